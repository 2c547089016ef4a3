//! A start-up computation whose result is known, run on the chosen device.
//!
//! It multiplies two fixed 32×32 matrices, applies a row softmax and reads the result back
//! (asynchronously, as WebGPU requires), then compares it with the same computation in plain
//! f64 Rust. A device that compiles kernels wrongly or returns garbage fails here, not later.

use burn::tensor::{Device, Tensor, TensorData, activation::softmax};

/// Side of the square matrices of the self-test.
const SIDE: usize = 32;
/// Largest absolute difference from the reference that still counts as correct.
const TOLERANCE: f64 = 1e-4;

/// The outcome of the start-up self-test.
#[derive(Clone, Debug, PartialEq)]
pub struct SelfTestReport {
    /// Weighted sum of the device's result; equals [`reference_checksum`] up to rounding.
    pub checksum: f64,
    /// Largest absolute difference between the device's and the reference result.
    pub max_error: f64,
}

impl SelfTestReport {
    /// Whether the device's result matches the reference.
    pub fn passed(&self) -> bool {
        self.max_error <= TOLERANCE
    }
}

fn left(i: usize, j: usize) -> f64 {
    (i as f64 * 0.37 + j as f64 * 0.11).sin()
}

fn right(i: usize, j: usize) -> f64 {
    (i as f64 * 0.23 - j as f64 * 0.19).cos()
}

fn matrix(entry: fn(usize, usize) -> f64) -> Vec<f32> {
    (0..SIDE * SIDE)
        .map(|k| entry(k / SIDE, k % SIDE) as f32)
        .collect()
}

fn reference_result() -> Vec<f64> {
    let mut out = vec![0.0; SIDE * SIDE];
    for i in 0..SIDE {
        let row: Vec<f64> = (0..SIDE)
            .map(|j| (0..SIDE).map(|k| left(i, k) * right(k, j)).sum())
            .collect();
        let max = row.iter().cloned().fold(f64::MIN, f64::max);
        let total: f64 = row.iter().map(|v| (v - max).exp()).sum();
        for j in 0..SIDE {
            out[i * SIDE + j] = (row[j] - max).exp() / total;
        }
    }
    out
}

fn checksum(values: impl Iterator<Item = f64>) -> f64 {
    values
        .enumerate()
        .map(|(k, v)| (k % 97 + 1) as f64 * v)
        .sum()
}

/// The checksum a correct device must report, computed without burn.
pub fn reference_checksum() -> f64 {
    checksum(reference_result().into_iter())
}

/// Runs the self-test on `device` and reports how close it came to the reference.
pub async fn run_self_test(device: &Device) -> Result<SelfTestReport, String> {
    let a = Tensor::<2>::from_data(TensorData::new(matrix(left), [SIDE, SIDE]), device);
    let b = Tensor::<2>::from_data(TensorData::new(matrix(right), [SIDE, SIDE]), device);
    let result = softmax(a.matmul(b), 1);
    let data = result
        .into_data_async()
        .await
        .map_err(|e| format!("reading the self-test result back failed: {e:?}"))?;
    let values = data
        .try_into_vec_as::<f32>()
        .map_err(|e| format!("self-test result has an unexpected type: {e:?}"))?;
    let reference = reference_result();
    let max_error = values
        .iter()
        .zip(&reference)
        .map(|(v, r)| (*v as f64 - r).abs())
        .fold(0.0, f64::max);
    Ok(SelfTestReport {
        checksum: checksum(values.iter().map(|v| *v as f64)),
        max_error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flex_device_passes_the_self_test() {
        let report = futures_executor::block_on(run_self_test(&Device::flex())).unwrap();
        assert!(report.passed(), "max error {}", report.max_error);
        assert!((report.checksum - reference_checksum()).abs() < 1e-3);
    }

    #[test]
    fn reference_rows_are_probability_distributions() {
        let reference = reference_result();
        for row in reference.chunks(SIDE) {
            assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn a_wrong_result_fails() {
        let report = SelfTestReport {
            checksum: 0.0,
            max_error: 0.5,
        };
        assert!(!report.passed());
    }
}

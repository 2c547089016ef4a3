//! A step the size of the network's widest layers, run on a device so that start-up can compare
//! the devices by speed rather than by presence. The caller holds the clock (a page has
//! `performance.now()`, a process `Instant`).

use burn::tensor::{Device, Tensor, TensorData, activation::relu};

/// Points in one view of a scan, as the network encodes them.
const POINTS: usize = 2048;
/// The network's width and its feed-forward width.
const WIDTH: usize = 128;
const HIDDEN: usize = 256;

fn values(rows: usize, cols: usize, phase: f32) -> TensorData {
    let data = (0..rows * cols)
        .map(|k| ((k as f32) * 0.013 + phase).sin() * 0.1)
        .collect::<Vec<f32>>();
    TensorData::new(data, [rows, cols])
}

/// Runs one feed-forward step over a view's worth of points on `device` (2048×128 → 256 → 128,
/// 134 M multiply-adds) and reads its sum back, as a prediction reads its outputs back.
pub async fn run_speed_probe(device: &Device) -> Result<f32, String> {
    let points = Tensor::<2>::from_data(values(POINTS, WIDTH, 0.0), device);
    let up = Tensor::<2>::from_data(values(WIDTH, HIDDEN, 0.5), device);
    let down = Tensor::<2>::from_data(values(HIDDEN, WIDTH, 1.0), device);
    let out = relu(points.matmul(up)).matmul(down).sum();
    let data = out
        .into_data_async()
        .await
        .map_err(|e| format!("reading the speed probe back failed: {e:?}"))?;
    data.try_into_vec_as::<f32>()
        .map_err(|e| format!("the speed probe has an unexpected type: {e:?}"))?
        .first()
        .copied()
        .ok_or_else(|| "the speed probe returned nothing".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_probe_gives_the_same_sum_as_plain_arithmetic() {
        let sum = futures_executor::block_on(run_speed_probe(&Device::flex())).unwrap();
        let at = |d: &TensorData, r: usize, c: usize, cols: usize| {
            d.as_slice::<f32>().unwrap()[r * cols + c] as f64
        };
        let (p, u, w) = (
            values(POINTS, WIDTH, 0.0),
            values(WIDTH, HIDDEN, 0.5),
            values(HIDDEN, WIDTH, 1.0),
        );
        // Σ_i Σ_j relu(Σ_k p_ik u_kj) · (Σ_c w_jc), over every row.
        let w_rows: Vec<f64> = (0..HIDDEN)
            .map(|j| (0..WIDTH).map(|c| at(&w, j, c, WIDTH)).sum())
            .collect();
        let row_total = |i: usize| -> f64 {
            (0..HIDDEN)
                .map(|j| {
                    let h: f64 = (0..WIDTH)
                        .map(|k| at(&p, i, k, WIDTH) * at(&u, k, j, HIDDEN))
                        .sum();
                    h.max(0.0) * w_rows[j]
                })
                .sum()
        };
        let expected: f64 = (0..POINTS).map(row_total).sum();
        assert!(
            (sum as f64 - expected).abs() <= 1e-3 * expected.abs().max(1.0),
            "probe {sum}, arithmetic {expected}"
        );
    }
}

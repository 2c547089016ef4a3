//! Start-up: choose the compute device and prove it with the self-test.

use crate::adapter_info::webgpu_adapter_description;
use predict::compute::{
    ComputeBackend, ComputeDevice, SelfTestReport, run_self_test, select_device,
};
use std::fmt;

/// Where start-up stands, as the status line shows it.
#[derive(Clone, Debug)]
pub enum Startup {
    /// The device is being chosen and tested.
    Pending,
    /// The device computed the self-test correctly.
    Ready {
        /// The chosen device.
        device: ComputeDevice,
        /// Its self-test result.
        report: SelfTestReport,
    },
    /// The device could not be used.
    Failed {
        /// The backend that was tried, if one was chosen.
        backend: Option<ComputeBackend>,
        /// What went wrong, for the user.
        message: String,
    },
}

impl Startup {
    /// A short machine-readable state for the page: `pending`, `ready` or `failed`.
    pub fn state_name(&self) -> &'static str {
        match self {
            Startup::Pending => "pending",
            Startup::Ready { .. } => "ready",
            Startup::Failed { .. } => "failed",
        }
    }

    /// `webgpu`, `cpu`, or empty while none is chosen.
    pub fn backend_name(&self) -> &'static str {
        let backend = match self {
            Startup::Ready { device, .. } => Some(&device.backend),
            Startup::Failed { backend, .. } => backend.as_ref(),
            Startup::Pending => None,
        };
        match backend {
            Some(ComputeBackend::Gpu { .. }) => "webgpu",
            Some(ComputeBackend::Cpu { .. }) => "cpu",
            None => "",
        }
    }

    /// Why the GPU was not used, for the status line's tooltip, or empty.
    pub fn fallback_reason(&self) -> String {
        match self {
            Startup::Ready {
                device:
                    ComputeDevice {
                        backend:
                            ComputeBackend::Cpu {
                                reason: Some(reason),
                            },
                        ..
                    },
                ..
            } => reason.clone(),
            _ => String::new(),
        }
    }

    /// The self-test checksum with enough digits to compare, or empty.
    pub fn checksum_text(&self) -> String {
        match self {
            Startup::Ready { report, .. } => format!("{:.6}", report.checksum),
            _ => String::new(),
        }
    }
}

impl fmt::Display for Startup {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Startup::Pending => write!(f, "Starting the compute engine…"),
            Startup::Ready { device, report } => {
                write!(f, "Computing on {}: self-test passed", device.backend)?;
                write!(f, " (checksum {:.6}).", report.checksum)?;
                if let ComputeBackend::Cpu { reason: Some(_) } = &device.backend {
                    write!(f, " This browser offers no usable WebGPU adapter.")?;
                }
                Ok(())
            }
            Startup::Failed { message, .. } => write!(f, "Compute unavailable: {message}"),
        }
    }
}

/// Chooses the device, runs the self-test on it and falls back to the CPU if the GPU fails it.
pub async fn start_compute() -> Startup {
    let mut chosen = select_device().await;
    if let ComputeBackend::Gpu { adapter } = &mut chosen.backend
        && let Some(description) = webgpu_adapter_description().await
    {
        *adapter = description;
    }
    match test_device(chosen).await {
        Ok(ready) => ready,
        Err((ComputeBackend::Gpu { adapter }, message)) => {
            let reason = format!("{adapter} failed the self-test: {message}");
            test_device(ComputeDevice::cpu(Some(reason)))
                .await
                .unwrap_or_else(|(backend, message)| Startup::Failed {
                    backend: Some(backend),
                    message,
                })
        }
        Err((backend, message)) => Startup::Failed {
            backend: Some(backend),
            message,
        },
    }
}

async fn test_device(device: ComputeDevice) -> Result<Startup, (ComputeBackend, String)> {
    match run_self_test(&device.device).await {
        Ok(report) if report.passed() => Ok(Startup::Ready { device, report }),
        Ok(report) => Err((
            device.backend,
            format!("result off by {:.2e}", report.max_error),
        )),
        Err(message) => Err((device.backend, message)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use predict::compute::reference_checksum;
    use wasm_bindgen_test::*;

    wasm_bindgen_test_configure!(run_in_browser);

    #[wasm_bindgen_test]
    async fn start_up_computes_the_reference_result() {
        let startup = start_compute().await;
        let Startup::Ready { report, .. } = &startup else {
            panic!("start-up failed: {startup}");
        };
        assert!((report.checksum - reference_checksum()).abs() < 1e-3);
        assert_eq!(startup.state_name(), "ready");
        // web/webdriver.json starts Chromium with --enable-unsafe-webgpu (SwiftShader).
        assert_eq!(startup.backend_name(), "webgpu", "{startup}");
    }

    #[wasm_bindgen_test]
    async fn flex_runs_in_the_browser() {
        let report = run_self_test(&ComputeDevice::cpu(None).device)
            .await
            .unwrap();
        assert!(report.passed(), "max error {}", report.max_error);
    }

    #[wasm_bindgen_test]
    fn pending_state_has_no_backend() {
        assert_eq!(Startup::Pending.backend_name(), "");
        assert_eq!(Startup::Pending.checksum_text(), "");
    }
}

//! Start-up: choose the compute device by speed, not by presence, and prove it with the self-test.
//!
//! The page's own wasm module computes on the CPU only; the WebGPU path lives in a second module
//! (the `web_gpu` crate, about two thirds of the code), which the network worker loads only where
//! a WebGPU path is worth trying ([`choose_module`]), so that a first visit downloads it only
//! there. A GPU must pass the self-test first. A software WebGPU adapter (SwiftShader, what a machine
//! without GPU drivers offers) is never preferred to the CPU. Otherwise both paths run the same
//! network-sized step ([`run_speed_probe`]) and the faster one is taken. The page's address can
//! ask for one path: `?compute=cpu` or `?compute=webgpu`. The status line says why it chose.

use crate::adapter_info::webgpu_adapter_info;
use crate::stopwatch::now;
use crate::worker_protocol::ComputeStatus;
use predict::Device;
use predict::compute::{
    ComputeBackend, ComputeDevice, SelfTestReport, run_self_test, run_speed_probe, select_device,
};
use serde::{Deserialize, Serialize};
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
        /// Why this device was chosen, for the user.
        why: String,
    },
    /// The device could not be used.
    Failed {
        /// The backend that was tried, if one was chosen.
        backend: Option<ComputeBackend>,
        /// What went wrong, for the user.
        message: String,
    },
}

/// The compute path the page's address asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Requested {
    /// `?compute=cpu`.
    Cpu,
    /// `?compute=webgpu`.
    WebGpu,
}

/// The path a query string (`?compute=webgpu&…`) asks for, if it names one.
pub fn requested_in(search: &str) -> Option<Requested> {
    search
        .trim_start_matches('?')
        .split('&')
        .find_map(|pair| match pair.split_once('=') {
            Some(("compute", "cpu")) => Some(Requested::Cpu),
            Some(("compute", "webgpu")) => Some(Requested::WebGpu),
            _ => None,
        })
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

    /// Why the device was chosen, or empty.
    pub fn why(&self) -> String {
        match self {
            Startup::Ready { why, .. } => why.clone(),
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

    /// The device to compute on: the chosen one, or the CPU when none could be used.
    pub fn device(&self) -> Device {
        match self {
            Startup::Ready { device, .. } => device.device.clone(),
            _ => Device::flex(),
        }
    }

    /// What the page's status line shows of it.
    pub fn status(&self) -> ComputeStatus {
        ComputeStatus {
            state: self.state_name().into(),
            backend: self.backend_name().into(),
            checksum: self.checksum_text(),
            why: self.why(),
            text: self.to_string(),
        }
    }
}

impl fmt::Display for Startup {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Startup::Pending => write!(f, "Starting the compute engine…"),
            Startup::Ready {
                device,
                report,
                why,
            } => {
                write!(f, "Computing on {}: self-test passed", device.backend)?;
                write!(f, " (checksum {:.6}). Why: {why}.", report.checksum)
            }
            Startup::Failed { message, .. } => write!(f, "Compute unavailable: {message}"),
        }
    }
}

/// Which build of the app the network worker runs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum WorkerModule {
    /// The page's own module, which computes on the CPU only, chosen for `why`.
    Cpu {
        /// Why the CPU, for the status line.
        why: String,
    },
    /// The WebGPU module, which chooses between its GPU and its CPU path ([`start_compute`]).
    Gpu,
}

/// The module the network worker should run: the WebGPU one only where the browser offers a
/// hardware adapter, or the address asks for WebGPU.
pub async fn choose_module(requested: Option<Requested>) -> WorkerModule {
    if requested == Some(Requested::Cpu) {
        return WorkerModule::Cpu {
            why: ASKED_FOR_CPU.into(),
        };
    }
    match webgpu_adapter_info().await {
        None => WorkerModule::Cpu {
            why: no_usable_adapter("navigator.gpu gives none"),
        },
        Some(info) if info.software && requested != Some(Requested::WebGpu) => WorkerModule::Cpu {
            why: software_only(&info.description),
        },
        Some(_) => WorkerModule::Gpu,
    }
}

/// Why the CPU when the address asks for it.
const ASKED_FOR_CPU: &str = "the address asks for it (?compute=cpu)";

/// Why the CPU when no WebGPU adapter can be used, for `reason`.
fn no_usable_adapter(reason: &str) -> String {
    format!("this browser offers no usable WebGPU adapter ({reason})")
}

/// Why the CPU when the only adapter, `adapter`, draws in software.
fn software_only(adapter: &str) -> String {
    format!("the only WebGPU adapter, {adapter}, is a software renderer, slower than the CPU path")
}

/// The path the page's own address asks for.
pub fn requested_by_address() -> Option<Requested> {
    let search = web_sys::window()?.location().search().ok()?;
    requested_in(&search)
}

/// Chooses the device (see the module's doc), or the `requested` one, and proves it with the
/// self-test.
pub async fn start_compute(requested: Option<Requested>) -> Startup {
    if requested == Some(Requested::Cpu) {
        return on_cpu(ASKED_FOR_CPU.into()).await;
    }
    let mut chosen = select_device().await;
    let adapter = match &mut chosen.backend {
        ComputeBackend::Gpu { adapter } => adapter,
        ComputeBackend::Cpu { reason } => {
            return on_cpu(no_usable_adapter(reason.as_deref().unwrap_or("none"))).await;
        }
    };
    let info = webgpu_adapter_info().await;
    if let Some(info) = &info {
        adapter.clone_from(&info.description);
    }
    let adapter = adapter.clone();
    let report = match test_device(&chosen.device).await {
        Ok(report) => report,
        Err(message) => return on_cpu(format!("{adapter} failed the self-test: {message}")).await,
    };
    let gpu = |why: String| Startup::Ready {
        device: chosen.clone(),
        report: report.clone(),
        why,
    };
    if requested == Some(Requested::WebGpu) {
        return gpu("the address asks for it (?compute=webgpu)".into());
    }
    if info.is_some_and(|info| info.software) {
        return on_cpu(software_only(&adapter)).await;
    }
    match (
        time_probe(&chosen.device).await,
        time_probe(&Device::flex()).await,
    ) {
        (Ok(gpu_ms), Ok(cpu_ms)) => {
            let timing = format!(
                "a network-sized step took {gpu_ms:.0} ms on WebGPU and {cpu_ms:.0} ms on the CPU"
            );
            if gpu_ms <= cpu_ms {
                gpu(timing)
            } else {
                on_cpu(timing).await
            }
        }
        (Err(message), _) => on_cpu(format!("{adapter} failed the speed probe: {message}")).await,
        (Ok(_), Err(_)) => gpu("the CPU failed the speed probe".into()),
    }
}

/// The CPU, after the GPU device was lost for `reason`.
pub async fn after_gpu_loss(reason: &str) -> Startup {
    on_cpu(format!(
        "the GPU device was lost ({reason}), so the page moved to the CPU and kept the design"
    ))
    .await
}

/// The CPU, chosen for `why`, once it passes the self-test.
pub async fn on_cpu(why: String) -> Startup {
    let device = ComputeDevice::cpu(Some(why.clone()));
    match test_device(&device.device).await {
        Ok(report) => Startup::Ready {
            device,
            report,
            why,
        },
        Err(message) => Startup::Failed {
            backend: Some(device.backend),
            message,
        },
    }
}

/// The self-test's report when `device` passes it, or what went wrong.
async fn test_device(device: &Device) -> Result<SelfTestReport, String> {
    match run_self_test(device).await {
        Ok(report) if report.passed() => Ok(report),
        Ok(report) => Err(format!("result off by {:.2e}", report.max_error)),
        Err(message) => Err(message),
    }
}

/// Milliseconds the speed probe takes on `device`, after one run that compiles its kernels.
async fn time_probe(device: &Device) -> Result<f64, String> {
    run_speed_probe(device).await?;
    let started = now();
    run_speed_probe(device).await?;
    Ok(now() - started)
}

#[cfg(test)]
mod tests {
    use super::*;
    use predict::compute::reference_checksum;
    use wasm_bindgen_test::*;

    wasm_bindgen_test_configure!(run_in_browser);

    #[wasm_bindgen_test]
    async fn start_up_prefers_the_cpu_to_a_software_adapter_and_says_so() {
        // web/webdriver.json starts Chromium with --enable-unsafe-webgpu (SwiftShader).
        let WorkerModule::Cpu { why } = choose_module(None).await else {
            panic!("the WebGPU module was chosen for a software adapter");
        };
        assert!(why.contains("software renderer"), "{why}");
        let startup = on_cpu(why).await;
        let Startup::Ready { report, .. } = &startup else {
            panic!("start-up failed: {startup}");
        };
        assert!((report.checksum - reference_checksum()).abs() < 1e-3);
        assert_eq!(startup.state_name(), "ready");
        assert_eq!(startup.backend_name(), "cpu", "{startup}");
        assert!(startup.to_string().contains("Why: the only WebGPU adapter"));
        let status = startup.status();
        assert_eq!(
            (status.state.as_str(), status.backend.as_str()),
            ("ready", "cpu")
        );
        assert_eq!(status.checksum, startup.checksum_text());
    }

    #[wasm_bindgen_test]
    async fn the_address_decides_the_module_when_it_names_a_path() {
        assert_eq!(
            choose_module(Some(Requested::WebGpu)).await,
            WorkerModule::Gpu
        );
        assert_eq!(
            choose_module(Some(Requested::Cpu)).await,
            WorkerModule::Cpu {
                why: ASKED_FOR_CPU.into()
            }
        );
    }

    #[wasm_bindgen_test]
    async fn the_cpu_module_says_it_has_no_gpu_path_when_asked_for_one() {
        let startup = start_compute(Some(Requested::WebGpu)).await;
        assert_eq!(startup.backend_name(), "cpu", "{startup}");
        assert!(
            startup.why().contains("built without GPU support"),
            "{startup}"
        );
    }

    #[wasm_bindgen_test]
    async fn the_probe_takes_measurable_time_on_the_cpu() {
        let ms = time_probe(&Device::flex()).await.unwrap();
        assert!(ms > 0.0 && ms < 5_000.0, "{ms} ms");
    }

    #[wasm_bindgen_test]
    fn the_address_can_ask_for_either_path() {
        assert_eq!(requested_in("?compute=cpu"), Some(Requested::Cpu));
        assert_eq!(requested_in("?a=1&compute=webgpu"), Some(Requested::WebGpu));
        assert_eq!(requested_in("?compute=tpu"), None);
        assert_eq!(requested_in(""), None);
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

//! Run-time choice between the GPU (WebGPU or native wgpu) and the CPU (flex).

use burn::tensor::Device;
use std::fmt;

/// Which kind of hardware the network runs on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ComputeBackend {
    /// A GPU reached through wgpu (WebGPU in the browser); `adapter` describes it.
    Gpu {
        /// The adapter's own description (vendor, name, driver) as the platform reports it.
        adapter: String,
    },
    /// The pure-Rust CPU backend (burn's flex).
    Cpu {
        /// Why the GPU was not used, when one was tried.
        reason: Option<String>,
    },
}

impl fmt::Display for ComputeBackend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ComputeBackend::Gpu { adapter } => write!(f, "WebGPU ({adapter})"),
            ComputeBackend::Cpu { .. } => write!(f, "CPU (flex)"),
        }
    }
}

/// A burn device together with a description of what it is.
#[derive(Clone, Debug)]
pub struct ComputeDevice {
    /// The device every tensor of the session is created on.
    pub device: Device,
    /// What kind of hardware `device` is.
    pub backend: ComputeBackend,
}

impl ComputeDevice {
    /// The CPU device (flex), with the reason the GPU was not taken.
    pub fn cpu(reason: Option<String>) -> Self {
        Self {
            device: Device::flex(),
            backend: ComputeBackend::Cpu { reason },
        }
    }
}

/// Picks the GPU when one can be initialised and the CPU otherwise.
///
/// Call it once per process: burn's wgpu runtime cannot be initialised twice.
pub async fn select_device() -> ComputeDevice {
    #[cfg(any(feature = "wgpu", feature = "webgpu"))]
    {
        match Device::wgpu_options().init_with_setup_async().await {
            Ok((device, setup)) => {
                let backend = ComputeBackend::Gpu {
                    adapter: describe_adapter(&setup.adapter.get_info()),
                };
                ComputeDevice { device, backend }
            }
            Err(error) => ComputeDevice::cpu(Some(error.to_string())),
        }
    }
    #[cfg(not(any(feature = "wgpu", feature = "webgpu")))]
    {
        ComputeDevice::cpu(Some("built without GPU support".into()))
    }
}

#[cfg(any(feature = "wgpu", feature = "webgpu"))]
fn describe_adapter(info: &burn::tensor::wgpu::wgpu::AdapterInfo) -> String {
    let parts = [
        info.name.as_str(),
        info.driver.as_str(),
        info.driver_info.as_str(),
    ];
    let described: Vec<&str> = parts.into_iter().filter(|p| !p.is_empty()).collect();
    if described.is_empty() {
        format!("{:?} adapter", info.backend)
    } else {
        described.join(" / ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cpu_device_is_labelled_cpu() {
        let chosen = ComputeDevice::cpu(None);
        assert_eq!(chosen.backend.to_string(), "CPU (flex)");
    }

    #[test]
    fn gpu_label_names_the_adapter() {
        let backend = ComputeBackend::Gpu {
            adapter: "google / swiftshader".into(),
        };
        assert_eq!(backend.to_string(), "WebGPU (google / swiftshader)");
    }
}

//! Choosing the compute device at start-up, proving that it computes correctly and timing it.

mod backend;
mod self_test;
mod speed_probe;

pub use backend::{ComputeBackend, ComputeDevice, select_device};
pub use self_test::{SelfTestReport, reference_checksum, run_self_test};
pub use speed_probe::run_speed_probe;

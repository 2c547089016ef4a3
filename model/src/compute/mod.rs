//! Choosing the compute device at start-up and proving that it computes correctly.

mod backend;
mod self_test;

pub use backend::{ComputeBackend, ComputeDevice, select_device};
pub use self_test::{SelfTestReport, reference_checksum, run_self_test};

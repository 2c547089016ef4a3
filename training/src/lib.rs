//! Training the PersonalTailor network of the `model` crate: dataset items read through the
//! drape and pattern crates' own readers, batches, losses, part transplants, prompt mixing and
//! the optimizer step. Nothing here reaches the browser build.

pub mod batch;
pub mod example_loader;
pub mod losses;
pub mod prompt_mixing;
pub mod scan_like;
pub mod synthetic;
pub mod train_step;
pub mod training_set;
pub mod transplant;

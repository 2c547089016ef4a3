//! A user's design: the predicted pattern and its edit history, prompt interpretation and share links.

pub mod document;
pub mod edit;
pub mod garment_types;
pub mod history;
pub mod instruction;
pub mod interpret;
pub mod limits;
pub mod link;
pub mod operation;
pub mod reshape;
pub mod sketch;
pub mod slotted_pattern;
mod vocabulary;
mod words;

pub use document::{DESIGN_VERSION, Design};
pub use edit::Edit;
pub use history::History;
pub use instruction::{Instruction, SlotState};
pub use interpret::{Interpretation, interpret};
pub use link::{LinkError, decode, encode};
pub use operation::SlotOperation;
pub use reshape::{Change, Landmark, Reshape, ReshapedPart, read_reshapes};
pub use sketch::{Sketch, SketchFrame};
pub use slotted_pattern::{SlottedPattern, slots_by_panel_name};

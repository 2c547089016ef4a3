//! One user edit of the instruction: a toggle, a prompt, a sketch or a cleared sketch.

use serde::{Deserialize, Serialize};

use crate::instruction::{Instruction, SlotState};
use crate::operation::SlotOperation;
use crate::reshape::Reshape;
use crate::sketch::{Sketch, SketchFrame};

/// An edit of the instruction, as kept in the history and in share links.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Edit {
    /// Switch one slot on (an off slot gets a text prompt) or off.
    Toggle {
        /// The slot, 0..23.
        slot: usize,
        /// Whether it is switched on.
        on: bool,
    },
    /// A text prompt with the operations it was interpreted as, stored so that a link
    /// replays identically whatever later versions make of the text.
    Prompt {
        /// The prompt as typed.
        text: String,
        /// The operations it was interpreted as.
        operations: Vec<SlotOperation>,
        /// The lengths and widths it asked for (none in links made before they existed).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        reshapes: Vec<Reshape>,
    },
    /// A sketch of one slot's silhouette, which switches the slot on with that sketch.
    Sketch {
        /// The slot, 0..23.
        slot: usize,
        /// Stroke steps `[dx, dy, pen]` (see [`Sketch::steps`]).
        strokes: Vec<[f32; 3]>,
        /// The size and place it was drawn at, over the panel's guide (none in links made
        /// before frames existed, and none where no panel was there to draw over).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        frame: Option<SketchFrame>,
    },
    /// Drop a slot's sketch: the slot goes back to its text prompt.
    ClearSketch {
        /// The slot, 0..23.
        slot: usize,
    },
}

impl Edit {
    /// The instruction after this edit; a slot that does not exist changes nothing.
    pub fn apply(&self, instruction: &Instruction) -> Instruction {
        match self {
            Edit::Toggle { slot, on } => instruction.switched(*slot, *on),
            Edit::Prompt {
                operations,
                reshapes,
                ..
            } => instruction.after_prompt(operations, reshapes),
            Edit::Sketch {
                slot,
                strokes,
                frame,
            } => instruction.with_slot(
                *slot,
                SlotState::Sketch(Sketch {
                    steps: strokes.clone(),
                    frame: *frame,
                }),
            ),
            Edit::ClearSketch { slot } => match instruction.slots.get(*slot) {
                Some(SlotState::Sketch(_)) => instruction.with_slot(*slot, SlotState::Text),
                _ => instruction.clone(),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interpret::interpret;

    #[test]
    fn toggle_sketch_and_clear_change_one_slot() {
        let start = Instruction::all_text();
        let off = Edit::Toggle { slot: 7, on: false }.apply(&start);
        assert_eq!(off.slots[7], SlotState::Off);
        assert_eq!(off.slots[8], SlotState::Text);
        let strokes = vec![[0.1, 0.0, 1.0], [0.0, 0.1, 0.0]];
        let frame = Some(SketchFrame {
            centre_cm: [1.0, 2.0],
            extent_cm: 30.0,
        });
        let sketched = Edit::Sketch {
            slot: 7,
            strokes: strokes.clone(),
            frame,
        }
        .apply(&off);
        assert_eq!(
            sketched.slots[7],
            SlotState::Sketch(Sketch {
                steps: strokes,
                frame
            })
        );
        let cleared = Edit::ClearSketch { slot: 7 }.apply(&sketched);
        assert_eq!(cleared, start);
        assert_eq!(Edit::ClearSketch { slot: 7 }.apply(&off), off);
    }

    #[test]
    fn a_prompt_replays_its_stored_operations() {
        let text = "make it a skirt";
        let edit = Edit::Prompt {
            text: text.into(),
            operations: interpret(text).operations,
            reshapes: Vec::new(),
        };
        let skirt = edit.apply(&Instruction::all_text());
        assert_eq!(skirt.active().iter().filter(|&&on| on).count(), 2);
        let stale = Edit::Prompt {
            text: text.into(),
            operations: vec![SlotOperation::Remove(0)],
            reshapes: Vec::new(),
        };
        assert_eq!(
            stale
                .apply(&Instruction::all_text())
                .active()
                .iter()
                .filter(|&&on| on)
                .count(),
            22
        );
    }

    #[test]
    fn edits_serialize_with_a_kind_tag() {
        let edit = Edit::Toggle { slot: 3, on: true };
        let json = serde_json::to_string(&edit).unwrap();
        assert_eq!(json, r#"{"kind":"toggle","slot":3,"on":true}"#);
        let clear: Edit = serde_json::from_str(r#"{"kind":"clear_sketch","slot":2}"#).unwrap();
        assert_eq!(clear, Edit::ClearSketch { slot: 2 });
        let old_sketch: Edit =
            serde_json::from_str(r#"{"kind":"sketch","slot":2,"strokes":[[0.5,0.5,1.0]]}"#)
                .unwrap();
        assert!(matches!(old_sketch, Edit::Sketch { frame: None, .. }));
        assert!(serde_json::from_str::<Edit>(r#"{"kind":"explode"}"#).is_err());
    }

    #[test]
    fn edits_on_missing_slots_change_nothing() {
        let start = Instruction::all_text();
        for edit in [
            Edit::Toggle {
                slot: 23,
                on: false,
            },
            Edit::Sketch {
                slot: 99,
                strokes: vec![],
                frame: None,
            },
            Edit::ClearSketch { slot: usize::MAX },
        ] {
            assert_eq!(edit.apply(&start), start);
        }
    }

    #[test]
    fn a_prompt_with_words_with_content_adds_its_reshapes_to_the_instruction() {
        let text = "sleeves 10 cm longer";
        let reading = interpret(text);
        let edit = Edit::Prompt {
            text: text.into(),
            operations: reading.operations.clone(),
            reshapes: reading.reshapes.clone(),
        };
        let start = Instruction::all_text();
        let next = edit.apply(&start);
        assert_eq!(next.slots, start.slots, "no slot switches");
        assert_eq!(next.reshapes, reading.reshapes);
        assert_eq!(
            edit.apply(&next).reshapes.len(),
            2,
            "a second time, twice as long"
        );
    }
}

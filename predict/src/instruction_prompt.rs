//! A design's instruction (the editor's slot states) as the network's prompt.

use design::{Instruction, SlotState};
use model::inference::{Prompt, SlotPrompt};
use model::sketch_strokes::encoder_steps;

/// The network's prompt for `instruction`: off slots inactive, text slots by their text
/// prompt, sketched slots by their strokes.
pub fn instruction_prompt(instruction: &Instruction) -> Prompt {
    Prompt {
        slots: instruction
            .slots
            .iter()
            .map(|state| match state {
                SlotState::Off => SlotPrompt::Inactive,
                SlotState::Text => SlotPrompt::Text,
                SlotState::Sketch(sketch) => SlotPrompt::Sketch(
                    encoder_steps(&sketch.steps).unwrap_or_else(|| sketch.steps.clone()),
                ),
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_slot_state_maps_to_its_prompt() {
        let instruction = Instruction::from_active(&[true, false, true]).with_slot(
            2,
            SlotState::Sketch(design::Sketch::shape(vec![
                [0.1, 0.2, 0.0],
                [0.0, 0.1, 1.0],
            ])),
        );
        let prompt = instruction_prompt(&instruction);
        assert_eq!(prompt.slots.len(), model::SLOT_COUNT);
        assert_eq!(prompt.slots[0], SlotPrompt::Text);
        assert_eq!(prompt.slots[1], SlotPrompt::Inactive);
        // A sketch of any count of steps reaches the encoder as the steps it was trained on.
        let steps = model::sketch_strokes::SKETCH_STEPS;
        assert!(matches!(&prompt.slots[2], SlotPrompt::Sketch(s) if s.len() == steps));
        assert_eq!(prompt.slots[3], SlotPrompt::Inactive);
    }
}

//! One change of the instruction that a prompt asks for.

use serde::{Deserialize, Serialize};

use crate::garment_types::garment_slots;
use crate::instruction::Instruction;

/// A change of the slots, as interpreted from a prompt.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlotOperation {
    /// Switch on exactly the slots of this garment type (one of the 19 template names);
    /// slots that stay on keep their prompts.
    Garment(String),
    /// Switch this slot on.
    Add(usize),
    /// Switch this slot off.
    Remove(usize),
}

impl SlotOperation {
    /// The instruction after this operation; an unknown garment or slot changes nothing.
    pub fn apply(&self, instruction: &Instruction) -> Instruction {
        match self {
            SlotOperation::Garment(name) => match garment_slots(name) {
                Some(slots) => slots
                    .iter()
                    .enumerate()
                    .fold(instruction.clone(), |next, (slot, &on)| {
                        next.switched(slot, on)
                    }),
                None => instruction.clone(),
            },
            SlotOperation::Add(slot) => instruction.switched(*slot, true),
            SlotOperation::Remove(slot) => instruction.switched(*slot, false),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instruction::SlotState;

    #[test]
    fn garment_sets_exactly_its_slots_and_keeps_sketches() {
        let sketch = SlotState::Sketch(crate::Sketch::shape(vec![[0.5, 0.0, 1.0]]));
        let start = Instruction::all_text().with_slot(9, sketch.clone());
        let skirt = SlotOperation::Garment("skirt_2_panels".into()).apply(&start);
        let on: Vec<usize> = (0..skirt.slots.len())
            .filter(|&s| skirt.slots[s].is_on())
            .collect();
        assert_eq!(on, [9, 10]);
        assert_eq!(skirt.slots[9], sketch);
    }

    #[test]
    fn add_and_remove_switch_one_slot_and_unknowns_change_nothing() {
        let start = Instruction::from_active(&[]);
        let added = SlotOperation::Add(7).apply(&start);
        assert_eq!(added.slots[7], SlotState::Text);
        assert_eq!(SlotOperation::Remove(7).apply(&added), start);
        assert_eq!(SlotOperation::Add(99).apply(&start), start);
        assert_eq!(SlotOperation::Garment("kilt".into()).apply(&start), start);
    }
}

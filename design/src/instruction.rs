//! The instruction the network decodes under: one prompt state per panel class slot.

use pattern::classes::PANEL_CLASS_COUNT;
use serde::{Deserialize, Serialize};

use crate::operation::SlotOperation;
use crate::reshape::Reshape;
use crate::sketch::Sketch;

/// What one slot asks of the network.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlotState {
    /// The slot is switched off: the pattern has no panel there.
    Off,
    /// The slot is on and prompted by its text (the slot's name).
    Text,
    /// The slot is on and prompted by a sketch of its silhouette.
    Sketch(Sketch),
}

impl SlotState {
    /// Whether the slot is on (text or sketch).
    pub fn is_on(&self) -> bool {
        !matches!(self, SlotState::Off)
    }
}

/// The prompt state of all [`PANEL_CLASS_COUNT`] slots, in slot order, and the lengths and
/// widths asked of the predicted panels.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Instruction {
    /// One state per slot; exactly [`PANEL_CLASS_COUNT`] of them.
    pub slots: Vec<SlotState>,
    /// The reshapes applied to the predicted pattern, in order (none in designs saved before
    /// they existed).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reshapes: Vec<Reshape>,
}

impl Instruction {
    /// Every slot on, prompted by text.
    pub fn all_text() -> Instruction {
        Instruction {
            slots: vec![SlotState::Text; PANEL_CLASS_COUNT],
            reshapes: Vec::new(),
        }
    }

    /// Text prompts on the slots where `active` is true, the others off; missing entries are
    /// off and entries past the last slot are ignored.
    pub fn from_active(active: &[bool]) -> Instruction {
        Instruction {
            slots: (0..PANEL_CLASS_COUNT)
                .map(|slot| match active.get(slot) {
                    Some(true) => SlotState::Text,
                    _ => SlotState::Off,
                })
                .collect(),
            reshapes: Vec::new(),
        }
    }

    /// Whether each slot is on: the instruction mask.
    pub fn active(&self) -> Vec<bool> {
        self.slots.iter().map(SlotState::is_on).collect()
    }

    /// Whether each slot is prompted by a sketch.
    pub fn uses_sketch(&self) -> Vec<bool> {
        self.slots
            .iter()
            .map(|s| matches!(s, SlotState::Sketch(_)))
            .collect()
    }

    /// The same instruction with `slot` set to `state`; unchanged if there is no such slot.
    pub fn with_slot(&self, slot: usize, state: SlotState) -> Instruction {
        let mut next = self.clone();
        if let Some(s) = next.slots.get_mut(slot) {
            *s = state;
        }
        next
    }

    /// The instruction after a prompt read as `operations` (in order) and `reshapes` (added
    /// after its own).
    pub fn after_prompt(&self, operations: &[SlotOperation], reshapes: &[Reshape]) -> Instruction {
        let mut next = operations
            .iter()
            .fold(self.clone(), |next, op| op.apply(&next));
        next.reshapes.extend(reshapes.iter().copied());
        next
    }

    /// The same instruction with `slot` switched on (an off slot gets a text prompt, a
    /// prompted one keeps its prompt) or off.
    pub fn switched(&self, slot: usize, on: bool) -> Instruction {
        match (self.slots.get(slot), on) {
            (Some(SlotState::Off), true) => self.with_slot(slot, SlotState::Text),
            (Some(_), false) => self.with_slot(slot, SlotState::Off),
            _ => self.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_active_and_active_round_trip_and_pad() {
        let mut mask = vec![false; PANEL_CLASS_COUNT];
        mask[3] = true;
        mask[22] = true;
        let instruction = Instruction::from_active(&mask);
        assert_eq!(instruction.active(), mask);
        assert_eq!(instruction.slots[3], SlotState::Text);
        let short = Instruction::from_active(&[true, true]);
        assert_eq!(short.slots.len(), PANEL_CLASS_COUNT);
        assert_eq!(short.active().iter().filter(|&&on| on).count(), 2);
    }

    #[test]
    fn switching_on_keeps_a_sketch_and_off_drops_it() {
        let sketch = SlotState::Sketch(Sketch::shape(vec![[0.1, 0.2, 1.0]]));
        let instruction = Instruction::all_text().with_slot(5, sketch.clone());
        assert_eq!(instruction.switched(5, true).slots[5], sketch);
        assert_eq!(instruction.switched(5, false).slots[5], SlotState::Off);
        let off = instruction.switched(5, false);
        assert_eq!(off.switched(5, true).slots[5], SlotState::Text);
        assert!(instruction.uses_sketch()[5]);
        assert!(!off.uses_sketch()[5]);
    }

    #[test]
    fn slots_past_the_end_change_nothing() {
        let instruction = Instruction::all_text();
        assert_eq!(instruction.switched(PANEL_CLASS_COUNT, false), instruction);
        assert_eq!(
            instruction.with_slot(usize::MAX, SlotState::Off),
            instruction
        );
    }
}

//! The list of edits with a cursor: undo and redo over every edit.

use serde::{Deserialize, Serialize};

use crate::edit::Edit;
use crate::instruction::Instruction;

/// Every edit made, and how many of them are applied (the rest can be redone).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct History {
    /// The edits in the order they were made.
    pub edits: Vec<Edit>,
    /// How many edits, from the first, are applied; at most `edits.len()`.
    pub cursor: usize,
}

impl History {
    /// Applies a new edit after the applied ones, dropping the edits that were undone.
    pub fn push(&mut self, edit: Edit) {
        self.edits.truncate(self.applied().len());
        self.edits.push(edit);
        self.cursor = self.edits.len();
    }

    /// Whether there is an applied edit to undo.
    pub fn can_undo(&self) -> bool {
        !self.applied().is_empty()
    }

    /// Whether there is an undone edit to redo.
    pub fn can_redo(&self) -> bool {
        self.applied().len() < self.edits.len()
    }

    /// Undoes the last applied edit; returns whether there was one.
    pub fn undo(&mut self) -> bool {
        let can = self.can_undo();
        if can {
            self.cursor = self.applied().len() - 1;
        }
        can
    }

    /// Redoes the first undone edit; returns whether there was one.
    pub fn redo(&mut self) -> bool {
        let can = self.can_redo();
        if can {
            self.cursor = self.applied().len() + 1;
        }
        can
    }

    /// The applied edits (a cursor past the end counts as the end).
    pub fn applied(&self) -> &[Edit] {
        &self.edits[..self.cursor.min(self.edits.len())]
    }

    /// The instruction after the applied edits, starting from `initial`.
    pub fn instruction(&self, initial: &Instruction) -> Instruction {
        self.applied()
            .iter()
            .fold(initial.clone(), |next, edit| edit.apply(&next))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instruction::SlotState;

    fn toggle(slot: usize) -> Edit {
        Edit::Toggle { slot, on: false }
    }

    #[test]
    fn undo_and_redo_walk_the_edits() {
        let initial = Instruction::all_text();
        let mut history = History::default();
        assert!(!history.can_undo() && !history.can_redo());
        history.push(toggle(0));
        history.push(toggle(1));
        assert_eq!(history.instruction(&initial).slots[1], SlotState::Off);
        assert!(history.undo());
        let once = history.instruction(&initial);
        assert_eq!(
            (once.slots[0].clone(), once.slots[1].clone()),
            (SlotState::Off, SlotState::Text)
        );
        assert!(history.undo());
        assert_eq!(history.instruction(&initial), initial);
        assert!(!history.undo());
        assert!(history.redo() && history.redo());
        assert!(!history.redo());
        assert_eq!(
            history
                .instruction(&initial)
                .active()
                .iter()
                .filter(|&&on| !on)
                .count(),
            2
        );
    }

    #[test]
    fn pushing_after_undo_drops_the_redo_tail() {
        let mut history = History::default();
        history.push(toggle(0));
        history.push(toggle(1));
        history.undo();
        history.push(toggle(2));
        assert_eq!(history.edits, [toggle(0), toggle(2)]);
        assert!(!history.can_redo());
        assert_eq!(history.cursor, 2);
    }

    #[test]
    fn a_cursor_past_the_end_counts_as_the_end() {
        let mut history = History {
            edits: vec![toggle(4)],
            cursor: 9,
        };
        assert!(!history.can_redo());
        assert_eq!(
            history.instruction(&Instruction::all_text()).slots[4],
            SlotState::Off
        );
        assert!(history.undo());
        assert_eq!(history.cursor, 0);
    }
}

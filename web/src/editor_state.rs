//! The editor's state as a plain type, as leptos' TodoMVC keeps its todos: the open scan, the
//! design being edited, whether the network worker holds the scan's encoding, and the tickets
//! that let only the latest open or re-prediction land. The component holds it in one signal and
//! calls its methods.

use design::{Design, Edit, Instruction, SlottedPattern, slots_by_panel_name};
use pattern::classes::PANEL_CLASS_COUNT;

use crate::scan_source::OpenedScan;

/// The design being edited, with each panel's slot.
#[derive(Clone, Debug, PartialEq)]
struct Editing {
    design: Design,
    panel_slots: Vec<(String, usize)>,
    /// The pattern the scan was first predicted as (none for a design from a link): what the
    /// design's first instruction shows again, after an undo back to it.
    first: Option<SlottedPattern>,
}

/// A re-prediction to run: its ticket and the instruction.
pub struct Reprediction {
    /// Only the reprediction holding the latest ticket may land.
    pub ticket: u64,
    /// The instruction to decode under.
    pub instruction: Instruction,
}

/// Everything the editor knows about the current scan and design.
#[derive(Clone, Default)]
pub struct EditorState {
    scan: Option<OpenedScan>,
    editing: Option<Editing>,
    /// Whether the network worker holds the open scan's encoding, so that it can decode again.
    encoded: bool,
    opening: u64,
    decoding: u64,
}

impl EditorState {
    /// Starts opening a scan; the ticket says later whether it is still the latest.
    pub fn begin_open(&mut self) -> u64 {
        self.opening += 1;
        self.opening
    }

    /// Whether the open of `ticket` is still the latest.
    pub fn is_latest_open(&self, ticket: u64) -> bool {
        self.opening == ticket
    }

    /// A scan opened and predicted: its design starts with the predicted panels switched on.
    pub fn open(&mut self, scan: OpenedScan, prediction: SlottedPattern) {
        let mut active = [false; PANEL_CLASS_COUNT];
        for &(_, slot) in &prediction.panel_slots {
            if let Some(on) = active.get_mut(slot) {
                *on = true;
            }
        }
        self.editing = Some(Editing {
            design: Design::new(
                scan.name.clone(),
                Instruction::from_active(&active),
                prediction.pattern.clone(),
            ),
            panel_slots: prediction.panel_slots.clone(),
            first: Some(prediction),
        });
        self.encoded = true;
        self.scan = Some(scan);
    }

    /// A scan opened that the network could not predict: it is shown, with no design.
    pub fn open_without_design(&mut self, scan: OpenedScan) {
        self.editing = None;
        self.encoded = false;
        self.scan = Some(scan);
    }

    /// A design opened from a link, without its scan: nothing can be predicted again.
    pub fn restore(&mut self, design: Design) {
        self.opening += 1;
        self.decoding += 1;
        self.encoded = false;
        self.scan = None;
        let panel_slots = slots_by_panel_name(&design.pattern);
        self.editing = Some(Editing {
            design,
            panel_slots,
            first: None,
        });
    }

    /// The open scan.
    pub fn scan(&self) -> Option<&OpenedScan> {
        self.scan.as_ref()
    }

    /// The design being edited.
    pub fn design(&self) -> Option<&Design> {
        self.editing.as_ref().map(|e| &e.design)
    }

    /// The current instruction.
    pub fn instruction(&self) -> Option<Instruction> {
        self.design().map(Design::instruction)
    }

    /// The pattern as the current instruction shows it.
    pub fn shown(&self) -> Option<SlottedPattern> {
        let editing = self.editing.as_ref()?;
        let instruction = editing.design.instruction();
        let predicted = SlottedPattern {
            pattern: editing.design.pattern.clone(),
            panel_slots: editing.panel_slots.clone(),
        };
        Some(predicted.shown(|slot| instruction.slots.get(slot).is_some_and(|s| s.is_on())))
    }

    /// Starts decoding the scan again under `instruction`, when there is a scan to decode.
    pub fn begin_reprediction(&mut self, instruction: Instruction) -> Option<Reprediction> {
        self.decoding += 1;
        self.encoded.then_some(Reprediction {
            ticket: self.decoding,
            instruction,
        })
    }

    /// Whether `instruction` shows the first prediction: it is the design's first instruction,
    /// and the design was predicted from its scan.
    pub fn shows_first_prediction(&self, instruction: &Instruction) -> bool {
        self.editing
            .as_ref()
            .is_some_and(|e| e.first.is_some() && *instruction == e.design.initial)
    }

    /// Shows the first prediction again when `instruction` is the design's first one (an undo
    /// back to it, or a slot switched back): the network's first answer is the pattern it gave,
    /// and decoding it anew under the voted slots would give a slightly different one. Any
    /// re-prediction under way is dropped. Returns whether it did.
    pub fn restore_first(&mut self, instruction: &Instruction) -> bool {
        if !self.shows_first_prediction(instruction) {
            return false;
        }
        let Some(e) = &mut self.editing else {
            return false;
        };
        let Some(first) = &e.first else {
            return false;
        };
        e.design.pattern = first.pattern.clone();
        e.panel_slots = first.panel_slots.clone();
        self.decoding += 1;
        true
    }

    /// Whether the re-prediction of `ticket` is still the latest.
    pub fn is_latest_reprediction(&self, ticket: u64) -> bool {
        self.decoding == ticket
    }

    /// The re-predicted pattern replaces the design's, its history kept.
    pub fn repredicted(&mut self, prediction: SlottedPattern) {
        if let Some(e) = &mut self.editing {
            e.design.pattern = prediction.pattern;
            e.panel_slots = prediction.panel_slots;
        }
    }

    /// Records an edit of the instruction.
    pub fn edit(&mut self, edit: Edit) {
        if let Some(e) = &mut self.editing {
            e.design.history.push(edit);
        }
    }

    /// Undoes the last edit.
    pub fn undo(&mut self) {
        if let Some(e) = &mut self.editing {
            e.design.history.undo();
        }
    }

    /// Redoes the last undone edit.
    pub fn redo(&mut self) {
        if let Some(e) = &mut self.editing {
            e.design.history.redo();
        }
    }

    /// Whether there is an edit to undo.
    pub fn can_undo(&self) -> bool {
        self.design().is_some_and(|d| d.history.can_undo())
    }

    /// Whether there is an edit to redo.
    pub fn can_redo(&self) -> bool {
        self.design().is_some_and(|d| d.history.can_redo())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scan_source::ScanSource;
    use pattern::classes::{CLASS_SLOTS, class_slot};
    use pattern::templates::template;
    use scan_import::FrameChoice;
    use wasm_bindgen_test::*;

    /// The tee template with its panels named by their class slot, as a shared design has them.
    fn shared_tee() -> Design {
        let tee = template("tee").unwrap();
        let key = |name: &str| CLASS_SLOTS[class_slot("tee", name).unwrap()].0.to_string();
        let mut pattern = tee.clone();
        pattern.panels = tee
            .panels
            .iter()
            .map(|(name, panel)| (key(name), panel.clone()))
            .collect();
        pattern.panel_order = None;
        for side in pattern.stitches.iter_mut().flat_map(|s| s.sides.iter_mut()) {
            side.panel = key(&side.panel);
        }
        let active: Vec<bool> = CLASS_SLOTS
            .iter()
            .map(|(key, _)| pattern.panels.contains_key(*key))
            .collect();
        Design::new("tee", Instruction::from_active(&active), pattern)
    }

    /// The editor with the tee sample's scan opened and predicted as the shared tee, and that
    /// first prediction.
    fn opened_tee() -> (EditorState, SlottedPattern) {
        let mut state = EditorState::default();
        let design = shared_tee();
        let scan = OpenedScan::new(
            &ScanSource::Sample("tee"),
            FrameChoice::default(),
            vec![[0.0; 3]; 4],
            Vec::new(),
            String::new(),
        );
        let first = SlottedPattern {
            panel_slots: slots_by_panel_name(&design.pattern),
            pattern: design.pattern.clone(),
        };
        state.open(scan, first.clone());
        (state, first)
    }

    fn shown_names(state: &EditorState) -> Vec<String> {
        let shown = state.shown().expect("a design is open");
        shown.pattern.panels.keys().cloned().collect()
    }

    #[wasm_bindgen_test]
    fn a_restored_design_hides_a_switched_off_slot_until_the_edit_is_undone() {
        let mut state = EditorState::default();
        state.restore(shared_tee());
        assert!(state.scan().is_none());
        assert_eq!(shown_names(&state).len(), 6);
        let sleeve = CLASS_SLOTS
            .iter()
            .position(|(k, _)| *k == "sleeve_lf")
            .unwrap();
        state.edit(Edit::Toggle {
            slot: sleeve,
            on: false,
        });
        assert!(!shown_names(&state).contains(&"sleeve_lf".to_string()));
        assert_eq!(shown_names(&state).len(), 5);
        assert!(state.can_undo() && !state.can_redo());
        state.undo();
        assert_eq!(shown_names(&state).len(), 6);
        assert!(state.can_redo());
        state.redo();
        assert_eq!(shown_names(&state).len(), 5);
    }

    #[wasm_bindgen_test]
    fn only_the_latest_open_lands_and_a_design_without_its_scan_is_not_predicted_again() {
        let mut state = EditorState::default();
        let first = state.begin_open();
        let second = state.begin_open();
        assert!(!state.is_latest_open(first) && state.is_latest_open(second));
        state.restore(shared_tee());
        assert!(
            !state.is_latest_open(second),
            "a link opened meanwhile wins"
        );
        let instruction = state.instruction().unwrap();
        assert!(state.begin_reprediction(instruction).is_none());
    }

    #[wasm_bindgen_test]
    fn an_opened_scan_is_predicted_again_until_a_link_replaces_it() {
        let (mut state, _) = opened_tee();
        let design = shared_tee();
        assert_eq!(shown_names(&state).len(), 6);
        let instruction = state.instruction().unwrap();
        let run = state
            .begin_reprediction(instruction.clone())
            .expect("the worker holds the scan's encoding");
        assert!(state.is_latest_reprediction(run.ticket));
        state.restore(design);
        assert!(!state.is_latest_reprediction(run.ticket));
        assert!(state.begin_reprediction(instruction).is_none());
    }

    #[wasm_bindgen_test]
    fn undoing_back_to_the_first_instruction_shows_the_first_prediction_exactly() {
        let (mut state, first) = opened_tee();
        state.edit(Edit::Toggle { slot: 0, on: false });
        let edited = state.instruction().unwrap();
        assert!(
            !state.restore_first(&edited),
            "an edited instruction is decoded"
        );
        let run = state.begin_reprediction(edited).unwrap();
        let mut other = first.clone();
        other.pattern.panels.remove("top_front");
        state.repredicted(other);
        state.undo();
        assert!(state.restore_first(&state.instruction().unwrap()));
        assert!(!state.is_latest_reprediction(run.ticket));
        assert_eq!(state.design().unwrap().pattern, first.pattern);
        // A design from a link has no first prediction to show.
        state.restore(shared_tee());
        assert!(!state.restore_first(&state.instruction().unwrap()));
    }
}

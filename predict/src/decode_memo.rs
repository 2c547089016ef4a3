//! The decoder's outputs for one encoded scan, remembered by prompt: an edit that hands the
//! decoder a prompt it has already seen for this scan (a reshape, which only moves the predicted
//! panels; an undo or redo; a slot switched back on) reads the remembered output instead of
//! running the network again. The network is deterministic, so the pattern is the same.

use std::cell::RefCell;
use std::collections::VecDeque;

use model::inference::{NetworkOutput, Prompt};

/// How many prompts one scan's memo keeps: about 0.8 MB each with the committed network's
/// masks (24 slots of 2 × 64 × 64), so a few MB in all.
pub const DECODE_MEMO_CAPACITY: usize = 8;

/// The decoder's outputs for one encoded scan, the most recently used first. Keep one per
/// scan (and per device): outputs of another scan or another device must not be mixed in.
#[derive(Debug, Default)]
pub struct DecodeMemo {
    entries: RefCell<VecDeque<(Prompt, NetworkOutput)>>,
}

impl DecodeMemo {
    /// An empty memo.
    pub fn new() -> Self {
        Self::default()
    }

    /// The output remembered for `prompt`, if any (it becomes the most recently used).
    pub fn recall(&self, prompt: &Prompt) -> Option<NetworkOutput> {
        let mut entries = self.entries.borrow_mut();
        let at = entries.iter().position(|(p, _)| p == prompt)?;
        let entry = entries.remove(at)?;
        let output = entry.1.clone();
        entries.push_front(entry);
        Some(output)
    }

    /// Remembers `output` as the decoder's answer to `prompt`, forgetting the least recently
    /// used entry beyond [`DECODE_MEMO_CAPACITY`].
    pub fn remember(&self, prompt: &Prompt, output: &NetworkOutput) {
        let mut entries = self.entries.borrow_mut();
        entries.retain(|(p, _)| p != prompt);
        entries.push_front((prompt.clone(), output.clone()));
        entries.truncate(DECODE_MEMO_CAPACITY);
    }

    /// How many prompts are remembered.
    pub fn len(&self) -> usize {
        self.entries.borrow().len()
    }

    /// Whether nothing is remembered.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use model::inference::SlotPrompt;

    fn prompt(active: usize) -> Prompt {
        Prompt {
            slots: (0..DECODE_MEMO_CAPACITY + 2)
                .map(|slot| {
                    if slot == active {
                        SlotPrompt::Inactive
                    } else {
                        SlotPrompt::Text
                    }
                })
                .collect(),
        }
    }

    fn output(confidence: f32) -> NetworkOutput {
        NetworkOutput {
            confidences: vec![confidence],
            rotations: vec![[0.0, 0.0, 0.0, 1.0]],
            translations: vec![[0.0; 3]],
            mask_size: 1,
            mask_channels: 1,
            masks: vec![confidence],
            outlines: None,
            stitches: Vec::new(),
        }
    }

    #[test]
    fn a_prompt_seen_before_recalls_its_own_output() {
        let memo = DecodeMemo::new();
        memo.remember(&prompt(0), &output(0.1));
        memo.remember(&prompt(1), &output(0.2));
        assert_eq!(memo.recall(&prompt(0)), Some(output(0.1)));
        assert_eq!(memo.recall(&prompt(1)), Some(output(0.2)));
        assert_eq!(memo.recall(&prompt(2)), None);
    }

    #[test]
    fn the_least_recently_used_prompt_is_forgotten_first() {
        let memo = DecodeMemo::new();
        for i in 0..DECODE_MEMO_CAPACITY {
            memo.remember(&prompt(i), &output(i as f32));
        }
        // Using the oldest makes the second oldest the one to go.
        assert!(memo.recall(&prompt(0)).is_some());
        memo.remember(&prompt(DECODE_MEMO_CAPACITY), &output(9.0));
        assert_eq!(memo.len(), DECODE_MEMO_CAPACITY);
        assert!(memo.recall(&prompt(0)).is_some());
        assert_eq!(memo.recall(&prompt(1)), None);
    }

    #[test]
    fn remembering_a_prompt_again_replaces_its_output() {
        let memo = DecodeMemo::new();
        memo.remember(&prompt(0), &output(0.1));
        memo.remember(&prompt(0), &output(0.3));
        assert_eq!(memo.len(), 1);
        assert_eq!(memo.recall(&prompt(0)), Some(output(0.3)));
    }
}

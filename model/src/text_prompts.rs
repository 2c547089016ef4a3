//! The bundled text prompts: one all-MiniLM-L6-v2 sentence embedding per panel slot of the
//! prompt "garment {panel name}", computed offline by `model/data/make_text_prompts.py`.

use std::sync::OnceLock;

use serde::Deserialize;

use crate::SLOT_COUNT;

/// Width of the bundled sentence embeddings.
pub const TEXT_EMBEDDING_DIM: usize = 384;

/// The bundled prompt file.
const PROMPT_FILE: &str = include_str!("../data/text_prompts.json");

/// The text prompt of one slot.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct SlotTextPrompt {
    /// The slot's key in NeuralTailor's class file.
    pub key: String,
    /// The human-readable panel name the prompt was made from.
    pub name: String,
    /// The prompt sentence given to the encoder.
    pub prompt: String,
    /// Its sentence embedding (unit length), `TEXT_EMBEDDING_DIM` values.
    pub embedding: Vec<f32>,
}

/// The text prompts of all slots and the encoder that made them.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct TextPromptTable {
    /// The sentence encoder's name.
    pub encoder: String,
    /// One prompt per slot, in slot order.
    pub slots: Vec<SlotTextPrompt>,
}

impl TextPromptTable {
    /// The table bundled with the crate, parsed once.
    pub fn bundled() -> &'static TextPromptTable {
        static TABLE: OnceLock<TextPromptTable> = OnceLock::new();
        TABLE.get_or_init(|| {
            let table: TextPromptTable =
                serde_json::from_str(PROMPT_FILE).expect("bundled text prompts are valid JSON");
            assert_eq!(table.slots.len(), SLOT_COUNT, "one text prompt per slot");
            table
        })
    }

    /// The embedding of slot `slot`.
    pub fn embedding(&self, slot: usize) -> &[f32] {
        &self.slots[slot].embedding
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_slot_has_a_unit_embedding() {
        let table = TextPromptTable::bundled();
        assert_eq!(table.slots[0].key, "top_front");
        assert_eq!(table.slots[22].key, "pant_back_right");
        for slot in 0..SLOT_COUNT {
            let embedding = table.embedding(slot);
            assert_eq!(embedding.len(), TEXT_EMBEDDING_DIM);
            let norm: f32 = embedding.iter().map(|v| v * v).sum::<f32>().sqrt();
            assert!((norm - 1.0).abs() < 1e-3, "slot {slot} has norm {norm}");
        }
    }

    #[test]
    fn different_panels_have_different_prompts() {
        let table = TextPromptTable::bundled();
        let dot: f32 = table
            .embedding(0)
            .iter()
            .zip(table.embedding(9))
            .map(|(a, b)| a * b)
            .sum();
        assert!(dot < 0.999);
    }
}

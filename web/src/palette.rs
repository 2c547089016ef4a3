//! One colour per panel slot, shared by the 3D view and the pattern editor.

/// Distinct colours, one for each of the 23 slots (and then repeating).
const SLOT_COLOURS: [&str; 23] = [
    "#4e79a7", "#a0cbe8", "#f28e2b", "#ffbe7d", "#59a14f", "#8cd17d", "#b6992d", "#f1ce63",
    "#499894", "#86bcb6", "#e15759", "#ff9d9a", "#79706e", "#bab0ac", "#d37295", "#fabfd2",
    "#b07aa1", "#d4a6c8", "#9d7660", "#d7b5a6", "#6b8e23", "#c49c94", "#17becf",
];

/// The colour of a panel in `slot`, grey when its slot is unknown.
pub fn slot_colour(slot: Option<usize>) -> &'static str {
    slot.map_or("#9aa5ab", |s| SLOT_COLOURS[s % SLOT_COLOURS.len()])
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn every_slot_has_its_own_colour() {
        let mut colours: Vec<&str> = (0..23).map(|s| slot_colour(Some(s))).collect();
        colours.sort();
        colours.dedup();
        assert_eq!(colours.len(), 23);
        assert_eq!(slot_colour(None), "#9aa5ab");
    }
}

//! The panel sets real garments have, in class slots: each template's, and for two-piece
//! outfits (a top with trousers or a skirt in one mesh) a top's with a bottom's. A set outside
//! these (three sleeves, one half of a hood, a waistband's front without its back) is no garment.

use std::sync::OnceLock;

use crate::classes::{PANEL_CLASS_COUNT, class_slot};
use crate::templates::{TEMPLATES, template};

/// Which class slots a garment has.
pub type SlotSet = [bool; PANEL_CLASS_COUNT];

/// The slots of the upper body (bodice, sleeves, hood); the rest are the lower body's.
const UPPER_SLOTS: std::ops::Range<usize> = 0..9;

/// The class slots of template `name`'s panels, if there is such a template.
pub fn template_slot_set(name: &str) -> Option<SlotSet> {
    let pattern = template(name)?;
    let mut set = [false; PANEL_CLASS_COUNT];
    for panel in pattern.panels.keys() {
        if let Some(slot) = class_slot(name, panel) {
            set[slot] = true;
        }
    }
    Some(set)
}

/// Every slot set a garment has, each once: the templates' (those the class file lists) and the
/// unions of an upper-body template's with a lower-body template's.
pub fn garment_slot_sets() -> &'static [SlotSet] {
    static SETS: OnceLock<Vec<SlotSet>> = OnceLock::new();
    SETS.get_or_init(|| {
        let singles: Vec<SlotSet> = TEMPLATES
            .iter()
            .filter_map(|(name, _)| template_slot_set(name))
            // A template the class file does not list (pants_flare) has no slots.
            .filter(|set| set.contains(&true))
            .collect();
        let upper_only =
            |set: &SlotSet| (0..PANEL_CLASS_COUNT).all(|s| !set[s] || UPPER_SLOTS.contains(&s));
        let lower_only = |set: &SlotSet| UPPER_SLOTS.clone().all(|s| !set[s]);
        let mut sets = singles.clone();
        for top in singles.iter().filter(|s| upper_only(s)) {
            for bottom in singles.iter().filter(|s| lower_only(s)) {
                sets.push(std::array::from_fn(|s| top[s] || bottom[s]));
            }
        }
        sets.sort();
        sets.dedup();
        sets
    })
}

/// Whether `set` is the panel set of some garment or two-piece outfit.
pub fn is_garment_slot_set(set: &SlotSet) -> bool {
    garment_slot_sets().contains(set)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::classes::CLASS_SLOTS;

    fn set_of(keys: &[&str]) -> SlotSet {
        std::array::from_fn(|s| keys.contains(&CLASS_SLOTS[s].0))
    }

    #[test]
    fn a_tee_has_its_bodice_and_four_sleeve_panels() {
        let tee = template_slot_set("tee").unwrap();
        let expected = set_of(&[
            "top_front",
            "top_back",
            "sleeve_lf",
            "sleeve_lb",
            "sleeve_rf",
            "sleeve_rb",
        ]);
        assert_eq!(tee, expected);
        assert!(is_garment_slot_set(&tee));
    }

    #[test]
    fn a_tee_with_trousers_is_an_outfit_but_a_dress_with_trousers_is_not() {
        let tee = template_slot_set("tee").unwrap();
        let pants = template_slot_set("pants_straight_sides").unwrap();
        let dress = template_slot_set("dress").unwrap();
        let union = |a: SlotSet, b: SlotSet| -> SlotSet { std::array::from_fn(|s| a[s] || b[s]) };
        assert!(is_garment_slot_set(&union(tee, pants)));
        assert!(!is_garment_slot_set(&union(dress, pants)));
    }

    #[test]
    fn three_sleeves_half_a_hood_or_nothing_are_no_garment() {
        let three_sleeves = set_of(&["sleeve_lf", "sleeve_lb", "sleeve_rf"]);
        let half_hood = set_of(&[
            "top_front",
            "top_back",
            "sleeve_lf",
            "sleeve_lb",
            "sleeve_rf",
            "sleeve_rb",
            "hood_left",
        ]);
        assert!(!is_garment_slot_set(&three_sleeves));
        assert!(!is_garment_slot_set(&half_hood));
        assert!(!is_garment_slot_set(&[false; PANEL_CLASS_COUNT]));
    }

    #[test]
    fn every_template_and_top_and_bottom_pairing_is_listed_once() {
        let sets = garment_slot_sets();
        let mut sorted = sets.to_vec();
        sorted.dedup();
        assert_eq!(sorted.len(), sets.len());
        for name in crate::templates::GARMENT_TYPES {
            assert!(sets.contains(&template_slot_set(name).unwrap()), "{name}");
        }
        assert!(sets.len() > TEMPLATES.len(), "two-piece outfits are listed");
    }
}

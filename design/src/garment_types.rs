//! The 19 garment types as slot sets, derived from the bundled templates and panel classes,
//! and the everyday names a prompt may call them by.

use std::sync::OnceLock;

use pattern::classes::{PANEL_CLASS_COUNT, class_slot};
use pattern::templates::{GARMENT_TYPES, template};

/// Each garment type with the names a prompt may use for it; the first name is the one shown.
/// Every type's own name, with spaces for underscores, is accepted as well.
pub const GARMENT_NAMES: [(&str, &[&str]); 19] = [
    ("dress", &["dress", "gown", "frock"]),
    ("dress_sleeveless", &["sleeveless dress", "sundress"]),
    ("jacket", &["jacket", "coat", "blazer", "cardigan"]),
    (
        "jacket_hood",
        &["hoodie", "hooded jacket", "hooded coat", "parka"],
    ),
    (
        "jacket_hood_sleeveless",
        &[
            "sleeveless hoodie",
            "sleeveless hooded jacket",
            "hooded vest",
            "hooded gilet",
        ],
    ),
    (
        "jacket_sleeveless",
        &["sleeveless jacket", "vest", "gilet", "waistcoat"],
    ),
    (
        "jumpsuit",
        &["jumpsuit", "overall", "overalls", "boilersuit"],
    ),
    (
        "jumpsuit_sleeveless",
        &["sleeveless jumpsuit", "sleeveless overall", "dungarees"],
    ),
    (
        "pants_straight_sides",
        &["pants", "trousers", "straight pants", "straight trousers"],
    ),
    (
        "skirt_2_panels",
        &["skirt", "2 panel skirt", "two panel skirt"],
    ),
    (
        "skirt_4_panels",
        &["4 panel skirt", "four panel skirt", "a line skirt"],
    ),
    (
        "skirt_8_panels",
        &["8 panel skirt", "eight panel skirt", "flared skirt"],
    ),
    (
        "skirt_waistband",
        &["waistband skirt", "skirt on a waistband"],
    ),
    (
        "tee",
        &["t-shirt", "t shirt", "tshirt", "tee", "shirt", "top"],
    ),
    (
        "tee_hood",
        &[
            "hooded t-shirt",
            "hooded t shirt",
            "hooded tee",
            "hooded shirt",
        ],
    ),
    (
        "tee_sleeveless",
        &[
            "sleeveless t-shirt",
            "sleeveless t shirt",
            "sleeveless tee",
            "sleeveless shirt",
            "sleeveless top",
            "tank top",
            "tank",
        ],
    ),
    (
        "wb_dress_sleeveless",
        &["waistband dress", "sleeveless waistband dress"],
    ),
    (
        "wb_jumpsuit_sleeveless",
        &["waistband jumpsuit", "sleeveless waistband jumpsuit"],
    ),
    (
        "wb_pants_straight",
        &["waistband pants", "waistband trousers"],
    ),
];

/// The readable name of garment type `name`, if it is one of the 19.
pub fn garment_display_name(name: &str) -> Option<&'static str> {
    GARMENT_NAMES
        .iter()
        .find(|(t, _)| *t == name)
        .map(|(_, names)| names[0])
}

/// Which slots garment type `name` uses, if it is one of the 19.
pub fn garment_slots(name: &str) -> Option<&'static [bool; PANEL_CLASS_COUNT]> {
    static SLOTS: OnceLock<Vec<[bool; PANEL_CLASS_COUNT]>> = OnceLock::new();
    let all = SLOTS.get_or_init(|| GARMENT_TYPES.iter().map(|t| slots_of(t)).collect());
    GARMENT_TYPES
        .iter()
        .position(|t| *t == name)
        .map(|index| &all[index])
}

/// How many of the 19 garment types use each slot.
pub fn slot_popularity() -> [usize; PANEL_CLASS_COUNT] {
    let mut counts = [0; PANEL_CLASS_COUNT];
    for name in GARMENT_TYPES {
        for (count, used) in counts
            .iter_mut()
            .zip(garment_slots(name).into_iter().flatten())
        {
            *count += usize::from(*used);
        }
    }
    counts
}

fn slots_of(name: &str) -> [bool; PANEL_CLASS_COUNT] {
    let mut slots = [false; PANEL_CLASS_COUNT];
    for panel in template(name)
        .into_iter()
        .flat_map(|t| t.panels.into_keys())
    {
        if let Some(slot) = class_slot(name, &panel) {
            slots[slot] = true;
        }
    }
    slots
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::classes::CLASS_SLOTS;

    fn keys(name: &str) -> Vec<&'static str> {
        garment_slots(name)
            .unwrap()
            .iter()
            .zip(CLASS_SLOTS)
            .filter(|(on, _)| **on)
            .map(|(_, (key, _))| key)
            .collect()
    }

    #[test]
    fn every_garment_type_has_names_and_the_slots_of_its_template() {
        for name in GARMENT_TYPES {
            assert!(garment_display_name(name).is_some(), "{name}");
            let t = template(name).unwrap();
            let count = garment_slots(name)
                .unwrap()
                .iter()
                .filter(|&&on| on)
                .count();
            assert_eq!(count, t.panels.len(), "{name}");
        }
        assert!(garment_slots("pants_flare").is_none());
    }

    #[test]
    fn slot_sets_follow_the_class_file() {
        assert_eq!(keys("skirt_2_panels"), ["skirt_front", "skirt_back"]);
        assert_eq!(
            keys("wb_pants_straight"),
            [
                "wb_front",
                "wb_back",
                "pant_front_left",
                "pant_front_right",
                "pant_back_left",
                "pant_back_right"
            ]
        );
        assert!(keys("jacket_hood").contains(&"hood_left"));
        assert!(!keys("jacket_hood_sleeveless").contains(&"sleeve_lf"));
    }

    #[test]
    fn front_and_back_bodice_are_the_most_used_slots() {
        let counts = slot_popularity();
        assert_eq!(counts[0], 13);
        assert_eq!(counts[2], 13);
        assert_eq!(counts[1], 4);
    }
}

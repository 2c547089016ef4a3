//! The 23 panel classes of NeuralTailor (`data/panel_classes/panel_classes_condenced.json`, MIT):
//! each is a fixed output slot listing which (template, panel) pairs belong to it.
//!
//! The pant classes' keys do not describe the panels they hold (`pant_front_right` holds
//! `Lback`); the file is the authority, and the display names describe what each slot holds.

use std::sync::OnceLock;

use serde_json::Value;

/// The number of class slots.
pub const PANEL_CLASS_COUNT: usize = 23;

/// The class file, bundled.
const CLASS_FILE: &str = include_str!("../data/panel_classes/panel_classes_condenced.json");

/// Each slot's key in the class file (in the file's order, which fixes the slot index) and a
/// human-readable name for the interface.
pub const CLASS_SLOTS: [(&str, &str); PANEL_CLASS_COUNT] = [
    ("top_front", "Front bodice"),
    ("top_front_left", "Left front bodice"),
    ("top_back", "Back bodice"),
    ("sleeve_lf", "Left front sleeve"),
    ("sleeve_lb", "Left back sleeve"),
    ("sleeve_rf", "Right front sleeve"),
    ("sleeve_rb", "Right back sleeve"),
    ("hood_left", "Left hood"),
    ("hood_right", "Right hood"),
    ("skirt_front", "Front skirt"),
    ("skirt_back", "Back skirt"),
    ("skirt_left", "Left skirt"),
    ("skirt_right", "Right skirt"),
    ("skirt_front_left", "Left front skirt"),
    ("skirt_front_right", "Right front skirt"),
    ("skirt_back_left", "Left back skirt"),
    ("skirt_back_right", "Right back skirt"),
    ("wb_front", "Front waistband"),
    ("wb_back", "Back waistband"),
    ("pant_front_left", "Left front leg"),
    ("pant_front_right", "Left back leg"),
    ("pant_back_left", "Right front leg"),
    ("pant_back_right", "Right back leg"),
];

/// One output slot and the template panels it holds.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelClass {
    /// The slot index, 0..23.
    pub slot: usize,
    /// The key in the class file.
    pub key: &'static str,
    /// A human-readable name for the interface.
    pub display_name: &'static str,
    /// The (template, panel) pairs of this class.
    pub members: Vec<(String, String)>,
}

/// All 23 classes in slot order.
pub fn panel_classes() -> &'static [PanelClass] {
    static CLASSES: OnceLock<Vec<PanelClass>> = OnceLock::new();
    CLASSES.get_or_init(|| {
        let file: Value = serde_json::from_str(CLASS_FILE).expect("bundled class file is JSON");
        CLASS_SLOTS
            .iter()
            .enumerate()
            .map(|(slot, &(key, display_name))| PanelClass {
                slot,
                key,
                display_name,
                members: file[key]
                    .as_array()
                    .expect("every slot key is in the class file")
                    .iter()
                    .map(|pair| {
                        let text = |i: usize| pair[i].as_str().expect("pairs of names").to_string();
                        (text(0), text(1))
                    })
                    .collect(),
            })
            .collect()
    })
}

/// The slot of panel `panel` of template `template`, if the class file lists it.
pub fn class_slot(template: &str, panel: &str) -> Option<usize> {
    panel_classes()
        .iter()
        .position(|c| c.members.iter().any(|(t, p)| t == template && p == panel))
}

/// The human-readable name of a slot.
pub fn slot_display_name(slot: usize) -> Option<&'static str> {
    CLASS_SLOTS.get(slot).map(|(_, name)| *name)
}

/// The slots whose panels are left/right mirror images of each other, as (left key, right key):
/// every slot whose display name says "Left" with the one that says "Right" instead.
pub fn mirror_slot_pairs() -> Vec<(&'static str, &'static str)> {
    CLASS_SLOTS
        .iter()
        .filter_map(|&(left_key, left_name)| {
            let right_name = left_name
                .strip_prefix("Left ")
                .map(|rest| format!("Right {rest}"))?;
            let &(right_key, _) = CLASS_SLOTS.iter().find(|(_, name)| *name == right_name)?;
            Some((left_key, right_key))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::{GARMENT_TYPES, template};

    #[test]
    fn slots_follow_the_order_of_the_class_file() {
        let positions: Vec<usize> = CLASS_SLOTS
            .iter()
            .map(|(key, _)| CLASS_FILE.find(&format!("\"{key}\":")).unwrap())
            .collect();
        assert!(positions.windows(2).all(|w| w[0] < w[1]));
        let file: Value = serde_json::from_str(CLASS_FILE).unwrap();
        assert_eq!(file.as_object().unwrap().len(), PANEL_CLASS_COUNT);
    }

    #[test]
    fn every_panel_of_every_garment_type_has_exactly_one_slot() {
        for name in GARMENT_TYPES {
            let t = template(name).unwrap();
            let mut slots: Vec<usize> = t
                .panels
                .keys()
                .map(|p| class_slot(name, p).unwrap_or_else(|| panic!("{name}/{p}")))
                .collect();
            let count = slots.len();
            slots.sort();
            slots.dedup();
            assert_eq!(slots.len(), count, "{name}: two panels share a slot");
            for (t_name, p) in panel_classes().iter().flat_map(|c| &c.members) {
                if t_name == name {
                    assert!(t.panels.contains_key(p), "{name}/{p} listed but missing");
                }
            }
        }
    }

    #[test]
    fn pant_slots_trust_the_file_not_their_keys() {
        let slot = class_slot("wb_pants_straight", "Lback").unwrap();
        assert_eq!(CLASS_SLOTS[slot].0, "pant_front_right");
        assert_eq!(slot_display_name(slot), Some("Left back leg"));
    }

    #[test]
    fn left_slots_pair_with_their_right_counterparts_and_a_lone_left_front_has_none() {
        let pairs = mirror_slot_pairs();
        assert_eq!(pairs.len(), 8, "{pairs:?}");
        assert!(pairs.contains(&("sleeve_lf", "sleeve_rf")));
        assert!(pairs.contains(&("hood_left", "hood_right")));
        assert!(pairs.contains(&("pant_front_left", "pant_back_left")));
        assert!(pairs.contains(&("pant_front_right", "pant_back_right")));
        assert!(pairs.iter().all(|(l, _)| *l != "top_front_left"));
    }
}

//! The 20 garment templates of Korosteleva & Lee 2021 (MIT, see `data/templates/LICENSE`), bundled.

use crate::pattern::Pattern;

/// Every bundled template by name, with its JSON text.
pub const TEMPLATES: [(&str, &str); 20] = [
    ("dress", include_str!("../data/templates/dress.json")),
    (
        "dress_sleeveless",
        include_str!("../data/templates/dress_sleeveless.json"),
    ),
    ("jacket", include_str!("../data/templates/jacket.json")),
    (
        "jacket_hood",
        include_str!("../data/templates/jacket_hood.json"),
    ),
    (
        "jacket_hood_sleeveless",
        include_str!("../data/templates/jacket_hood_sleeveless.json"),
    ),
    (
        "jacket_sleeveless",
        include_str!("../data/templates/jacket_sleeveless.json"),
    ),
    ("jumpsuit", include_str!("../data/templates/jumpsuit.json")),
    (
        "jumpsuit_sleeveless",
        include_str!("../data/templates/jumpsuit_sleeveless.json"),
    ),
    (
        "pants_flare",
        include_str!("../data/templates/pants_flare.json"),
    ),
    (
        "pants_straight_sides",
        include_str!("../data/templates/pants_straight_sides.json"),
    ),
    (
        "skirt_2_panels",
        include_str!("../data/templates/skirt_2_panels.json"),
    ),
    (
        "skirt_4_panels",
        include_str!("../data/templates/skirt_4_panels.json"),
    ),
    (
        "skirt_8_panels",
        include_str!("../data/templates/skirt_8_panels.json"),
    ),
    (
        "skirt_waistband",
        include_str!("../data/templates/skirt_waistband.json"),
    ),
    ("tee", include_str!("../data/templates/tee.json")),
    ("tee_hood", include_str!("../data/templates/tee_hood.json")),
    (
        "tee_sleeveless",
        include_str!("../data/templates/tee_sleeveless.json"),
    ),
    (
        "wb_dress_sleeveless",
        include_str!("../data/templates/wb_dress_sleeveless.json"),
    ),
    (
        "wb_jumpsuit_sleeveless",
        include_str!("../data/templates/wb_jumpsuit_sleeveless.json"),
    ),
    (
        "wb_pants_straight",
        include_str!("../data/templates/wb_pants_straight.json"),
    ),
];

/// The 19 garment types of the dataset protocol (FACTS §5): every template but `pants_flare`.
pub const GARMENT_TYPES: [&str; 19] = [
    "dress",
    "dress_sleeveless",
    "jacket",
    "jacket_hood",
    "jacket_hood_sleeveless",
    "jacket_sleeveless",
    "jumpsuit",
    "jumpsuit_sleeveless",
    "pants_straight_sides",
    "skirt_2_panels",
    "skirt_4_panels",
    "skirt_8_panels",
    "skirt_waistband",
    "tee",
    "tee_hood",
    "tee_sleeveless",
    "wb_dress_sleeveless",
    "wb_jumpsuit_sleeveless",
    "wb_pants_straight",
];

/// The 12 garment types seen in training.
pub const SEEN_TYPES: [&str; 12] = [
    "dress_sleeveless",
    "jumpsuit_sleeveless",
    "skirt_8_panels",
    "wb_pants_straight",
    "skirt_2_panels",
    "jacket",
    "tee_sleeveless",
    "wb_dress_sleeveless",
    "jacket_hood",
    "pants_straight_sides",
    "tee",
    "skirt_4_panels",
];

/// The 7 garment types held out for testing.
pub const UNSEEN_TYPES: [&str; 7] = [
    "jacket_hood_sleeveless",
    "skirt_waistband",
    "tee_hood",
    "jacket_sleeveless",
    "dress",
    "jumpsuit",
    "wb_jumpsuit_sleeveless",
];

/// The JSON text of the bundled template `name`.
pub fn template_json(name: &str) -> Option<&'static str> {
    TEMPLATES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| *text)
}

/// The bundled template `name`, read into a pattern (in cm).
pub fn template(name: &str) -> Option<Pattern> {
    template_json(name)
        .map(|text| Pattern::from_json(text).expect("bundled templates follow the format"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_template_reads() {
        for (name, _) in TEMPLATES {
            let t = template(name).unwrap();
            assert!(!t.panels.is_empty(), "{name}");
            assert!(t.parametrization.is_some(), "{name}");
        }
    }

    #[test]
    fn garment_types_split_into_seen_and_unseen() {
        let mut split: Vec<&str> = SEEN_TYPES.iter().chain(&UNSEEN_TYPES).copied().collect();
        split.sort();
        let mut all = GARMENT_TYPES.to_vec();
        all.sort();
        assert_eq!(split, all);
        assert!(template("pants_flare").is_some());
        assert!(!GARMENT_TYPES.contains(&"pants_flare"));
    }

    #[test]
    fn unknown_name_has_no_template() {
        assert!(template("kilt").is_none());
    }
}

//! The words and phrases a prompt may use, and what each one means.

use std::collections::HashMap;
use std::sync::OnceLock;

use pattern::classes::{PANEL_CLASS_COUNT, slot_display_name};
use pattern::templates::GARMENT_TYPES;

use crate::garment_types::GARMENT_NAMES;
use crate::words::words;

/// The longest phrase in the vocabulary, in words.
const MAX_PHRASE_WORDS: usize = 5;

/// Whether what follows is added or removed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Polarity {
    /// Switch the named panels on.
    Add,
    /// Switch the named panels off.
    Remove,
}

/// A kind of panel, the last word of the slots' display names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// The bodice (top) panels.
    Bodice,
    /// The sleeve panels.
    Sleeve,
    /// The hood panels.
    Hood,
    /// The skirt panels.
    Skirt,
    /// The waistband panels.
    Waistband,
    /// The leg panels of pants.
    Leg,
}

/// A word that narrows which panels of a part are meant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Modifier {
    /// Left or right.
    Side(&'static str),
    /// Front or back.
    Position(&'static str),
}

/// What a phrase of the vocabulary means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Meaning {
    /// Understood as nothing ("please", "the").
    Filler,
    /// Understood as nothing, and it ends the run of an "add" or "remove" ("make", "turn").
    Restart,
    /// "add", "with", "no", "without", ...
    Polarity(Polarity),
    /// A garment type by its template name.
    Garment(&'static str),
    /// A word that names a garment, or a part after "add", "no" or a modifier ("skirt").
    GarmentOrPart(&'static str, Part),
    /// A kind of panel.
    Part(Part),
    /// "left", "right", "front", "back".
    Modifier(Modifier),
    /// "sleeveless": remove the sleeves.
    Sleeveless,
}

impl Part {
    /// The word that ends the display names of this part's slots.
    fn noun(self) -> &'static str {
        match self {
            Part::Bodice => "bodice",
            Part::Sleeve => "sleeve",
            Part::Hood => "hood",
            Part::Skirt => "skirt",
            Part::Waistband => "waistband",
            Part::Leg => "leg",
        }
    }

    /// The slots of this part that carry every modifier given (any of several sides, any of
    /// several positions).
    pub fn slots(self, modifiers: &[Modifier]) -> Vec<usize> {
        (0..PANEL_CLASS_COUNT)
            .filter(|&slot| {
                let name = slot_display_name(slot).unwrap_or_default().to_lowercase();
                let names: Vec<&str> = name.split(' ').collect();
                let group_fits = |side: bool| {
                    let wanted: Vec<&str> = modifiers
                        .iter()
                        .filter_map(|m| match (m, side) {
                            (Modifier::Side(w), true) | (Modifier::Position(w), false) => Some(*w),
                            _ => None,
                        })
                        .collect();
                    wanted.is_empty() || wanted.iter().any(|w| names.contains(w))
                };
                names.last() == Some(&self.noun()) && group_fits(true) && group_fits(false)
            })
            .collect()
    }
}

const PARTS: [(Part, &[&str]); 6] = [
    (
        Part::Bodice,
        &["bodice", "bodices", "top", "tops", "torso", "chest"],
    ),
    (Part::Sleeve, &["sleeve", "sleeves", "arm", "arms"]),
    (Part::Hood, &["hood", "hoods"]),
    (Part::Skirt, &["skirt", "skirts"]),
    (
        Part::Waistband,
        &[
            "waistband",
            "waistbands",
            "waist band",
            "waist bands",
            "belt",
            "band",
            "wb",
        ],
    ),
    (
        Part::Leg,
        &[
            "leg",
            "legs",
            "pants",
            "trousers",
            "pant leg",
            "pant legs",
            "trouser leg",
            "trouser legs",
        ],
    ),
];

const MODIFIERS: [(Modifier, &[&str]); 4] = [
    (Modifier::Side("left"), &["left"]),
    (Modifier::Side("right"), &["right"]),
    (Modifier::Position("front"), &["front"]),
    (Modifier::Position("back"), &["back", "rear"]),
];

const REMOVE: [&str; 12] = [
    "no",
    "without",
    "remove",
    "drop",
    "minus",
    "take off",
    "take away",
    "delete",
    "lose",
    "not",
    "get rid of",
    "cut off",
];

const ADD: [&str; 8] = [
    "add", "with", "plus", "give it", "give", "put", "include", "attach",
];

const RESTART: [&str; 5] = ["make", "turn", "change", "convert", "instead"];

const FILLERS: [&str; 28] = [
    "a", "an", "the", "it", "its", "please", "into", "to", "and", "of", "also", "some", "me", "i",
    "want", "would", "like", "can", "you", "just", "on", "in", "be", "is", "so", "that", "has",
    "have",
];

/// Every phrase (as its words joined by a space) and its meaning.
fn phrases() -> &'static HashMap<String, Meaning> {
    static TABLE: OnceLock<HashMap<String, Meaning>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut table = HashMap::new();
        let mut put = |phrase: &str, meaning: Meaning| {
            let key = normal(phrase);
            let merged = match (table.get(&key), meaning) {
                (Some(Meaning::Part(part)), Meaning::Garment(name)) => {
                    Meaning::GarmentOrPart(name, *part)
                }
                _ => meaning,
            };
            table.insert(key, merged);
        };
        for (list, meaning) in [
            (&FILLERS[..], Meaning::Filler),
            (&RESTART[..], Meaning::Restart),
            (&REMOVE[..], Meaning::Polarity(Polarity::Remove)),
            (&ADD[..], Meaning::Polarity(Polarity::Add)),
        ] {
            for phrase in list {
                put(phrase, meaning);
            }
        }
        put("sleeveless", Meaning::Sleeveless);
        for (modifier, names) in MODIFIERS {
            for name in names {
                put(name, Meaning::Modifier(modifier));
            }
        }
        for (part, names) in PARTS {
            for name in names {
                put(name, Meaning::Part(part));
            }
        }
        for name in GARMENT_TYPES {
            put(&name.replace('_', " "), Meaning::Garment(name));
        }
        for (name, readable) in GARMENT_NAMES {
            for phrase in readable {
                put(phrase, Meaning::Garment(name));
            }
        }
        table
    })
}

/// A phrase's words in lowercase joined by single spaces.
fn normal(phrase: &str) -> String {
    words(phrase)
        .into_iter()
        .map(|w| w.text)
        .collect::<Vec<_>>()
        .join(" ")
}

/// The longest phrase of the vocabulary at the start of `words`: its length in words and
/// its meaning.
pub fn longest_match(words: &[String]) -> Option<(usize, Meaning)> {
    (1..=MAX_PHRASE_WORDS.min(words.len()))
        .rev()
        .find_map(|n| phrases().get(&words[..n].join(" ")).map(|m| (n, *m)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lookup(text: &str) -> Option<(usize, Meaning)> {
        let list: Vec<String> = words(text).into_iter().map(|w| w.text).collect();
        longest_match(&list)
    }

    #[test]
    fn longest_phrase_wins() {
        assert_eq!(
            lookup("sleeveless dress please"),
            Some((2, Meaning::Garment("dress_sleeveless")))
        );
        assert_eq!(lookup("sleeveless"), Some((1, Meaning::Sleeveless)));
        assert_eq!(lookup("T-shirt"), Some((2, Meaning::Garment("tee"))));
        assert_eq!(
            lookup("take off the hood"),
            Some((2, Meaning::Polarity(Polarity::Remove)))
        );
        assert_eq!(lookup("kilt"), None);
    }

    #[test]
    fn garment_names_that_are_parts_are_both() {
        assert_eq!(
            lookup("skirt"),
            Some((1, Meaning::GarmentOrPart("skirt_2_panels", Part::Skirt)))
        );
        assert_eq!(
            lookup("trousers"),
            Some((1, Meaning::GarmentOrPart("pants_straight_sides", Part::Leg)))
        );
    }

    #[test]
    fn every_phrase_is_within_the_longest_phrase() {
        assert!(
            phrases()
                .keys()
                .all(|k| k.split(' ').count() <= MAX_PHRASE_WORDS)
        );
    }

    #[test]
    fn every_part_has_slots_and_modifiers_narrow_them() {
        for (part, _) in PARTS {
            assert!(!part.slots(&[]).is_empty(), "{part:?}");
        }
        assert_eq!(Part::Sleeve.slots(&[]), [3, 4, 5, 6]);
        assert_eq!(Part::Sleeve.slots(&[Modifier::Side("left")]), [3, 4]);
        assert_eq!(
            Part::Sleeve.slots(&[Modifier::Side("left"), Modifier::Side("right")]),
            [3, 4, 5, 6]
        );
        assert_eq!(
            Part::Skirt.slots(&[Modifier::Side("left"), Modifier::Position("back")]),
            [15]
        );
        assert!(Part::Waistband.slots(&[Modifier::Side("left")]).is_empty());
    }
}

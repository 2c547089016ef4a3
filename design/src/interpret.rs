//! Free text turned into slot operations: garment types, panel names and their synonyms.
//!
//! A prompt is read left to right, longest phrase first. A garment name sets the garment; a
//! panel name ("sleeves", "left hood", "front skirt") is added, or removed when a negation
//! ("no", "without", ...) came before it since the last "make" or "turn". Garment operations
//! come first in the result, so "no sleeves, make it a dress" is a dress without sleeves.

use std::ops::Range;

use pattern::classes::slot_display_name;

use crate::garment_types::{garment_display_name, slot_popularity};
use crate::instruction::Instruction;
use crate::operation::SlotOperation;
use crate::reshape::{Reshape, read_reshapes};
use crate::vocabulary::{Meaning, Modifier, Part, Polarity, longest_match};
use crate::words::words;

/// How a prompt was understood.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Interpretation {
    /// The operations, garments first, then panel additions and removals in text order.
    pub operations: Vec<SlotOperation>,
    /// Each meaningful word or phrase as typed, with what it was taken to mean; filler words
    /// ("please", "make it a") are understood as nothing and not listed.
    pub understood: Vec<(String, String)>,
    /// The words (as typed) that mean nothing known.
    pub unknown: Vec<String>,
    /// The lengths and widths asked for ([`read_reshapes`]), in text order.
    pub reshapes: Vec<Reshape>,
}

/// Modifiers read but not yet attached to a panel name.
struct Pending {
    modifiers: Vec<(Modifier, Range<usize>)>,
}

/// Reads a prompt: its reshape clauses ([`read_reshapes`]) first, then the rest for slots.
pub fn interpret(text: &str) -> Interpretation {
    let reshaped = read_reshapes(text);
    // The reshape clauses blanked out, byte for byte, so that spans stay where they were.
    let mut blanked = text.to_string();
    for clause in &reshaped.clauses {
        blanked.replace_range(clause.clone(), &" ".repeat(clause.len()));
    }
    let mut out = read_slots(&blanked);
    out.understood.extend(reshaped.understood);
    out.unknown.extend(reshaped.unknown);
    out.reshapes = reshaped.reshapes;
    out
}

/// Reads a prompt for garment types and panels to switch on and off.
fn read_slots(text: &str) -> Interpretation {
    let found = words(text);
    let lower: Vec<String> = found.iter().map(|w| w.text.clone()).collect();
    let mut garments = Vec::new();
    let mut panels = Vec::new();
    let mut out = Interpretation::default();
    let mut polarity = None;
    let mut pending = Pending {
        modifiers: Vec::new(),
    };
    let mut i = 0;
    while i < found.len() {
        let Some((n, meaning)) = longest_match(&lower[i..]) else {
            pending.flush(text, &mut out.unknown);
            out.unknown.push(text[found[i].span.clone()].to_string());
            i += 1;
            continue;
        };
        let span = found[i].span.start..found[i + n - 1].span.end;
        let phrase = text[span.clone()].to_string();
        i += n;
        let part = match meaning {
            Meaning::Filler => None,
            Meaning::Restart => {
                pending.flush(text, &mut out.unknown);
                polarity = None;
                None
            }
            Meaning::Polarity(p) => {
                pending.flush(text, &mut out.unknown);
                polarity = Some(p);
                let what = match p {
                    Polarity::Add => "add what follows",
                    Polarity::Remove => "remove what follows",
                };
                out.understood.push((phrase, what.to_string()));
                None
            }
            Meaning::Garment(name) => {
                pending.flush(text, &mut out.unknown);
                garments.push(garment_operation(name, phrase, &mut out.understood));
                None
            }
            Meaning::GarmentOrPart(name, part) => {
                if polarity.is_none() && pending.modifiers.is_empty() {
                    garments.push(garment_operation(name, phrase, &mut out.understood));
                    None
                } else {
                    Some(part)
                }
            }
            Meaning::Part(part) => Some(part),
            Meaning::Modifier(m) => {
                pending.modifiers.push((m, span.clone()));
                None
            }
            Meaning::Sleeveless => {
                pending.flush(text, &mut out.unknown);
                let ops = slot_operations(Part::Sleeve, &[], Polarity::Remove);
                out.understood.push((phrase, describe_run(&ops)));
                panels.extend(ops);
                None
            }
        };
        if let Some(part) = part {
            let start = pending
                .modifiers
                .first()
                .map_or(span.start, |(_, r)| r.start);
            let modifiers: Vec<Modifier> = pending.modifiers.drain(..).map(|(m, _)| m).collect();
            let ops = slot_operations(part, &modifiers, polarity.unwrap_or(Polarity::Add));
            let phrase = text[start..span.end].to_string();
            if ops.is_empty() {
                out.unknown.push(phrase);
            } else {
                out.understood.push((phrase, describe_run(&ops)));
                panels.extend(ops);
            }
        }
    }
    pending.flush(text, &mut out.unknown);
    out.operations = garments.into_iter().chain(panels).collect();
    out
}

/// The operation for a garment named by `phrase`, noting how it was understood.
fn garment_operation(
    name: &str,
    phrase: String,
    understood: &mut Vec<(String, String)>,
) -> SlotOperation {
    let shown = garment_display_name(name).unwrap_or(name);
    understood.push((phrase, format!("garment: {shown}")));
    SlotOperation::Garment(name.to_string())
}

impl Pending {
    /// Reports modifiers that named no panel as unknown.
    fn flush(&mut self, text: &str, unknown: &mut Vec<String>) {
        unknown.extend(self.modifiers.drain(..).map(|(_, r)| text[r].to_string()));
    }
}

/// The operations for a part with modifiers: a removal takes every matching slot, an
/// addition only the matching slots that most garment types use (the front and back skirt,
/// not all eight skirt panels).
fn slot_operations(part: Part, modifiers: &[Modifier], polarity: Polarity) -> Vec<SlotOperation> {
    let slots = part.slots(modifiers);
    match polarity {
        Polarity::Remove => slots.into_iter().map(SlotOperation::Remove).collect(),
        Polarity::Add => {
            let popularity = slot_popularity();
            let most = slots.iter().map(|&s| popularity[s]).max().unwrap_or(0);
            slots
                .into_iter()
                .filter(|&s| popularity[s] == most)
                .map(SlotOperation::Add)
                .collect()
        }
    }
}

/// A slot's display name in lowercase.
fn slot_name(slot: usize) -> String {
    slot_display_name(slot).map_or_else(|| format!("slot {slot}"), str::to_lowercase)
}

/// "verb: a, b" for a run of operations of one kind.
fn describe_run(ops: &[SlotOperation]) -> String {
    let verb = match ops.first() {
        Some(SlotOperation::Add(_)) => "add",
        Some(SlotOperation::Remove(_)) => "remove",
        _ => "garment",
    };
    let names: Vec<String> = ops
        .iter()
        .map(|op| match op {
            SlotOperation::Garment(name) => garment_display_name(name).unwrap_or(name).to_string(),
            SlotOperation::Add(slot) | SlotOperation::Remove(slot) => slot_name(*slot),
        })
        .collect();
    format!("{verb}: {}", names.join(", "))
}

impl Interpretation {
    /// The instruction after every operation, in order, with the reshapes added to its own.
    pub fn apply(&self, instruction: &Instruction) -> Instruction {
        instruction.after_prompt(&self.operations, &self.reshapes)
    }

    /// Whether the prompt asks for anything: a slot operation or a reshape.
    pub fn asks_anything(&self) -> bool {
        !self.operations.is_empty() || !self.reshapes.is_empty()
    }

    /// The operations in words, runs of one kind joined, then the reshapes: "garment:
    /// jumpsuit; remove: left front sleeve, left back sleeve; sleeves: 10 cm longer"; "nothing"
    /// when there is none.
    pub fn describe(&self) -> String {
        if !self.asks_anything() {
            return "nothing".to_string();
        }
        let kind = |op: &SlotOperation| std::mem::discriminant(op);
        let mut runs: Vec<&[SlotOperation]> = Vec::new();
        let mut start = 0;
        for end in 1..=self.operations.len() {
            if end == self.operations.len()
                || kind(&self.operations[end]) != kind(&self.operations[start])
            {
                runs.push(&self.operations[start..end]);
                start = end;
            }
        }
        runs.into_iter()
            .filter(|run| !run.is_empty())
            .map(describe_run)
            .chain(self.reshapes.iter().map(Reshape::describe))
            .collect::<Vec<_>>()
            .join("; ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reshape_clause_switches_no_slot_and_the_rest_of_the_prompt_still_does() {
        // "skirt" alone would make the dress a skirt; as the part of a reshape it does not.
        let reading = interpret("make the skirt knee-length, no sleeves");
        assert_eq!(reading.reshapes.len(), 1, "{reading:?}");
        assert!(
            reading
                .operations
                .iter()
                .all(|op| matches!(op, SlotOperation::Remove(3..=6))),
            "{reading:?}"
        );
        assert!(reading.unknown.is_empty(), "{reading:?}");
        assert!(
            reading.describe().ends_with("skirt: hem at the knee"),
            "{}",
            reading.describe()
        );
        let next = reading.apply(&Instruction::all_text());
        assert_eq!(next.reshapes, reading.reshapes);
        assert!(interpret("sleeves 10 cm longer").asks_anything());
    }
    use crate::garment_types::garment_slots;
    use crate::instruction::SlotState;
    use SlotOperation::{Add, Garment, Remove};

    fn active_slots(instruction: &Instruction) -> Vec<usize> {
        (0..instruction.slots.len())
            .filter(|&s| instruction.slots[s].is_on())
            .collect()
    }

    fn garment(name: &str) -> Vec<usize> {
        active_slots(&Instruction::from_active(garment_slots(name).unwrap()))
    }

    #[test]
    fn make_it_a_jumpsuit_sets_the_jumpsuit_slots() {
        let reading = interpret("make it a jumpsuit");
        assert_eq!(reading.operations, [Garment("jumpsuit".into())]);
        assert_eq!(
            reading.understood,
            [("jumpsuit".to_string(), "garment: jumpsuit".to_string())]
        );
        assert!(reading.unknown.is_empty());
        let tee = Instruction::from_active(garment_slots("tee").unwrap());
        assert_eq!(active_slots(&reading.apply(&tee)), garment("jumpsuit"));
    }

    #[test]
    fn no_sleeves_removes_all_four_sleeves() {
        let reading = interpret("no sleeves");
        assert_eq!(
            reading.operations,
            [Remove(3), Remove(4), Remove(5), Remove(6)]
        );
        assert_eq!(
            reading.describe(),
            "remove: left front sleeve, left back sleeve, right front sleeve, right back sleeve"
        );
        let tee = Instruction::from_active(garment_slots("tee").unwrap());
        assert_eq!(active_slots(&reading.apply(&tee)), [0, 2]);
        assert_eq!(interpret("sleeveless").operations, reading.operations);
    }

    #[test]
    fn add_a_hood_adds_both_hood_panels() {
        let reading = interpret("add a hood");
        assert_eq!(reading.operations, [Add(7), Add(8)]);
        assert_eq!(reading.understood[0].0, "add");
        assert_eq!(
            reading.understood[1],
            ("hood".into(), "add: left hood, right hood".into())
        );
        let jacket = Instruction::from_active(garment_slots("jacket").unwrap());
        assert_eq!(
            active_slots(&reading.apply(&jacket)),
            garment("jacket_hood")
        );
    }

    #[test]
    fn with_a_waistband_adds_front_and_back_waistband() {
        let reading = interpret("with a waistband");
        assert_eq!(reading.operations, [Add(17), Add(18)]);
        let skirt = Instruction::from_active(garment_slots("skirt_2_panels").unwrap());
        assert_eq!(
            active_slots(&reading.apply(&skirt)),
            garment("skirt_waistband")
        );
    }

    #[test]
    fn a_dress_without_sleeves_is_the_sleeveless_dress() {
        let reading = interpret("make it a dress without sleeves");
        assert_eq!(reading.operations[0], Garment("dress".into()));
        assert_eq!(
            reading.describe(),
            "garment: dress; remove: left front sleeve, left back sleeve, right front sleeve, right back sleeve"
        );
        let pants = Instruction::from_active(garment_slots("wb_pants_straight").unwrap());
        assert_eq!(
            active_slots(&reading.apply(&pants)),
            garment("dress_sleeveless")
        );
        let reversed = interpret("No sleeves. Make it a dress!");
        assert_eq!(reversed.apply(&pants), reading.apply(&pants));
    }

    #[test]
    fn gibberish_is_unknown_and_changes_nothing() {
        let reading = interpret("florp zzgrx 42");
        assert!(reading.operations.is_empty());
        assert!(reading.understood.is_empty());
        assert_eq!(reading.unknown, ["florp", "zzgrx", "42"]);
        assert_eq!(reading.describe(), "nothing");
        let start = Instruction::all_text();
        assert_eq!(reading.apply(&start), start);
    }

    #[test]
    fn empty_text_means_nothing() {
        for text in ["", "   ", "?!,."] {
            assert_eq!(interpret(text), Interpretation::default());
        }
    }

    #[test]
    fn case_and_punctuation_do_not_matter() {
        let reading = interpret("PLEASE, Make It A T-Shirt... With A HOOD!!!");
        assert_eq!(reading.operations, [Garment("tee".into()), Add(7), Add(8)]);
        assert_eq!(
            reading.understood[0],
            ("T-Shirt".into(), "garment: t-shirt".into())
        );
        assert_eq!(reading.understood[2].0, "HOOD");
        assert!(reading.unknown.is_empty());
        let jacket = Instruction::from_active(garment_slots("jacket").unwrap());
        assert_eq!(active_slots(&reading.apply(&jacket)), garment("tee_hood"));
    }

    #[test]
    fn modifiers_narrow_the_panels_and_dangling_ones_are_unknown() {
        let reading = interpret("remove the left sleeve and a collar");
        assert_eq!(reading.operations, [Remove(3), Remove(4)]);
        assert_eq!(reading.understood[1].0, "left sleeve");
        assert_eq!(reading.unknown, ["collar"]);
        let both = interpret("drop left and right sleeves");
        assert_eq!(both.operations.len(), 4);
        assert_eq!(interpret("no front").unknown, ["front"]);
        assert_eq!(
            interpret("add a left waistband").unknown,
            ["left waistband"]
        );
    }

    #[test]
    fn skirt_is_a_garment_unless_it_is_added_or_removed() {
        assert_eq!(
            interpret("a skirt").operations,
            [Garment("skirt_2_panels".into())]
        );
        assert_eq!(interpret("with a skirt").operations, [Add(9), Add(10)]);
        assert_eq!(interpret("no skirt").operations.len(), 8);
        assert_eq!(
            interpret("front skirt").operations,
            [Add(9)],
            "a modifier makes it a panel"
        );
        let jumpsuit = interpret("a jumpsuit, take off the pants");
        assert_eq!(jumpsuit.operations.len(), 5);
        assert_eq!(
            jumpsuit.operations[1..],
            [Remove(19), Remove(20), Remove(21), Remove(22)]
        );
    }

    #[test]
    fn every_garment_type_and_readable_name_is_understood() {
        for (name, readable) in crate::garment_types::GARMENT_NAMES {
            for phrase in readable
                .iter()
                .copied()
                .chain([name.replace('_', " ").as_str()])
            {
                let reading = interpret(&format!("make it a {phrase}"));
                assert_eq!(reading.operations, [Garment(name.into())], "{phrase}");
            }
        }
    }

    #[test]
    fn a_sketched_slot_keeps_its_sketch_when_the_garment_keeps_it() {
        let sketch = SlotState::Sketch(crate::Sketch::shape(vec![[0.2, 0.1, 1.0]]));
        let start = Instruction::all_text().with_slot(0, sketch.clone());
        let dress = interpret("make it a dress").apply(&start);
        assert_eq!(dress.slots[0], sketch);
        assert_eq!(active_slots(&dress), garment("dress"));
    }
}

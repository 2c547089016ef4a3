//! Words with content: lengths, widths and shapes asked of a part of the garment ("sleeves
//! 10 cm longer", "a knee-length skirt", "wider legs", "cropped"), read clause by clause.
//!
//! A clause (text between commas, full stops, "and", "then" or "but") that holds a change word
//! is a reshape: its part word (sleeves, skirt, legs, top) says what changes, a number with a
//! unit (cm, mm, in) says by how much; without a number, "longer" and "shorter" mean 10 cm (5
//! with "slightly" or "a bit"). Such a clause switches no panel on or off. A garment's name
//! stays a garment ("a flared skirt", "straight pants" are templates).

use std::ops::Range;

use serde::{Deserialize, Serialize};

use crate::vocabulary::{Meaning, longest_match};
use crate::words::{Word, words};

/// The part of a garment a reshape changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReshapedPart {
    /// The sleeve panels.
    Sleeves,
    /// The skirt panels (of a skirt or a dress).
    Skirt,
    /// The leg panels of trousers.
    Legs,
    /// The bodice panels.
    Bodice,
}

impl ReshapedPart {
    /// The part in words.
    pub fn name(self) -> &'static str {
        match self {
            ReshapedPart::Sleeves => "sleeves",
            ReshapedPart::Skirt => "skirt",
            ReshapedPart::Legs => "legs",
            ReshapedPart::Bodice => "bodice",
        }
    }
}

/// A height on the body a hem can be put at.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Landmark {
    /// Half way from hip to knee (mini).
    MidThigh,
    /// The knee.
    Knee,
    /// Half way from knee to ankle (midi).
    MidCalf,
    /// The ankle.
    Ankle,
    /// The floor (maxi).
    Floor,
}

impl Landmark {
    /// The landmark in words.
    pub fn name(self) -> &'static str {
        match self {
            Landmark::MidThigh => "mid-thigh",
            Landmark::Knee => "the knee",
            Landmark::MidCalf => "mid-calf",
            Landmark::Ankle => "the ankle",
            Landmark::Floor => "the floor",
        }
    }
}

/// What a reshape does to its part.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Change {
    /// Longer by this many cm (shorter when negative), at the hem.
    LengthBy(f64),
    /// The hem at this height of the body.
    LengthTo(Landmark),
    /// The hem this many times as wide (above 1 wider, flared; below 1 narrower, fitted).
    HemBy(f64),
    /// The hem this many cm wider (narrower when negative) round each opening: the skirt's
    /// or the bodice's hem round the body, each sleeve's cuff, each leg's hem.
    HemWiderBy(f64),
    /// The hem as wide as the panel where its kept top ends: straight sides.
    StraightHem,
}

/// One change asked of one part; with no part named, the applier picks the garment's skirt or
/// legs for lengths and hems.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Reshape {
    /// The part named, if any.
    pub part: Option<ReshapedPart>,
    /// The change.
    pub change: Change,
}

impl Reshape {
    /// The reshape in words: "sleeves: 10 cm longer", "skirt: hem at the knee".
    pub fn describe(&self) -> String {
        let part = self.part.map_or("skirt or legs", ReshapedPart::name);
        let change = match self.change {
            Change::LengthBy(cm) if cm >= 0.0 => format!("{} cm longer", round(cm)),
            Change::LengthBy(cm) => format!("{} cm shorter", round(-cm)),
            Change::LengthTo(landmark) => format!("hem at {}", landmark.name()),
            Change::HemBy(factor) if factor >= 1.0 => {
                format!("hem {:.0}% wider", (factor - 1.0) * 100.0)
            }
            Change::HemBy(factor) => format!("hem {:.0}% narrower", (1.0 - factor) * 100.0),
            Change::HemWiderBy(cm) if cm >= 0.0 => format!("hem {} cm wider", round(cm)),
            Change::HemWiderBy(cm) => format!("hem {} cm narrower", round(-cm)),
            Change::StraightHem => "straight sides".to_string(),
        };
        format!("{part}: {change}")
    }
}

/// A length in cm without needless decimals.
fn round(cm: f64) -> String {
    let text = format!("{cm:.1}");
    text.strip_suffix(".0").unwrap_or(&text).to_string()
}

/// What the reshape clauses of a prompt say.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadReshapes {
    /// The reshapes, in text order.
    pub reshapes: Vec<Reshape>,
    /// Each reshape clause as typed, with what it was read as.
    pub understood: Vec<(String, String)>,
    /// Words of reshape clauses that mean nothing known.
    pub unknown: Vec<String>,
    /// The byte ranges of the reshape clauses: the slot reader skips them.
    pub clauses: Vec<Range<usize>>,
}

/// One word's meaning inside a reshape clause.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Token {
    Part(ReshapedPart),
    Longer,
    Shorter,
    Cropped,
    Landmark(Landmark),
    Hem(f64),
    Straight,
    Slightly,
    Number(f64),
    Unit(f64),
    /// A number glued to its unit, in cm.
    Length(f64),
    Filler,
}

/// How wide a hem each width word asks for, as a factor.
const WIDER: f64 = 1.2;
const NARROWER: f64 = 0.85;
const FLARED: f64 = 1.4;
const A_LINE: f64 = 1.25;

/// "Longer" and "shorter" without a number, in cm.
const DEFAULT_LENGTH_CM: f64 = 10.0;

/// How much "cropped" takes off a bodice or sleeves, in cm (legs go to mid-calf).
const CROPPED_CM: f64 = 15.0;

/// The meaning of one lowercase word, looking at the next one for "knee length" and "a line".
fn token(word: &str, next: Option<&str>) -> Option<(Token, usize)> {
    let one = |t| Some((t, 1));
    let landmark = |l| match next {
        Some("length" | "long") => Some((Token::Landmark(l), 2)),
        _ => Some((Token::Landmark(l), 1)),
    };
    match word {
        "sleeve" | "sleeves" | "arms" => one(Token::Part(ReshapedPart::Sleeves)),
        "skirt" | "skirts" | "dress" => one(Token::Part(ReshapedPart::Skirt)),
        "leg" | "legs" | "trousers" | "trouser" | "pants" | "jeans" => {
            one(Token::Part(ReshapedPart::Legs))
        }
        "top" | "bodice" | "shirt" | "tee" | "jacket" => one(Token::Part(ReshapedPart::Bodice)),
        "longer" | "lengthen" | "lengthened" => one(Token::Longer),
        "shorter" | "shorten" | "shortened" => one(Token::Shorter),
        "cropped" | "crop" => one(Token::Cropped),
        "knee" | "knees" => landmark(Landmark::Knee),
        "ankle" | "ankles" => landmark(Landmark::Ankle),
        "floor" => landmark(Landmark::Floor),
        "mini" => one(Token::Landmark(Landmark::MidThigh)),
        "midi" => one(Token::Landmark(Landmark::MidCalf)),
        "maxi" => one(Token::Landmark(Landmark::Floor)),
        "wider" | "widen" | "looser" | "loose" | "baggy" => one(Token::Hem(WIDER)),
        "narrower" | "fitted" | "tighter" | "slim" | "slimmer" | "tapered" => {
            one(Token::Hem(NARROWER))
        }
        "flared" | "flare" | "flares" => one(Token::Hem(FLARED)),
        "a" if next == Some("line") => Some((Token::Hem(A_LINE), 2)),
        "aline" => one(Token::Hem(A_LINE)),
        "straight" => one(Token::Straight),
        "slightly" | "bit" | "little" => one(Token::Slightly),
        "cm" | "centimetres" | "centimeters" | "centimetre" | "centimeter" => one(Token::Unit(1.0)),
        "mm" | "millimetres" | "millimeters" => one(Token::Unit(0.1)),
        "in" | "inch" | "inches" => one(Token::Unit(2.54)),
        "make" | "it" | "the" | "a" | "an" | "my" | "please" | "by" | "to" | "at" | "be"
        | "more" | "much" | "length" | "long" | "hem" | "and" | "with" | "of" | "its" | "i"
        | "want" | "would" | "like" => one(Token::Filler),
        _ => number_token(word),
    }
}

/// A number, or a number glued to its unit ("10cm", "4in").
fn number_token(word: &str) -> Option<(Token, usize)> {
    if let Ok(n) = word.parse::<f64>() {
        return Some((Token::Number(n), 1));
    }
    let split = word.find(|c: char| !c.is_ascii_digit())?;
    let (digits, unit) = word.split_at(split);
    let n: f64 = digits.parse().ok()?;
    match token(unit, None)? {
        (Token::Unit(cm), _) => Some((Token::Length(n * cm), 1)),
        _ => None,
    }
}

/// Whether a word is one that makes its clause a reshape.
fn is_change(t: Token) -> bool {
    matches!(
        t,
        Token::Longer
            | Token::Shorter
            | Token::Cropped
            | Token::Landmark(_)
            | Token::Hem(_)
            | Token::Straight
    )
}

/// The number two words of `text` make around a point between them ("5.5"), if they do.
fn decimal_of(text: &str, whole: &Word, fraction: &Word) -> Option<f64> {
    let digits = |w: &Word| !w.text.is_empty() && w.text.chars().all(|c| c.is_ascii_digit());
    (&text[whole.span.end..fraction.span.start] == "." && digits(whole) && digits(fraction))
        .then(|| format!("{}.{}", whole.text, fraction.text).parse().ok())
        .flatten()
}

/// The clauses of `text` as ranges of its words: split at punctuation between words and at
/// "and", "then" and "but" (a decimal point between two numbers does not split).
fn clauses(text: &str, found: &[Word]) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut start = 0;
    for i in 0..found.len() {
        let joiner = matches!(found[i].text.as_str(), "and" | "then" | "but");
        let gap_after = found
            .get(i + 1)
            .map(|next| &text[found[i].span.end..next.span.start]);
        let decimal = found
            .get(i + 1)
            .is_some_and(|next| decimal_of(text, &found[i], next).is_some());
        let punctuated =
            gap_after.is_some_and(|g| g.contains([',', ';', '.', '!', '?'])) && !decimal;
        if joiner {
            if start < i {
                out.push(start..i);
            }
            start = i + 1;
        } else if punctuated || i + 1 == found.len() {
            out.push(start..i + 1);
            start = i + 1;
        }
    }
    out
}

/// Reads the reshape clauses of `text`.
pub fn read_reshapes(text: &str) -> ReadReshapes {
    let found = words(text);
    let mut out = ReadReshapes::default();
    for clause in clauses(text, &found) {
        let ws = &found[clause.clone()];
        let mut tokens: Vec<(Token, Range<usize>)> = Vec::new();
        let mut unknown = Vec::new();
        let mut i = 0;
        while i < ws.len() {
            let decimal = ws
                .get(i + 1)
                .and_then(|next| decimal_of(text, &ws[i], next));
            if let Some(n) = decimal {
                tokens.push((Token::Number(n), ws[i].span.start..ws[i + 1].span.end));
                i += 2;
                continue;
            }
            let next = ws.get(i + 1).map(|w| w.text.as_str());
            match token(&ws[i].text, next) {
                Some((t, n)) => {
                    tokens.push((t, ws[i].span.start..ws[i + n - 1].span.end));
                    i += n;
                }
                None => {
                    unknown.push(text[ws[i].span.clone()].to_string());
                    i += 1;
                }
            }
        }
        // A change word inside a garment's name ("straight pants") is the garment's.
        let lower: Vec<String> = ws.iter().map(|w| w.text.clone()).collect();
        let mut in_garment_name = vec![false; ws.len()];
        for k in 0..ws.len() {
            if let Some((n, Meaning::Garment(_))) = longest_match(&lower[k..])
                && n >= 2
            {
                in_garment_name[k..k + n].iter_mut().for_each(|g| *g = true);
            }
        }
        let word_of = |at: usize| ws.iter().position(|w| w.span.start == at);
        let changes_outside = tokens
            .iter()
            .any(|(t, r)| is_change(*t) && word_of(r.start).is_none_or(|k| !in_garment_name[k]));
        if !changes_outside {
            continue;
        }
        let range = ws[0].span.start..ws[ws.len() - 1].span.end;
        let phrase = text[range.clone()].to_string();
        match reshape_of(&tokens) {
            Ok(reshape) => {
                out.understood.push((phrase, reshape.describe()));
                out.reshapes.push(reshape);
            }
            Err(why) => {
                out.understood
                    .push((phrase.clone(), format!("not a change: {why}")));
                unknown.push(phrase);
            }
        }
        out.unknown.extend(unknown);
        out.clauses.push(range);
    }
    out
}

/// The one reshape a clause's tokens ask for, or why there is none.
fn reshape_of(tokens: &[(Token, Range<usize>)]) -> Result<Reshape, String> {
    let parts: Vec<ReshapedPart> = tokens
        .iter()
        .filter_map(|(t, _)| match t {
            Token::Part(p) => Some(*p),
            _ => None,
        })
        .collect();
    let part = parts.first().copied();
    if parts.iter().any(|p| Some(*p) != part) {
        return Err("it names two parts; say one change per part".into());
    }
    let mut number: Option<f64> = None;
    let mut slightly = false;
    let mut change = None;
    for (k, (t, _)) in tokens.iter().enumerate() {
        match *t {
            Token::Number(n) => {
                let unit = match tokens.get(k + 1) {
                    Some((Token::Unit(cm), _)) => *cm,
                    _ => return Err(format!("{n} what? say cm or in")),
                };
                number = Some(n * unit);
            }
            Token::Length(cm) => number = Some(cm),
            Token::Slightly => slightly = true,
            t if is_change(t) => {
                if change.is_some() {
                    return Err("it asks for two changes; say one per part".into());
                }
                change = Some(t);
            }
            _ => {}
        }
    }
    let amount = number.unwrap_or(if slightly {
        DEFAULT_LENGTH_CM / 2.0
    } else {
        DEFAULT_LENGTH_CM
    });
    let change = match change.expect("a reshape clause has a change word") {
        Token::Longer => Change::LengthBy(amount),
        Token::Shorter => Change::LengthBy(-amount),
        Token::Cropped if part == Some(ReshapedPart::Legs) => Change::LengthTo(Landmark::MidCalf),
        Token::Cropped => Change::LengthBy(-number.unwrap_or(CROPPED_CM)),
        Token::Landmark(l) => Change::LengthTo(l),
        // With a number, a width word says by how much round the opening, not its factor.
        Token::Hem(factor) => match number {
            Some(cm) => Change::HemWiderBy(if factor >= 1.0 { cm } else { -cm }),
            None if slightly => Change::HemBy(1.0 + (factor - 1.0) / 2.0),
            None => Change::HemBy(factor),
        },
        Token::Straight => Change::StraightHem,
        _ => unreachable!("is_change covers the change words"),
    };
    Ok(Reshape { part, change })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Vec<Reshape> {
        read_reshapes(text).reshapes
    }

    #[test]
    fn numbers_with_units_give_lengths_in_cm() {
        assert_eq!(
            read("sleeves 10 cm longer"),
            [Reshape {
                part: Some(ReshapedPart::Sleeves),
                change: Change::LengthBy(10.0)
            }]
        );
        assert_eq!(
            read("make the skirt 2 in shorter")[0].change,
            Change::LengthBy(-5.08)
        );
        assert_eq!(
            read("skirt 15cm shorter")[0].change,
            Change::LengthBy(-15.0)
        );
        assert_eq!(
            read("sleeves 5.5 cm shorter")[0].change,
            Change::LengthBy(-5.5)
        );
        assert_eq!(
            read("slightly longer sleeves")[0].change,
            Change::LengthBy(5.0)
        );
    }

    #[test]
    fn landmarks_widths_and_shapes_are_read_with_their_part() {
        let knee = read("make the skirt knee-length");
        assert_eq!(knee[0].part, Some(ReshapedPart::Skirt));
        assert_eq!(knee[0].change, Change::LengthTo(Landmark::Knee));
        assert_eq!(
            read("an ankle length dress")[0].change,
            Change::LengthTo(Landmark::Ankle)
        );
        let legs = read("wider legs");
        assert_eq!(legs[0].part, Some(ReshapedPart::Legs));
        assert_eq!(legs[0].change, Change::HemBy(WIDER));
        assert_eq!(read("an A-line dress")[0].change, Change::HemBy(A_LINE));
        assert!(
            read("an A-line skirt").is_empty(),
            "a garment's name, not a reshape"
        );
        assert_eq!(
            read("cropped trousers")[0].change,
            Change::LengthTo(Landmark::MidCalf)
        );
        assert_eq!(
            read("a cropped top")[0].change,
            Change::LengthBy(-CROPPED_CM)
        );
        assert_eq!(read("straight legs")[0].change, Change::StraightHem);
    }

    #[test]
    fn a_width_word_with_a_number_widens_the_hem_by_that_much() {
        let skirt = read("skirt hem 20 cm wider");
        assert_eq!(skirt[0].part, Some(ReshapedPart::Skirt));
        assert_eq!(skirt[0].change, Change::HemWiderBy(20.0));
        assert_eq!(
            read("sleeves 2 in narrower")[0].change,
            Change::HemWiderBy(-5.08)
        );
        assert_eq!(read("legs 4cm looser")[0].change, Change::HemWiderBy(4.0));
        let r = read_reshapes("top 6 cm wider");
        assert_eq!(
            r.understood[0].1, "bodice: hem 6 cm wider",
            "the preview says the cm, not a factor"
        );
    }

    #[test]
    fn each_clause_is_one_reshape_and_clauses_without_change_words_are_left() {
        let r = read_reshapes("longer sleeves and a flared dress, no hood");
        assert_eq!(r.reshapes.len(), 2, "{r:?}");
        assert_eq!(r.reshapes[1].part, Some(ReshapedPart::Skirt));
        assert_eq!(r.clauses.len(), 2);
        assert_eq!(
            r.understood[0],
            (
                "longer sleeves".to_string(),
                "sleeves: 10 cm longer".to_string()
            )
        );
        assert!(read("no sleeves").is_empty());
    }

    #[test]
    fn a_number_without_unit_or_two_parts_is_not_a_change_and_says_why() {
        let r = read_reshapes("sleeves 10 longer");
        assert!(r.reshapes.is_empty());
        assert!(r.understood[0].1.contains("10 what?"), "{r:?}");
        let r = read_reshapes("longer sleeves legs");
        assert!(r.understood[0].1.contains("two parts"), "{r:?}");
    }
}

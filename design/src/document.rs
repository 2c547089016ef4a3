//! The user's design document: where it came from, the starting instruction, the last
//! predicted pattern and the edit history. It never holds scan data.

use pattern::Pattern;
use serde::{Deserialize, Serialize};

use crate::history::History;
use crate::instruction::Instruction;

/// The version of the design document's layout that this crate writes and reads.
pub const DESIGN_VERSION: u32 = 1;

/// A user's design.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// The document layout's version, [`DESIGN_VERSION`].
    pub version: u32,
    /// A label for where the design came from, such as the sample's or file's name; never
    /// scan data.
    pub source: String,
    /// The instruction before any edit.
    pub initial: Instruction,
    /// The last predicted pattern, written in the Korosteleva JSON format.
    #[serde(with = "pattern_json")]
    pub pattern: Pattern,
    /// The edits, with undo and redo.
    pub history: History,
}

impl Design {
    /// A new design with no edits.
    pub fn new(source: impl Into<String>, initial: Instruction, pattern: Pattern) -> Design {
        Design {
            version: DESIGN_VERSION,
            source: source.into(),
            initial,
            pattern,
            history: History::default(),
        }
    }

    /// The instruction after the applied edits.
    pub fn instruction(&self) -> Instruction {
        self.history.instruction(&self.initial)
    }
}

/// The pattern as a JSON value in its own format, inside the design's JSON.
mod pattern_json {
    use pattern::Pattern;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};
    use serde_json::Value;

    pub fn serialize<S: Serializer>(pattern: &Pattern, serializer: S) -> Result<S::Ok, S::Error> {
        pattern.to_json_value().serialize(serializer)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Pattern, D::Error> {
        let value = Value::deserialize(deserializer)?;
        Pattern::from_json_value(&value)
            .map_err(|e| serde::de::Error::custom(format!("pattern: {e}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edit::Edit;
    use pattern::templates::template;

    #[test]
    fn a_design_round_trips_through_json_with_its_pattern() {
        let mut design = Design::new(
            "tee sample",
            Instruction::all_text(),
            template("tee").unwrap(),
        );
        design.history.push(Edit::Toggle { slot: 3, on: false });
        let json = serde_json::to_string(&design).unwrap();
        let back: Design = serde_json::from_str(&json).unwrap();
        assert_eq!(back, design);
        assert_eq!(back.instruction().slots[3], crate::SlotState::Off);
    }

    #[test]
    fn a_bad_pattern_names_the_pattern() {
        let design = Design::new("x", Instruction::all_text(), template("tee").unwrap());
        let mut value = serde_json::to_value(&design).unwrap();
        value["pattern"]["pattern"]["panels"] = serde_json::json!(7);
        let error = serde_json::from_value::<Design>(value)
            .unwrap_err()
            .to_string();
        assert!(error.starts_with("pattern: pattern.panels"), "{error}");
    }
}

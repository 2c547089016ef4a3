//! Where the network's prediction plugs into the editor. Until the trained weights are wired in,
//! a bundled sample's ground-truth pattern (`./samples/<type>.json`) stands in for the prediction,
//! and an instruction's effect is shown by hiding the panels of the slots it switches off.

use pattern::Pattern;
use pattern::classes::class_slot;
use pattern::export::layout::is_drawable;

use crate::browser::fetch_text;
use crate::scan_open::OpenedScan;

/// A pattern with the class slot of each panel, as the network predicts it.
#[derive(Clone, Debug, PartialEq)]
pub struct Prediction {
    /// The sewing pattern (cm).
    pub pattern: Pattern,
    /// Each panel's name and class slot.
    pub panel_slots: Vec<(String, usize)>,
}

impl Prediction {
    /// The slot of panel `name`, if it has one.
    pub fn slot_of(&self, name: &str) -> Option<usize> {
        self.panel_slots
            .iter()
            .find(|(n, _)| n == name)
            .map(|&(_, slot)| slot)
    }

    /// The pattern as shown: only panels whose slot `is_on` (and panels without a slot), only
    /// panels that can be drawn, and only the stitches between the panels kept.
    pub fn shown(&self, is_on: impl Fn(usize) -> bool) -> Prediction {
        let mut pattern = self.pattern.clone();
        pattern
            .panels
            .retain(|name, panel| is_drawable(panel) && self.slot_of(name).is_none_or(&is_on));
        let kept = pattern.panels.clone();
        pattern.stitches.retain(|s| {
            s.sides.iter().all(|side| {
                kept.get(&side.panel)
                    .is_some_and(|p| side.edge < p.edges.len())
            })
        });
        let panel_slots = self
            .panel_slots
            .iter()
            .filter(|(n, _)| kept.contains_key(n))
            .cloned()
            .collect();
        Prediction {
            pattern,
            panel_slots,
        }
    }
}

/// The pattern of an opened scan.
pub async fn predict(scan: &OpenedScan) -> Result<Prediction, String> {
    match scan.sample {
        Some(garment) => ground_truth(garment).await,
        None => Err(format!(
            "{} opened, but this build has no trained weights yet: only the samples show a pattern.",
            scan.name
        )),
    }
}

/// The bundled ground-truth pattern of a sample garment, each panel in its template's slot.
pub async fn ground_truth(garment: &str) -> Result<Prediction, String> {
    let text = fetch_text(&format!("./samples/{garment}.json")).await?;
    let pattern = Pattern::from_json(&text)
        .map_err(|e| format!("the {garment} sample's pattern is unreadable: {e}"))?;
    Ok(with_template_slots(pattern, garment))
}

fn with_template_slots(pattern: Pattern, garment: &str) -> Prediction {
    let panel_slots = pattern
        .panels
        .keys()
        .filter_map(|name| class_slot(garment, name).map(|slot| (name.clone(), slot)))
        .collect();
    Prediction {
        pattern,
        panel_slots,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::templates::template;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn switching_the_sleeve_slots_off_hides_the_sleeves_and_their_stitches() {
        let tee = with_template_slots(template("tee").unwrap(), "tee");
        assert_eq!(tee.panel_slots.len(), tee.pattern.panels.len());
        let sleeves: Vec<usize> = (3..=6).collect();
        let shown = tee.shown(|slot| !sleeves.contains(&slot));
        let mut names: Vec<&String> = shown.pattern.panels.keys().collect();
        names.sort();
        assert_eq!(names, ["back", "front"]);
        assert!(shown.pattern.stitches.len() < tee.pattern.stitches.len());
        assert!(
            shown
                .pattern
                .stitches
                .iter()
                .all(|s| s.sides.iter().all(|side| names.contains(&&side.panel)))
        );
        assert_eq!(tee.shown(|_| true), tee);
    }

    #[wasm_bindgen_test]
    fn a_panel_naming_a_missing_vertex_is_not_shown() {
        let mut tee = with_template_slots(template("tee").unwrap(), "tee");
        tee.pattern.panels.get_mut("front").unwrap().edges[0].endpoints = [0, 99];
        let shown = tee.shown(|_| true);
        assert!(!shown.pattern.panels.contains_key("front"));
        assert_eq!(shown.pattern.panels.len(), tee.pattern.panels.len() - 1);
    }
}

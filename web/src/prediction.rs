//! The network in the editor: the committed weights loaded once on the start-up device, a scan
//! encoded once, and its pattern decoded again under each new instruction.

use std::cell::RefCell;
use std::rc::Rc;

use design::Instruction;
use model::Device;
use pattern::Pattern;
use pattern::export::layout::is_drawable;
use predict::{PatternPredictor, instruction_prompt};

use crate::browser::{fetch_bytes, fetch_text, yield_to_browser};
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

/// The trained network on the device chosen at start-up, loaded once per page.
pub struct Network {
    predictor: PatternPredictor,
}

thread_local! {
    static NETWORK: RefCell<Option<Rc<Network>>> = const { RefCell::new(None) };
}

/// Where the committed weights are served.
const WEIGHTS_URL: &str = "./weights/personaltailor.bpk";
/// Where their network configuration is served.
const CONFIG_URL: &str = "./weights/personaltailor.config.json";

/// Whether the network's weights are already loaded, so that [`network`] fetches nothing.
pub fn network_loaded() -> bool {
    NETWORK.with(|n| n.borrow().is_some())
}

/// The network, fetching and loading its weights on `device` the first time.
pub async fn network(device: &Device) -> Result<Rc<Network>, String> {
    if let Some(network) = NETWORK.with(|n| n.borrow().clone()) {
        return Ok(network);
    }
    let config = fetch_text(CONFIG_URL).await?;
    let weights = fetch_bytes(WEIGHTS_URL).await?;
    let predictor = PatternPredictor::from_bytes(&config, &weights, device.clone())
        .map_err(|e| format!("the network could not be loaded: {e}"))?;
    let network = Rc::new(Network { predictor });
    NETWORK.with(|n| *n.borrow_mut() = Some(Rc::clone(&network)));
    Ok(network)
}

/// A scan after the network's encoders, kept so that every edit re-runs only the decoder.
#[derive(Clone)]
pub struct EncodedScan(Rc<model::predictor::EncodedScan>);

impl Network {
    /// Encodes `scan` and predicts its pattern: the network votes on which panels the scan has
    /// (over several views of its cloud), then predicts those panels as if asked for them.
    pub async fn predict(&self, scan: &OpenedScan) -> Result<(EncodedScan, Prediction), String> {
        let (encoded, predicted) = self
            .predictor
            .predict_cloud(&scan.points, yield_to_browser)
            .await
            .map_err(|e| e.to_string())?;
        Ok((EncodedScan(Rc::new(encoded)), from_predicted(predicted)))
    }

    /// The pattern of an encoded scan under `instruction` (decoder only).
    pub async fn repredict(
        &self,
        scan: &EncodedScan,
        instruction: &Instruction,
    ) -> Result<Prediction, String> {
        let predicted = self
            .predictor
            .predict(&scan.0, &instruction_prompt(instruction))
            .await
            .map_err(|e| e.to_string())?;
        Ok(from_predicted(predicted))
    }
}

fn from_predicted(predicted: predict::PredictedPattern) -> Prediction {
    Prediction {
        pattern: predicted.pattern,
        panel_slots: predicted.panel_slots,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::classes::class_slot;
    use pattern::templates::template;
    use wasm_bindgen_test::*;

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

//! Where each panel sits on the body: its outline placed in 3D by its rotation and translation.

use pattern::Pattern;

/// Flattening tolerance (cm) of the outlines drawn in 3D.
const TOLERANCE_CM: f64 = 0.5;

/// One panel's outline in the model's frame (cm, y up).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedOutline {
    /// The panel's name.
    pub name: String,
    /// Its class slot, if known.
    pub slot: Option<usize>,
    /// The closed outline's points in 3D.
    pub points: Vec<[f64; 3]>,
}

/// Every panel's outline placed in 3D, in panel order.
pub fn placed_outlines(
    pattern: &Pattern,
    slot_of: impl Fn(&str) -> Option<usize>,
) -> Vec<PlacedOutline> {
    pattern
        .ordered_panel_names()
        .into_iter()
        .map(|name| {
            let panel = &pattern.panels[name];
            PlacedOutline {
                name: name.to_string(),
                slot: slot_of(name),
                points: panel
                    .flatten(TOLERANCE_CM)
                    .into_iter()
                    .map(|p| panel.point_3d(p))
                    .collect(),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::templates::template;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn tee_panels_surround_the_torso() {
        let tee = template("tee").unwrap();
        let outlines = placed_outlines(&tee, |_| None);
        assert_eq!(outlines.len(), tee.panels.len());
        let front = outlines.iter().find(|o| o.name == "front").unwrap();
        let back = outlines.iter().find(|o| o.name == "back").unwrap();
        let mean_z =
            |o: &PlacedOutline| o.points.iter().map(|p| p[2]).sum::<f64>() / o.points.len() as f64;
        assert!(
            mean_z(front) > mean_z(back),
            "the front is in front of the back"
        );
        for p in outlines.iter().flat_map(|o| &o.points) {
            assert!(p.iter().all(|c| c.abs() < 120.0), "{p:?} is off the body");
        }
    }
}

//! A slot's sketch: its shape as the sketch encoder reads it, and, when it was drawn over the
//! panel's guide, the size and place it was drawn at.
//!
//! In a design's JSON a sketch is `{"steps": [[dx, dy, pen], …], "frame": {"centre_cm": [x, y],
//! "extent_cm": e}}`, `frame` left out when unknown; a bare list of steps (designs saved before
//! frames existed) reads as a sketch without a frame.

use serde::{Deserialize, Serialize};

/// Where a sketch was drawn, in its panel's own frame (cm, y up): the centre of its bounding box
/// and the box's larger side. The stroke steps, centred on that box with its larger side 1, scale
/// back to the drawing by this.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SketchFrame {
    /// The drawing's bounding-box centre, cm.
    pub centre_cm: [f32; 2],
    /// The larger side of the drawing's bounding box, cm.
    pub extent_cm: f32,
}

impl SketchFrame {
    /// A point of the unit-box sketch (steps summed from the box's centre) in cm in the panel's
    /// frame.
    pub fn place(&self, unit: [f64; 2]) -> [f64; 2] {
        let (c, e) = (self.centre_cm, f64::from(self.extent_cm));
        [f64::from(c[0]) + e * unit[0], f64::from(c[1]) + e * unit[1]]
    }
}

/// A sketch prompt of one slot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "SketchForm")]
pub struct Sketch {
    /// Stroke steps `[dx, dy, pen]` as the sketch encoder reads them: offsets from the previous
    /// point in the sketch's centred unit box (the first from the box's centre) and a pen flag of
    /// 0 or 1 (`model::sketch_strokes` writes 1 where the pen lifts).
    pub steps: Vec<[f32; 3]>,
    /// The size and place it was drawn at; `None` when only its shape is known (then the panel
    /// keeps its size).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame: Option<SketchFrame>,
}

impl Sketch {
    /// A sketch known by its shape only.
    pub fn shape(steps: Vec<[f32; 3]>) -> Sketch {
        Sketch { steps, frame: None }
    }
}

/// The forms a sketch is read from.
#[derive(Deserialize)]
#[serde(untagged)]
enum SketchForm {
    /// Steps only, as designs wrote sketches before frames.
    Steps(Vec<[f32; 3]>),
    /// Steps and, perhaps, a frame.
    Framed {
        steps: Vec<[f32; 3]>,
        #[serde(default)]
        frame: Option<SketchFrame>,
    },
}

impl From<SketchForm> for Sketch {
    fn from(form: SketchForm) -> Sketch {
        match form {
            SketchForm::Steps(steps) => Sketch::shape(steps),
            SketchForm::Framed { steps, frame } => Sketch { steps, frame },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sketch_round_trips_and_bare_steps_read_as_a_shape() {
        let framed = Sketch {
            steps: vec![[0.5, 0.0, 0.0], [0.0, 0.5, 1.0]],
            frame: Some(SketchFrame {
                centre_cm: [10.0, -20.0],
                extent_cm: 40.0,
            }),
        };
        let json = serde_json::to_string(&framed).unwrap();
        assert_eq!(serde_json::from_str::<Sketch>(&json).unwrap(), framed);
        let old: Sketch = serde_json::from_str("[[0.5, 0.0, 0.0], [0.0, 0.5, 1.0]]").unwrap();
        assert_eq!(old, Sketch::shape(framed.steps.clone()));
        assert_eq!(
            serde_json::to_string(&old).unwrap(),
            r#"{"steps":[[0.5,0.0,0.0],[0.0,0.5,1.0]]}"#
        );
    }

    #[test]
    fn a_frame_places_the_unit_box_in_cm() {
        let frame = SketchFrame {
            centre_cm: [10.0, -20.0],
            extent_cm: 40.0,
        };
        assert_eq!(frame.place([0.0, 0.0]), [10.0, -20.0]);
        assert_eq!(frame.place([0.5, -0.25]), [30.0, -30.0]);
    }
}

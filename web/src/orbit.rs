//! The 3D view's camera: it orbits a centre point, and projects model points (cm, y up) to the canvas.

/// Radians of turn per pixel dragged.
const TURN_PER_PIXEL: f64 = 0.01;

/// Pitch stays short of straight up or down so that the view never flips.
const PITCH_LIMIT: f64 = 1.5;

/// Zoom factors the wheel cannot go beyond.
const ZOOM_RANGE: (f64, f64) = (0.2, 8.0);

/// An orbiting camera with an orthographic projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Turn around the vertical axis, radians.
    pub yaw: f64,
    /// Tilt up or down, radians.
    pub pitch: f64,
    /// 1 fits the scene's radius to the canvas.
    pub zoom: f64,
}

/// The part of the scene the camera looks at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    /// The centre the camera turns around (cm).
    pub centre: [f64; 3],
    /// The radius (cm) that fits the canvas at zoom 1.
    pub radius: f64,
}

/// A projected point: canvas pixels, and its depth (larger is nearer the viewer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projected {
    /// Pixels from the left.
    pub x: f64,
    /// Pixels from the top.
    pub y: f64,
    /// Distance towards the viewer (cm) from the centre.
    pub depth: f64,
}

impl Default for Orbit {
    fn default() -> Self {
        Orbit {
            yaw: 0.5,
            pitch: 0.2,
            zoom: 1.0,
        }
    }
}

impl Orbit {
    /// The camera after dragging by `dx`, `dy` pixels.
    pub fn dragged(self, dx: f64, dy: f64) -> Orbit {
        Orbit {
            yaw: self.yaw + dx * TURN_PER_PIXEL,
            pitch: (self.pitch + dy * TURN_PER_PIXEL).clamp(-PITCH_LIMIT, PITCH_LIMIT),
            ..self
        }
    }

    /// The camera after a wheel turn of `delta` (positive zooms out, as browsers report it).
    pub fn wheeled(self, delta: f64) -> Orbit {
        Orbit {
            zoom: (self.zoom * (-delta * 0.001).exp()).clamp(ZOOM_RANGE.0, ZOOM_RANGE.1),
            ..self
        }
    }

    /// Where `point` lands on a canvas of `width` by `height` pixels.
    pub fn project(
        &self,
        framing: &Framing,
        point: [f64; 3],
        width: f64,
        height: f64,
    ) -> Projected {
        let [x, y, z] = [0, 1, 2].map(|i| point[i] - framing.centre[i]);
        let (sy, cy) = self.yaw.sin_cos();
        let (x, z) = (x * cy + z * sy, -x * sy + z * cy);
        let (sp, cp) = self.pitch.sin_cos();
        let (y, z) = (y * cp - z * sp, y * sp + z * cp);
        let scale = self.zoom * 0.45 * width.min(height) / framing.radius.max(1e-6);
        Projected {
            x: width / 2.0 + x * scale,
            y: height / 2.0 - y * scale,
            depth: z,
        }
    }
}

impl Framing {
    /// The centre and radius of the box around `points`; a unit box around the origin if empty.
    pub fn around(points: impl IntoIterator<Item = [f64; 3]>) -> Framing {
        let mut low = [f64::INFINITY; 3];
        let mut high = [f64::NEG_INFINITY; 3];
        for p in points {
            for i in 0..3 {
                low[i] = low[i].min(p[i]);
                high[i] = high[i].max(p[i]);
            }
        }
        if low[0] > high[0] {
            return Framing {
                centre: [0.0; 3],
                radius: 1.0,
            };
        }
        let centre = [0, 1, 2].map(|i| (low[i] + high[i]) / 2.0);
        let radius = (0..3)
            .map(|i| (high[i] - low[i]) / 2.0)
            .map(|h| h * h)
            .sum::<f64>()
            .sqrt();
        Framing {
            centre,
            radius: radius.max(1.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn the_centre_lands_mid_canvas_and_up_is_up() {
        let framing = Framing::around([[-10.0, -20.0, -5.0], [10.0, 20.0, 5.0]]);
        assert_eq!(framing.centre, [0.0; 3]);
        let orbit = Orbit::default();
        let mid = orbit.project(&framing, [0.0; 3], 400.0, 300.0);
        assert!((mid.x - 200.0).abs() < 1e-9 && (mid.y - 150.0).abs() < 1e-9);
        let top = orbit.project(&framing, [0.0, 20.0, 0.0], 400.0, 300.0);
        assert!(top.y < mid.y);
    }

    #[wasm_bindgen_test]
    fn dragging_turns_and_the_wheel_zooms_within_limits() {
        let framing = Framing::around([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]);
        let front = Orbit {
            yaw: 0.0,
            pitch: 0.0,
            zoom: 1.0,
        };
        let side = front.dragged(std::f64::consts::FRAC_PI_2 / TURN_PER_PIXEL, 0.0);
        let p = side.project(&framing, [1.0, 0.0, 0.0], 100.0, 100.0);
        assert!((p.x - 50.0).abs() < 1e-6, "x turned away from the viewer");
        assert!(front.dragged(0.0, 1e6).pitch <= PITCH_LIMIT);
        assert!(front.wheeled(-100.0).zoom > 1.0);
        assert_eq!(front.wheeled(1e9).zoom, ZOOM_RANGE.0);
    }
}

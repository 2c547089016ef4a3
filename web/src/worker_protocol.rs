//! The messages between the page and its network worker (`network_worker.rs`, started by
//! `network_client.rs`). Each message is a JavaScript object `{ json, bytes }`: `json` is the
//! serde JSON of [`ToWorker`] or [`FromWorker`], `bytes` an ArrayBuffer moved (transferred, not
//! copied) with the messages that carry one: a scan file's bytes to the worker, the sampled
//! points back (little-endian f32, x y z per point, cm).

use design::{Instruction, SlottedPattern};
use js_sys::{Array, Object, Reflect, Uint8Array};
use pattern::Pattern;
use scan_import::FrameChoice;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use wasm_bindgen::{JsCast, JsValue};

use crate::progress::Step;
use crate::startup::Requested;

/// What the page asks of the worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ToWorker {
    /// Choose and test the compute device, as the page's address asks (`?compute=`).
    Start {
        /// The path the address asks for, if any.
        requested: Option<Requested>,
        /// Why the page gave the worker its CPU-only module, when it did
        /// ([`crate::startup::choose_module`]): the worker then tests the CPU alone.
        cpu_because: Option<String>,
    },
    /// Open the scan file in `bytes` and predict its pattern; it becomes the open scan.
    Open {
        /// The page's ticket for this open.
        id: u64,
        /// The user's choice of unit, up axis and turns, in place of the reader's.
        frame: FrameChoice,
    },
    /// Decode the open scan again under `instruction`.
    Repredict {
        /// The page's ticket for this re-prediction.
        id: u64,
        /// The instruction to decode under.
        instruction: Instruction,
    },
    /// Destroy the worker's GPU devices, as a driver reset would (for DevTools and the tests).
    LoseGpu,
}

/// What the worker tells the page.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum FromWorker {
    /// The worker runs and listens.
    Loaded,
    /// Where the compute start-up stands (again after the GPU device was lost).
    Status(ComputeStatus),
    /// The step of request `id` that starts now.
    Step {
        /// The request.
        id: u64,
        /// The step.
        step: Step,
    },
    /// The scan of request `id` was read and sampled: its points are in `bytes`.
    Sampled {
        /// The request.
        id: u64,
        /// What the reader assumed (units, orientation, skipped parts).
        notes: Vec<String>,
        /// The frame it was read in, in one line ("read as metres, Y up, front towards +Z").
        frame: String,
    },
    /// The pattern of request `id`.
    Predicted {
        /// The request.
        id: u64,
        /// The predicted pattern.
        pattern: WirePattern,
        /// The worker's steps, timed.
        laps: Vec<Lap>,
    },
    /// Request `id` failed; `message` says why, for the user.
    Failed {
        /// The request.
        id: u64,
        /// What went wrong.
        message: String,
    },
}

/// A predicted pattern as it crosses to the page.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WirePattern {
    /// The pattern in the JSON format of `pattern::Pattern::to_json`.
    pub pattern_json: String,
    /// Each panel's name and class slot, in slot order.
    pub panel_slots: Vec<(String, usize)>,
}

impl WirePattern {
    /// The pattern with its panels' slots, as the editor keeps it.
    pub fn slotted(self) -> Result<SlottedPattern, String> {
        let pattern = Pattern::from_json(&self.pattern_json)
            .map_err(|e| format!("the worker sent an unreadable pattern: {e}"))?;
        Ok(SlottedPattern {
            pattern,
            panel_slots: self.panel_slots,
        })
    }
}

/// One timed step of the worker, in milliseconds since the Unix epoch (the worker's
/// `performance.timeOrigin + performance.now()`), so that the page can place it on its own
/// timeline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lap {
    /// The step's name.
    pub step: String,
    /// When it started.
    pub start: f64,
    /// When it ended.
    pub end: f64,
}

/// The compute start-up as the page's status line shows it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ComputeStatus {
    /// `pending`, `ready` or `failed`.
    pub state: String,
    /// `webgpu`, `cpu`, or empty while none is chosen.
    pub backend: String,
    /// The self-test checksum, or empty.
    pub checksum: String,
    /// Why the device was chosen, or empty.
    pub why: String,
    /// The sentence the user reads.
    pub text: String,
}

/// The `{ json, bytes }` object for `message` with `bytes`, and what posting it transfers.
pub fn envelope<T: Serialize>(message: &T, bytes: Option<&[u8]>) -> (JsValue, Array) {
    let object = Object::new();
    let json = serde_json::to_string(message).expect("messages serialize");
    let _ = Reflect::set(&object, &"json".into(), &json.into());
    let transfer = Array::new();
    if let Some(bytes) = bytes {
        let buffer = Uint8Array::from(bytes).buffer();
        let _ = Reflect::set(&object, &"bytes".into(), &buffer);
        transfer.push(&buffer);
    }
    (object.into(), transfer)
}

/// The message and its bytes out of a received `{ json, bytes }` object.
pub fn open_envelope<T: DeserializeOwned>(data: &JsValue) -> Result<(T, Option<Vec<u8>>), String> {
    let json = Reflect::get(data, &"json".into())
        .ok()
        .and_then(|j| j.as_string())
        .ok_or("a message without its json")?;
    let message = serde_json::from_str(&json).map_err(|e| format!("an unreadable message: {e}"))?;
    let bytes = Reflect::get(data, &"bytes".into())
        .ok()
        .and_then(|b| b.dyn_into::<js_sys::ArrayBuffer>().ok())
        .map(|buffer| Uint8Array::new(&buffer).to_vec());
    Ok((message, bytes))
}

/// Points as the bytes that carry them (little-endian f32, x y z per point).
pub fn points_to_bytes(points: &[[f32; 3]]) -> Vec<u8> {
    points
        .iter()
        .flat_map(|p| p.iter().flat_map(|v| v.to_le_bytes()))
        .collect()
}

/// The points that `bytes` carry.
pub fn points_from_bytes(bytes: &[u8]) -> Vec<[f32; 3]> {
    bytes
        .chunks_exact(12)
        .map(|p| {
            let v = |k: usize| f32::from_le_bytes([p[k], p[k + 1], p[k + 2], p[k + 3]]);
            [v(0), v(4), v(8)]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    wasm_bindgen_test_configure!(run_in_browser);

    #[wasm_bindgen_test]
    fn messages_survive_their_json() {
        let to = ToWorker::Repredict {
            id: 7,
            instruction: Instruction::from_active(&[true, false, true]),
        };
        let text = serde_json::to_string(&to).unwrap();
        assert_eq!(serde_json::from_str::<ToWorker>(&text).unwrap(), to);
        assert_eq!(
            serde_json::to_string(&ToWorker::LoseGpu).unwrap(),
            "\"LoseGpu\""
        );
        let from = FromWorker::Step {
            id: 7,
            step: Step::Sampling,
        };
        let text = serde_json::to_string(&from).unwrap();
        assert_eq!(serde_json::from_str::<FromWorker>(&text).unwrap(), from);
    }

    #[wasm_bindgen_test]
    fn an_envelope_carries_its_message_and_bytes() {
        let points = [[1.0, -2.5, 3.25], [0.0, 1e-3, -7.0]];
        let open = ToWorker::Open {
            id: 3,
            frame: FrameChoice {
                unit: Some(scan_import::Unit::Inches),
                turns: vec![scan_import::Axis::Z],
                ..FrameChoice::default()
            },
        };
        let (object, transfer) = envelope(&open, Some(&points_to_bytes(&points)));
        assert_eq!(transfer.length(), 1);
        let (message, bytes) = open_envelope::<ToWorker>(&object).unwrap();
        assert_eq!(message, open);
        assert_eq!(points_from_bytes(&bytes.unwrap()), points);
        let (_, none) = open_envelope::<ToWorker>(&envelope(&ToWorker::LoseGpu, None).0).unwrap();
        assert!(none.is_none());
    }
}

//! The network in the network worker: the committed weights loaded once on the start-up device,
//! a scan encoded once, and its pattern decoded again under each new instruction.

use std::cell::RefCell;
use std::rc::Rc;

use design::Instruction;
use predict::{DecodeMemo, Device, EncodedScan, PatternPredictor, PredictedPattern, Stage};

use crate::browser::{fetch_bytes, fetch_text, yield_to_browser};
use crate::stopwatch::Stopwatch;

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

/// Drops the loaded network, so that the next [`network`] loads it on the device it is given
/// (after the GPU device was lost).
pub fn forget_network() {
    NETWORK.with(|n| *n.borrow_mut() = None);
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

impl Network {
    /// Encodes a scan's `cloud` and predicts its pattern: the network votes on which panels the scan has
    /// (over several views of its cloud), then predicts those panels as if asked for them. Each
    /// step is timed on `watch`, and the browser gets its turn after it.
    pub async fn predict(
        &self,
        cloud: &[[f32; 3]],
        watch: &Stopwatch,
    ) -> Result<(Rc<EncodedScan>, PredictedPattern), String> {
        let (encoded, predicted) = self
            .predictor
            .predict_cloud(cloud, lap_and_yield(watch))
            .await
            .map_err(|e| e.to_string())?;
        Ok((Rc::new(encoded), predicted))
    }

    /// The pattern of an encoded scan under `instruction` (decoder only, or its output recalled
    /// from the scan's memo `decoded`; then its sketches and reshapes), timed on `watch`.
    pub async fn repredict(
        &self,
        scan: &EncodedScan,
        decoded: &DecodeMemo,
        instruction: &Instruction,
        watch: &Stopwatch,
    ) -> Result<PredictedPattern, String> {
        self.predictor
            .predict_instruction_remembered(scan, instruction, decoded, lap_and_yield(watch))
            .await
            .map_err(|e| e.to_string())
    }
}

/// The predictor's pause: the step that ended is timed, then the browser gets its turn.
fn lap_and_yield(watch: &Stopwatch) -> impl AsyncFn(Stage) {
    async move |stage: Stage| {
        watch.lap(stage);
        yield_to_browser().await;
    }
}

//! The network's own thread: a dedicated worker running the page's own wasm module, or the WebGPU
//! module where the page chose it (`public/network-worker.js` loads it and calls
//! [`network_worker_main`]). It chooses and tests
//! the compute device, loads the weights, reads and samples scans and runs the network, so that
//! the page's thread only draws. It keeps the open scan's cloud and encoding, so that an edit
//! runs the decoder only; after the GPU device is lost it encodes the cloud again on the CPU.

use std::cell::RefCell;
use std::rc::Rc;

use design::Instruction;
use predict::{DecodeMemo, EncodedScan, PredictedPattern, SAMPLING_SEED, scan_cloud};
use scan_import::FrameChoice;
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::spawn_local;

use crate::browser::sleep_ms;
use crate::gpu_loss::{destroy_gpu_devices, on_gpu_device_lost};
use crate::prediction::{Network, forget_network, network, network_loaded};
use crate::progress::Step;
use crate::startup::{Startup, after_gpu_loss, on_cpu, start_compute};
use crate::stopwatch::Stopwatch;
use crate::worker_protocol::{
    FromWorker, ToWorker, WirePattern, envelope, open_envelope, points_to_bytes,
};

/// The scan the page has open, as the worker holds it.
struct OpenScan {
    /// The page's request that opened it.
    id: u64,
    /// Its sampled cloud (cm).
    cloud: Rc<Vec<[f32; 3]>>,
    /// Its encoding, the device generation it was made on, and the decoder's outputs for it.
    encoded: Option<Encoding>,
}

/// An open scan's encoding on one device, and the decoder's outputs for it by prompt, so that
/// an edit back to a prompt already decoded (an undo, a reshape) skips the decoder.
#[derive(Clone)]
struct Encoding {
    /// The device generation it was made on.
    generation: u64,
    scan: Rc<EncodedScan>,
    decoded: Rc<DecodeMemo>,
}

/// What the worker knows between messages.
#[derive(Default)]
struct WorkerState {
    /// The start-up result, once there is one.
    startup: Option<Startup>,
    /// Counts the devices the network has run on: one more after each GPU loss.
    generation: u64,
    /// The open scan.
    open: Option<OpenScan>,
    /// Why this worker runs the page's CPU-only module in place of the WebGPU one it was given.
    fell_back: Option<String>,
}

thread_local! {
    static STATE: RefCell<WorkerState> = RefCell::new(WorkerState::default());
}

/// The worker's entry point: listens to the page and says it is loaded. `fell_back` says why the
/// bootstrap loaded the page's CPU-only module in place of the WebGPU one, when it did.
#[wasm_bindgen]
pub fn network_worker_main(fell_back: Option<String>) {
    console_error_panic_hook::set_once();
    STATE.with(|s| s.borrow_mut().fell_back = fell_back);
    on_gpu_device_lost(|reason| spawn_local(async move { gpu_lost(&reason).await }));
    let scope: web_sys::DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let on_message =
        Closure::<dyn FnMut(web_sys::MessageEvent)>::new(|event: web_sys::MessageEvent| {
            match open_envelope::<ToWorker>(&event.data()) {
                Ok((message, bytes)) => spawn_local(handle(message, bytes.unwrap_or_default())),
                Err(why) => web_sys::console::error_1(&why.into()),
            }
        });
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    // The worker listens for as long as it lives.
    on_message.forget();
    post(&FromWorker::Loaded, None);
}

/// Posts `message` (with `bytes`, transferred) to the page.
fn post(message: &FromWorker, bytes: Option<&[u8]>) {
    let scope: web_sys::DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let (object, transfer) = envelope(message, bytes);
    if let Err(e) = scope.post_message_with_transfer(&object, &transfer) {
        web_sys::console::error_2(&"the worker could not answer".into(), &e);
    }
}

async fn handle(message: ToWorker, bytes: Vec<u8>) {
    match message {
        ToWorker::Start {
            requested,
            cpu_because,
        } => {
            let fell_back = STATE.with(|s| s.borrow().fell_back.clone());
            let startup = match cpu_because.or(fell_back) {
                Some(why) => on_cpu(why).await,
                None => start_compute(requested).await,
            };
            post(&FromWorker::Status(startup.status()), None);
            STATE.with(|s| s.borrow_mut().startup = Some(startup));
        }
        ToWorker::Open { id, frame } => {
            if let Err(message) = open(id, &bytes, &frame).await {
                post(&FromWorker::Failed { id, message }, None);
            }
        }
        ToWorker::Repredict { id, instruction } => {
            if let Err(message) = repredict(id, &instruction).await {
                post(&FromWorker::Failed { id, message }, None);
            }
        }
        ToWorker::LoseGpu => destroy_gpu_devices(),
    }
}

/// The network on the device start-up chose (waiting for start-up), and its generation.
async fn loaded_network(id: u64) -> Result<(Rc<Network>, u64), String> {
    let device = loop {
        let ready = STATE.with(|s| {
            let s = s.borrow();
            s.startup
                .as_ref()
                .map(|startup| (startup.device(), s.generation))
        });
        match ready {
            Some(ready) => break ready,
            None => sleep_ms(5).await,
        }
    };
    if !network_loaded() {
        post(
            &FromWorker::Step {
                id,
                step: Step::LoadingWeights,
            },
            None,
        );
    }
    Ok((network(&device.0).await?, device.1))
}

/// Reads the scan file `bytes` in the frame `choice` leaves to assume, samples it, sends its
/// points, and predicts its pattern.
async fn open(id: u64, bytes: &[u8], choice: &FrameChoice) -> Result<(), String> {
    let watch = Stopwatch::start("prediction");
    let mesh = scan_import::read_scan_as(bytes, choice).map_err(|e| e.to_string())?;
    watch.lap("parse mesh");
    post(
        &FromWorker::Step {
            id,
            step: Step::Sampling,
        },
        None,
    );
    let cloud = Rc::new(scan_cloud(&mesh, SAMPLING_SEED));
    watch.lap("sample points");
    let sampled = FromWorker::Sampled {
        id,
        frame: mesh.frame.describe(),
        notes: mesh.notes,
    };
    post(&sampled, Some(&points_to_bytes(&cloud)));
    STATE.with(|s| {
        let mut s = s.borrow_mut();
        if s.open.as_ref().is_none_or(|open| open.id < id) {
            s.open = Some(OpenScan {
                id,
                cloud: Rc::clone(&cloud),
                encoded: None,
            });
        }
    });
    let (network, generation) = loaded_network(id).await?;
    watch.lap("wait for device and weights");
    post(
        &FromWorker::Step {
            id,
            step: Step::Predicting,
        },
        None,
    );
    let (encoded, predicted) = network.predict(&cloud, &watch).await?;
    keep_encoding(id, generation, encoded);
    post(&predicted_message(id, predicted, &watch), None);
    Ok(())
}

/// Decodes the open scan again under `instruction`, encoding it again first if the device
/// changed since it was encoded.
async fn repredict(id: u64, instruction: &Instruction) -> Result<(), String> {
    let watch = Stopwatch::start("edit");
    let (network, generation) = loaded_network(id).await?;
    let open = STATE.with(|s| {
        s.borrow()
            .open
            .as_ref()
            .map(|o| (o.id, Rc::clone(&o.cloud), o.encoded.clone()))
    });
    let (open_id, cloud, encoded) = open.ok_or("no scan is open to predict again")?;
    let encoding = match encoded {
        Some(encoding) if encoding.generation == generation => encoding,
        _ => {
            let (encoded, _) = network.predict(&cloud, &watch).await?;
            keep_encoding(open_id, generation, encoded)
        }
    };
    let predicted = network
        .repredict(&encoding.scan, &encoding.decoded, instruction, &watch)
        .await?;
    post(&predicted_message(id, predicted, &watch), None);
    Ok(())
}

/// Keeps `encoded` as the encoding of the open scan of request `id`, if it is still open,
/// with an empty memo of its decoder outputs.
fn keep_encoding(id: u64, generation: u64, encoded: Rc<EncodedScan>) -> Encoding {
    let encoding = Encoding {
        generation,
        scan: encoded,
        decoded: Rc::new(DecodeMemo::new()),
    };
    STATE.with(|s| {
        if let Some(open) = s.borrow_mut().open.as_mut().filter(|o| o.id == id) {
            open.encoded = Some(encoding.clone());
        }
    });
    encoding
}

fn predicted_message(id: u64, predicted: PredictedPattern, watch: &Stopwatch) -> FromWorker {
    FromWorker::Predicted {
        id,
        pattern: WirePattern {
            pattern_json: predicted.pattern.to_json(),
            panel_slots: predicted.panel_slots,
        },
        laps: watch.laps(),
    }
}

/// The GPU device is gone: the network moves to the CPU and the page hears why.
async fn gpu_lost(reason: &str) {
    forget_network();
    STATE.with(|s| {
        let mut s = s.borrow_mut();
        s.generation += 1;
        s.startup = None;
    });
    let startup = after_gpu_loss(reason).await;
    post(&FromWorker::Status(startup.status()), None);
    STATE.with(|s| s.borrow_mut().startup = Some(startup));
}

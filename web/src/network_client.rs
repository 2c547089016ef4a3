//! The page's side of the network worker (`network_worker.rs`): starts it on this page's own
//! wasm module or on the WebGPU module, sends it requests and hands each reply to the request it
//! answers. The worker is kept in `globalThis.ptNetworkWorker`, where DevTools and the tests can
//! reach it.

use std::cell::RefCell;
use std::collections::HashMap;
use std::pin::Pin;
use std::rc::Rc;

use futures_channel::mpsc::{UnboundedReceiver, UnboundedSender, unbounded};
use futures_core::Stream;
use js_sys::{Array, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::spawn_local;

use crate::startup::{Requested, WorkerModule, choose_module};
use crate::worker_protocol::{ComputeStatus, FromWorker, ToWorker, envelope, open_envelope};

/// The worker's bootstrap script, served beside the page.
const WORKER_SCRIPT: &str = "./network-worker.js";

/// The WebGPU module's file stem (the `web_gpu` crate, built beside the page's module).
const WEBGPU_MODULE: &str = "web_gpu";

/// A reply of the worker with the bytes it carried.
pub type Reply = (FromWorker, Option<Vec<u8>>);

/// What the client keeps between messages.
#[derive(Default)]
struct Inbox {
    /// Whether the worker said it listens; until then requests wait in `queued`.
    loaded: bool,
    queued: Vec<(JsValue, Array)>,
    /// The open requests, by id.
    waiting: HashMap<u64, UnboundedSender<Reply>>,
    /// The last request id handed out.
    last_id: u64,
}

/// The page's handle on its network worker.
pub struct NetworkClient {
    /// The worker, once the page chose its module; until then requests wait in the inbox.
    worker: RefCell<Option<web_sys::Worker>>,
    inbox: Rc<RefCell<Inbox>>,
}

thread_local! {
    static CLIENT: RefCell<Option<Rc<NetworkClient>>> = const { RefCell::new(None) };
}

/// The page's network worker, once [`start_network_worker`] started it.
pub fn network_client() -> Result<Rc<NetworkClient>, String> {
    CLIENT
        .with(|c| c.borrow().clone())
        .ok_or_else(|| "the network worker did not start".to_string())
}

/// A wasm-bindgen module: its JavaScript and its wasm.
#[derive(Clone, Debug)]
struct ModuleUrls {
    js: String,
    wasm: String,
}

/// Starts the network worker on the module [`choose_module`] picks, asks it to choose the device
/// as the address `requested`, and calls `on_status` with each compute status it reports.
pub fn start_network_worker(
    requested: Option<Requested>,
    on_status: impl Fn(ComputeStatus) + 'static,
) -> Result<(), String> {
    let on_status: Rc<dyn Fn(ComputeStatus)> = Rc::new(on_status);
    let page_module = own_module_urls()?;
    let client = Rc::new(NetworkClient {
        worker: RefCell::new(None),
        inbox: Rc::new(RefCell::new(Inbox::default())),
    });
    CLIENT.with(|c| *c.borrow_mut() = Some(Rc::clone(&client)));
    spawn_local(async move {
        let (module, fallback, cpu_because) = match choose_module(requested).await {
            WorkerModule::Cpu { why } => (page_module, None, Some(why)),
            WorkerModule::Gpu => (webgpu_module_urls(&page_module), Some(page_module), None),
        };
        if let Err(message) = client.boot(&module, fallback.as_ref(), Rc::clone(&on_status)) {
            on_status(ComputeStatus {
                state: "failed".into(),
                text: format!("Compute unavailable: {message}."),
                ..ComputeStatus::default()
            });
            return;
        }
        client.send(
            &ToWorker::Start {
                requested,
                cpu_because,
            },
            None,
        );
    });
    Ok(())
}

impl NetworkClient {
    /// Starts the worker on `module` (`fallback` should it fail to load) and listens to it.
    fn boot(
        &self,
        module: &ModuleUrls,
        fallback: Option<&ModuleUrls>,
        on_status: Rc<dyn Fn(ComputeStatus)>,
    ) -> Result<(), String> {
        let options = web_sys::WorkerOptions::new();
        options.set_type(web_sys::WorkerType::Module);
        let worker = web_sys::Worker::new_with_options(WORKER_SCRIPT, &options)
            .map_err(|_| "this browser cannot start the network worker".to_string())?;
        worker
            .post_message(&boot_message(module, fallback))
            .map_err(|_| "the network worker could not be told what to load".to_string())?;
        let _ = Reflect::set(&js_sys::global(), &"ptNetworkWorker".into(), &worker);
        let on_message = {
            let inbox = Rc::clone(&self.inbox);
            let worker = worker.clone();
            let on_status = Rc::clone(&on_status);
            Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |event: web_sys::MessageEvent| {
                match open_envelope::<FromWorker>(&event.data()) {
                    Ok((FromWorker::Loaded, _)) => {
                        let queued = {
                            let mut inbox = inbox.borrow_mut();
                            inbox.loaded = true;
                            std::mem::take(&mut inbox.queued)
                        };
                        for (object, transfer) in queued {
                            let _ = worker.post_message_with_transfer(&object, &transfer);
                        }
                    }
                    Ok((FromWorker::Status(status), _)) => on_status(status),
                    Ok((reply, bytes)) => deliver(&inbox, reply, bytes),
                    Err(why) => web_sys::console::error_1(&why.into()),
                }
            })
        };
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        // The page listens to its worker for as long as it lives.
        on_message.forget();
        let on_error = Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
            let message = Reflect::get(&event, &"message".into())
                .ok()
                .and_then(|m| m.as_string())
                .unwrap_or_else(|| "it could not be loaded".into());
            on_status(ComputeStatus {
                state: "failed".into(),
                text: format!("Compute unavailable: the network worker failed ({message})."),
                ..ComputeStatus::default()
            });
        });
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        on_error.forget();
        *self.worker.borrow_mut() = Some(worker);
        Ok(())
    }
}

/// The worker's first message: `{ js, wasm, fallback: { js, wasm } | null }`
/// (`public/network-worker.js` reads it).
fn boot_message(module: &ModuleUrls, fallback: Option<&ModuleUrls>) -> js_sys::Object {
    let object = |urls: &ModuleUrls| {
        let object = js_sys::Object::new();
        let _ = Reflect::set(&object, &"js".into(), &urls.js.as_str().into());
        let _ = Reflect::set(&object, &"wasm".into(), &urls.wasm.as_str().into());
        object
    };
    let boot = object(module);
    let fallback = fallback.map_or(JsValue::NULL, |urls| object(urls).into());
    let _ = Reflect::set(&boot, &"fallback".into(), &fallback);
    boot
}

/// Hands `reply` to the request it answers; a final reply closes the request.
fn deliver(inbox: &RefCell<Inbox>, reply: FromWorker, bytes: Option<Vec<u8>>) {
    let id = match &reply {
        FromWorker::Step { id, .. }
        | FromWorker::Sampled { id, .. }
        | FromWorker::Predicted { id, .. }
        | FromWorker::Failed { id, .. } => *id,
        FromWorker::Loaded | FromWorker::Status(_) => return,
    };
    let last = matches!(
        reply,
        FromWorker::Predicted { .. } | FromWorker::Failed { .. }
    );
    let mut inbox = inbox.borrow_mut();
    if let Some(sender) = inbox.waiting.get(&id) {
        let _ = sender.unbounded_send((reply, bytes));
    }
    if last {
        inbox.waiting.remove(&id);
    }
}

impl NetworkClient {
    /// A new request id.
    pub fn next_id(&self) -> u64 {
        let mut inbox = self.inbox.borrow_mut();
        inbox.last_id += 1;
        inbox.last_id
    }

    /// Sends request `message` (with `bytes`, transferred) whose replies carry `id`; they come
    /// out of the returned receiver, the last being `Predicted` or `Failed`.
    pub fn request(
        &self,
        id: u64,
        message: &ToWorker,
        bytes: Option<&[u8]>,
    ) -> UnboundedReceiver<Reply> {
        let (sender, receiver) = unbounded();
        self.inbox.borrow_mut().waiting.insert(id, sender);
        self.send(message, bytes);
        receiver
    }

    /// Sends `message` now, or once the worker listens.
    fn send(&self, message: &ToWorker, bytes: Option<&[u8]>) {
        let (object, transfer) = envelope(message, bytes);
        let mut inbox = self.inbox.borrow_mut();
        let worker = self.worker.borrow();
        if let (true, Some(worker)) = (inbox.loaded, worker.as_ref()) {
            let _ = worker.post_message_with_transfer(&object, &transfer);
        } else {
            inbox.queued.push((object, transfer));
        }
    }
}

/// The next reply to a request, or `None` once the worker is gone.
pub async fn next_reply(replies: &mut UnboundedReceiver<Reply>) -> Option<Reply> {
    std::future::poll_fn(|context| Pin::new(&mut *replies).poll_next(context)).await
}

/// The URLs of this page's own wasm-bindgen module and wasm, from the preload links the build writes
/// into `index.html`.
fn own_module_urls() -> Result<ModuleUrls, String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let href = |selector: &str| {
        document
            .query_selector(selector)
            .ok()
            .flatten()
            .and_then(|link| link.get_attribute("href"))
    };
    let js = href(r#"link[rel="modulepreload"]:not([href*="/snippets/"])"#);
    let wasm = href(r#"link[rel="preload"][type="application/wasm"]"#);
    js.zip(wasm)
        .map(|(js, wasm)| ModuleUrls { js, wasm })
        .ok_or_else(|| {
            "the page does not name its own module, so the network worker cannot start".into()
        })
}

/// The WebGPU module's URLs: `web_gpu.js` and `web_gpu_bg.wasm` beside the page's own module
/// (web/build/build_app.py keeps their names; the page's own are named after their content).
fn webgpu_module_urls(page_module: &ModuleUrls) -> ModuleUrls {
    let folder = page_module
        .js
        .rsplit_once('/')
        .map_or(String::new(), |(folder, _)| format!("{folder}/"));
    ModuleUrls {
        js: format!("{folder}{WEBGPU_MODULE}.js"),
        wasm: format!("{folder}{WEBGPU_MODULE}_bg.wasm"),
    }
}

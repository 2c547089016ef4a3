//! Small helpers over the browser's APIs: reading files, fetching the app's own files, yielding.

use js_sys::{Function, Promise, Reflect, Uint8Array};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;

/// The bytes of a file the user chose or dropped.
pub async fn file_bytes(file: &web_sys::File) -> Result<Vec<u8>, String> {
    let buffer = JsFuture::from(file.array_buffer())
        .await
        .map_err(|e| format!("the browser could not read the file ({})", describe(&e)))?;
    Ok(Uint8Array::new(&buffer).to_vec())
}

/// The bytes of one of the app's own files, e.g. `./samples/tee.glb` (from the page or a worker).
pub async fn fetch_bytes(url: &str) -> Result<Vec<u8>, String> {
    let response = fetch(url).await?;
    let promise = response
        .array_buffer()
        .map_err(|e| format!("{url} could not be read ({})", describe(&e)))?;
    let buffer = JsFuture::from(promise)
        .await
        .map_err(|e| format!("{url} could not be read ({})", describe(&e)))?;
    Ok(Uint8Array::new(&buffer).to_vec())
}

/// The text of one of the app's own files.
pub async fn fetch_text(url: &str) -> Result<String, String> {
    let bytes = fetch_bytes(url).await?;
    String::from_utf8(bytes).map_err(|_| format!("{url} is not UTF-8 text"))
}

async fn fetch(url: &str) -> Result<web_sys::Response, String> {
    let global = js_sys::global();
    let request = if let Some(window) = global.dyn_ref::<web_sys::Window>() {
        window.fetch_with_str(url)
    } else if let Some(worker) = global.dyn_ref::<web_sys::WorkerGlobalScope>() {
        worker.fetch_with_str(url)
    } else {
        return Err("this context cannot fetch".into());
    };
    let response = JsFuture::from(request)
        .await
        .map_err(|e| format!("{url} could not be loaded ({})", describe(&e)))?;
    let response: web_sys::Response = response
        .dyn_into()
        .map_err(|_| format!("{url} gave no response"))?;
    if !response.ok() {
        return Err(format!(
            "{url} could not be loaded (HTTP {})",
            response.status()
        ));
    }
    Ok(response)
}

/// Lets the browser handle input and paint before the next heavy step.
pub async fn yield_to_browser() {
    sleep_ms(0).await;
}

/// Waits `ms` milliseconds on the global timer (the window's, or a worker's).
pub async fn sleep_ms(ms: i32) {
    let promise = Promise::new(&mut |resolve, _| {
        let set_timeout = Reflect::get(&js_sys::global(), &"setTimeout".into())
            .ok()
            .and_then(|f| f.dyn_into::<Function>().ok());
        match set_timeout {
            Some(set_timeout) => {
                let _ = set_timeout.call2(&JsValue::NULL, &resolve, &ms.into());
            }
            None => {
                let _ = resolve.call0(&JsValue::NULL);
            }
        }
    });
    let _ = JsFuture::from(promise).await;
}

/// The next animation frame, asked for at the call (not when first awaited): resolves as the
/// frame begins, before its style, layout and paint.
pub fn next_frame() -> JsFuture {
    let promise = Promise::new(&mut |resolve, _| {
        let frame =
            web_sys::window().and_then(|window| window.request_animation_frame(&resolve).ok());
        if frame.is_none() {
            let _ = resolve.call0(&JsValue::NULL);
        }
    });
    JsFuture::from(promise)
}

/// Waits until the browser has drawn the animation frame that `frame` (from [`next_frame`])
/// waits for: the task after it, by which time style, layout and paint of that frame are done.
pub async fn after_paint(frame: JsFuture) {
    let _ = frame.await;
    yield_to_browser().await;
}

fn describe(error: &JsValue) -> String {
    error
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| error.as_string())
        .unwrap_or_else(|| "unknown error".to_string())
}

/// The 2D drawing context of `canvas`, if the browser gives one.
pub fn context_2d(
    canvas: &web_sys::HtmlCanvasElement,
) -> Option<web_sys::CanvasRenderingContext2d> {
    canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
}

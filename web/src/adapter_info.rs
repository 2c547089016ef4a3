//! The browser's own description of its WebGPU adapter (wgpu's web backend leaves it empty), and
//! whether it is a software renderer.

use js_sys::{Function, Promise, Reflect};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;

/// What the browser says of the WebGPU adapter it offers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AdapterInfo {
    /// `vendor / architecture / description`, the parts the browser fills in.
    pub description: String,
    /// Whether the adapter draws in software on the CPU (SwiftShader, llvmpipe, lavapipe, or
    /// one the browser marks as a fallback adapter).
    pub software: bool,
}

/// Names of software renderers as browsers report them, lower case.
const SOFTWARE_RENDERERS: [&str; 4] = ["swiftshader", "llvmpipe", "lavapipe", "software"];

impl AdapterInfo {
    /// The info of an adapter described by `parts`, `fallback` when the browser flags it so.
    pub fn new(parts: &[String], fallback: bool) -> Self {
        let description = parts.join(" / ");
        let lower = description.to_lowercase();
        let software = fallback || SOFTWARE_RENDERERS.iter().any(|name| lower.contains(name));
        Self {
            description,
            software,
        }
    }
}

/// The adapter `navigator.gpu` offers (in a page or a worker), if any.
pub async fn webgpu_adapter_info() -> Option<AdapterInfo> {
    let navigator = Reflect::get(&js_sys::global(), &"navigator".into()).ok()?;
    let gpu = Reflect::get(&navigator, &"gpu".into()).ok()?;
    if gpu.is_undefined() {
        return None;
    }
    let request: Function = Reflect::get(&gpu, &"requestAdapter".into())
        .ok()?
        .dyn_into()
        .ok()?;
    let promise: Promise = request.call0(&gpu).ok()?.dyn_into().ok()?;
    let adapter = JsFuture::from(promise).await.ok()?;
    if adapter.is_null() {
        return None;
    }
    let info = Reflect::get(&adapter, &"info".into()).ok()?;
    let field = |name: &str| {
        Reflect::get(&info, &JsValue::from_str(name))
            .ok()
            .and_then(|v| v.as_string())
            .filter(|s| !s.is_empty())
    };
    let parts: Vec<String> = ["vendor", "architecture", "description"]
        .into_iter()
        .filter_map(field)
        .collect();
    let flagged = |object: &JsValue| {
        Reflect::get(object, &"isFallbackAdapter".into())
            .ok()
            .and_then(|v| v.as_bool())
            .unwrap_or(false)
    };
    let fallback = flagged(&info) || flagged(&adapter);
    (!parts.is_empty() || fallback).then(|| AdapterInfo::new(&parts, fallback))
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    wasm_bindgen_test_configure!(run_in_browser);

    fn parts(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[wasm_bindgen_test]
    fn swiftshader_and_mesa_software_renderers_count_as_software() {
        assert!(AdapterInfo::new(&parts(&["google", "swiftshader"]), false).software);
        assert!(AdapterInfo::new(&parts(&["mesa", "llvmpipe (LLVM 15)"]), false).software);
        assert!(AdapterInfo::new(&parts(&["Microsoft Basic Render Driver"]), true).software);
    }

    #[wasm_bindgen_test]
    fn a_hardware_adapter_is_not_software() {
        let info = AdapterInfo::new(&parts(&["nvidia", "ampere"]), false);
        assert!(!info.software);
        assert_eq!(info.description, "nvidia / ampere");
    }

    #[wasm_bindgen_test]
    async fn this_browser_offers_swiftshader_as_a_software_adapter() {
        // web/webdriver.json starts Chromium with --enable-unsafe-webgpu (SwiftShader).
        let info = webgpu_adapter_info().await.expect("an adapter");
        assert!(info.software, "{info:?}");
    }
}

//! The browser side (wasm32): start-up on the canvas `the_canvas_id`, the
//! `window.bugsim` JavaScript API, file picking, downloads, printing and
//! the URL fragment.
//!
//! Entry points: [`start`] (run by wasm-bindgen when the module loads),
//! [`pick_file`], [`download`], [`print`], [`location_hash`],
//! [`set_location_hash`], [`clear_location_hash`], [`page_address`]. The
//! API calls run synchronously on the app through
//! `eframe::WebRunner::app_mut`, between frames.
//!
//! `?backend=gl` in the page URL forces wgpu's WebGL2 backend (otherwise
//! WebGPU is used where the browser has it, WebGL2 elsewhere).

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use crate::action::Action;
use crate::app::BugApp;
use crate::files::{FileKind, Inbox, Incoming};

/// The id of the canvas the app draws on.
pub const CANVAS_ID: &str = "the_canvas_id";
/// The id of the element a start-up failure is written into.
pub const ERROR_ID: &str = "bugsim-error";

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

fn show_startup_error(message: &str) {
    log::error!("{message}");
    if let Some(el) = document().and_then(|d| d.get_element_by_id(ERROR_ID)) {
        el.set_text_content(Some(message));
        let _ = el.set_attribute("style", "display:block");
    }
    if let Some(el) = document().and_then(|d| d.get_element_by_id("bugsim-loading")) {
        el.remove();
    }
}

fn wants_gl() -> bool {
    let Some(search) = web_sys::window().and_then(|w| w.location().search().ok()) else {
        return false;
    };
    web_sys::UrlSearchParams::new_with_str(&search)
        .ok()
        .and_then(|p| p.get("backend"))
        .is_some_and(|b| b.eq_ignore_ascii_case("gl") || b.eq_ignore_ascii_case("webgl"))
}

fn web_options() -> eframe::WebOptions {
    let mut options = eframe::WebOptions::default();
    if wants_gl()
        && let eframe::egui_wgpu::WgpuSetup::CreateNew(create) = &mut options.wgpu_options.wgpu_setup
    {
        create.instance_descriptor.backends = eframe::wgpu::Backends::GL;
    }
    options
}

/// Starts the app on the canvas; run when the module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    wasm_bindgen_futures::spawn_local(async {
        let Some(canvas) = document()
            .and_then(|d| d.get_element_by_id(CANVAS_ID))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_startup_error(&format!("bugsim: the page has no <canvas id=\"{CANVAS_ID}\">"));
            return;
        };
        let runner = eframe::WebRunner::new();
        let result = runner
            .start(canvas, web_options(), Box::new(|cc| Ok(Box::new(BugApp::new(cc)))))
            .await;
        match result {
            Ok(()) => {
                if let Some(el) = document().and_then(|d| d.get_element_by_id("bugsim-loading")) {
                    el.remove();
                }
                if let Err(e) = install_api(&runner) {
                    log::error!("window.bugsim could not be installed: {e:?}");
                }
            }
            Err(e) => show_startup_error(&format!(
                "bugsim could not start: {}. The browser needs WebGPU or WebGL2; try ?backend=gl.",
                js_text(&e)
            )),
        }
    });
}

fn js_text(v: &JsValue) -> String {
    v.as_string()
        .or_else(|| js_sys::JSON::stringify(v).ok().and_then(|s| s.as_string()))
        .unwrap_or_else(|| format!("{v:?}"))
}

fn js_error(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// Runs `f` on the app between frames and asks for a repaint (the API's
/// actions are applied at once, so the next call already sees their effect).
fn with_app<R>(runner: &eframe::WebRunner, f: impl FnOnce(&mut BugApp) -> R) -> Result<R, JsValue> {
    let mut app = runner
        .app_mut::<BugApp>()
        .ok_or_else(|| js_error("bugsim is busy or has stopped; try again"))?;
    let out = f(&mut app);
    app.files().request_repaint();
    Ok(out)
}

fn set_fn(obj: &js_sys::Object, name: &str, f: &JsValue) -> Result<(), JsValue> {
    js_sys::Reflect::set(obj, &JsValue::from_str(name), f).map(|_| ())
}

/// Attaches `window.bugsim` (see the help page "The window.bugsim JS API").
fn install_api(runner: &eframe::WebRunner) -> Result<(), JsValue> {
    let api = js_sys::Object::new();
    let r = runner.clone();
    let state = Closure::<dyn Fn() -> Result<JsValue, JsValue>>::new(move || {
        let json = with_app(&r, |app| app.api_state_json())?;
        js_sys::JSON::parse(&json)
    });
    set_fn(&api, "state", state.as_ref())?;
    state.forget();

    let r = runner.clone();
    let scenario = Closure::<dyn Fn() -> Result<JsValue, JsValue>>::new(move || {
        with_app(&r, |app| JsValue::from_str(&app.doc().to_json()))
    });
    set_fn(&api, "scenario", scenario.as_ref())?;
    scenario.forget();

    let r = runner.clone();
    let share_link = Closure::<dyn Fn() -> Result<JsValue, JsValue>>::new(move || {
        let link = with_app(&r, |app| app.share_link())?;
        link.map(|l| JsValue::from_str(&l)).map_err(|e| js_error(&e))
    });
    set_fn(&api, "shareLink", share_link.as_ref())?;
    share_link.forget();

    let r = runner.clone();
    let load = Closure::<dyn Fn(JsValue) -> Result<(), JsValue>>::new(move |json: JsValue| {
        let text = match json.as_string() {
            Some(s) => s,
            None => js_sys::JSON::stringify(&json)?.as_string().unwrap_or_default(),
        };
        let load = Action::LoadScenario {
            name: "loadScenario".to_string(),
            json: text,
        };
        with_app(&r, |app| app.apply(load))?.map_err(|e| js_error(&e))
    });
    set_fn(&api, "loadScenario", load.as_ref())?;
    load.forget();

    let r = runner.clone();
    let set_algorithm = Closure::<dyn Fn(String) -> Result<(), JsValue>>::new(move |name: String| {
        with_app(&r, |app| app.api_set_algorithm(&name))?.map_err(|e| js_error(&e))
    });
    set_fn(&api, "setAlgorithm", set_algorithm.as_ref())?;
    set_algorithm.forget();

    let r = runner.clone();
    let compare = Closure::<dyn Fn(JsValue) -> Result<(), JsValue>>::new(move |runs: JsValue| {
        let text = js_sys::JSON::stringify(&runs)?.as_string().unwrap_or_default();
        with_app(&r, |app| app.api_compare(&text))?.map_err(|e| js_error(&e))
    });
    set_fn(&api, "compare", compare.as_ref())?;
    compare.forget();

    let r = runner.clone();
    let replay = Closure::<dyn Fn(JsValue) -> Result<(), JsValue>>::new(move |step: JsValue| {
        // A cycle number, or null/undefined for the run as it is.
        let at = step.as_f64().filter(|v| v.is_finite() && *v >= 0.0).map(|v| v as u64);
        with_app(&r, |app| app.apply(Action::ReplayAt(at)))?.map_err(|e| js_error(&e))
    });
    set_fn(&api, "replayAt", replay.as_ref())?;
    replay.forget();

    for (name, action) in [
        ("start", Action::Start),
        ("stop", Action::Stop),
        ("reset", Action::Reset),
        ("closeCompare", Action::CloseCompare),
    ] {
        let r = runner.clone();
        let call = Closure::<dyn Fn() -> Result<(), JsValue>>::new(move || {
            with_app(&r, |app| app.apply(action.clone()))?.map_err(|e| js_error(&e))
        });
        set_fn(&api, name, call.as_ref())?;
        call.forget();
    }

    let window = web_sys::window().ok_or_else(|| js_error("no window"))?;
    js_sys::Reflect::set(&window, &JsValue::from_str("bugsim"), &api)?;
    Ok(())
}

/// Opens the browser's file picker; the chosen file lands in `inbox`.
pub fn pick_file(kind: FileKind, inbox: Inbox, ctx: Option<egui::Context>) {
    let Some(doc) = document() else {
        return;
    };
    let Some(input) = doc
        .create_element("input")
        .ok()
        .and_then(|e| e.dyn_into::<web_sys::HtmlInputElement>().ok())
    else {
        return;
    };
    input.set_type("file");
    input.set_accept(kind.accept());
    // Several files at once: a ROS map is a .yaml and its picture.
    input.set_multiple(kind == FileKind::Map);
    let picked = input.clone();
    let on_change = Closure::<dyn FnMut()>::new(move || {
        let Some(list) = picked.files() else {
            return;
        };
        let files: Vec<web_sys::File> = (0..list.length()).filter_map(|i| list.get(i)).collect();
        let inbox = inbox.clone();
        let ctx = ctx.clone();
        wasm_bindgen_futures::spawn_local(async move {
            let mut batch = Vec::with_capacity(files.len());
            for file in files {
                let name = file.name();
                // A file that cannot be read arrives empty and fails to import with its name.
                let bytes = match wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await {
                    Ok(buf) => js_sys::Uint8Array::new(&buf).to_vec(),
                    Err(_) => Vec::new(),
                };
                batch.push(Incoming {
                    kind: Some(kind),
                    name,
                    bytes,
                });
            }
            inbox.borrow_mut().extend(batch);
            if let Some(ctx) = ctx {
                ctx.request_repaint();
            }
        });
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    on_change.forget();
    input.click();
}

/// Offers `bytes` as a download called `name`.
pub fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let doc = document().ok_or("no document")?;
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts).map_err(|e| js_text(&e))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|e| js_text(&e))?;
    let a = doc
        .create_element("a")
        .map_err(|e| js_text(&e))?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| "not an anchor".to_string())?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

/// Opens the browser's print dialog.
pub fn print() -> bool {
    web_sys::window().is_some_and(|w| w.print().is_ok())
}

/// The URL fragment without `#`.
pub fn location_hash() -> Option<String> {
    let hash = web_sys::window()?.location().hash().ok()?;
    Some(hash.trim_start_matches('#').to_string())
}

/// Sets the URL fragment (without adding a history entry per page change
/// of the same kind, the browser's back button still walks the pages).
pub fn set_location_hash(hash: &str) {
    if let Some(w) = web_sys::window() {
        let _ = w.location().set_hash(hash);
    }
}

/// Removes the URL fragment in place (`history.replaceState`): no history
/// entry, no `hashchange`, no bare `#` left behind.
pub fn clear_location_hash() {
    let Some(w) = web_sys::window() else {
        return;
    };
    let Some(address) = page_address() else {
        return;
    };
    if let Ok(history) = w.history() {
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&address));
    }
}

/// The page's address without its fragment.
pub fn page_address() -> Option<String> {
    let href = web_sys::window()?.location().href().ok()?;
    Some(href.split_once('#').map_or(href.as_str(), |(a, _)| a).to_string())
}

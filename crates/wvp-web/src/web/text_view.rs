//! The text view: the current trace — the stage table and every matrix — as HTML tables outside
//! the canvas, which screen readers read, Ctrl+F finds, the mouse selects and a printer prints.
//!
//! It is built from the trace JSON the app exports (the same text as `window.wvp.trace()`), and
//! only formats: every number goes through the app's own rounding ([`wvp_app::format::num`]) with
//! the app's decimals, so the two show the same digits. Text is always set as text, never parsed
//! as HTML.

use std::rc::Rc;

use serde_json::Value;
use wasm_bindgen::prelude::{JsCast as _, JsValue};
use wvp_app::format::num;

use super::dom::{self, Listener, add};

/// The matrices in the order of the pipeline (factors before their product); keys the trace has
/// beyond these follow in the trace's order.
const MATRIX_ORDER: [&str; 18] = [
    "world_translation",
    "world_yaw",
    "world_pitch",
    "world_roll",
    "world_rotation",
    "world_scale",
    "world_from_object",
    "view_translation",
    "view_yaw",
    "view_pitch",
    "view_roll",
    "view_rotation",
    "view_from_world",
    "clip_from_view",
    "clip_from_world",
    "clip_from_object",
    "gpu_clip_from_clip",
    "gpu_clip_from_object",
];

const COMPONENTS: [&str; 4] = ["x", "y", "z", "w"];

/// The overlay: a title bar with Print and Close, and the tables below.
pub struct TextView {
    section: web_sys::HtmlElement,
    title: web_sys::HtmlElement,
    content: web_sys::Element,
    _listeners: Vec<Listener>,
}

impl TextView {
    /// Adds the (hidden) overlay to `doc`'s body; `on_close` runs when the user closes it with
    /// the button or Esc.
    ///
    /// # Errors
    /// When the document refuses an element or a listener.
    pub fn new(
        window: &web_sys::Window,
        doc: &web_sys::Document,
        on_close: impl Fn() + 'static,
    ) -> Result<Self, JsValue> {
        let section: web_sys::HtmlElement =
            dom::el(doc, "section", Some("text-view"), None)?.dyn_into()?;
        section.set_id("wvp-text-view");
        section.set_hidden(true);
        section.set_attribute("aria-labelledby", "wvp-text-view-title")?;
        let bar = add(&section, "div", Some("text-view-bar"), None)?;
        let title: web_sys::HtmlElement = add(&bar, "h1", None, Some("Text view"))?.dyn_into()?;
        title.set_id("wvp-text-view-title");
        // Focus lands on the title when the view opens, so a screen reader starts there.
        title.set_tab_index(-1);
        let print = add(&bar, "button", Some("print"), Some("Print"))?;
        print.set_attribute("type", "button")?;
        let close = add(&bar, "button", Some("close"), Some("Close"))?;
        close.set_attribute("type", "button")?;
        close.set_attribute("aria-keyshortcuts", "Escape")?;
        let content = add(&section, "div", Some("text-view-content"), None)?;
        doc.body()
            .ok_or_else(|| JsValue::from_str("no document body"))?
            .append_child(&section)?;

        let on_close = Rc::new(on_close);
        let close_button = Rc::clone(&on_close);
        let esc = Rc::clone(&on_close);
        let print_window = window.clone();
        let listeners = vec![
            Listener::new(&close, "click", false, move |_| close_button())?,
            Listener::new(&print, "click", false, move |_| {
                print_window.print().ok();
            })?,
            Listener::new(&section, "keydown", false, move |e| {
                if let Some(k) = e.dyn_ref::<web_sys::KeyboardEvent>()
                    && k.key() == "Escape"
                {
                    k.prevent_default();
                    esc();
                }
            })?,
        ];
        Ok(Self {
            section,
            title,
            content,
            _listeners: listeners,
        })
    }

    /// Whether the overlay is shown.
    pub fn is_open(&self) -> bool {
        !self.section.hidden()
    }

    /// Fills the overlay with the tables of `trace_json`, numbers with `decimals` decimals, and
    /// shows it with the focus on its title (see [`Self::render`]).
    ///
    /// # Errors
    /// When the document refuses an element.
    pub fn show(&self, trace_json: &str, decimals: usize, theme: &str) -> Result<(), JsValue> {
        self.render(trace_json, decimals, theme)?;
        let was_open = self.is_open();
        self.section.set_hidden(false);
        if !was_open {
            let options = web_sys::FocusOptions::new();
            options.set_prevent_scroll(true);
            self.title.focus_with_options(&options).ok();
        }
        Ok(())
    }

    /// Hides the overlay.
    pub fn hide(&self) {
        self.section.set_hidden(true);
    }

    /// Replaces the tables with those of `trace_json`, in the app's theme (`light`, `dark` or
    /// `system`).
    ///
    /// # Errors
    /// When the document refuses an element.
    pub fn render(&self, trace_json: &str, decimals: usize, theme: &str) -> Result<(), JsValue> {
        self.section.set_attribute("data-theme", theme)?;
        self.content.set_text_content(None);
        let trace: Value = serde_json::from_str(trace_json).unwrap_or(Value::Null);
        let c = &self.content;
        if let Some(error) = trace.get("error").and_then(Value::as_str) {
            let field = trace.get("field").and_then(Value::as_str);
            let text = match field {
                Some(f) => format!("This scene has no trace: {error} (field {f})"),
                None => format!("This scene has no trace: {error}"),
            };
            add(c, "p", Some("text-view-error"), Some(&text))?;
            return Ok(());
        }
        if trace.get("vertices").is_none() {
            add(
                c,
                "p",
                Some("text-view-error"),
                Some("There is no trace yet"),
            )?;
            return Ok(());
        }
        let plural = if decimals == 1 { "" } else { "s" };
        add(
            c,
            "p",
            Some("text-view-note"),
            Some(&format!(
                "The trace of the current scene, rounded to {decimals} decimal{plural} as in the \
                 explorer. Vectors are columns; matrices are read row by row, translation in the \
                 last column"
            )),
        )?;
        stage_table(c, &trace, decimals)?;
        matrices(c, &trace, decimals)?;
        Ok(())
    }
}

impl Drop for TextView {
    fn drop(&mut self) {
        self.section.remove();
    }
}

fn str_of<'a>(v: &'a Value, key: &str) -> &'a str {
    v.get(key).and_then(Value::as_str).unwrap_or("")
}

/// A number as the app shows it: floats rounded, integers (closest pixels) as they are.
fn cell_text(v: Option<&Value>, decimals: usize) -> String {
    match v {
        Some(Value::Number(n)) if n.is_f64() => {
            n.as_f64().map_or("—".into(), |x| num(x, decimals))
        }
        Some(Value::Number(n)) => n.to_string(),
        _ => "—".into(),
    }
}

fn stage_table(c: &web_sys::Element, trace: &Value, decimals: usize) -> Result<(), JsValue> {
    add(c, "h2", None, Some("Stage table"))?;
    let vertices: &[Value] = trace
        .get("vertices")
        .and_then(Value::as_array)
        .map_or(&[], Vec::as_slice);
    let stages: &[Value] = trace
        .get("stages")
        .and_then(Value::as_array)
        .map_or(&[], Vec::as_slice);
    let pixel_y_up = trace.pointer("/screen/pixel_y").and_then(Value::as_str) == Some("up");
    let selected = if pixel_y_up { "pixel_y_up" } else { "pixel" };

    let scroll = add(c, "div", Some("table-scroll"), None)?;
    let table = add(&scroll, "table", Some("stages"), None)?;
    add(
        &table,
        "caption",
        None,
        Some("Every vertex through every stage, one column per vertex"),
    )?;
    let head = add(&table, "thead", None, None)?;
    let row = add(&head, "tr", None, None)?;
    add(&row, "th", None, Some("Coordinate"))?.set_attribute("scope", "col")?;
    for v in vertices {
        add(&row, "th", None, Some(str_of(v, "name")))?.set_attribute("scope", "col")?;
    }
    // Each stage is a group of rows under a heading row of its own (the table pattern for row
    // groups): the numbers keep the whole width, down to a phone's.
    let columns = (vertices.len() + 1).to_string();
    let group = |class: Option<&str>, name: &str, notes: &[&str]| {
        let body = add(&table, "tbody", class, None)?;
        let row = add(&body, "tr", Some("stage-row"), None)?;
        let th = add(&row, "th", Some("stage"), None)?;
        th.set_attribute("scope", "rowgroup")?;
        th.set_attribute("colspan", &columns)?;
        add(&th, "span", Some("stage-name"), Some(name))?;
        for (note, class) in notes.iter().zip(["formula", "convention"]) {
            add(&th, "span", Some(class), Some(note))?;
        }
        Ok::<_, JsValue>(body)
    };
    let values = |body: &web_sys::Element, comp: &str, cells: Vec<String>| {
        let row = add(body, "tr", None, None)?;
        add(&row, "th", Some("component"), Some(comp))?.set_attribute("scope", "row")?;
        for text in cells {
            add(&row, "td", None, Some(&text))?;
        }
        Ok::<_, JsValue>(())
    };

    for st in stages {
        let key = str_of(st, "key");
        let n = vertices
            .iter()
            .find_map(|v| v.get(key).and_then(Value::as_array).map(Vec::len))
            .unwrap_or(0)
            .min(COMPONENTS.len());
        if n == 0 {
            continue;
        }
        let class = (key == selected).then_some("selected");
        let name = format!("{} · {}", str_of(st, "step"), str_of(st, "name"));
        let body = group(
            class,
            &name,
            &[str_of(st, "formula"), str_of(st, "convention")],
        )?;
        for (i, comp) in COMPONENTS.iter().take(n).enumerate() {
            let cells = vertices
                .iter()
                .map(|v| cell_text(v.get(key).and_then(|s| s.get(i)), decimals))
                .collect();
            values(&body, comp, cells)?;
        }
    }

    // The slide's last table: the closest integer pixel, in the scene's convention.
    let (rounded, convention) = if pixel_y_up {
        ("pixel_y_up_rounded", "y up")
    } else {
        ("pixel_rounded", "y down")
    };
    let name = format!("Step V · Closest pixel ({convention})");
    let body = group(Some("selected"), &name, &[])?;
    for (i, comp) in ["x", "y"].iter().enumerate() {
        let cells = vertices
            .iter()
            .map(|v| cell_text(v.get(rounded).and_then(|s| s.get(i)), decimals))
            .collect();
        values(&body, comp, cells)?;
    }

    let body = add(&table, "tbody", None, None)?;
    let row = add(&body, "tr", None, None)?;
    add(&row, "th", Some("component"), Some("Flags"))?.set_attribute("scope", "row")?;
    for v in vertices {
        add(&row, "td", Some("flags"), Some(&flags(v)))?;
    }
    Ok(())
}

/// A vertex's flags in the app's words.
fn flags(v: &Value) -> String {
    let mut out = Vec::new();
    if v.get("inside").and_then(Value::as_bool) == Some(true) {
        out.push("inside".to_owned());
    }
    let outside: Vec<&str> = v
        .get("outside")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    if !outside.is_empty() {
        out.push(format!("outside: {}", outside.join(", ")));
    }
    if v.get("behind_camera").and_then(Value::as_bool) == Some(true) {
        out.push("behind the camera".to_owned());
    }
    if let Some(e) = v.get("error").and_then(Value::as_str) {
        out.push(e.to_owned());
    }
    out.join("; ")
}

fn matrices(c: &web_sys::Element, trace: &Value, decimals: usize) -> Result<(), JsValue> {
    add(c, "h2", None, Some("Matrices"))?;
    let Some(all) = trace.get("matrices").and_then(Value::as_object) else {
        return Ok(());
    };
    let known = MATRIX_ORDER.iter().filter_map(|k| all.get(*k));
    let others = all
        .iter()
        .filter(|(k, _)| !MATRIX_ORDER.contains(&k.as_str()))
        .map(|(_, m)| m);
    let list = add(c, "div", Some("matrices"), None)?;
    for m in known.chain(others) {
        let figure = add(&list, "section", Some("matrix"), None)?;
        let symbol = str_of(m, "symbol");
        let name = str_of(m, "name");
        add(&figure, "h3", None, Some(&format!("{symbol} · {name}")))?;
        let has_factors = m
            .get("factors")
            .and_then(Value::as_array)
            .is_some_and(|f| !f.is_empty());
        let formula = str_of(m, "formula");
        let formula = if has_factors {
            format!("{symbol} = {formula}")
        } else {
            formula.to_owned()
        };
        add(&figure, "p", Some("formula"), Some(&formula))?;
        let table = add(&figure, "table", Some("matrix"), None)?;
        add(
            &table,
            "caption",
            Some("visually-hidden"),
            Some(&format!("{symbol}, 4 rows of 4")),
        )?;
        let body = add(&table, "tbody", None, None)?;
        let rows: &[Value] = m
            .get("rows")
            .and_then(Value::as_array)
            .map_or(&[], Vec::as_slice);
        for r in rows {
            let tr = add(&body, "tr", None, None)?;
            let cells: &[Value] = r.as_array().map_or(&[], Vec::as_slice);
            for x in cells {
                add(&tr, "td", None, Some(&cell_text(Some(x), decimals)))?;
            }
        }
    }
    Ok(())
}

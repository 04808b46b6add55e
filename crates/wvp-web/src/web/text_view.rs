//! The text view: the trace as HTML tables outside the canvas, for screen readers and print.
//!
//! The stage table and every matrix, which screen readers read, Ctrl+F finds, the mouse selects
//! and a printer prints. It reads the app's typed [`Trace`] (the one `window.wvp.trace()`
//! exports as JSON) and only formats: every number goes through the app's own rounding
//! ([`wvp_app::format::num`]) with the app's decimals and decimal separator, so the two show the same digits. Text is
//! always set as text, never parsed as HTML.

use std::rc::Rc;

use wasm_bindgen::prelude::{JsCast as _, JsValue};
use wvp_app::format::{Digits, localize, num};
use wvp_core::SceneError;
use wvp_core::export::stage_values;
use wvp_core::pipeline::{MatrixInfo, MatrixKey, MatrixSteps, StageKey, Trace, VertexTrace};
use wvp_core::scene::PixelY;

use super::dom::{self, Listener, add};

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

    /// Shows the overlay, with the focus on its title when it was hidden (fill it first with
    /// [`Self::render`]).
    pub fn open(&self) {
        let was_open = self.is_open();
        self.section.set_hidden(false);
        if !was_open {
            let options = web_sys::FocusOptions::new();
            options.set_prevent_scroll(true);
            self.title.focus_with_options(&options).ok();
        }
    }

    /// Hides the overlay.
    pub fn hide(&self) {
        self.section.set_hidden(true);
    }

    /// Replaces the tables with those of `trace`, in the app's theme (`light`, `dark` or
    /// `system`).
    ///
    /// # Errors
    /// When the document refuses an element.
    pub fn render(&self, trace: Shown<'_>, digits: Digits, theme: &str) -> Result<(), JsValue> {
        self.section.set_attribute("data-theme", theme)?;
        self.content.set_text_content(None);
        let c = &self.content;
        let trace = match trace {
            Shown::Trace(t) => t,
            Shown::Error { error: e, steps } => {
                let text = match e.field() {
                    Some(f) => format!("This scene has no trace: {e} (field {f})"),
                    None => format!("This scene has no trace: {e}"),
                };
                add(c, "p", Some("text-view-error"), Some(&text))?;
                // The steps whose inputs are good stand, as in the explorer's tables.
                return standing_steps(c, steps, digits);
            }
            Shown::NotYet => {
                add(
                    c,
                    "p",
                    Some("text-view-error"),
                    Some("There is no trace yet"),
                )?;
                return Ok(());
            }
        };
        let decimals = digits.decimals;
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
        stage_table(c, trace, digits)?;
        matrices(c, trace, digits)?;
        Ok(())
    }
}

impl Drop for TextView {
    fn drop(&mut self) {
        self.section.remove();
    }
}

/// What the text view is asked to show.
#[derive(Clone, Copy)]
pub enum Shown<'a> {
    /// The current scene's trace.
    Trace(&'a Trace),
    /// Why the current scene has none, and the matrix steps that stand without it.
    Error {
        /// The first error, naming its field.
        error: &'a SceneError,
        /// Steps I, II and III, each from its own inputs.
        steps: &'a MatrixSteps,
    },
    /// Nothing to show yet: the app is not running, or busy in a frame.
    NotYet,
}

/// A number as the app shows it, rounded; a dash where there is none (NaN or beyond f64).
fn cell_text(v: Option<f64>, digits: Digits) -> String {
    match v {
        Some(x) if x.is_finite() => num(x, digits),
        _ => "—".into(),
    }
}

/// The key of the stage the scene's pixel convention selects.
fn selected_pixels(pixel_y: PixelY) -> StageKey {
    match pixel_y {
        PixelY::Down => StageKey::Pixel,
        PixelY::Up => StageKey::PixelYUp,
    }
}

fn stage_table(c: &web_sys::Element, trace: &Trace, digits: Digits) -> Result<(), JsValue> {
    add(c, "h2", None, Some("Stage table"))?;
    let vertices = trace.vertices();
    let pixel_y = trace.screen.pixel_y;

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
    for v in &vertices {
        add(&row, "th", None, Some(&v.name))?.set_attribute("scope", "col")?;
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

    for st in &trace.stages {
        let key = st.key;
        // A stage's values where a vertex has them (NDC and pixels need w > 0).
        let at = |v: &VertexTrace| stage_values(v, key).ok();
        let n = vertices
            .iter()
            .find_map(|v| at(v).map(|c| c.len()))
            .unwrap_or(0)
            .min(COMPONENTS.len());
        if n == 0 {
            continue;
        }
        let class = (key == selected_pixels(pixel_y)).then_some("selected");
        let name = format!("{} · {}", st.step, st.name);
        let body = group(class, &name, &[st.formula, &st.convention])?;
        for (i, comp) in COMPONENTS.iter().take(n).enumerate() {
            let cells = vertices
                .iter()
                .map(|v| cell_text(at(v).and_then(|c| c.get(i).copied()), digits))
                .collect();
            values(&body, comp, cells)?;
        }
    }

    // The slide's last table: the closest integer pixel, in the scene's convention.
    let convention = match pixel_y {
        PixelY::Down => "y down",
        PixelY::Up => "y up",
    };
    let name = format!("Step V · Closest pixel ({convention})");
    let body = group(Some("selected"), &name, &[])?;
    for (i, comp) in ["x", "y"].iter().enumerate() {
        let cells = vertices
            .iter()
            .map(|v| {
                v.pixel_rounded(pixel_y)
                    .map_or_else(|| "—".into(), |p| p[i].to_string())
            })
            .collect();
        values(&body, comp, cells)?;
    }

    let body = add(&table, "tbody", None, None)?;
    let row = add(&body, "tr", None, None)?;
    add(&row, "th", Some("component"), Some("Flags"))?.set_attribute("scope", "row")?;
    for v in &vertices {
        add(&row, "td", Some("flags"), Some(&flags(v)))?;
    }
    Ok(())
}

/// A vertex's flags in the app's words.
fn flags(v: &VertexTrace) -> String {
    let mut out = Vec::new();
    if v.inside {
        out.push("inside".to_owned());
    }
    if !v.outside.is_empty() {
        let planes: Vec<&str> = v.outside.iter().map(|p| p.name()).collect();
        out.push(format!("outside: {}", planes.join(", ")));
    }
    if v.behind_camera {
        out.push("behind the camera".to_owned());
    }
    if let Some(e) = v.error() {
        out.push(e.to_string());
    }
    out.join("; ")
}

/// One matrix as the text view lists it.
struct Listed<'a> {
    symbol: &'a str,
    name: &'a str,
    formula: &'a str,
    rows: [[f64; 4]; 4],
    /// Whether it is a product, so that its formula reads `symbol = factors`.
    product: bool,
}

impl<'a> From<&'a MatrixInfo> for Listed<'a> {
    fn from(m: &'a MatrixInfo) -> Self {
        Self {
            symbol: m.symbol,
            name: m.name,
            formula: &m.formula,
            rows: m.rows(),
            product: !m.factors.is_empty(),
        }
    }
}

/// Every matrix, factors before their product: the world's as M_W multiplies them, the view's in
/// the order they act on a point (T first), then the projection, the products and the GPU's.
fn listed(trace: &Trace) -> Vec<Listed<'_>> {
    let m = &trace.matrices;
    let mut list: Vec<Listed<'_>> = m.world_factors.iter().map(Listed::from).collect();
    list.push((&m.world_from_object).into());
    list.extend(m.view_factors.iter().rev().map(Listed::from));
    for product in [
        &m.view_from_world,
        &m.clip_from_view,
        &m.clip_from_world,
        &m.clip_from_object,
        &trace.gpu.conversion,
    ] {
        list.push(product.into());
    }
    // The export's `gpu_clip_from_object`, which has no `MatrixInfo` of its own.
    let gpu = MatrixKey::GpuClipFromObject;
    list.push(Listed {
        symbol: gpu.symbol(),
        name: gpu.name(),
        formula: gpu.symbol(),
        rows: wvp_core::pipeline::rows(trace.gpu.clip_from_object),
        product: true,
    });
    list
}

fn matrices(c: &web_sys::Element, trace: &Trace, digits: Digits) -> Result<(), JsValue> {
    add(c, "h2", None, Some("Matrices"))?;
    matrix_list(c, listed(trace), digits)
}

/// Steps I, II and III of a scene without a trace: the matrices of each step that stands, and
/// why each other one is missing.
fn standing_steps(
    c: &web_sys::Element,
    steps: &MatrixSteps,
    digits: Digits,
) -> Result<(), JsValue> {
    add(c, "h2", None, Some("Matrices"))?;
    let mut list: Vec<Listed<'_>> = Vec::new();
    let mut missing = Vec::new();
    match &steps.world {
        Ok(w) => {
            list.extend(w.factors.iter().map(Listed::from));
            list.push((&w.world_from_object).into());
        }
        Err(e) => missing.push(format!("M_W cannot be built: {e}")),
    }
    match &steps.view {
        Ok(v) => {
            list.extend(v.factors.iter().rev().map(Listed::from));
            list.push((&v.view_from_world).into());
        }
        Err(e) => missing.push(format!("M_V cannot be built: {e}")),
    }
    match &steps.projection {
        Ok(m) => list.push(m.into()),
        Err(e) => missing.push(format!("M_P cannot be built: {e}")),
    }
    for text in &missing {
        add(c, "p", Some("text-view-error"), Some(text))?;
    }
    matrix_list(c, list, digits)
}

/// Each matrix as a heading, its formula and a table of its rows.
fn matrix_list(
    c: &web_sys::Element,
    listed: Vec<Listed<'_>>,
    digits: Digits,
) -> Result<(), JsValue> {
    let list = add(c, "div", Some("matrices"), None)?;
    for m in listed {
        let figure = add(&list, "section", Some("matrix"), None)?;
        let (symbol, name) = (m.symbol, m.name);
        add(&figure, "h3", None, Some(&format!("{symbol} · {name}")))?;
        let formula = if m.product {
            format!("{symbol} = {}", localize(m.formula, digits.decimal))
        } else {
            localize(m.formula, digits.decimal).into_owned()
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
        for r in m.rows {
            let tr = add(&body, "tr", None, None)?;
            for x in r {
                add(&tr, "td", None, Some(&cell_text(Some(x), digits)))?;
            }
        }
    }
    Ok(())
}

//! The Starship pipeline tab as text: its inputs, its errors (in the editor's words, as the
//! tab shows them), the stage table and every matrix. It reads the app's typed [`Trace`] (the
//! one `window.wvp.trace()` exports as JSON) and only formats: every number goes through the
//! app's own rounding ([`wvp_app::format::num`]) with the app's decimals and decimal separator.

use wasm_bindgen::prelude::JsValue;
use wvp_app::format::{Digits, localize, num, short_in};
use wvp_app::panels::pipeline as pipeline_panel;
use wvp_app::panels::pipeline::labels::{
    self, CAMERA, MODEL, NumberInput, PROJECTION, SCREEN, SHIP, VectorInput,
};
use wvp_core::export::stage_values;
use wvp_core::pipeline::{
    MatrixInfo, MatrixKey, MatrixSteps, StageKey, StepError, Trace, VertexTrace,
};
use wvp_core::scene::{PixelY, Projection, Rotation, View};
use wvp_core::views::morph::PipelineSpace;
use wvp_core::views::{describe, observer};
use wvp_core::{DepthRange, Scene, SceneError};

use super::super::dom::add;
use super::html::{self, Row};

const COMPONENTS: [&str; 4] = ["x", "y", "z", "w"];

/// What the tab shows of the scene.
pub struct Pipeline<'a> {
    /// The scene being edited.
    pub scene: &'a Scene,
    /// Its trace, or why there is none.
    pub trace: Result<&'a Trace, &'a SceneError>,
    /// Steps I, II and III, each from its own inputs.
    pub steps: &'a MatrixSteps,
    /// The journey's stop: which space the observer view shows.
    pub observer_stop: f64,
    /// The page's decimals and decimal separator.
    pub digits: Digits,
}

/// Writes the tab into `c`.
///
/// # Errors
/// When the document refuses an element.
pub fn render(c: &web_sys::Element, p: &Pipeline<'_>) -> Result<(), JsValue> {
    let digits = p.digits;
    if let Err(e) = p.trace {
        let text = match e.field() {
            Some(f) => format!("This scene has no trace: {e} (field {f})"),
            None => format!("This scene has no trace: {e}"),
        };
        html::para(c, Some("text-view-error"), &text)?;
    }
    html::inputs(
        c,
        "Every input of the scene, as the editor shows it",
        &inputs(p.scene, digits),
    )?;
    html::errors(c, &errors(p))?;
    match p.trace {
        Ok(trace) => {
            let decimals = digits.decimals;
            let plural = if decimals == 1 { "" } else { "s" };
            html::para(
                c,
                Some("text-view-note"),
                &format!(
                    "The trace of the current scene, rounded to {decimals} decimal{plural} as in \
                     the explorer. Vectors are columns; matrices are read row by row, \
                     translation in the last column"
                ),
            )?;
            views(c, trace, p.observer_stop, digits)?;
            stage_table(c, trace, digits)?;
            matrices(c, trace, digits)
        }
        // The steps whose inputs are good stand, as in the explorer's tables.
        Err(_) => standing_steps(c, p.steps, digits),
    }
}

/// The observer view and the camera image in words.
fn views(c: &web_sys::Element, trace: &Trace, stop: f64, digits: Digits) -> Result<(), JsValue> {
    let vertices = trace.vertices();
    let words = describe::words(digits.decimal);
    let observer = observer::observer(trace).map_or_else(
        |e| format!("The observer view cannot be drawn: {e}"),
        |scene| describe::observer(&scene, &vertices, PipelineSpace::nearest(stop), &words),
    );
    html::views(
        c,
        &[
            (pipeline_panel::observer::VIEW_NAME, observer),
            (
                pipeline_panel::camera_image::VIEW_NAME,
                describe::camera_image(trace, &vertices),
            ),
        ],
    )
}

/// Each input with its value, as its field shows it ([`short_in`]), labelled as the editor
/// labels it ("Position px (Ship)").
fn inputs(scene: &Scene, digits: Digits) -> Vec<Row> {
    let v = |x: f64| short_in(x, digits.decimal);
    let mut rows = Vec::new();
    let mut add = |label: String, value: String| rows.push(Row::pair(label, value));
    for vertex in &scene.model.vertices {
        for (name, x) in ["x", "y", "z"].iter().zip(vertex.position) {
            add(
                format!("vertex {} {name} ({})", vertex.name, MODEL.name),
                v(x),
            );
        }
    }
    add(
        format!("Edges ({})", MODEL.name),
        labels::edge_list(&scene.model),
    );
    let vector = |add: &mut dyn FnMut(String, String), i: VectorInput<'_>| {
        for (name, x) in i.components.iter().zip(*i.value) {
            add(format!("{} {name} ({})", i.label, i.section), v(x));
        }
    };
    let number = |add: &mut dyn FnMut(String, String), i: NumberInput<'_>| {
        add(
            format!("{} ({})", i.label, i.section),
            format!("{}{}", v(*i.value), i.suffix),
        );
    };
    // Copies of the scene's parts: the inputs' lists take what they list by `&mut` (the editor
    // edits through them); the text view only reads.
    let mut ship = scene.ship.clone();
    vector(&mut add, labels::position_input(&mut ship));
    let rotation = match ship.rotation {
        Rotation::Euler { .. } => "Euler angles",
        Rotation::Quaternion(_) => "Quaternion",
    };
    add(format!("Rotation ({})", SHIP.name), rotation.into());
    for i in labels::rotation_inputs(&mut ship.rotation) {
        number(&mut add, i);
    }
    vector(&mut add, labels::scale_input(&mut ship));
    let mut view = scene.camera.view;
    let kind = match view {
        View::LookInDirection { .. } => "Look-in-direction",
        View::LookAt { .. } => "Look-at",
    };
    add(format!("View ({})", CAMERA.name), kind.into());
    let (vectors, angles) = labels::view_inputs(&mut view);
    for i in vectors {
        vector(&mut add, i);
    }
    for i in angles {
        number(&mut add, i);
    }
    let mut projection = scene.camera.projection;
    let kind = match projection {
        Projection::Perspective { .. } => "Perspective",
        Projection::Parallel { .. } => "Parallel",
    };
    add(format!("Projection ({})", PROJECTION.name), kind.into());
    for i in labels::projection_inputs(&mut projection) {
        number(&mut add, i);
    }
    let depth = match scene.camera.depth {
        DepthRange::NegativeOneToOne => "[−1, 1] OpenGL",
        DepthRange::ZeroToOne => "[0, 1] Vulkan",
    };
    add(format!("Depth ({})", PROJECTION.name), depth.into());
    let screen = &scene.screen;
    add(
        format!("{} ({})", labels::label("screen.width"), SCREEN.name),
        screen.width.to_string(),
    );
    add(
        format!("{} ({})", labels::label("screen.height"), SCREEN.name),
        screen.height.to_string(),
    );
    let pixel_y = match screen.pixel_y {
        PixelY::Down => "y down (formula)",
        PixelY::Up => "y up (slide's table)",
    };
    add(format!("Pixel y ({})", SCREEN.name), pixel_y.into());
    rows
}

/// The messages the tab shows: the input's, under the input, then those in place of the
/// missing tables, each with the fields named as the editor labels them.
fn errors(p: &Pipeline<'_>) -> Vec<String> {
    let Err(e) = p.trace else {
        return Vec::new();
    };
    let scene = Some(p.scene);
    let mut out = vec![labels::in_words(e, scene)];
    let steps = p.steps;
    for (symbol, r) in [
        ("M_W", steps.world.as_ref().err()),
        ("M_V", steps.view.as_ref().err()),
        ("M_P", steps.projection.as_ref().err()),
    ] {
        if let Some(e) = r {
            out.push(format!(
                "{symbol} cannot be built: {}",
                labels::in_words(e, scene)
            ));
        }
    }
    out.push(match steps.blocker() {
        Some(b) => {
            let cause = labels::in_words(b.cause(), scene);
            let why = match &b {
                StepError::Invalid(_) => cause,
                StepError::Needs { needs, .. } => {
                    format!(
                        "needs {}, which could not be built: {cause}",
                        needs.symbol()
                    )
                }
            };
            format!("M_WVP and the vertices' stages are missing: {why}")
        }
        None => format!("The scene cannot be traced: {}", labels::in_words(e, scene)),
    });
    out.dedup();
    out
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
/// which are missing.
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
        Err(_) => missing.push("M_W"),
    }
    match &steps.view {
        Ok(v) => {
            list.extend(v.factors.iter().rev().map(Listed::from));
            list.push((&v.view_from_world).into());
        }
        Err(_) => missing.push("M_V"),
    }
    match &steps.projection {
        Ok(m) => list.push(m.into()),
        Err(_) => missing.push("M_P"),
    }
    // Why, in the editor's words, is under "Errors".
    for symbol in &missing {
        let text = format!("{symbol} cannot be built: see Errors above");
        add(c, "p", Some("text-view-note"), Some(&text))?;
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
        let rows: Vec<Vec<String>> = m
            .rows
            .iter()
            .map(|r| r.iter().map(|x| cell_text(Some(*x), digits)).collect())
            .collect();
        html::matrix(&figure, &format!("{symbol}, 4 rows of 4"), false, &rows)?;
    }
    Ok(())
}

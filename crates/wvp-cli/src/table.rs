//! `wvp trace --format table`: the trace for a person, numbers rounded to `--precision`.
//!
//! Every number comes from the core's [`Trace`]; this module only lays it out, in the order the
//! slides present it: the matrices step by step, each vertex through each stage, the flags, the
//! pixels in both y conventions, and the edges.

use std::fmt::Write as _;

use wvp_core::pipeline::{MatrixInfo, MatrixKey, StageKey, rows};
use wvp_core::{PixelY, Trace};

use crate::text::{Align, Grid, fixed};
use wvp_core::export::{stage_len, stage_values};

/// The trace as text, numbers at `precision` decimals.
#[must_use]
pub fn render(trace: &Trace, precision: usize) -> String {
    let mut out = String::new();
    header(&mut out, trace, precision);
    matrices(&mut out, trace, precision);
    stages(&mut out, trace, precision);
    flags(&mut out, trace);
    pixels(&mut out, trace);
    edges(&mut out, trace);
    out
}

fn pixel_y_name(y: PixelY) -> &'static str {
    match y {
        PixelY::Down => "down",
        PixelY::Up => "up",
    }
}

fn section(out: &mut String, title: &str) {
    let _ = writeln!(out, "\n{title}\n{}", "=".repeat(title.chars().count()));
}

fn header(out: &mut String, trace: &Trace, precision: usize) {
    let selected = trace.screen.pixel_y;
    let mut g = Grid::new(&[]);
    g.row(vec![
        "model".into(),
        format!(
            "{} vertices, {} edges",
            trace.projected.len(),
            trace.edges.len()
        ),
    ]);
    g.row(vec![
        "screen".into(),
        format!(
            "{} × {} pixels, pixel y {} selected",
            trace.screen.width,
            trace.screen.height,
            pixel_y_name(selected)
        ),
    ]);
    g.row(vec!["depth".into(), trace.depth.label().into()]);
    g.row(vec![
        "orientation".into(),
        format!(
            "q = {:.precision$} (the ship's rotation as a unit quaternion)",
            trace.orientation
        ),
    ]);
    g.row(vec![
        "vectors".into(),
        "column vectors, p' = M · p; matrices by rows, translation in the last column".into(),
    ]);
    let _ = write!(out, "World-View-Projection trace\n\n{}", g.render(2));
}

fn matrix(out: &mut String, m: &MatrixInfo, rows: [[f64; 4]; 4], precision: usize) {
    let _ = writeln!(out, "\n{}  {}  ({})", m.symbol, m.name, m.key);
    let _ = writeln!(out, "  formula     {}", m.formula);
    if !m.factors.is_empty() {
        let factors: Vec<&str> = m.factors.iter().map(|k| k.as_str()).collect();
        let _ = writeln!(out, "  product of  {}", factors.join(" · "));
    }
    matrix_rows(out, rows, precision);
}

fn matrix_rows(out: &mut String, rows: [[f64; 4]; 4], precision: usize) {
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|v| fixed(*v, precision)).collect())
        .collect();
    let w = cells
        .iter()
        .flatten()
        .map(|c| c.chars().count())
        .max()
        .unwrap_or(0);
    for row in cells {
        let padded: Vec<String> = row.iter().map(|c| format!("{c:>w$}")).collect();
        let _ = writeln!(out, "  | {} |", padded.join("  "));
    }
}

fn matrices(out: &mut String, trace: &Trace, precision: usize) {
    let m = &trace.matrices;
    section(out, "Step I: world matrix M_W (object to world)");
    for f in &m.world_factors {
        matrix(out, f, f.rows(), precision);
    }
    matrix(
        out,
        &m.world_from_object,
        m.world_from_object.rows(),
        precision,
    );
    section(out, "Step II: view matrix M_V (world to camera)");
    for f in &m.view_factors {
        matrix(out, f, f.rows(), precision);
    }
    matrix(out, &m.view_from_world, m.view_from_world.rows(), precision);
    section(out, "Step III: projection M_P and the products");
    for f in [&m.clip_from_view, &m.clip_from_world, &m.clip_from_object] {
        matrix(out, f, f.rows(), precision);
    }
    section(out, "For the GPU: wgpu clips 0 ≤ z ≤ w");
    let conversion = &trace.gpu.conversion;
    matrix(out, conversion, conversion.rows(), precision);
    let gpu = MatrixKey::GpuClipFromObject;
    let _ = writeln!(out, "\n{}  {}  ({gpu})", gpu.symbol(), gpu.name());
    let _ = writeln!(out, "  formula     {}", gpu.symbol());
    let _ = writeln!(
        out,
        "  product of  {} · {}",
        conversion.key,
        MatrixKey::ClipFromObject
    );
    matrix_rows(out, rows(trace.gpu.clip_from_object), precision);
}

fn stages(out: &mut String, trace: &Trace, precision: usize) {
    section(out, "Vertices, stage by stage");
    let selected = trace.screen.pixel_y;
    for stage in &trace.stages {
        let convention = match stage.key {
            StageKey::Pixel => Some(PixelY::Down),
            StageKey::PixelYUp => Some(PixelY::Up),
            _ => None,
        };
        let is_pixel = convention.is_some();
        let mark = if convention == Some(selected) {
            format!("  [selected: --pixel-y {}]", pixel_y_name(selected))
        } else {
            String::new()
        };
        let _ = writeln!(out, "\n{}  {}{mark}", stage.step, stage.name);
        let _ = writeln!(out, "  {}", stage.formula);
        let _ = writeln!(out, "  {}", stage.convention);
        let n = stage_len(stage.key);
        let mut align = vec![Align::Left];
        align.extend(std::iter::repeat_n(Align::Right, n));
        let mut g = Grid::new(&align);
        let mut head = vec!["vertex".to_string()];
        head.extend(
            ["x", "y", "z", "w"]
                .iter()
                .take(n)
                .map(|s| (*s).to_string()),
        );
        if is_pixel {
            head.push("closest".into());
        }
        g.row(head);
        for v in &trace.vertices() {
            let mut row = vec![v.name.clone()];
            match stage_values(v, stage.key) {
                Ok(values) => {
                    row.extend(values.iter().take(n).map(|x| fixed(*x, precision)));
                    if let Some([x, y]) = convention.and_then(|c| v.pixel_rounded(c)) {
                        row.push(format!("({x}, {y})"));
                    }
                }
                Err(reason) => {
                    row.extend(std::iter::repeat_n("—".to_string(), n));
                    if is_pixel {
                        row.push("—".into());
                    }
                    row.push(reason);
                }
            }
            g.row(row);
        }
        out.push_str(&g.render(2));
    }
}

fn yes_no(b: bool) -> String {
    if b { "yes" } else { "no" }.into()
}

fn flags(out: &mut String, trace: &Trace) {
    section(out, "Flags");
    let mut g = Grid::new(&[]);
    g.row(vec![
        "vertex".into(),
        "inside".into(),
        "outside planes".into(),
        "behind camera".into(),
    ]);
    for v in &trace.vertices() {
        let outside = if v.outside.is_empty() {
            "none".to_string()
        } else {
            v.outside
                .iter()
                .map(|p| p.name())
                .collect::<Vec<_>>()
                .join(", ")
        };
        g.row(vec![
            v.name.clone(),
            yes_no(v.inside),
            outside,
            yes_no(v.behind_camera),
        ]);
    }
    out.push_str(&g.render(2));
    for v in &trace.vertices() {
        if let Some(e) = v.error() {
            let _ = writeln!(out, "  {}: {e}", v.name);
        }
    }
}

fn rounded(trace: &Trace, i: usize, y: PixelY) -> String {
    trace
        .vertex_at(i)
        .and_then(|v| v.pixel_rounded(y))
        .map_or_else(|| "—".to_string(), |[x, y]| format!("({x}, {y})"))
}

fn pixels(out: &mut String, trace: &Trace) {
    section(out, "Pixels, closest integers");
    let selected = trace.screen.pixel_y;
    let label = |y: PixelY, text: &str| {
        if y == selected {
            format!("* {text}")
        } else {
            format!("  {text}")
        }
    };
    let mut g = Grid::new(&[]);
    g.row(vec![
        "vertex".into(),
        label(PixelY::Down, "y down (Step V formula)"),
        label(PixelY::Up, "y up (the slide's table)"),
    ]);
    for (i, v) in trace.vertices().iter().enumerate() {
        g.row(vec![
            v.name.clone(),
            format!("  {}", rounded(trace, i, PixelY::Down)),
            format!("  {}", rounded(trace, i, PixelY::Up)),
        ]);
    }
    out.push_str(&g.render(2));
    let _ = writeln!(
        out,
        "  * selected (--pixel-y {}, or the scene's screen.pixel_y)",
        pixel_y_name(selected)
    );
}

fn edges(out: &mut String, trace: &Trace) {
    let selected = trace.screen.pixel_y;
    section(
        out,
        &format!("Edges, pixels with y {}", pixel_y_name(selected)),
    );
    let names = trace.edge_names();
    let mut g = Grid::new(&[]);
    for (name, [a, b]) in names.into_iter().zip(&trace.edges) {
        g.row(vec![
            name,
            rounded(trace, *a, selected),
            "→".into(),
            rounded(trace, *b, selected),
        ]);
    }
    if trace.edges.is_empty() {
        out.push_str("  (the model has no edges)\n");
    } else {
        out.push_str(&g.render(2));
    }
    if trace
        .vertices()
        .iter()
        .any(|v| v.pixel_in(selected).is_none())
    {
        out.push_str("  — marks a vertex without a pixel (w ≤ 0, see Flags)\n");
    }
}

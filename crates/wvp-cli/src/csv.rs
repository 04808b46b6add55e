//! `wvp trace --format csv`: one table that spreadsheet and data-frame tools read as is.
//!
//! ```text
//! kind,name,stage_or_row,x,y,z,w
//! vertex,A,object,0.0,0.0,-2.0,
//! vertex,A,local,0.0,0.0,-2.0,1.0
//! …
//! matrix,world_from_object,0,-0.4999999999999998,0.6123724356957945,0.6123724356957946,3.0
//! ```
//!
//! - `vertex` rows: one per (vertex, stage), vertices in model order, stages in the trace's order
//!   (`object`, `local`, `world`, `view`, `clip`, `ndc`, `pixel`, `pixel_y_up`). A stage with
//!   fewer than four components leaves the last cells empty; a stage without a value (NDC and
//!   pixels when w ≤ 0) leaves all four empty.
//! - `matrix` rows: one per matrix row, `stage_or_row` is the row index 0–3 and x, y, z, w are
//!   the row's four values; matrices keyed as in the JSON export, in pipeline order.
//!
//! Numbers are written at full precision: the shortest decimal that reads back as the same f64,
//! in exponent notation only for magnitudes below 1e-5 or from 1e16 (`1e300`); `NaN` and `inf`
//! where an overflow produced them.

use std::fmt::Write as _;

use wvp_core::Trace;
use wvp_core::pipeline::rows;

use crate::values::stage_values;

/// The header line.
pub const HEADER: &str = "kind,name,stage_or_row,x,y,z,w";

/// Quotes a cell when it holds a comma, a quote or a line break (RFC 4180).
fn cell(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn line(out: &mut String, kind: &str, name: &str, part: &str, values: &[f64]) {
    // `{:?}` is the shortest text that reads back as the same f64, with an exponent for very
    // large or small magnitudes (1e300 rather than 301 digits).
    let mut cells: Vec<String> = values.iter().take(4).map(|v| format!("{v:?}")).collect();
    cells.resize(4, String::new());
    let _ = writeln!(
        out,
        "{kind},{},{},{}",
        cell(name),
        cell(part),
        cells.join(",")
    );
}

/// The trace as CSV text.
#[must_use]
pub fn render(trace: &Trace) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{HEADER}");
    for v in &trace.vertices() {
        for stage in &trace.stages {
            let values = stage_values(v, stage.key)
                .and_then(Result::ok)
                .unwrap_or_default();
            line(&mut out, "vertex", &v.name, stage.key, &values);
        }
    }
    let mut matrices: Vec<(&str, [[f64; 4]; 4])> = trace
        .matrices
        .all()
        .into_iter()
        .map(|m| (m.key, m.rows()))
        .collect();
    matrices.push((trace.gpu.conversion.key, trace.gpu.conversion.rows()));
    matrices.push(("gpu_clip_from_object", rows(trace.gpu.clip_from_object)));
    for (key, rows) in matrices {
        for (r, row) in rows.iter().enumerate() {
            line(&mut out, "matrix", key, &r.to_string(), row);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting() {
        assert_eq!(cell("A"), "A");
        assert_eq!(cell("a,b"), "\"a,b\"");
        assert_eq!(cell("say \"hi\""), "\"say \"\"hi\"\"\"");
    }
}

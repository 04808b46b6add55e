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

use wvp_core::Trace;
use wvp_core::pipeline::rows;

use crate::error::CliError;
use crate::values::stage_values;

/// The header line's cells.
pub const HEADER: [&str; 7] = ["kind", "name", "stage_or_row", "x", "y", "z", "w"];

fn line(
    out: &mut csv::Writer<Vec<u8>>,
    kind: &str,
    name: &str,
    part: &str,
    values: &[f64],
) -> Result<(), csv::Error> {
    // `{:?}` is the shortest text that reads back as the same f64, with an exponent for very
    // large or small magnitudes (1e300 rather than 301 digits).
    let mut cells: Vec<String> = values.iter().take(4).map(|v| format!("{v:?}")).collect();
    cells.resize(4, String::new());
    out.write_record(
        [kind, name, part]
            .into_iter()
            .chain(cells.iter().map(String::as_str)),
    )
}

/// The trace as CSV (RFC 4180 quoting, `\n` line ends).
///
/// # Errors
/// [`CliError::Csv`] or [`CliError::Output`], which writing into memory does not produce.
pub fn render(trace: &Trace) -> Result<Vec<u8>, CliError> {
    let mut out = csv::Writer::from_writer(Vec::new());
    out.write_record(HEADER)?;
    for v in &trace.vertices {
        for stage in &trace.stages {
            let values = stage_values(v, stage.key)
                .and_then(Result::ok)
                .unwrap_or_default();
            line(&mut out, "vertex", &v.name, stage.key, &values)?;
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
            line(&mut out, "matrix", key, &r.to_string(), row)?;
        }
    }
    out.into_inner()
        .map_err(|e| CliError::Output(e.into_error()))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    #[test]
    fn names_are_quoted_where_csv_needs_it() {
        let mut scene = wvp_core::Scene::starship();
        let names = ["A", "a,b", "say \"hi\"", "two\nlines"];
        for (v, name) in scene.model.vertices.iter_mut().zip(names) {
            v.name = name.into();
        }
        scene.model.edges.clear();
        let text = String::from_utf8(render(&wvp_core::trace(&scene).unwrap()).unwrap()).unwrap();
        assert!(text.starts_with("kind,name,stage_or_row,x,y,z,w\nvertex,A,object,"));
        assert!(text.contains("\nvertex,\"a,b\",object,"), "{text}");
        assert!(
            text.contains("\nvertex,\"say \"\"hi\"\"\",object,"),
            "{text}"
        );
        assert!(text.contains("\nvertex,\"two\nlines\",object,"), "{text}");
    }
}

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
use wvp_core::export::{HEADER, records};

use crate::error::CliError;

/// The trace as CSV (RFC 4180 quoting, `\n` line ends): the records of
/// [`wvp_core::export::records`], which the page's "Export CSV" writes too.
///
/// # Errors
/// [`CliError::Csv`] or [`CliError::Output`], which writing into memory does not produce.
pub fn render(trace: &Trace) -> Result<Vec<u8>, CliError> {
    let mut out = csv::Writer::from_writer(Vec::new());
    out.write_record(HEADER)?;
    for r in records(trace) {
        out.write_record(&r)?;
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

//! The trace as flat records, for CSV writers (the CLI's `--format csv` and the page's
//! "Export CSV"), so that both export the same table.
//!
//! ```text
//! kind,name,stage_or_row,x,y,z,w
//! vertex,A,object,0.0,0.0,-2.0,
//! vertex,A,local,0.0,0.0,-2.0,1.0
//! …
//! matrix,world_from_object,0,-0.4999999999999998,0.6123724356957945,0.6123724356957946,3.0
//! ```
//!
//! - `vertex` records: one per (vertex, stage), vertices in model order, stages in the trace's
//!   order (`object`, `local`, `world`, `view`, `clip`, `ndc`, `pixel`, `pixel_y_up`). A stage
//!   with fewer than four components leaves the last cells empty; a stage without a value (NDC
//!   and pixels when w ≤ 0) leaves all four empty.
//! - `matrix` records: one per matrix row, `stage_or_row` is the row index 0–3 and x, y, z, w
//!   are the row's four values; matrices keyed as in the JSON export, in pipeline order.
//!
//! Numbers are written at full precision: the shortest decimal that reads back as the same f64
//! (Rust's `{:?}`), in exponent notation only for magnitudes below 1e-5 or from 1e16.

use crate::pipeline::{MatrixKey, StageKey, Trace, VertexTrace, rows};

/// The header record.
pub const HEADER: [&str; 7] = ["kind", "name", "stage_or_row", "x", "y", "z", "w"];

/// How many components a stage has: 3 for p_M and NDC, 2 for pixels, 4 for the homogeneous
/// stages ([`StageKey::component_count`]).
#[must_use]
pub fn stage_len(key: StageKey) -> usize {
    key.component_count()
}

/// The coordinates of `v` at stage `key`.
///
/// # Errors
/// The reason, in words, when the vertex has no value at this stage, such as NDC and pixels
/// for w ≤ 0.
pub fn stage_values(v: &VertexTrace, key: StageKey) -> Result<Vec<f64>, String> {
    let no_pixel = || {
        v.error()
            .map_or_else(|| "no pixel".to_string(), |e| format!("no pixel: {e}"))
    };
    match key {
        StageKey::Object => Ok(v.object.to_array().to_vec()),
        StageKey::Local => Ok(v.local.to_array().to_vec()),
        StageKey::World => Ok(v.world.to_array().to_vec()),
        StageKey::View => Ok(v.view.to_array().to_vec()),
        StageKey::Clip => Ok(v.clip.to_array().to_vec()),
        StageKey::Ndc => match &v.ndc {
            Ok(n) => Ok(n.to_array().to_vec()),
            Err(e) => Err(e.to_string()),
        },
        StageKey::Pixel => v.pixel.map(|p| p.to_array().to_vec()).ok_or_else(no_pixel),
        StageKey::PixelYUp => v
            .pixel_y_up
            .map(|p| p.to_array().to_vec())
            .ok_or_else(no_pixel),
    }
}

fn record(kind: &str, name: &str, part: &str, values: &[f64]) -> [String; 7] {
    let cell = |i: usize| values.get(i).map(|v| format!("{v:?}")).unwrap_or_default();
    [
        kind.to_string(),
        name.to_string(),
        part.to_string(),
        cell(0),
        cell(1),
        cell(2),
        cell(3),
    ]
}

/// Every record of the table, without the header, in the order described in the module docs.
#[must_use]
pub fn records(trace: &Trace) -> Vec<[String; 7]> {
    let mut out = Vec::new();
    for v in &trace.vertices() {
        for stage in &trace.stages {
            let values = stage_values(v, stage.key).unwrap_or_default();
            out.push(record("vertex", &v.name, stage.key.as_str(), &values));
        }
    }
    let mut matrices: Vec<(MatrixKey, [[f64; 4]; 4])> = trace
        .matrices
        .all()
        .into_iter()
        .map(|m| (m.key, m.rows()))
        .collect();
    matrices.push((trace.gpu.conversion.key, trace.gpu.conversion.rows()));
    matrices.push((
        MatrixKey::GpuClipFromObject,
        rows(trace.gpu.clip_from_object),
    ));
    for (key, rows) in matrices {
        for (r, row) in rows.iter().enumerate() {
            out.push(record("matrix", key.as_str(), &r.to_string(), row));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::Scene;

    #[test]
    fn the_starship_table_has_every_stage_and_matrix() {
        let t = crate::trace(&Scene::starship()).unwrap();
        let r = records(&t);
        let vertex_rows = r.iter().filter(|x| x[0] == "vertex").count();
        assert_eq!(vertex_rows, t.vertices().len() * t.stages.len());
        let a_local = r.iter().find(|x| x[1] == "A" && x[2] == "local").unwrap();
        assert_eq!(&a_local[3..], ["0.0", "0.0", "-2.0", "1.0"]);
        let a_pixel = r.iter().find(|x| x[1] == "A" && x[2] == "pixel").unwrap();
        assert_eq!(a_pixel[6], "", "pixels have two components");
        let x: f64 = a_pixel[3].parse().unwrap();
        assert!((x - t.vertex("A").unwrap().pixel.unwrap().x).abs() < 1e-12);
        let clip_from_object_row0 = r
            .iter()
            .find(|x| x[1] == "clip_from_object" && x[2] == "0")
            .unwrap();
        let v: f64 = clip_from_object_row0[3].parse().unwrap();
        assert!((v - t.matrices.clip_from_object.at(0, 0)).abs() < 1e-15);
    }
}

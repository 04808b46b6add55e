//! Matrices, vectors and quaternions as the row-major cells of an answer, and back.

use glam::{DMat3, DMat4, DVec2, DVec3, DVec4};

use crate::pipeline::rows;
use crate::quaternion::Quaternion;

/// Whether `v` is an integer (up to rounding noise): such an entry is written exactly.
pub(super) fn is_integer(v: f64) -> bool {
    (v - v.round()).abs() < 1e-12
}

/// A 4×4 matrix, row by row.
pub(super) fn mat4_cells(m: DMat4) -> Vec<f64> {
    rows(m).concat()
}

/// A 3×3 matrix, row by row.
pub(super) fn mat3_cells(m: DMat3) -> Vec<f64> {
    m.transpose().to_cols_array().to_vec()
}

/// The 4×4 matrix of 16 cells row by row; `None` for another length.
pub(super) fn mat4(cells: &[f64]) -> Option<DMat4> {
    let a: [f64; 16] = cells.try_into().ok()?;
    Some(DMat4::from_cols_array(&a).transpose())
}

/// A transposed matrix's cells (rows × cols in, cols × rows out).
pub(super) fn transpose_cells(cells: &[f64], rows: usize, cols: usize) -> Vec<f64> {
    let mut out = vec![0.0; cells.len()];
    for i in 0..rows {
        for j in 0..cols {
            if let (Some(v), Some(o)) = (cells.get(i * cols + j), out.get_mut(j * rows + i)) {
                *o = *v;
            }
        }
    }
    out
}

/// a, b, c, d.
pub(super) fn quaternion_cells(q: Quaternion) -> [f64; 4] {
    q.to_array()
}

/// The quaternion of 4 cells a, b, c, d; `None` for another length.
pub(super) fn quaternion(cells: &[f64]) -> Option<Quaternion> {
    match cells {
        [a, b, c, d] => Some(Quaternion::new(*a, *b, *c, *d)),
        _ => None,
    }
}

/// The cells of a 2-, 3- or 4-vector.
pub(super) fn vec2_cells(v: DVec2) -> Vec<f64> {
    v.to_array().to_vec()
}

/// The cells of a 3-vector.
pub(super) fn vec3_cells(v: DVec3) -> Vec<f64> {
    v.to_array().to_vec()
}

/// The cells of a 4-vector.
pub(super) fn vec4_cells(v: DVec4) -> Vec<f64> {
    v.to_array().to_vec()
}

/// The 4-vector of 4 cells.
pub(super) fn vec4(cells: &[f64]) -> Option<DVec4> {
    let a: [f64; 4] = cells.try_into().ok()?;
    Some(DVec4::from_array(a))
}

/// The 3-vector of 3 cells.
pub(super) fn vec3(cells: &[f64]) -> Option<DVec3> {
    let a: [f64; 3] = cells.try_into().ok()?;
    Some(DVec3::from_array(a))
}

/// `v` rounded to `decimals` decimals, as it is shown to the student.
pub(super) fn round_to(v: f64, decimals: usize) -> f64 {
    let s = 10f64.powi(i32::try_from(decimals).unwrap_or(12));
    // + 0.0 turns −0 into 0: the key shows no negative zero.
    (v * s).round() / s + 0.0
}

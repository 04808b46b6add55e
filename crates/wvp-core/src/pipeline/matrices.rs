//! The matrices of the trace, each with its key, formula and factors, and the steps' sets.

use glam::DMat4;

use super::keys::MatrixKey;
use crate::quaternion::Quaternion;

/// A matrix of the trace, with what produced it.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixInfo {
    /// Stable key, used in the JSON export: `world_from_object`, `world_translation`, …
    pub key: MatrixKey,
    /// The slides' symbol: "T", "Ry", "M_W", "M_WVP", …; [`MatrixKey::symbol`] but for M_P,
    /// which says which projection ("M_P-Persp", "M_P-Ort").
    pub symbol: &'static str,
    /// A short human name ([`MatrixKey::name`] but for M_P, "Perspective projection", …).
    pub name: &'static str,
    /// How it was built, with the actual parameters, e.g. "Ry(120°)".
    pub formula: String,
    /// The matrix (column vectors: p' = M · p).
    pub matrix: DMat4,
    /// Keys of the factors whose product this is, left to right; empty for elementary ones.
    pub factors: Vec<MatrixKey>,
}

impl MatrixInfo {
    /// An elementary matrix, with its key's symbol and name.
    pub(super) fn new(key: MatrixKey, formula: String, matrix: DMat4) -> Self {
        Self {
            key,
            symbol: key.symbol(),
            name: key.name(),
            formula,
            matrix,
            factors: Vec::new(),
        }
    }

    /// The product of `factors`, left to right; its formula lists their symbols when `labels`.
    pub(super) fn product(key: MatrixKey, factors: &[&MatrixInfo], labels: bool) -> Self {
        let matrix = factors
            .iter()
            .fold(DMat4::IDENTITY, |acc, f| acc * f.matrix);
        let formula = text(labels, || {
            factors
                .iter()
                .map(|f| f.symbol)
                .collect::<Vec<_>>()
                .join(" · ")
        });
        Self {
            factors: factors.iter().map(|f| f.key).collect(),
            ..Self::new(key, formula, matrix)
        }
    }

    /// Element at (row, col), 0-based.
    #[must_use]
    pub fn at(&self, row: usize, col: usize) -> f64 {
        self.matrix.col(col)[row]
    }

    /// The rows, as printed on the slides.
    #[must_use]
    pub fn rows(&self) -> [[f64; 4]; 4] {
        rows(self.matrix)
    }
}

/// The rows of a matrix, row-major, in the column-vector convention (translation in the last column).
#[must_use]
pub fn rows(m: DMat4) -> [[f64; 4]; 4] {
    let t = m.transpose();
    [
        t.x_axis.to_array(),
        t.y_axis.to_array(),
        t.z_axis.to_array(),
        t.w_axis.to_array(),
    ]
}

/// All matrices of the pipeline.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// The world matrix's factors: T, Ry, Rx, Rz, S (Euler) or T, R(q), S (quaternion).
    pub world_factors: Vec<MatrixInfo>,
    /// M_W.
    pub world_from_object: MatrixInfo,
    /// The view matrix's factors: Rz(−ρ), Rx(−β), Ry(−α), T(−c) (look-in-direction) or R_c, T(−c) (look-at).
    pub view_factors: Vec<MatrixInfo>,
    /// M_V.
    pub view_from_world: MatrixInfo,
    /// M_P.
    pub clip_from_view: MatrixInfo,
    /// M_P · M_V.
    pub clip_from_world: MatrixInfo,
    /// M_WVP = M_P · M_V · M_W.
    pub clip_from_object: MatrixInfo,
}

impl Matrices {
    /// Every matrix in pipeline order: world factors, M_W, view factors, M_V, M_P, M_P·M_V, M_WVP.
    #[must_use]
    pub fn all(&self) -> Vec<&MatrixInfo> {
        let mut v: Vec<&MatrixInfo> = self.world_factors.iter().collect();
        v.push(&self.world_from_object);
        v.extend(self.view_factors.iter());
        v.push(&self.view_from_world);
        v.push(&self.clip_from_view);
        v.push(&self.clip_from_world);
        v.push(&self.clip_from_object);
        v
    }

    /// The matrix with this key, if any (the GPU's matrices are in [`GpuStep`]).
    #[must_use]
    pub fn get(&self, key: MatrixKey) -> Option<&MatrixInfo> {
        self.all().into_iter().find(|m| m.key == key)
    }
}

/// The step that hands the matrix to wgpu, whose clip volume has 0 ≤ z ≤ w.
#[derive(Debug, Clone, PartialEq)]
pub struct GpuStep {
    /// z' = (z + w)/2 for the [−1, 1] convention, the identity for [0, 1].
    pub conversion: MatrixInfo,
    /// conversion · M_WVP: what the renderer multiplies the vertices with.
    pub clip_from_object: DMat4,
}

/// Step I: the ship's pose as matrices, which need nothing but the pose.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldStep {
    /// The ship's orientation as a unit quaternion (from Euler angles via qy·qx·qz, or given).
    pub orientation: Quaternion,
    /// T, Ry, Rx, Rz, S (Euler) or T, R(q), S (quaternion).
    pub factors: Vec<MatrixInfo>,
    /// M_W, their product.
    pub world_from_object: MatrixInfo,
}

/// Step II: the camera's view as matrices, which need nothing but the view.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewStep {
    /// Rz(−ρ), Rx(−β), Ry(−α), T(−c) (look-in-direction) or R_c, T(−c) (look-at).
    pub factors: Vec<MatrixInfo>,
    /// M_V, their product.
    pub view_from_world: MatrixInfo,
}

/// The text `f` builds, or nothing when no labels are wanted (the overflow search rebuilds the
/// matrices many times and reads only their numbers).
pub(super) fn text(labels: bool, f: impl FnOnce() -> String) -> String {
    if labels { f() } else { String::new() }
}

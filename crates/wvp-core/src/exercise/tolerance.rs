//! Tolerances: half a unit of the digit asked for, plus the error the rounded inputs carry.
//!
//! [`Approx`] is a row-major matrix (a vector is one column) with a bound on each entry's
//! error. Products propagate the bounds to first order and beyond (|a·b − a'·b'| ≤
//! |a|·e_b + e_a·|b| + e_a·e_b); an entry the student writes down is rounded to the decimals
//! asked, which adds half a unit of the last one unless the value is an integer (0 and 1 are
//! written exactly).

use super::cells::{is_integer, quaternion_cells};
use crate::quaternion::Quaternion;

/// The absolute floor of every tolerance, so that a value exactly half-way between two
/// roundings, or a key that is 0 up to floating-point noise, still passes.
pub(super) const FLOOR: f64 = 1e-9;

/// Half a unit of the `decimals`-th decimal: 0.005 for 2.
pub(super) fn half_unit(decimals: usize) -> f64 {
    0.5 * 10f64.powi(-i32::try_from(decimals).unwrap_or(12))
}

/// A matrix of values with an error bound on each entry.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Approx {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// The values, row by row.
    pub v: Vec<f64>,
    /// The bounds, row by row.
    pub e: Vec<f64>,
}

impl Approx {
    /// Exact values (the givens, which are shown as they are).
    pub(super) fn exact(rows: usize, cols: usize, v: Vec<f64>) -> Self {
        let e = vec![0.0; v.len()];
        Self { rows, cols, v, e }
    }

    /// Values the student writes down at `decimals` decimals.
    pub(super) fn written(rows: usize, cols: usize, v: Vec<f64>, decimals: usize) -> Self {
        Self::exact(rows, cols, v).then_written(decimals)
    }

    /// The same values, written down at `decimals` decimals: half a unit more on every entry
    /// that is not an integer.
    pub(super) fn then_written(mut self, decimals: usize) -> Self {
        let h = half_unit(decimals);
        for (e, v) in self.e.iter_mut().zip(&self.v) {
            if !is_integer(*v) {
                *e += h;
            }
        }
        self
    }

    /// The product `self · rhs`, or `None` when the shapes do not fit.
    pub(super) fn mul(&self, rhs: &Self) -> Option<Self> {
        if self.cols != rhs.rows {
            return None;
        }
        let (n, m, k) = (self.rows, rhs.cols, self.cols);
        let mut v = vec![0.0; n * m];
        let mut e = vec![0.0; n * m];
        for i in 0..n {
            for j in 0..m {
                for l in 0..k {
                    let (a, ea) = (self.v[i * k + l], self.e[i * k + l]);
                    let (b, eb) = (rhs.v[l * m + j], rhs.e[l * m + j]);
                    v[i * m + j] += a * b;
                    e[i * m + j] += a.abs() * eb + ea * b.abs() + ea * eb;
                }
            }
        }
        Some(Self {
            rows: n,
            cols: m,
            v,
            e,
        })
    }

    /// The product of a chain, left to right.
    pub(super) fn product(factors: &[Self]) -> Option<Self> {
        let (first, rest) = factors.split_first()?;
        rest.iter().try_fold(first.clone(), |acc, f| acc.mul(f))
    }

    /// The tolerance of an answer at `decimals` decimals: the carried bound, half a unit of
    /// the last decimal, and the floor.
    pub(super) fn tol(&self, decimals: usize) -> Vec<f64> {
        self.e
            .iter()
            .map(|e| e + half_unit(decimals) + FLOOR)
            .collect()
    }
}

/// The tolerance of `n` cells computed from exact inputs.
pub(super) fn plain(n: usize, decimals: usize) -> Vec<f64> {
    vec![half_unit(decimals) + FLOOR; n]
}

/// The error bound of the Hamilton product p · q, given bounds on p's and q's components.
pub(super) fn hamilton_bound(p: Quaternion, ep: [f64; 4], q: Quaternion, eq: [f64; 4]) -> [f64; 4] {
    let abs = |x: Quaternion| x.to_array().map(f64::abs);
    let (pa, qa) = (abs(p), abs(q));
    let plus = |x: [f64; 4], y: [f64; 4]| {
        // Each component of the product is a sum of four products; their magnitudes add.
        [
            x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3],
            x[0] * y[1] + x[1] * y[0] + x[2] * y[3] + x[3] * y[2],
            x[0] * y[2] + x[2] * y[0] + x[3] * y[1] + x[1] * y[3],
            x[0] * y[3] + x[3] * y[0] + x[1] * y[2] + x[2] * y[1],
        ]
    };
    let (a, b, c) = (plus(pa, eq), plus(ep, qa), plus(ep, eq));
    [0, 1, 2, 3].map(|i| a[i] + b[i] + c[i])
}

/// The bound of a quaternion written at `decimals` decimals.
pub(super) fn written_quaternion(q: Quaternion, decimals: usize) -> [f64; 4] {
    quaternion_cells(q).map(|v| {
        if is_integer(v) {
            0.0
        } else {
            half_unit(decimals)
        }
    })
}

/// The bound of x / w for bounds e_x, e_w (w > e_w); ∞ where w may be 0.
pub(super) fn quotient_bound(x: f64, ex: f64, w: f64, ew: f64) -> f64 {
    let low = w.abs() - ew;
    if low <= 0.0 {
        return f64::INFINITY;
    }
    (ex + (x / w).abs() * ew) / low
}

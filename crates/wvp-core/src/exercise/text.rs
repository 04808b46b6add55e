//! The numbers of statements, givens and solutions, written through [`crate::format`].

use crate::format::{FORMULA, Format, TABLE};
use crate::quaternion::Quaternion;

/// A number as a formula shows it: up to 4 decimals, `−2`, `0.87`.
pub(super) fn num(v: f64) -> String {
    FORMULA.format(v)
}

/// A number with exactly `decimals` decimals, as a table shows it.
pub(super) fn fixed(v: f64, decimals: usize) -> String {
    table(decimals).format(v)
}

fn table(decimals: usize) -> Format {
    TABLE.with_decimals(decimals)
}

/// An angle in degrees: "120°".
pub(super) fn deg(v: f64) -> String {
    format!("{}°", num(v))
}

/// A tuple: "(3, −1, −5)".
pub(super) fn tuple(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| num(*x)).collect();
    format!("({})", parts.join(", "))
}

/// A tuple at fixed decimals: "(0.50, −0.87)".
pub(super) fn tuple_fixed(v: &[f64], decimals: usize) -> String {
    let f = table(decimals);
    let parts: Vec<String> = v.iter().map(|x| f.format(*x)).collect();
    format!("({})", parts.join(", "))
}

/// A quaternion a + bi + cj + dk with signs folded in: "0.5 − 0.5i + 0j + 0.71k".
pub(super) fn quat(q: Quaternion, decimals: Option<usize>) -> String {
    let f = |v: f64| match decimals {
        Some(d) => fixed(v, d),
        None => num(v),
    };
    let term = |v: f64, unit: &str| {
        if v < 0.0 {
            format!(" − {}{unit}", f(-v))
        } else {
            format!(" + {}{unit}", f(v))
        }
    };
    format!(
        "{}{}{}{}",
        f(q.a),
        term(q.b, "i"),
        term(q.c, "j"),
        term(q.d, "k")
    )
}

/// A matrix row by row, one line per row, columns aligned: "[ 1.00  0.00 ]".
pub(super) fn matrix(cells: &[f64], cols: usize, decimals: usize) -> String {
    let f = table(decimals);
    let texts: Vec<String> = cells.iter().map(|v| f.format(*v)).collect();
    let width = texts.iter().map(|t| t.chars().count()).max().unwrap_or(0);
    texts
        .chunks(cols.max(1))
        .map(|row| {
            let cells: Vec<String> = row.iter().map(|t| format!("{t:>width$}")).collect();
            format!("[ {} ]", cells.join("  "))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

//! The Quaternions tab as text: its inputs, the algebra of q1 and q2, the products of the
//! basis, the rotation from axis and angle (q · v · q* beside R(q) · v, R(q) correct and as
//! the slide prints it) and slerp against matrix lerp at the current t, with the messages the
//! tab shows where a result is undefined. The values are the core's (the same calls the tab
//! makes), rounded as the tab rounds them (at least 3 decimals).

use wasm_bindgen::prelude::JsValue;
use wvp_app::AppState;
use wvp_app::format::{Digits, num, quaternion, short_in, tuple};
use wvp_app::panels::quaternions::{axis_angle, slerp};
use wvp_core::glam::{DMat3, DVec3};
use wvp_core::quaternion::Basis;
use wvp_core::views::{arcs, describe};
use wvp_core::{MathError, Quaternion, steps};

use super::html::{self, Row};

/// A 3 × 3 matrix's displayed values, row by row.
fn m3(m: DMat3, p: Digits) -> Vec<Vec<String>> {
    (0..3)
        .map(|r| (0..3).map(|c| num(m.col(c)[r], p)).collect())
        .collect()
}

/// Writes the tab into `c`.
///
/// # Errors
/// When the document refuses an element.
pub fn render(c: &web_sys::Element, state: &AppState, digits: Digits) -> Result<(), JsValue> {
    let s = &state.quaternions;
    let p = digits.at_least(3);
    let v = |x: f64| short_in(x, digits.decimal);
    let mut rows = Vec::new();
    for (name, q) in [("q1", s.q1), ("q2", s.q2)] {
        for (part, x) in [("a", q.a), ("b", q.b), ("c", q.c), ("d", q.d)] {
            rows.push(Row::pair(format!("{name} {part}"), v(x)));
        }
    }
    rows.push(Row::pair("Scalar s", v(s.scalar)));
    rows.push(Row::pair("Exponent α", v(s.alpha)));
    for (name, x) in ["x", "y", "z"].iter().zip(s.axis) {
        rows.push(Row::pair(format!("Axis {name}"), v(x)));
    }
    rows.push(Row::pair("Angle", format!("{}°", v(s.angle_deg))));
    for (name, x) in ["vx", "vy", "vz"].iter().zip(s.vector) {
        rows.push(Row::pair(format!("Vector v {name}"), v(x)));
    }
    for (end, angles) in [("Start q₀", s.slerp_from_deg), ("End q₁", s.slerp_to_deg)] {
        for (name, x) in ["yaw", "pitch", "roll"].iter().zip(angles) {
            rows.push(Row::pair(format!("{end} {name}"), format!("{}°", v(x))));
        }
    }
    rows.push(Row::pair("t", num(state.views.slerp_t, p.with(3))));
    html::inputs(c, "The tab's inputs", &rows)?;

    let mut errors = Vec::new();
    algebra(c, s.q1, s.q2, (s.scalar, s.alpha), p, &mut errors)?;
    basis(c)?;
    let mut described = Vec::new();
    rotation(c, s, p, &mut errors, &mut described)?;
    interpolation(c, state, p, &mut errors, &mut described)?;
    html::views(c, &described)?;
    html::errors(c, &errors)
}

/// A result's text, or "undefined (see Errors)" with its message kept, as the tab does.
fn cell(r: Result<String, MathError>, label: &str, errors: &mut Vec<String>) -> String {
    r.unwrap_or_else(|e| {
        errors.push(format!("{label}: {e}"));
        "undefined (see Errors)".into()
    })
}

fn algebra(
    c: &web_sys::Element,
    q1: Quaternion,
    q2: Quaternion,
    (scalar, alpha): (f64, f64),
    p: Digits,
    errors: &mut Vec<String>,
) -> Result<(), JsValue> {
    let s = html::section(c, 2, "Quaternion algebra")?;
    html::para(
        &s,
        None,
        "q = a + ib + jc + kd, with i² = j² = k² = ijk = −1",
    )?;
    let q = |r: Result<Quaternion, MathError>| r.map(|q| quaternion(q, p));
    let results: [(&str, Result<String, MathError>); 11] = [
        ("q1 + q2", q(Ok(q1 + q2))),
        ("s · q1", q(Ok(q1.scale(scalar)))),
        ("q1 · q2", q(Ok(q1 * q2))),
        ("q2 · q1 (not commutative)", q(Ok(q2 * q1))),
        ("‖q1‖", Ok(num(q1.norm(), p))),
        (
            "phase θ of q1",
            q1.phase()
                .map(|t| format!("{} rad = {}°", num(t, p), num(t.to_degrees(), p))),
        ),
        ("q1^α", q(q1.powf(alpha))),
        ("conjugate q1*", q(Ok(q1.conjugate()))),
        ("inverse q1⁻¹", q(q1.try_inverse())),
        ("normalize(q1)", q(q1.try_normalize())),
        ("dot(q1, q2)", Ok(num(q1.dot(q2), p))),
    ];
    let rows: Vec<Row> = results
        .into_iter()
        .map(|(label, r)| Row::pair(label, cell(r, label, errors)))
        .collect();
    html::table(&s, "Results for q1 and q2", &["Operation", "Result"], &rows)?;
    Ok(())
}

fn basis(c: &web_sys::Element) -> Result<(), JsValue> {
    let s = html::section(c, 2, "Products of the basis")?;
    let mut columns = vec!["·"];
    columns.extend(Basis::ALL.iter().map(|b| b.symbol()));
    let rows: Vec<Row> = Basis::ALL
        .iter()
        .map(|a| Row {
            head: a.symbol().into(),
            cells: Basis::ALL
                .iter()
                .map(|b| {
                    let (sign, c) = a.product(*b);
                    let sign = if sign < 0 { "−" } else { "" };
                    format!("{sign}{}", c.symbol())
                })
                .collect(),
        })
        .collect();
    html::table(
        &s,
        "Row times column: the row's unit on the left",
        &columns,
        &rows,
    )?;
    Ok(())
}

fn rotation(
    c: &web_sys::Element,
    s: &wvp_app::panels::quaternions::State,
    p: Digits,
    errors: &mut Vec<String>,
    described: &mut Vec<(&'static str, String)>,
) -> Result<(), JsValue> {
    let sec = html::section(c, 2, "Rotation from axis and angle")?;
    let aa = match steps::axis_angle(DVec3::from_array(s.axis), s.angle_deg.to_radians()) {
        Ok(aa) => aa,
        Err(e) => {
            errors.push(e.to_string());
            html::para(&sec, Some("text-view-note"), "No rotation: see Errors")?;
            return Ok(());
        }
    };
    if aa.normalized() {
        html::para(
            &sec,
            None,
            &format!(
                "The axis {} has length {}: the formula needs a unit vector, so it is divided \
                 by its length, v = {}",
                tuple(&aa.axis.to_array(), p),
                num(aa.length, p),
                tuple(&aa.unit_axis.to_array(), p)
            ),
        )?;
    }
    let q = aa.q;
    html::para(
        &sec,
        None,
        &format!(
            "q = cos(θ/2) + sin(θ/2)(ix + jy + kz) = {} + {}·({}) = {}",
            num(aa.cos_half, p),
            num(aa.sin_half, p),
            tuple(&aa.unit_axis.to_array(), p),
            quaternion(q, p)
        ),
    )?;
    let v = DVec3::from_array(s.vector);
    match arcs::axis_angle(q, v, 64) {
        Ok(picture) => described.push((
            axis_angle::VIEW_NAME,
            describe::axis_angle(&picture, &describe::words(p.decimal)),
        )),
        Err(e) => errors.push(e.to_string()),
    }
    match steps::sandwich(q, v) {
        Err(e) => errors.push(e.to_string()),
        Ok(sw) => {
            let rows = [
                Row::pair("p = 0 + v", quaternion(sw.p, p)),
                Row::pair("q · p", quaternion(sw.qp, p)),
                Row::pair("q*", quaternion(sw.q_conjugate, p)),
                Row::pair("q · p · q*", quaternion(sw.qpq, p)),
                Row::pair("v' (vector part)", tuple(&sw.rotated.to_array(), p)),
                Row::pair("R(q) · v", tuple(&sw.by_matrix.to_array(), p)),
            ];
            html::table(
                &sec,
                "The sandwich product q · v · q*",
                &["Step", "Value"],
                &rows,
            )?;
            html::para(
                &sec,
                None,
                &format!(
                    "q·v·q* and R(q)·v agree to {}",
                    num(sw.difference(), p.with(15))
                ),
            )?;
        }
    }
    html::matrix(
        &sec,
        "R(q), column vectors (correct)",
        true,
        &m3(q.to_mat3(), p),
    )?;
    html::matrix(
        &sec,
        "R(q) as the slide prints it",
        true,
        &m3(q.to_mat3_as_printed(), p),
    )?;
    html::para(
        &sec,
        None,
        &format!(
            "as printed · v = {}",
            tuple(&q.rotate_as_printed(v).to_array(), p)
        ),
    )?;
    if let (Ok(a), Ok(b)) = (s.q1.try_normalize(), s.q2.try_normalize()) {
        html::para(
            &sec,
            None,
            &format!(
                "M1·M2 ⇔ q1·q2: the largest difference between R(q1·q2) and R(q1)·R(q2) for \
                 the normalized q1, q2 above is {}",
                num(a.composition_error(b), p.with(12))
            ),
        )?;
    }
    Ok(())
}

fn interpolation(
    c: &web_sys::Element,
    state: &AppState,
    p: Digits,
    errors: &mut Vec<String>,
    described: &mut Vec<(&'static str, String)>,
) -> Result<(), JsValue> {
    let s = &state.quaternions;
    let sec = html::section(c, 2, "Slerp versus matrix lerp")?;
    html::para(
        &sec,
        None,
        "Between two orientations, slerp turns at a steady rate and stays a rotation; averaging \
         the two matrices entry by entry does not",
    )?;
    let t = state.views.slerp_t;
    let blend = slerp::interpolation(s.slerp_from_deg, s.slerp_to_deg).and_then(|i| i.at(t));
    let b = match blend {
        Ok(b) => b,
        Err(e) => {
            errors.push(e.to_string());
            return Ok(());
        }
    };
    let words = describe::words(p.decimal);
    described.push((slerp::VIEW_NAMES[0], describe::slerp(&b, &words)));
    described.push((slerp::VIEW_NAMES[1], describe::matrix_lerp(&b, &words)));
    let [x, y, z] = b.lerp_axis_lengths;
    let rows = [
        Row::pair("t", num(t, p.with(3))),
        Row::pair("Slerp q(t)", quaternion(b.slerp, p)),
        Row::pair("Slerp |q(t)|", num(b.slerp.norm(), p)),
        Row::pair("Slerp det R", num(b.slerp_matrix.determinant(), p)),
        Row::pair("Matrix lerp det", num(b.lerp_determinant, p)),
        Row::pair(
            "Matrix lerp axis lengths",
            [x, y, z].map(|v| num(v, p)).join(p.list_separator()),
        ),
        Row::pair(
            "Matrix lerp: largest |cos| between two axes (0 when perpendicular)",
            num(b.lerp_skew, p),
        ),
    ];
    html::table(
        &sec,
        "Slerp and matrix lerp at t",
        &["Quantity", "Value"],
        &rows,
    )?;
    html::matrix(
        &sec,
        "Slerp: R(q(t)), always a rotation",
        true,
        &m3(b.slerp_matrix, p),
    )?;
    html::matrix(
        &sec,
        "Matrix lerp: (1 − t) · R₀ + t · R₁",
        true,
        &m3(b.lerp_matrix, p),
    )?;
    Ok(())
}

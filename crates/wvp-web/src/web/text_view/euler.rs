//! The Euler angles tab as text: the angles and Δq, each ring set's lock in the tab's words,
//! R, q (the course's, the slide's expanded formula, GLM's), the angles back from the matrix
//! (both solutions, or the gimbal lock), and the two copies stepped in world and local space.

use wasm_bindgen::prelude::JsValue;
use wvp_app::AppState;
use wvp_app::format::{Digits, num, quaternion, short_in, tuple};
use wvp_app::panels::euler::motion as motion_panel;
use wvp_app::panels::euler::{Extracted, gimbal};
use wvp_core::glam::DVec3;
use wvp_core::views::gimbal::Gimbal;
use wvp_core::views::motion::MotionPair;
use wvp_core::views::{EulerOrder, describe};
use wvp_core::{EulerAngles, glm};

use super::html::{self, Row};

/// Below this angle between the outer and inner axes (radians) the tab says "Gimbal lock"
/// rather than "Nearly locked" (the gimbal panel's threshold).
const LOCKED: f64 = 1e-9;

fn degs(a: EulerAngles, p: Digits) -> String {
    let [y, x, z] = a.to_degrees();
    format!(
        "yaw {}°, pitch {}°, roll {}°",
        num(y, p),
        num(x, p),
        num(z, p)
    )
}

/// Writes the tab into `c`.
///
/// # Errors
/// When the document refuses an element.
pub fn render(c: &web_sys::Element, state: &AppState, digits: Digits) -> Result<(), JsValue> {
    let s = &state.euler;
    let p = digits.at_least(2);
    let v = |x: f64| format!("{}°", short_in(x, digits.decimal));
    let [yaw, pitch, roll] = s.angles_deg;
    let axis = ["x", "y", "z"].get(s.delta_axis).copied().unwrap_or("?");
    let glm_rings = state.views.glm_rings;
    let rows = [
        Row::pair("Yaw", v(yaw)),
        Row::pair("Pitch", v(pitch)),
        Row::pair("Roll", v(roll)),
        Row::pair("GLM's ring set shown", if glm_rings { "yes" } else { "no" }),
        Row::pair("Δq axis", axis),
        Row::pair("Δ angle", v(s.delta_deg)),
    ];
    html::inputs(c, "The tab's inputs", &rows)?;

    let mut errors = Vec::new();
    let e = EulerAngles::from_degrees(yaw, pitch, roll);
    if let Err(err) = e.check_finite() {
        errors.push(err.to_string());
        return html::errors(c, &errors);
    }
    let mut described = Vec::new();
    rings(c, e, glm_rings, p, &mut errors, &mut described)?;
    numbers(c, e, p, &mut errors)?;
    motion(c, state, e, p, &mut errors, &mut described)?;
    html::views(c, &described)?;
    html::errors(c, &errors)
}

/// Each ring set's lock measure, in the gimbal panel's words.
fn rings(
    c: &web_sys::Element,
    e: EulerAngles,
    glm_rings: bool,
    p: Digits,
    errors: &mut Vec<String>,
    described: &mut Vec<(&'static str, String)>,
) -> Result<(), JsValue> {
    let sec = html::section(c, 2, "Euler angles: R = Ry(yaw) · Rx(pitch) · Rz(roll)")?;
    let orders: &[EulerOrder] = if glm_rings {
        &EulerOrder::ALL
    } else {
        &EulerOrder::ALL[..1]
    };
    for order in orders {
        match gimbal::rings(*order, e) {
            Ok(g) => {
                let text = lock_status(&g, p);
                let class = g.lock.locked.then_some("text-view-lock");
                html::para(&sec, class, &format!("{}: {text}", order.formula()))?;
                let words = describe::words(p.decimal);
                described.push((gimbal::view_name(*order), describe::gimbal(&g, &words)));
            }
            Err(err) => errors.push(err.to_string()),
        }
    }
    Ok(())
}

/// The lock in words, as the gimbal panel says it under the rings.
fn lock_status(g: &Gimbal, p: Digits) -> String {
    let [outer, middle, inner] = g.order.angle_names();
    let lock = g.lock;
    let at = num(lock.lock_at.to_degrees(), p.with(0));
    let apart = lock.axis_angle.to_degrees();
    if lock.axis_angle <= LOCKED {
        let sign = if lock.sign > 0.0 { "+" } else { "−" };
        format!(
            "Gimbal lock: at {middle} = {at}° the {outer} and {inner} rings are coplanar, so one \
             degree of freedom is lost: turning either does the same. Only {outer} {sign} \
             {inner} = {}° is determined",
            num(lock.combined.to_degrees(), p)
        )
    } else if lock.locked {
        format!(
            "Nearly locked: the {outer} and {inner} axes are {}° from parallel (coplanar rings \
             at {middle} = {at}°)",
            num(apart, p)
        )
    } else {
        format!(
            "The {outer} and {inner} axes are {}° from parallel; they lock at {middle} = ±90°",
            num(apart, p)
        )
    }
}

fn m3(m: wvp_core::glam::DMat3, p: Digits) -> Vec<Vec<String>> {
    (0..3)
        .map(|r| (0..3).map(|c| num(m.col(c)[r], p)).collect())
        .collect()
}

/// R, q and GLM's quaternion; the angles back from the matrix.
fn numbers(
    c: &web_sys::Element,
    e: EulerAngles,
    p: Digits,
    errors: &mut Vec<String>,
) -> Result<(), JsValue> {
    let sec = html::section(c, 2, "R and q")?;
    html::matrix(
        &sec,
        "R = Ry(yaw) · Rx(pitch) · Rz(roll)",
        true,
        &m3(e.to_mat3(), p),
    )?;
    let q = e.to_quaternion();
    let printed = e.to_quaternion_as_printed();
    let g = glm::quat_from_euler_vec3(e.pitch, e.yaw, e.roll);
    let rows = [
        Row::pair("q = qy · qx · qz (correct)", quaternion(q, p.more(2))),
        Row::pair(
            "slide's expanded formula",
            format!(
                "{} (norm {})",
                quaternion(printed, p.more(2)),
                num(printed.norm(), p.more(2))
            ),
        ),
        Row::pair(
            "glm::quat(vec3(pitch, yaw, roll))",
            format!("{} = qz · qy · qx", quaternion(g, p.more(2))),
        ),
    ];
    html::table(
        &sec,
        "The quaternion of the angles",
        &["Formula", "q"],
        &rows,
    )?;

    let sec = html::section(c, 2, "Angles back from the matrix")?;
    let mut lines = Vec::new();
    for line in wvp_app::panels::euler::extraction_lines(e, p) {
        match line {
            Extracted::Line(text) | Extracted::Lock(text) => lines.push(text),
            Extracted::Error(text) => errors.push(text),
        }
    }
    html::list(&sec, &lines)
}

/// The two copies: Δq, the steps taken, and each copy's q, angles and axis.
fn motion(
    c: &web_sys::Element,
    state: &AppState,
    e: EulerAngles,
    p: Digits,
    errors: &mut Vec<String>,
    described: &mut Vec<(&'static str, String)>,
) -> Result<(), JsValue> {
    let s = &state.euler;
    let sec = html::section(c, 2, "World space q' = Δq · q, local space q' = q · Δq")?;
    let axis = [DVec3::X, DVec3::Y, DVec3::Z]
        .get(s.delta_axis)
        .copied()
        .unwrap_or(DVec3::Y);
    let mut pair = match MotionPair::new(e.to_quaternion(), axis, s.delta_deg.to_radians()) {
        Ok(pair) => pair,
        Err(err) => {
            errors.push(format!("Δq cannot be built: {err}"));
            return Ok(());
        }
    };
    (pair.world, pair.local, pair.steps) = (s.world, s.local, s.steps);
    described.push((
        motion_panel::VIEW_NAME,
        describe::motion(&pair, &describe::words(p.decimal)),
    ));
    html::para(&sec, None, &format!("Δq = {}", quaternion(pair.delta, 4)))?;
    let plural = if pair.steps == 1 { "" } else { "s" };
    html::para(&sec, None, &format!("{} step{plural} of Δq", pair.steps))?;
    let rows: Vec<Row> = pair
        .states()
        .iter()
        .map(|st| {
            let title = match st.space {
                wvp_core::incremental::Space::World => "World space: q ← Δq · q",
                wvp_core::incremental::Space::Local => "Local space: q ← q · Δq",
            };
            let angles = match &st.euler {
                Ok(x) => degs(x.primary(), p),
                Err(err) => {
                    errors.push(err.to_string());
                    "undefined (see Errors)".into()
                }
            };
            Row {
                head: title.into(),
                cells: vec![
                    quaternion(st.q, p.more(2)),
                    angles,
                    tuple(&st.rotation_axis.to_array(), p),
                ],
            }
        })
        .collect();
    html::table(
        &sec,
        "The two copies after the steps",
        &["Copy", "q", "Angles", "Turns about (world coordinates)"],
        &rows,
    )?;
    if let Some(problem) = &s.problem {
        errors.push(problem.clone());
    }
    Ok(())
}

//! Each 3D view in words, from the same data the view draws: the text alternative a screen
//! reader gives for the picture (WCAG 1.1.1), recomputed whenever the data changes.
//!
//! | describer | view | from |
//! |---|---|---|
//! | [`observer`] | the observer (world, camera, view volume) | [`ObserverScene`], the trace's vertices |
//! | [`camera_image`] | the camera image with Step V's pixels | the trace's vertices and screen |
//! | [`pixels`] | the stage table's closest pixels (an edit's announcement) | the trace's vertices |
//! | [`gimbal`] | the nested Euler rings | [`Gimbal`] |
//! | [`motion`] | world- versus local-space steps | [`MotionPair`] |
//! | [`axis_angle`] | q · v · q* as axis and angle | [`AxisAngle`] |
//! | [`slerp`], [`matrix_lerp`] | slerp versus matrix lerp | [`Blend`] |
//!
//! Numbers are written by one [`Format`], usually [`words`] with the page's decimal separator;
//! the values of a tuple are separated by `, ` with the point and by `; ` with the comma, as
//! everywhere on the page. Angles are in degrees.

use glam::DVec3;

use super::arcs::{AxisAngle, Blend};
use super::gimbal::Gimbal;
use super::morph::PipelineSpace;
use super::motion::MotionPair;
use super::observer::ObserverScene;
use crate::format::{FORMULA, Format, Separator};
use crate::incremental::Space;
use crate::pipeline::{Trace, VertexTrace};
use crate::quaternion::Quaternion;
use crate::scene::PixelY;

/// How a description writes its numbers: up to 2 decimals (trailing zeros dropped), a real
/// minus sign, no negative zero, and `decimal` as the decimal separator (`−0.61`, `0,5`).
#[must_use]
pub const fn words(decimal: Separator) -> Format {
    Format { decimal, ..FORMULA }.with_decimals(2)
}

/// What separates the values of a tuple: `, `, or `; ` where the comma is the decimal separator.
const fn list_separator(f: &Format) -> &'static str {
    match f.decimal {
        Separator::Point => ", ",
        Separator::Comma => "; ",
    }
}

/// `(x, y, z)` in `f`.
fn tuple(values: &[f64], f: &Format) -> String {
    let parts: Vec<String> = values.iter().map(|v| f.format(*v)).collect();
    format!("({})", parts.join(list_separator(f)))
}

fn vec3(v: DVec3, f: &Format) -> String {
    tuple(&v.to_array(), f)
}

fn degrees(radians: f64, f: &Format) -> String {
    format!("{}°", f.format(radians.to_degrees()))
}

/// `a + bi + cj + dk`, the order the page writes a quaternion in, each coefficient in `f`.
fn quaternion(q: Quaternion, f: &Format) -> String {
    let mut s = f.format(q.a);
    for (v, unit) in [(q.b, "i"), (q.c, "j"), (q.d, "k")] {
        let text = f.format(v.abs());
        // "−0" is never written (the format has no negative zero), so the sign follows the text.
        let minus = v < 0.0 && text.chars().any(|c| c.is_ascii_digit() && c != '0');
        s.push_str(if minus { " − " } else { " + " });
        s.push_str(&text);
        s.push_str(unit);
    }
    s
}

/// "A", "A and B", "A, B and C".
fn and_list<S: AsRef<str>>(items: &[S]) -> String {
    match items {
        [] => String::new(),
        [one] => one.as_ref().to_string(),
        [init @ .., last] => {
            let init: Vec<&str> = init.iter().map(AsRef::as_ref).collect();
            format!("{} and {}", init.join(", "), last.as_ref())
        }
    }
}

/// Where a vertex that is not inside the view volume is, in words: "outside the right plane",
/// "outside the left and top planes", "behind the camera", "without normalized coordinates".
fn not_inside(v: &VertexTrace) -> String {
    if v.behind_camera {
        return "behind the camera".into();
    }
    let planes: Vec<&str> = v.outside.iter().map(|p| p.name()).collect();
    match planes.len() {
        0 => "without normalized coordinates".into(),
        1 => format!("outside the {} plane", planes[0]),
        _ => format!("outside the {} planes", and_list(&planes)),
    }
}

/// The vertices not inside the view volume, grouped by where they are, in their order:
/// `[("outside the far plane", ["B", "C"]), ("behind the camera", ["D"])]`.
fn groups(vertices: &[VertexTrace]) -> Vec<(String, Vec<&str>)> {
    let mut groups: Vec<(String, Vec<&str>)> = Vec::new();
    for v in vertices.iter().filter(|v| !v.inside) {
        let reason = not_inside(v);
        match groups.iter_mut().find(|(r, _)| *r == reason) {
            Some((_, names)) => names.push(&v.name),
            None => groups.push((reason, vec![&v.name])),
        }
    }
    groups
}

/// Which vertices of the ship are in the view volume: "the ship is inside the view volume",
/// "… except vertex D, outside the right plane", "… except vertices B and C, outside the far
/// plane", or, with several reasons, each group's in parentheses.
#[must_use]
pub fn containment(vertices: &[VertexTrace]) -> String {
    if vertices.is_empty() {
        return "the ship has no vertices".into();
    }
    let groups = groups(vertices);
    let out: usize = groups.iter().map(|(_, names)| names.len()).sum();
    let which = match groups.as_slice() {
        [] => return "the ship is inside the view volume".into(),
        [(reason, names)] if names.len() == 1 => format!("vertex {}, {reason}", names[0]),
        [(reason, names)] => format!("vertices {}, {reason}", and_list(names)),
        _ => {
            let parts: Vec<String> = groups
                .iter()
                .map(|(reason, names)| format!("{} ({reason})", and_list(names)))
                .collect();
            format!("vertices {}", and_list(&parts))
        }
    };
    if out == vertices.len() {
        format!("no vertex of the ship is inside the view volume: {which}")
    } else {
        format!("the ship is inside the view volume except {which}")
    }
}

/// The observer view: where the camera is and looks, which space the journey shows, and which
/// vertices are outside the view volume, e.g. "Observer, world space: the camera at (0, 3, 0)
/// looks along (−0.61, −0.5, −0.61); the ship is inside the view volume".
///
/// The eye and the view direction are the observer's own ([`ObserverScene::eye`], −z of
/// [`ObserverScene::world_from_camera`]): what the view draws as the camera.
#[must_use]
pub fn observer(
    scene: &ObserverScene,
    vertices: &[VertexTrace],
    space: PipelineSpace,
    f: &Format,
) -> String {
    let forward = (-scene.world_from_camera.z_axis.truncate()).normalize_or_zero();
    let space = match space {
        PipelineSpace::Ndc => "NDC".to_string(),
        other => other.label().to_lowercase(),
    };
    format!(
        "Observer, {space} space: the camera at {} looks along {}; {}",
        vec3(scene.eye, f),
        vec3(forward, f),
        containment(vertices)
    )
}

/// The closest pixel of every vertex in `y`'s convention, as the stage table shows them:
/// "A (343, 275), B (601, 333), …"; a vertex without one is "C (no pixel)".
#[must_use]
pub fn pixels(vertices: &[VertexTrace], y: PixelY) -> String {
    let parts: Vec<String> = vertices
        .iter()
        .map(|v| match v.pixel_rounded(y) {
            Some([x, y]) => format!("{} ({x}, {y})", v.name),
            None => format!("{} (no pixel)", v.name),
        })
        .collect();
    parts.join(", ")
}

/// Whether a pixel is one of the screen's.
fn on_screen([x, y]: [i64; 2], s: crate::scene::Screen) -> bool {
    (0..i64::from(s.width)).contains(&x) && (0..i64::from(s.height)).contains(&y)
}

/// The camera image: the screen's size and convention, each vertex's pixel, and which are off
/// the picture, e.g. "Camera image, 960 × 540 pixels, y down: A at (343, 275), …; the ship is
/// inside the view volume".
#[must_use]
pub fn camera_image(trace: &Trace, vertices: &[VertexTrace]) -> String {
    let s = trace.screen;
    let convention = match s.pixel_y {
        PixelY::Down => "y down",
        PixelY::Up => "y up",
    };
    let at: Vec<String> = vertices
        .iter()
        .map(|v| match v.pixel_rounded(s.pixel_y) {
            Some([x, y]) if on_screen([x, y], s) => format!("{} at ({x}, {y})", v.name),
            Some([x, y]) => format!("{} at ({x}, {y}), off the screen", v.name),
            None => format!("{} not drawn ({})", v.name, not_inside(v)),
        })
        .collect();
    format!(
        "Camera image, {} × {} pixels, {convention}: {}; {}",
        s.width,
        s.height,
        at.join(", "),
        containment(vertices)
    )
}

/// The gimbal rings: the order, the angles and how near the lock they are, e.g. "Gimbal rings,
/// R = Ry(yaw) · Rx(pitch) · Rz(roll): yaw 30°, pitch 0°, roll 0°; the yaw and roll axes are
/// 90° from parallel" or, at the lock, "… gimbal lock: the yaw and roll rings are coplanar,
/// only yaw − roll = 30° is determined".
#[must_use]
pub fn gimbal(g: &Gimbal, f: &Format) -> String {
    let names = g.order.angle_names();
    let values = g.order.ring_angles(g.angles);
    let angles: Vec<String> = names
        .iter()
        .zip(values)
        .map(|(n, v)| format!("{n} {}", degrees(v, f)))
        .collect();
    let [outer, _, inner] = names;
    let lock = g.lock;
    let state = if f.format(lock.axis_angle.to_degrees()) == f.format(0.0) {
        let sign = if lock.sign > 0.0 { "+" } else { "−" };
        format!(
            "gimbal lock: the {outer} and {inner} rings are coplanar, only {outer} {sign} {inner} \
             = {} is determined",
            degrees(lock.combined, f)
        )
    } else if lock.locked {
        format!(
            "nearly locked: the {outer} and {inner} axes are {} from parallel",
            degrees(lock.axis_angle, f)
        )
    } else {
        format!(
            "the {outer} and {inner} axes are {} from parallel",
            degrees(lock.axis_angle, f)
        )
    };
    format!(
        "Gimbal rings, R = {}: {}; {state}",
        g.order.formula(),
        angles.join(", ")
    )
}

/// The two copies stepped by Δq: how many steps, Δq, and each copy's orientation and the axis it
/// turns about, e.g. "World and local steps: 3 steps of Δq = 6° about (0, 1, 0); world copy
/// (Δq · q) 0.97 + …, turning about (0, 1, 0); local copy (q · Δq) …".
#[must_use]
pub fn motion(pair: &MotionPair, f: &Format) -> String {
    let states = pair.states();
    let copies: Vec<String> = states
        .iter()
        .map(|s| {
            let (name, formula) = match s.space {
                Space::World => ("world copy", "Δq · q"),
                Space::Local => ("local copy", "q · Δq"),
            };
            format!(
                "{name} ({formula}) q = {}, turning about {}",
                quaternion(s.q, f),
                vec3(s.rotation_axis, f)
            )
        })
        .collect();
    let steps = match pair.steps {
        1 => "1 step".to_string(),
        n => format!("{n} steps"),
    };
    format!(
        "World and local steps: {steps} of Δq = {} about {}; {}",
        degrees(pair.angle, f),
        vec3(pair.axis, f),
        copies.join("; ")
    )
}

/// The axis-angle picture: q as an angle about an axis, and where v goes, e.g. "Axis-angle
/// picture: q = 0.71 + 0i + 0j + 0.71k turns by 90° about (0, 0, 1); v = (1, 0, 0) goes to
/// (0, 1, 0)".
#[must_use]
pub fn axis_angle(a: &AxisAngle, f: &Format) -> String {
    let turn = match a.axis {
        Some(axis) => format!("turns by {} about {}", degrees(a.angle, f), vec3(axis, f)),
        None => "turns by 0°: it has no axis".into(),
    };
    format!(
        "Axis-angle picture: q = {} {turn}; v = {} goes to {}",
        quaternion(a.q, f),
        vec3(a.v, f),
        vec3(a.image, f)
    )
}

/// The slerp side of the comparison: t and the slerped rotation, always a rotation.
#[must_use]
pub fn slerp(b: &Blend, f: &Format) -> String {
    format!(
        "Slerp at t = {}: q(t) = {}, a rotation: its frame keeps unit, perpendicular axes",
        f.format(b.t),
        quaternion(b.slerp, f)
    )
}

/// The matrix-lerp side: t and how far the lerped matrix is from a rotation (determinant, the
/// lengths of its axes, their skew).
#[must_use]
pub fn matrix_lerp(b: &Blend, f: &Format) -> String {
    let rotation = f.format(b.lerp_determinant) == f.format(1.0)
        && b.lerp_axis_lengths
            .iter()
            .all(|l| f.format(*l) == f.format(1.0))
        && f.format(b.lerp_skew) == f.format(0.0);
    let verdict = if rotation {
        "a rotation here"
    } else {
        "not a rotation"
    };
    format!(
        "Matrix lerp at t = {}: {verdict}: determinant {}, axis lengths {}, largest |cos| between \
         axes {}",
        f.format(b.t),
        f.format(b.lerp_determinant),
        tuple(&b.lerp_axis_lengths, f),
        f.format(b.lerp_skew)
    )
}

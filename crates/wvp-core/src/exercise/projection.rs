//! Step III: the projection matrix M_P, perspective or parallel, in either depth range.

use super::cells::{is_integer, mat4_cells};
use super::mistake::Mistake;
use super::pipeline::{D, M4, transposed};
use super::question::Given;
use super::rng::Rng;
use super::scenes::{self, Traced};
use super::spec::{Expected, Variant, given, numbers, part, step};
use super::text::{deg, matrix, num};
use super::tolerance::{half_unit, plain};
use super::topic::Topic;
use crate::projection::{DepthRange, parallel, perspective_deg};
use crate::scene::Projection;

/// M_P with its two scale entries (rows 1 and 2 of the diagonal) recomputed for another
/// tan(fovy/2): what a wrong angle gives.
fn with_half_tan(key: &[f64], aspect: f64, t: f64) -> Option<Vec<f64>> {
    let mut m = key.to_vec();
    let (sx, sy) = (1.0 / (aspect * t), 1.0 / t);
    if !sx.is_finite() || !sy.is_finite() {
        return None;
    }
    *m.get_mut(0)? = sx;
    *m.get_mut(5)? = sy;
    Some(m)
}

/// The givens both kinds of projection have: aspect, near, far and the depth range.
fn shared_givens(aspect: f64, near: f64, far: f64, depth: DepthRange) -> [Given; 4] {
    [
        given("aspect", "Aspect a", num(aspect), vec![aspect]),
        given("near", "Near n", num(near), vec![near]),
        given("far", "Far f", num(far), vec![far]),
        given(
            "depth",
            "Depth range",
            depth.label().to_string(),
            Vec::new(),
        ),
    ]
}

/// Step III: the projection matrix, perspective or parallel, in the variant's depth range.
pub(super) fn projection(seed: u64) -> Variant {
    let topic = Topic::Projection;
    let mut rng = Rng::new(seed, topic.salt());
    let Some(Traced { scene, trace }) = scenes::traced(&mut rng, |_| true) else {
        return Variant::unavailable(topic, seed);
    };
    let depth = scene.camera.depth;
    let other = match depth {
        DepthRange::NegativeOneToOne => DepthRange::ZeroToOne,
        DepthRange::ZeroToOne => DepthRange::NegativeOneToOne,
    };
    let mp = trace.matrices.clip_from_view.matrix;
    let key = mat4_cells(mp);
    let mut tol = plain(16, D);
    let mut mistakes = vec![(Mistake::Transposed, transposed(mp))];
    let (statement, givens, how) = match scene.camera.projection {
        Projection::Perspective {
            fov_y_deg,
            aspect,
            near,
            far,
        } => {
            if let Ok(m) = perspective_deg(fov_y_deg, aspect, near, far, other) {
                mistakes.push((Mistake::DepthRange, mat4_cells(m)));
            }
            let half = (fov_y_deg / 2.0).to_radians();
            if let Some(m) = with_half_tan(&key, aspect, (fov_y_deg / 2.0).tan()) {
                mistakes.push((Mistake::DegreesForRadians, m));
            }
            if let Some(m) = with_half_tan(&key, aspect, (2.0 * half).tan()) {
                mistakes.push((Mistake::FullAngle, m));
            }
            // tan(fovy/2) written at D decimals carries into 1/(a·t) and 1/t.
            let t = half.tan();
            let et = if is_integer(t) { 0.0 } else { half_unit(D) };
            let carried = |scale: f64| {
                let low = t - et;
                if low > 0.0 {
                    et / (scale * low * t)
                } else {
                    0.0
                }
            };
            if let Some(v) = tol.get_mut(0) {
                *v += carried(aspect);
            }
            if let Some(v) = tol.get_mut(5) {
                *v += carried(1.0);
            }
            (
                format!(
                    "The camera's perspective has a vertical field of view of {}, aspect ratio a = {}, near n = {} and far f = {}, with NDC depth {}. Write M_P, to {D} decimals.",
                    deg(fov_y_deg),
                    num(aspect),
                    num(near),
                    num(far),
                    depth.label()
                ),
                std::iter::once(given(
                    "fov_y_deg",
                    "Field of view fovy",
                    deg(fov_y_deg),
                    vec![fov_y_deg],
                ))
                .chain(shared_givens(aspect, near, far, depth))
                .collect(),
                format!(
                    "t = tan(fovy/2) = tan({}) = {}; 1/(a·t) = {}, 1/t = {}",
                    deg(fov_y_deg / 2.0),
                    num(t),
                    num(1.0 / (aspect * t)),
                    num(1.0 / t)
                ),
            )
        }
        Projection::Parallel {
            half_height,
            aspect,
            near,
            far,
        } => {
            if let Ok(m) = parallel(half_height, aspect, near, far, other) {
                mistakes.push((Mistake::DepthRange, mat4_cells(m)));
            }
            (
                format!(
                    "The camera's parallel projection maps the box x ∈ [−a·h, a·h], y ∈ [−h, h], z ∈ [−f, −n] with half height h = {}, aspect a = {}, near n = {} and far f = {}, with NDC depth {}. Write M_P, to {D} decimals.",
                    num(half_height),
                    num(aspect),
                    num(near),
                    num(far),
                    depth.label()
                ),
                std::iter::once(given(
                    "half_height",
                    "Half height h",
                    num(half_height),
                    vec![half_height],
                ))
                .chain(shared_givens(aspect, near, far, depth))
                .collect(),
                format!(
                    "1/(a·h) = {}, 1/h = {}",
                    num(1.0 / (aspect * half_height)),
                    num(1.0 / half_height)
                ),
            )
        }
    };
    let specs = vec![numbers(
        part(
            "M_P",
            "Projection matrix M_P",
            M4,
            D,
            "Check the depth range: near must land on −1 for [−1, 1] and on 0 for [0, 1]",
        ),
        Expected {
            values: key.clone(),
            tol,
            mistakes,
        },
        false,
    )];
    let solution = vec![
        step("The scale entries", how),
        step(
            format!("M_P, {}", depth.label()),
            format!(
                "{}\n{}",
                trace.matrices.clip_from_view.formula,
                matrix(&key, 4, D)
            ),
        ),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens,
        specs,
        solution,
        scene: Some(scene),
    }
}

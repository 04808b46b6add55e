//! Orientation topics: Euler angles to q, gimbal lock, and world versus local steps.

use glam::{DMat3, DVec3};

use super::cells::quaternion;
use super::mistake::Mistake;
use super::quaternions::tidy_unit;
use super::question::Shape;
use super::rng::Rng;
use super::spec::{Chain, Expect, Expected, PartSpec, Variant, given, numbers, part, step};
use super::text::{deg, num, quat};
use super::tolerance::{FLOOR, half_unit, hamilton_bound, plain, written_quaternion};
use super::topic::Topic;
use crate::euler::{
    EulerAngles, EulerExtraction, ZyxAngles, ZyxExtraction, extract_course_order, extract_slide_zyx,
};
use crate::incremental::{Space, apply};
use crate::quaternion::Quaternion;

fn cells(q: Quaternion) -> Vec<f64> {
    q.to_array().to_vec()
}

/// The five other orders of three factors.
fn other_orders(a: Quaternion, b: Quaternion, c: Quaternion) -> [Quaternion; 5] {
    [a * c * b, b * a * c, b * c * a, c * a * b, c * b * a]
}

/// qy · qx · qz of factors written at `d` decimals, with its tolerance.
fn product_expected(
    qy: Quaternion,
    qx: Quaternion,
    qz: Quaternion,
    d: usize,
) -> (Vec<f64>, Vec<f64>) {
    let e1 = hamilton_bound(qy, written_quaternion(qy, d), qx, written_quaternion(qx, d));
    let e2 = hamilton_bound(qy * qx, e1, qz, written_quaternion(qz, d));
    let tol = e2.iter().map(|e| e + half_unit(d) + FLOOR).collect();
    (cells(qy * qx * qz), tol)
}

/// Course-order Euler angles to q = qy · qx · qz, factor by factor.
pub(super) fn to_quaternion(seed: u64) -> Variant {
    let topic = Topic::EulerToQuaternion;
    let mut rng = Rng::new(seed, topic.salt());
    let (yaw, pitch, roll) = (
        15.0 * rng.int(-12, 12),
        15.0 * rng.int(-5, 5),
        15.0 * rng.int(-6, 6),
    );
    const D: usize = 3;
    let angles = EulerAngles::from_degrees(yaw, pitch, roll);
    let [qy, qx, qz, _] = angles.to_quaternion_by_factors();
    let q = angles.to_quaternion();
    let full = EulerAngles::from_degrees(2.0 * yaw, 2.0 * pitch, 2.0 * roll);
    let [fy, fx, fz, fq] = full.to_quaternion_by_factors();
    // The degrees handed to sin and cos as radians.
    let [dy, dx, dz, dq] = EulerAngles::new(yaw, pitch, roll).to_quaternion_by_factors();
    let factor = |id: &'static str,
                  label: &str,
                  hint: &str,
                  f: Quaternion,
                  full: Quaternion,
                  d: Quaternion| {
        numbers(
            part(id, label, Shape::Quaternion, D, hint),
            Expected {
                values: cells(f),
                tol: plain(4, D),
                mistakes: vec![
                    (Mistake::FullAngle, cells(full)),
                    (Mistake::DegreesForRadians, cells(d)),
                ],
            },
            true,
        )
    };
    let (_, tol) = product_expected(qy, qx, qz, D);
    let mut q_mistakes: Vec<(Mistake, Vec<f64>)> = other_orders(qy, qx, qz)
        .into_iter()
        .map(|o| (Mistake::EulerOrder, cells(o)))
        .collect();
    q_mistakes.push((Mistake::FullAngle, cells(fq)));
    q_mistakes.push((Mistake::DegreesForRadians, cells(dq)));
    let mut q_spec = numbers(
        part(
            "q",
            "Orientation q = qy · qx · qz",
            Shape::Quaternion,
            D,
            "Multiply left to right, keeping the order: roll's qz is the rightmost factor",
        ),
        Expected {
            values: cells(q),
            tol,
            mistakes: q_mistakes,
        },
        true,
    );
    q_spec.chain = Some(Chain {
        previous: vec!["q_y", "q_x", "q_z"],
        derive: Box::new(|c: &[&[f64]]| {
            let (y, x, z) = (
                quaternion(c.first()?)?,
                quaternion(c.get(1)?)?,
                quaternion(c.get(2)?)?,
            );
            let (values, tol) = product_expected(y, x, z, D);
            Some(Expected {
                values,
                tol,
                mistakes: other_orders(y, x, z)
                    .into_iter()
                    .map(|o| (Mistake::EulerOrder, cells(o)))
                    .collect(),
            })
        }),
    });
    let specs = vec![
        factor(
            "q_y",
            "Yaw factor qy",
            "qy = cos(yaw/2) + j · sin(yaw/2)",
            qy,
            fy,
            dy,
        ),
        factor(
            "q_x",
            "Pitch factor qx",
            "qx = cos(pitch/2) + i · sin(pitch/2)",
            qx,
            fx,
            dx,
        ),
        factor(
            "q_z",
            "Roll factor qz",
            "qz = cos(roll/2) + k · sin(roll/2)",
            qz,
            fz,
            dz,
        ),
        q_spec,
    ];
    let statement = format!(
        "An orientation has yaw {}, pitch {} and roll {} in the course's order R = Ry(yaw) · Rx(pitch) · Rz(roll). Write its factors qy, qx, qz and q = qy · qx · qz, to {D} decimals.",
        deg(yaw),
        deg(pitch),
        deg(roll)
    );
    let half = |name: &str, a: f64| {
        let h = a.to_radians() / 2.0;
        format!(
            "{name}/2 = {}: cos = {}, sin = {}",
            deg(a / 2.0),
            num(h.cos()),
            num(h.sin())
        )
    };
    let solution = vec![
        step(
            "qy",
            format!("{}\nqy = {}", half("yaw", yaw), quat(qy, Some(D))),
        ),
        step(
            "qx",
            format!("{}\nqx = {}", half("pitch", pitch), quat(qx, Some(D))),
        ),
        step(
            "qz",
            format!("{}\nqz = {}", half("roll", roll), quat(qz, Some(D))),
        ),
        step("qy · qx", quat(qy * qx, Some(D))),
        step("q = (qy · qx) · qz", quat(q, Some(D))),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![
            given("yaw_deg", "Yaw", deg(yaw), vec![yaw]),
            given("pitch_deg", "Pitch", deg(pitch), vec![pitch]),
            given("roll_deg", "Roll", deg(roll), vec![roll]),
        ],
        specs,
        solution,
        scene: None,
    }
}

fn triple_text(t: [f64; 3]) -> String {
    format!("({}, {}, {})", deg(t[0]), deg(t[1]), deg(t[2]))
}

/// Whether course-order angles (degrees) lock the gimbal, by the core's extraction.
fn locked(t: [f64; 3]) -> bool {
    let m = EulerAngles::from_degrees(t[0], t[1], t[2]).to_mat3();
    matches!(
        extract_course_order(m),
        Ok(EulerExtraction::GimbalLock { .. })
    )
}

/// Whether the same three numbers lock the slide's other convention R = Rz · Ry · Rx (its
/// middle rotation is about y, the yaw).
fn locked_zyx(t: [f64; 3]) -> bool {
    let r = t.map(f64::to_radians);
    let m = ZyxAngles {
        psi: r[1],
        theta: r[0],
        phi: r[2],
    }
    .to_mat3();
    matches!(extract_slide_zyx(m), Ok(ZyxExtraction::GimbalLock { .. }))
}

const OPTION_IDS: [&str; 5] = ["option_1", "option_2", "option_3", "option_4", "option_5"];

const AXES: [&str; 3] = ["yaw and pitch", "pitch and roll", "yaw and roll"];

/// Which two of the three rotation axes coincide, given each axis in world space.
fn coinciding(yaw_axis: DVec3, pitch_axis: DVec3, roll_axis: DVec3) -> Option<&'static str> {
    let parallel = |a: DVec3, b: DVec3| a.cross(b).length() < 1e-9;
    if parallel(yaw_axis, pitch_axis) {
        Some(AXES[0])
    } else if parallel(pitch_axis, roll_axis) {
        Some(AXES[1])
    } else if parallel(yaw_axis, roll_axis) {
        Some(AXES[2])
    } else {
        None
    }
}

/// Which orientations lock the gimbal, and which axes then coincide.
pub(super) fn gimbal_lock(seed: u64) -> Variant {
    let topic = Topic::GimbalLock;
    let mut rng = Rng::new(seed, topic.salt());
    let angle = |rng: &mut Rng| 15.0 * rng.int(-5, 5);
    let n_locked = rng.below(3);
    let mut options: Vec<[f64; 3]> = Vec::new();
    for i in 0..5 {
        let sign = if rng.one_in(2) { 90.0 } else { -90.0 };
        let (a, b) = (15.0 * rng.int(-12, 12), angle(&mut rng));
        let t = match i {
            _ if i < n_locked => [a, sign, b],
            // Distractors: ±90° on yaw or roll, or no right angle at all.
            3 => [sign, angle(&mut rng), b],
            4 => [a, angle(&mut rng), sign],
            _ => [a, angle(&mut rng), b],
        };
        options.push(t);
    }
    // Shuffle, so the locked ones are not always first.
    for i in (1..options.len()).rev() {
        let j = rng.below(i + 1);
        options.swap(i, j);
    }
    let texts: Vec<String> = options.iter().map(|t| triple_text(*t)).collect();
    let pick = |f: &dyn Fn([f64; 3]) -> bool| -> Vec<String> {
        options
            .iter()
            .zip(&texts)
            .filter(|(t, _)| f(**t))
            .map(|(_, s)| s.clone())
            .collect()
    };
    let right = pick(&locked);
    let other = pick(&locked_zyx);
    // The axes in world space at pitch 90°: yaw turns about y; pitch about Ry·x; roll about
    // Ry·Rx·z. And in the other convention (Rz · Ry · Rx at 90° about y).
    let lock = EulerAngles::from_degrees(30.0, 90.0, 0.0);
    let ry = DMat3::from_rotation_y(lock.yaw);
    let ours = coinciding(
        DVec3::Y,
        ry * DVec3::X,
        ry * DMat3::from_rotation_x(lock.pitch) * DVec3::Z,
    );
    // Rz(φ) · Ry(θ) · Rx(ψ) locks at θ = 90°: roll's z is the outer axis, yaw's y the middle
    // one turned by Rz, pitch's x the inner one turned by Rz · Ry.
    let rz = DMat3::from_rotation_z(lock.yaw);
    let theirs = coinciding(
        rz * DVec3::Y,
        rz * DMat3::from_rotation_y(lock.pitch) * DVec3::X,
        DVec3::Z,
    );
    let (Some(ours), Some(theirs)) = (ours, theirs) else {
        return Variant::unavailable(topic, seed);
    };
    let specs = vec![
        PartSpec {
            part: part(
                "locked",
                "Orientations in gimbal lock",
                Shape::Set(texts.clone()),
                0,
                "In R = Ry(yaw) · Rx(pitch) · Rz(roll) the middle rotation decides",
            ),
            expect: Expect::Set {
                right: right.clone(),
                mistakes: vec![(Mistake::EulerOrder, other)],
            },
            chain: None,
        },
        PartSpec {
            part: part(
                "axes",
                "The two axes that coincide at gimbal lock",
                Shape::Choice(AXES.iter().map(|s| (*s).to_string()).collect()),
                0,
                "Turn the pitch to 90° and see where roll's axis ends up",
            ),
            expect: Expect::Choice {
                right: ours.to_string(),
                mistakes: vec![(Mistake::EulerOrder, theirs.to_string())],
            },
            chain: None,
        },
    ];
    let statement = "Each option gives (yaw, pitch, roll) in the course's order R = Ry(yaw) · Rx(pitch) · Rz(roll). Which of them are in gimbal lock (pick none if none is), and which two rotation axes then coincide?".to_string();
    let solution = vec![
        step(
            "Gimbal lock",
            format!(
                "The lock is pitch = ±90°: cos(pitch) = 0 and only yaw ∓ roll survives. Locked: {}",
                if right.is_empty() {
                    "none".to_string()
                } else {
                    right.join(", ")
                }
            ),
        ),
        step(
            "The axes",
            format!(
                "At pitch 90° roll's axis Ry · Rx · z is turned onto the vertical yaw axis y: {ours} coincide"
            ),
        ),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: options
            .iter()
            .zip(&texts)
            .zip(OPTION_IDS)
            .map(|((t, s), id)| given(id, "Option", s.clone(), t.to_vec()))
            .collect(),
        specs,
        solution,
        scene: None,
    }
}

/// A step Δq in world space (Δq · q) and in local space (q · Δq).
pub(super) fn world_local(seed: u64) -> Variant {
    let topic = Topic::WorldLocal;
    let mut rng = Rng::new(seed, topic.salt());
    let q = tidy_unit(&mut rng);
    let (c, s) = rng.pick(&[(0.6, 0.8), (0.8, 0.6), (0.28, 0.96), (0.96, 0.28)]);
    let s = if rng.one_in(2) { -s } else { s };
    let (delta, axis) = match rng.below(3) {
        0 => (Quaternion::new(c, s, 0.0, 0.0), "x"),
        1 => (Quaternion::new(c, 0.0, s, 0.0), "y"),
        _ => (Quaternion::new(c, 0.0, 0.0, s), "z"),
    };
    const D: usize = 3;
    let (Ok(world), Ok(local)) = (apply(q, delta, Space::World), apply(q, delta, Space::Local))
    else {
        return Variant::unavailable(topic, seed);
    };
    let spec = |id: &'static str, label: &str, hint: &str, v: Quaternion, other: Quaternion| {
        numbers(
            part(id, label, Shape::Quaternion, D, hint),
            Expected {
                values: cells(v),
                tol: plain(4, D),
                mistakes: vec![(Mistake::ReversedOrder, cells(other))],
            },
            true,
        )
    };
    let specs = vec![
        spec(
            "world",
            "After a step about the world's axis: q'",
            "A world-space step multiplies on the left: q' = Δq · q",
            world,
            local,
        ),
        spec(
            "local",
            "After a step about the ship's own axis: q'",
            "A local step multiplies on the right: q' = q · Δq",
            local,
            world,
        ),
    ];
    let statement = format!(
        "A ship's orientation is q = {}. It turns by Δq = {} (about {axis}). Write the new orientation when the step is about the world's {axis} axis, and when it is about the ship's own {axis} axis, to {D} decimals.",
        quat(q, None),
        quat(delta, None)
    );
    let solution = vec![
        step("World space: q' = Δq · q", quat(world, Some(D))),
        step("Local space: q' = q · Δq", quat(local, Some(D))),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![
            given("q", "q", quat(q, None), cells(q)),
            given("delta", "Δq", quat(delta, None), cells(delta)),
            given("axis", "Axis", axis.to_string(), Vec::new()),
        ],
        specs,
        solution,
        scene: None,
    }
}

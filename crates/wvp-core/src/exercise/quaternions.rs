//! Quaternion topics: the algebra, axis and angle to q, q to R, and rotating a vector.

use glam::DVec3;

use super::cells::{mat3_cells, quaternion, quaternion_cells, vec3, vec3_cells};
use super::mistake::Mistake;
use super::question::Shape;
use super::rng::Rng;
use super::spec::{Chain, Expected, Variant, given, numbers, part, step};
use super::text::{deg, matrix, num, quat, tuple};
use super::tolerance::{FLOOR, half_unit, hamilton_bound, plain, written_quaternion};
use super::topic::Topic;
use crate::quaternion::Quaternion;

/// A quaternion with integer components in −3..=3, not zero.
fn small_quaternion(rng: &mut Rng) -> Quaternion {
    loop {
        let q = Quaternion::new(
            rng.int(-3, 3),
            rng.int(-3, 3),
            rng.int(-3, 3),
            rng.int(-3, 3),
        );
        if q.norm() > 0.0 {
            return q;
        }
    }
}

/// A unit quaternion whose components have one decimal (a² + b² + c² + d² = 100 / 100), so
/// that R(q) and q · v · q* come out exact at two decimals.
pub(super) fn tidy_unit(rng: &mut Rng) -> Quaternion {
    const BASES: [[f64; 4]; 6] = [
        [1.0, 1.0, 7.0, 7.0],
        [1.0, 3.0, 3.0, 9.0],
        [1.0, 5.0, 5.0, 7.0],
        [5.0, 5.0, 5.0, 5.0],
        [0.0, 0.0, 6.0, 8.0],
        [2.0, 4.0, 4.0, 8.0],
    ];
    let mut v = BASES[rng.below(BASES.len())];
    // A random permutation (Fisher–Yates) and random signs.
    for i in (1..4).rev() {
        let j = rng.below(i + 1);
        v.swap(i, j);
    }
    let v = v.map(|x| if rng.one_in(2) { -x / 10.0 } else { x / 10.0 });
    // a ≥ 0, the representative the slides use.
    let q = Quaternion::new(v[0], v[1], v[2], v[3]);
    if q.a < 0.0 { -q } else { q }
}

fn quaternion_given(id: &'static str, label: &str, q: Quaternion) -> super::question::Given {
    given(id, label, quat(q, None), q.to_array().to_vec())
}

fn exact(q: Quaternion, decimals: usize, mistakes: Vec<(Mistake, Vec<f64>)>) -> Expected {
    Expected {
        values: q.to_array().to_vec(),
        tol: plain(4, decimals),
        mistakes,
    }
}

/// Decimals of the norm, and of the inverse.
const ND: usize = 2;
const ID: usize = 3;

/// The tolerance of q* / n² where n may be the norm written at ND decimals (the student
/// divides by the square of what they wrote): |d(x/n²)/dn| = 2|x|/|n|³.
fn inverse_tol(conj: Quaternion, n: f64) -> Vec<f64> {
    let e_n = half_unit(ND);
    let low = n.abs() - e_n;
    conj.to_array()
        .iter()
        .map(|x| {
            let carried = if low > 0.0 {
                2.0 * x.abs() / low.powi(3) * e_n
            } else {
                0.0
            };
            half_unit(ID) + carried + FLOOR
        })
        .collect()
}

/// Sum, both products, conjugate, norm and inverse.
pub(super) fn algebra(seed: u64) -> Variant {
    let topic = Topic::QuaternionAlgebra;
    let mut rng = Rng::new(seed, topic.salt());
    let q1 = small_quaternion(&mut rng);
    let q2 = small_quaternion(&mut rng);
    let norm = q1.norm();
    let Ok(inverse) = q1.try_inverse() else {
        return Variant::unavailable(topic, seed);
    };
    let (p12, p21) = (q1 * q2, q2 * q1);
    let q = Shape::Quaternion;
    let mut inverse_spec = numbers(
        part(
            "inverse",
            "Inverse q₁⁻¹",
            q.clone(),
            ID,
            "q⁻¹ = q* / ‖q‖²: the conjugate divided by the squared norm",
        ),
        Expected {
            values: inverse.to_array().to_vec(),
            tol: inverse_tol(q1.conjugate(), norm),
            mistakes: Vec::new(),
        },
        false,
    );
    inverse_spec.chain = Some(Chain {
        previous: vec!["conjugate", "norm"],
        derive: Box::new(|cells: &[&[f64]]| {
            let conj = quaternion(cells.first()?)?;
            let n = *cells.get(1)?.first()?;
            if n.abs() <= half_unit(ND) {
                return None;
            }
            Some(Expected {
                values: conj.scale(1.0 / (n * n)).to_array().to_vec(),
                tol: inverse_tol(conj, n),
                mistakes: Vec::new(),
            })
        }),
    });
    let specs = vec![
        numbers(
            part(
                "sum",
                "Sum q₁ + q₂",
                q.clone(),
                0,
                "Add component by component",
            ),
            exact(q1 + q2, 0, Vec::new()),
            false,
        ),
        numbers(
            part(
                "q1_q2",
                "Product q₁ · q₂",
                q.clone(),
                0,
                "Expand with i² = j² = k² = ijk = −1; ij = k but ji = −k",
            ),
            exact(
                p12,
                0,
                vec![(Mistake::ReversedOrder, p21.to_array().to_vec())],
            ),
            false,
        ),
        numbers(
            part(
                "q2_q1",
                "Product q₂ · q₁",
                q.clone(),
                0,
                "The product does not commute: only the vector part's cross term changes sign",
            ),
            exact(
                p21,
                0,
                vec![(Mistake::ReversedOrder, p12.to_array().to_vec())],
            ),
            false,
        ),
        numbers(
            part(
                "conjugate",
                "Conjugate q₁*",
                q.clone(),
                0,
                "Negate the vector part",
            ),
            exact(q1.conjugate(), 0, Vec::new()),
            false,
        ),
        numbers(
            part(
                "norm",
                "Norm ‖q₁‖",
                Shape::Scalar,
                ND,
                "‖q‖ = √(a² + b² + c² + d²)",
            ),
            Expected {
                values: vec![norm],
                tol: plain(1, ND),
                mistakes: Vec::new(),
            },
            false,
        ),
        inverse_spec,
    ];
    let statement = format!(
        "Given q₁ = {} and q₂ = {}, compute q₁ + q₂, q₁ · q₂, q₂ · q₁, q₁*, ‖q₁‖ (to {ND} decimals) and q₁⁻¹ (to {ID} decimals).",
        quat(q1, None),
        quat(q2, None)
    );
    let solution = vec![
        step("q₁ + q₂", quat(q1 + q2, None)),
        step(
            "q₁ · q₂",
            format!(
                "(a₁a₂ − b₁b₂ − c₁c₂ − d₁d₂) + i(a₁b₂ + b₁a₂ + c₁d₂ − d₁c₂) + j(a₁c₂ + c₁a₂ + d₁b₂ − b₁d₂) + k(a₁d₂ + d₁a₂ + b₁c₂ − c₁b₂) = {}",
                quat(p12, None)
            ),
        ),
        step("q₂ · q₁", quat(p21, None)),
        step("q₁*", quat(q1.conjugate(), None)),
        step("‖q₁‖", format!("√{} = {}", num(q1.dot(q1)), num(norm))),
        step(
            "q₁⁻¹ = q₁* / ‖q₁‖²",
            format!(
                "({}) / {} = {}",
                quat(q1.conjugate(), None),
                num(q1.dot(q1)),
                quat(inverse, Some(ID))
            ),
        ),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![
            quaternion_given("q1", "q₁", q1),
            quaternion_given("q2", "q₂", q2),
        ],
        specs,
        solution,
        scene: None,
    }
}

/// The tolerance of cos(θ/2) + sin(θ/2) · n with n written at `d` decimals.
fn axis_angle_tol(half: f64, d: usize) -> Vec<f64> {
    let carried = half.sin().abs() * half_unit(d);
    vec![
        half_unit(d) + FLOOR,
        half_unit(d) + carried + FLOOR,
        half_unit(d) + carried + FLOOR,
        half_unit(d) + carried + FLOOR,
    ]
}

/// The unit quaternion of θ about an axis.
pub(super) fn axis_angle(seed: u64) -> Variant {
    let topic = Topic::AxisAngle;
    let mut rng = Rng::new(seed, topic.salt());
    let axis = loop {
        let a = DVec3::new(rng.int(-2, 2), rng.int(-2, 2), rng.int(-2, 2));
        if a != DVec3::ZERO {
            break a;
        }
    };
    let angle = 15.0 * rng.int(1, 23);
    let (Ok(q), Ok(q_full), Ok(q_deg)) = (
        Quaternion::from_axis_angle(axis, angle.to_radians()),
        Quaternion::from_axis_angle(axis, 2.0 * angle.to_radians()),
        Quaternion::from_axis_angle(axis, angle),
    ) else {
        return Variant::unavailable(topic, seed);
    };
    const D: usize = 3;
    let unit = axis.normalize();
    let half = angle.to_radians() / 2.0;
    let mut q_spec = numbers(
        part(
            "q",
            "Quaternion q",
            Shape::Quaternion,
            D,
            "q = cos(θ/2) + sin(θ/2) · (i·nx + j·ny + k·nz), with n the unit axis",
        ),
        Expected {
            values: q.to_array().to_vec(),
            tol: axis_angle_tol(half, D),
            mistakes: vec![
                (Mistake::FullAngle, q_full.to_array().to_vec()),
                (Mistake::DegreesForRadians, q_deg.to_array().to_vec()),
            ],
        },
        true,
    );
    q_spec.chain = Some(Chain {
        previous: vec!["axis_unit"],
        derive: Box::new(move |cells: &[&[f64]]| {
            let n = vec3(cells.first()?)?;
            let with = |h: f64| Quaternion::from_scalar_vector(h.cos(), n * h.sin());
            Some(Expected {
                values: with(half).to_array().to_vec(),
                tol: axis_angle_tol(half, D),
                mistakes: vec![
                    (Mistake::FullAngle, with(2.0 * half).to_array().to_vec()),
                    (
                        Mistake::DegreesForRadians,
                        with(angle / 2.0).to_array().to_vec(),
                    ),
                ],
            })
        }),
    });
    let specs = vec![
        numbers(
            part(
                "axis_unit",
                "Unit axis n",
                Shape::Vector(3),
                D,
                "Divide the axis by its length",
            ),
            Expected {
                values: vec3_cells(unit),
                tol: plain(3, D),
                mistakes: Vec::new(),
            },
            false,
        ),
        q_spec,
    ];
    let statement = format!(
        "Write the unit quaternion of the rotation by θ = {} about the axis {}, to {D} decimals: first the unit axis n, then q.",
        deg(angle),
        tuple(&axis.to_array())
    );
    let solution = vec![
        step(
            "Unit axis",
            format!(
                "n = {} / {} = {}",
                tuple(&axis.to_array()),
                num(axis.length()),
                tuple(&unit.to_array())
            ),
        ),
        step(
            "Half angle",
            format!(
                "θ/2 = {}: cos = {}, sin = {}",
                deg(angle / 2.0),
                num(half.cos()),
                num(half.sin())
            ),
        ),
        step("q = cos(θ/2) + sin(θ/2) · n", quat(q, Some(D))),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![
            given(
                "axis",
                "Axis",
                tuple(&axis.to_array()),
                axis.to_array().to_vec(),
            ),
            given("angle_deg", "Angle θ", deg(angle), vec![angle]),
        ],
        specs,
        solution,
        scene: None,
    }
}

/// R(q) of a unit quaternion.
pub(super) fn to_matrix(seed: u64) -> Variant {
    let topic = Topic::QuaternionToMatrix;
    let mut rng = Rng::new(seed, topic.salt());
    let q = tidy_unit(&mut rng);
    const D: usize = 2;
    let r = q.to_mat3();
    let specs = vec![numbers(
        part(
            "R",
            "Rotation matrix R(q)",
            Shape::Matrix { rows: 3, cols: 3 },
            D,
            "Row 1 is (1 − 2c² − 2d², 2bc − 2ad, 2bd + 2ac) for column vectors",
        ),
        Expected {
            values: mat3_cells(r),
            tol: plain(9, D),
            // The slide prints this transpose, which is right only for row vectors.
            mistakes: vec![(Mistake::Transposed, mat3_cells(q.to_mat3_as_printed()))],
        },
        false,
    )];
    let statement = format!(
        "Write the 3 × 3 rotation matrix R(q) of the unit quaternion q = {}, for column vectors (p' = R · p), to {D} decimals.",
        quat(q, None)
    );
    let solution = vec![
        step(
            "The formula",
            "| 1 − 2c² − 2d²   2bc − 2ad       2bd + 2ac     |\n| 2bc + 2ad       1 − 2b² − 2d²   2cd − 2ab     |\n| 2bd − 2ac       2cd + 2ab       1 − 2b² − 2c² |",
        ),
        step("R(q)", matrix(&mat3_cells(r), 3, D)),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![quaternion_given("q", "q", q)],
        specs,
        solution,
        scene: None,
    }
}

/// The tolerance of the vector part of (q · v) · q* with q · v written at `d` decimals.
fn rotated_tol(qv: Quaternion, q: Quaternion, d: usize) -> Vec<f64> {
    let e = hamilton_bound(qv, written_quaternion(qv, d), q.conjugate(), [0.0; 4]);
    e[1..].iter().map(|e| e + half_unit(d) + FLOOR).collect()
}

/// q · v · q*, through the intermediate q · v.
pub(super) fn rotate_vector(seed: u64) -> Variant {
    let topic = Topic::RotateVector;
    let mut rng = Rng::new(seed, topic.salt());
    let q = tidy_unit(&mut rng);
    let v = loop {
        let v = DVec3::new(rng.int(-3, 3), rng.int(-3, 3), rng.int(-3, 3));
        if v != DVec3::ZERO {
            break v;
        }
    };
    const D: usize = 2;
    let pv = Quaternion::from_scalar_vector(0.0, v);
    let qv = q * pv;
    let rotated = q.rotate(v);
    let reversed = q.conjugate().rotate(v);
    let mut rot_spec = numbers(
        part(
            "v_rot",
            "Rotated vector v' (the vector part of q · v · q*)",
            Shape::Vector(3),
            D,
            "Multiply your q · v by q* on the right and keep the vector part",
        ),
        Expected {
            values: vec3_cells(rotated),
            tol: rotated_tol(qv, q, D),
            mistakes: vec![(Mistake::ReversedOrder, vec3_cells(reversed))],
        },
        false,
    );
    rot_spec.chain = Some(Chain {
        previous: vec!["q_v"],
        derive: Box::new(move |cells: &[&[f64]]| {
            let s = quaternion(cells.first()?)?;
            Some(Expected {
                values: vec3_cells((s * q.conjugate()).vector()),
                tol: rotated_tol(s, q, D),
                mistakes: Vec::new(),
            })
        }),
    });
    let specs = vec![
        numbers(
            part(
                "q_v",
                "Product q · v (v as the quaternion 0 + v)",
                Shape::Quaternion,
                D,
                "Write v as 0 + i·vx + j·vy + k·vz and expand the Hamilton product",
            ),
            exact(
                qv,
                D,
                vec![(Mistake::ReversedOrder, quaternion_cells(pv * q).to_vec())],
            ),
            false,
        ),
        rot_spec,
    ];
    let statement = format!(
        "Rotate v = {} by the unit quaternion q = {}: compute q · v, then v' = q · v · q*, to {D} decimals.",
        tuple(&v.to_array()),
        quat(q, None)
    );
    let solution = vec![
        step("q*", quat(q.conjugate(), None)),
        step("q · v", quat(qv, Some(D))),
        step("(q · v) · q*", quat(qv * q.conjugate(), Some(D))),
        step("v'", tuple(&rotated.to_array())),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![
            quaternion_given("q", "q", q),
            given("v", "v", tuple(&v.to_array()), v.to_array().to_vec()),
        ],
        specs,
        solution,
        scene: None,
    }
}

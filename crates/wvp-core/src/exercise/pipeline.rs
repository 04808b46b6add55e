//! Steps I and II: the world matrix and its factors, the view matrix and its factors.

use glam::{DMat4, DVec3};

use super::cells::{mat4, mat4_cells, transpose_cells};
use super::mistake::Mistake;
use super::question::Shape;
use super::rng::Rng;
use super::scenes::{self, Traced};
use super::spec::{Chain, Expected, PartSpec, Variant, given, numbers, part, step};
use super::text::{deg, matrix, num, tuple};
use super::tolerance::{Approx, plain};
use super::topic::Topic;
use crate::camera::look_in_direction;
use crate::euler::EulerAngles;
use crate::scene::View;
use crate::transform::{
    rotation_x, rotation_y, rotation_z, scaling, translation, world_factors_euler,
};

/// The decimals of every matrix entry in Steps I–III, as the slides print them.
pub(super) const D: usize = 2;

pub(super) const M4: Shape = Shape::Matrix { rows: 4, cols: 4 };

fn product(ms: &[DMat4]) -> DMat4 {
    ms.iter().fold(DMat4::IDENTITY, |acc, m| acc * *m)
}

fn written(m: DMat4) -> Approx {
    Approx::written(4, 4, mat4_cells(m), D)
}

/// What a product of factors the student wrote at D decimals gives, and its tolerance.
fn product_expected(factors: &[DMat4]) -> (Vec<f64>, Vec<f64>) {
    let approx: Vec<Approx> = factors.iter().map(|m| written(*m)).collect();
    let value = mat4_cells(product(factors));
    let tol = Approx::product(&approx).map_or_else(|| plain(16, D), |a| a.tol(D));
    (value, tol)
}

pub(super) fn transposed(m: DMat4) -> Vec<f64> {
    transpose_cells(&mat4_cells(m), 4, 4)
}

/// An elementary factor: the matrix, exact up to the half unit.
fn factor(m: DMat4, mistakes: Vec<(Mistake, Vec<f64>)>) -> Expected {
    Expected {
        values: mat4_cells(m),
        tol: plain(16, D),
        mistakes,
    }
}

/// The permutations of three factors other than the given order.
fn other_orders(a: DMat4, b: DMat4, c: DMat4) -> [DMat4; 5] {
    [a * c * b, b * a * c, b * c * a, c * a * b, c * b * a]
}

/// A product's mistakes: its transpose, its factors reversed, and the rotations in other
/// orders (`rotations` is the range of the factor list that holds them).
fn product_mistakes(
    factors: &[DMat4],
    rotations: std::ops::Range<usize>,
) -> Vec<(Mistake, Vec<f64>)> {
    let mut out = vec![(Mistake::Transposed, transposed(product(factors)))];
    let reversed: Vec<DMat4> = factors.iter().rev().copied().collect();
    out.push((Mistake::ReversedOrder, mat4_cells(product(&reversed))));
    if let (Some(r), true) = (factors.get(rotations.clone()), rotations.len() == 3) {
        let before = product(&factors[..rotations.start]);
        let after = product(&factors[rotations.end..]);
        for o in other_orders(r[0], r[1], r[2]) {
            out.push((Mistake::EulerOrder, mat4_cells(before * o * after)));
        }
    }
    out
}

/// The chain of a product part: the student's factors, multiplied.
fn product_chain(previous: Vec<&'static str>, rotations: std::ops::Range<usize>) -> Chain {
    Chain {
        previous,
        derive: Box::new(move |cells: &[&[f64]]| {
            let ms: Vec<DMat4> = cells.iter().map(|c| mat4(c)).collect::<Option<_>>()?;
            let (values, tol) = product_expected(&ms);
            Some(Expected {
                values,
                tol,
                mistakes: product_mistakes(&ms, rotations.clone()),
            })
        }),
    }
}

fn rotation_text(name: &str, axis: &str, angle: f64, m: DMat4) -> String {
    let r = angle.to_radians();
    format!(
        "{name}({}) about {axis}: cos = {}, sin = {}\n{}",
        deg(angle),
        num(r.cos()),
        num(r.sin()),
        matrix(&mat4_cells(m), 4, D)
    )
}

/// Step I: T, Ry, Rx, Rz, S and M_W = T · Ry · Rx · Rz · S.
pub(super) fn world_matrix(seed: u64) -> Variant {
    let topic = Topic::WorldMatrix;
    let mut rng = Rng::new(seed, topic.salt());
    let Some(t) = scenes::traced(&mut rng, |_| true) else {
        return Variant::unavailable(topic, seed);
    };
    let Traced { scene, trace } = t;
    let pose = &scene.ship;
    let [yaw, pitch, roll] = scenes::euler_deg(pose.rotation);
    let position = DVec3::from_array(pose.position);
    let scale = DVec3::from_array(pose.scale);
    let angles = EulerAngles::from_degrees(yaw, pitch, roll);
    let factors = world_factors_euler(position, angles, scale);
    let [tm, ry, rx, rz, sm] = factors;
    let mw = trace.matrices.world_from_object.matrix;
    // What the angles give when their degrees go in as radians.
    let (ry_deg, rx_deg, rz_deg) = (rotation_y(yaw), rotation_x(pitch), rotation_z(roll));
    let (_, tol) = product_expected(&factors);
    let mut mw_mistakes = product_mistakes(&factors, 1..4);
    mw_mistakes.push((
        Mistake::DegreesForRadians,
        mat4_cells(tm * ry_deg * rx_deg * rz_deg * sm),
    ));
    let mw_expected = Expected {
        values: mat4_cells(mw),
        tol,
        mistakes: mw_mistakes,
    };
    let rot = |m: DMat4, m_deg: DMat4| {
        factor(
            m,
            vec![
                (Mistake::Transposed, transposed(m)),
                (Mistake::DegreesForRadians, mat4_cells(m_deg)),
            ],
        )
    };
    let mut mw_spec = numbers(
        part(
            "M_W",
            "World matrix M_W = T · Ry · Rx · Rz · S",
            M4,
            D,
            "Multiply right to left: S acts first, then Rz, Rx, Ry, and T last; the translation stays in the last column",
        ),
        mw_expected,
        false,
    );
    mw_spec.chain = Some(product_chain(vec!["T", "Ry", "Rx", "Rz", "S"], 1..4));
    let specs: Vec<PartSpec> = vec![
        numbers(
            part(
                "T",
                "Translation T",
                M4,
                D,
                "The position goes in the last column",
            ),
            factor(tm, vec![(Mistake::Transposed, transposed(tm))]),
            false,
        ),
        numbers(
            part(
                "Ry",
                "Yaw Ry(yaw)",
                M4,
                D,
                "Ry(θ): cos θ at rows 1 and 3 of columns 1 and 3, sin θ in row 1, column 3",
            ),
            rot(ry, ry_deg),
            false,
        ),
        numbers(
            part(
                "Rx",
                "Pitch Rx(pitch)",
                M4,
                D,
                "Rx(θ): cos θ at rows 2 and 3 of columns 2 and 3, −sin θ in row 2, column 3",
            ),
            rot(rx, rx_deg),
            false,
        ),
        numbers(
            part(
                "Rz",
                "Roll Rz(roll)",
                M4,
                D,
                "Rz(θ): cos θ at rows 1 and 2 of columns 1 and 2, −sin θ in row 1, column 2",
            ),
            rot(rz, rz_deg),
            false,
        ),
        numbers(
            part(
                "S",
                "Scaling S",
                M4,
                D,
                "The scale factors go on the diagonal",
            ),
            factor(sm, Vec::new()),
            false,
        ),
        mw_spec,
    ];
    let statement = format!(
        "The ship is at {}, turned by yaw {}, pitch {} and roll {}, and scaled by {}. Write the factors of its world matrix and M_W = T · Ry(yaw) · Rx(pitch) · Rz(roll) · S, to {D} decimals.",
        tuple(&pose.position),
        deg(yaw),
        deg(pitch),
        deg(roll),
        tuple(&pose.scale)
    );
    let givens = vec![
        given(
            "position",
            "Ship position",
            tuple(&pose.position),
            pose.position.to_vec(),
        ),
        given("yaw_deg", "Yaw", deg(yaw), vec![yaw]),
        given("pitch_deg", "Pitch", deg(pitch), vec![pitch]),
        given("roll_deg", "Roll", deg(roll), vec![roll]),
        given("scale", "Scale", tuple(&pose.scale), pose.scale.to_vec()),
    ];
    let solution = vec![
        step(
            format!("T{}", tuple(&pose.position)),
            matrix(&mat4_cells(translation(position)), 4, D),
        ),
        step(
            format!("Ry({})", deg(yaw)),
            rotation_text("Ry", "y", yaw, ry),
        ),
        step(
            format!("Rx({})", deg(pitch)),
            rotation_text("Rx", "x", pitch, rx),
        ),
        step(
            format!("Rz({})", deg(roll)),
            rotation_text("Rz", "z", roll, rz),
        ),
        step(
            format!("S{}", tuple(&pose.scale)),
            matrix(&mat4_cells(scaling(scale)), 4, D),
        ),
        step(
            "M_W = T · Ry · Rx · Rz · S",
            format!(
                "Multiplied right to left (S acts first):\n{}",
                matrix(&mat4_cells(mw), 4, D)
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

/// The camera of a drawn scene: position and α, β, ρ in degrees.
fn camera_of(scene: &crate::scene::Scene) -> Option<([f64; 3], f64, f64, f64)> {
    match scene.camera.view {
        View::LookInDirection {
            position,
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => Some((position, yaw_deg, pitch_deg, roll_deg)),
        View::LookAt { .. } => None,
    }
}

/// Step II: M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c), look-in-direction.
pub(super) fn view_matrix(seed: u64) -> Variant {
    let topic = Topic::ViewMatrix;
    let mut rng = Rng::new(seed, topic.salt());
    let Some(Traced { scene, trace }) = scenes::traced(&mut rng, |_| true) else {
        return Variant::unavailable(topic, seed);
    };
    let Some((c, alpha, beta, rho)) = camera_of(&scene) else {
        return Variant::unavailable(topic, seed);
    };
    let position = DVec3::from_array(c);
    let Ok(f) = look_in_direction(
        position,
        alpha.to_radians(),
        beta.to_radians(),
        rho.to_radians(),
    ) else {
        return Variant::unavailable(topic, seed);
    };
    let mv = trace.matrices.view_from_world.matrix;
    let factors = [f.roll, f.pitch, f.yaw, f.translation];
    let (rz_deg, rx_deg, ry_deg) = (rotation_z(-rho), rotation_x(-beta), rotation_y(-alpha));
    let (_, tol) = product_expected(&factors);
    let mut mistakes = product_mistakes(&factors, 0..3);
    mistakes.push((
        Mistake::DegreesForRadians,
        mat4_cells(rz_deg * rx_deg * ry_deg * f.translation),
    ));
    let rot = |m: DMat4, m_deg: DMat4| {
        factor(
            m,
            vec![
                (Mistake::Transposed, transposed(m)),
                (Mistake::DegreesForRadians, mat4_cells(m_deg)),
            ],
        )
    };
    let mut mv_spec = numbers(
        part(
            "M_V",
            "View matrix M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c)",
            M4,
            D,
            "The camera's own transform inverted: the inverse factors in the opposite order, T(−c) acting first",
        ),
        Expected {
            values: mat4_cells(mv),
            tol,
            mistakes,
        },
        false,
    );
    mv_spec.chain = Some(product_chain(vec!["Rz", "Rx", "Ry", "T"], 0..3));
    let specs = vec![
        numbers(
            part("Rz", "Rz(−ρ)", M4, D, "Undo the roll: rotate by −ρ about z"),
            rot(f.roll, rz_deg),
            false,
        ),
        numbers(
            part(
                "Rx",
                "Rx(−β)",
                M4,
                D,
                "Undo the pitch: rotate by −β about x",
            ),
            rot(f.pitch, rx_deg),
            false,
        ),
        numbers(
            part("Ry", "Ry(−α)", M4, D, "Undo the yaw: rotate by −α about y"),
            rot(f.yaw, ry_deg),
            false,
        ),
        numbers(
            part(
                "T",
                "T(−c)",
                M4,
                D,
                "Move the camera to the origin: −c in the last column",
            ),
            factor(
                f.translation,
                vec![(Mistake::Transposed, transposed(f.translation))],
            ),
            false,
        ),
        mv_spec,
    ];
    let statement = format!(
        "The camera is at c = {} with yaw α = {}, pitch β = {} and roll ρ = {} (look-in-direction). Write the factors of the view matrix and M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c), to {D} decimals.",
        tuple(&c),
        deg(alpha),
        deg(beta),
        deg(rho)
    );
    let solution = vec![
        step(
            format!("Rz({})", deg(-rho)),
            rotation_text("Rz", "z", -rho, f.roll),
        ),
        step(
            format!("Rx({})", deg(-beta)),
            rotation_text("Rx", "x", -beta, f.pitch),
        ),
        step(
            format!("Ry({})", deg(-alpha)),
            rotation_text("Ry", "y", -alpha, f.yaw),
        ),
        step(
            format!("T{}", tuple(&(-position).to_array().map(|v| v + 0.0))),
            matrix(&mat4_cells(f.translation), 4, D),
        ),
        step(
            "M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c)",
            format!(
                "The inverse of the camera's T(c) · Ry(α) · Rx(β) · Rz(ρ):\n{}",
                matrix(&mat4_cells(mv), 4, D)
            ),
        ),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![
            given(
                "camera_position",
                "Camera position c",
                tuple(&c),
                c.to_vec(),
            ),
            given("alpha_deg", "Yaw α", deg(alpha), vec![alpha]),
            given("beta_deg", "Pitch β", deg(beta), vec![beta]),
            given("rho_deg", "Roll ρ", deg(rho), vec![rho]),
        ],
        specs,
        solution,
        scene: Some(scene),
    }
}

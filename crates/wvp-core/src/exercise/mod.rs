//! Exercises that check themselves: seeded variants, cell-by-cell marking, named mistakes.
//!
//! [`generate`] builds a variant of a [`Topic`] from a seed: its parameters are drawn by a
//! small seeded generator (SplitMix64, the same on every platform), **rounded to the digits
//! shown to the student first**, and the key is computed from those rounded values by the
//! core's own maths ([`crate::quaternion`], [`crate::euler`], [`crate::incremental`],
//! [`crate::transform`], [`crate::camera`], [`crate::projection`], [`crate::pipeline::trace()`]),
//! never by a second implementation. This is PrairieLearn's rule: a key computed at full
//! precision from values the student never saw is wrong by the rounding.
//!
//! [`key`] gives every part's value and a worked solution; [`check`] marks an [`Answer`] part
//! by part and cell by cell.
//!
//! ## Tolerance
//!
//! A cell is right when it is within its tolerance of the key:
//!
//! tol = ½ · 10^−d + carried + 10⁻⁹
//!
//! - d is the number of decimals the part asks for ([`Part::decimals`]): half a unit of the
//!   last digit is what correct rounding can be off by.
//! - *carried* is what the rounded numbers a student writes on the way carry through: every
//!   intermediate the course writes at d decimals (a factor Ry(120°) as −0.5, 0.87; a
//!   previous step's vector) is an input off by up to ½ · 10^−d, except integers (0, 1, 3),
//!   which are written exactly. The bounds are propagated through the very products the
//!   student does (|a·b − a'·b'| ≤ |a|·e_b + e_a·|b| + e_a·e_b; quotients likewise). So the
//!   slides' own two-decimal values pass where a question asks for two decimals: Ry's 0.87
//!   for sin 120° = 0.866, Rx's 0.71 for 0.7071, and M_W's 0.62 = 0.87 · 0.71 rounded, for
//!   0.6124.
//! - 10⁻⁹ is the absolute floor near zero: a value exactly half-way between two roundings, or
//!   a key that is 0 up to floating-point noise, never fails on the last bit.
//!
//! A rotation's quaternion is right as q or as −q (the same rotation; the report notes it).
//!
//! ## Mistakes
//!
//! A [`Mistake`] is recognised by computing what it would give from the variant (the
//! transpose, the factors swapped, the angle in degrees as radians, no divide, …) and
//! comparing the answer with that within the same tolerance; only where its result differs
//! from the key, so a mistake that changes nothing in this variant is never reported.
//!
//! ## Error carried forward
//!
//! A part built from earlier parts (M_W from T, R and S; p_V from p_W; the pixel from NDC) is
//! also checked against the student's own earlier values, within the tolerance of this step
//! alone: [`PartReport::consistent_with_previous`] says that it follows from them, and such a
//! part gets its points even where an earlier error makes it differ from the key (Numbas'
//! adaptive marking). A cell is right only when it is right against the key and, where the
//! earlier parts were answered, against the student's own values too. [`Report::first_wrong`]
//! names the step that went wrong first; the parts after it that are consistent with it say so.
//!
//! ## JSON
//!
//! [`Topic`] and [`Mistake`] serialize as their ids (`"world_matrix"`, `"transposed"`);
//! [`Shape`] in snake_case (`{"matrix": {"rows": 4, "cols": 4}}`); an [`Answer`] maps part
//! ids to untagged [`Value`]s, the same names [`key`] uses:
//!
//! ```json
//! {"M_W": [1, 0, 0, 3, 0, 1, 0, -1, 0, 0, 1, -5, 0, 0, 0, 1], "axes": "yaw and roll",
//!  "outside": ["left", "far"], "p_ndc": ["-0,28", "-0,02", "0,9"]}
//! ```
//!
//! Matrices go row by row, quaternions a, b, c, d; `[]` is the empty set; numbers may come as
//! text, with a decimal point or a decimal comma.
//!
//! ## Scores
//!
//! Each part is worth one point: all of it when right or consistent with the earlier parts,
//! otherwise the share of right cells (or options, for a set). Unanswered parts score 0; a
//! value that cannot be read (wrong length, NaN, a choice where numbers belong) is a wrong
//! part with the reason in its notes. Nothing here panics on any answer.

mod answer;
mod cells;
mod euler;
mod marking;
mod mistake;
mod pipeline;
mod projection;
mod quaternions;
mod question;
mod report;
mod rng;
mod scenes;
mod spec;
mod text;
mod tolerance;
mod topic;
mod vertex;

pub use answer::{Answer, Key, SolutionStep, Value};
pub use mistake::Mistake;
pub use question::{Exercise, Given, Part, Shape};
pub use report::{PartReport, Report};
pub use topic::Topic;

use spec::Variant;

fn build(topic: Topic, seed: u64) -> Variant {
    match topic {
        Topic::QuaternionAlgebra => quaternions::algebra(seed),
        Topic::AxisAngle => quaternions::axis_angle(seed),
        Topic::QuaternionToMatrix => quaternions::to_matrix(seed),
        Topic::RotateVector => quaternions::rotate_vector(seed),
        Topic::EulerToQuaternion => euler::to_quaternion(seed),
        Topic::GimbalLock => euler::gimbal_lock(seed),
        Topic::WorldLocal => euler::world_local(seed),
        Topic::WorldMatrix => pipeline::world_matrix(seed),
        Topic::ViewMatrix => pipeline::view_matrix(seed),
        Topic::Projection => projection::projection(seed),
        Topic::VertexPipeline => vertex::vertex_pipeline(seed),
        Topic::ClipPlanes => vertex::clip_planes(seed),
    }
}

/// The variant of `topic` chosen by `seed`: statement, givens (rounded as shown), parts, and
/// for the pipeline topics the whole scene.
#[must_use]
pub fn generate(topic: Topic, seed: u64) -> Exercise {
    build(topic, seed).exercise()
}

/// The key of the variant: every part's right value (computed from the rounded givens) and
/// the solution, step by step.
#[must_use]
pub fn key(topic: Topic, seed: u64) -> Key {
    build(topic, seed).key()
}

/// Marks `answer` for the variant, per part and per cell, naming the mistakes it recognises.
///
/// Never panics: missing parts are unanswered, unreadable ones wrong with a reason.
#[must_use]
pub fn check(topic: Topic, seed: u64, answer: &Answer) -> Report {
    marking::mark(&build(topic, seed), answer)
}

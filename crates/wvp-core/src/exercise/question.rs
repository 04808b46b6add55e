//! What the student sees: the statement, the givens and the parts to answer.

use serde::Serialize;

use super::topic::Topic;
use crate::scene::Scene;

/// One variant of a topic, as shown to the student.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Exercise {
    /// The topic.
    pub topic: Topic,
    /// The seed that chose the variant.
    pub seed: u64,
    /// What to compute, in words.
    pub statement: String,
    /// The parameters as shown to the student, already rounded: the key is computed from
    /// exactly these values.
    pub givens: Vec<Given>,
    /// What to answer, in order (a later part may build on an earlier one).
    pub parts: Vec<Part>,
    /// The pipeline topics' whole scene, in the format of `wvp scene`; `None` for the others.
    pub scene: Option<Scene>,
}

impl Exercise {
    /// The part with this id, if any.
    #[must_use]
    pub fn part(&self, id: &str) -> Option<&Part> {
        self.parts.iter().find(|p| p.id == id)
    }
}

/// A parameter of the variant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Given {
    /// A stable id for programs: "q1", "axis", "angle_deg", "position", …
    pub id: &'static str,
    /// What it is: "q₁", "Axis", "Ship position".
    pub label: String,
    /// Its value as shown: "1 + 2i − 3j + 0k", "(3, −1, −5)", "120°".
    pub value: String,
    /// The same value as numbers, exactly as shown (angles in degrees, quaternions a, b, c, d,
    /// matrices row by row).
    pub numbers: Vec<f64>,
}

/// One thing to answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Part {
    /// The stable id, the key of the answer: "M_W", "p_clip", "q".
    pub id: &'static str,
    /// What to enter: "World matrix M_W".
    pub label: String,
    /// The answer's shape.
    pub shape: Shape,
    /// The decimals asked for; the tolerance is half a unit of the last one plus what the
    /// rounded inputs carry (see the module's documentation).
    pub decimals: usize,
    /// A hint, for after two wrong tries.
    pub hint: String,
}

/// The shape of an answer. Serialized in snake_case: `"scalar"`, `{"vector": 3}`,
/// `"quaternion"`, `{"matrix": {"rows": 4, "cols": 4}}`, `{"choice": [...]}`, `{"set": [...]}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// One number.
    Scalar,
    /// A column vector of this many numbers.
    Vector(usize),
    /// Four numbers a, b, c, d of a + ib + jc + kd.
    Quaternion,
    /// A matrix, entered row by row.
    Matrix {
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
    },
    /// Exactly one of these options.
    Choice(Vec<String>),
    /// Any subset of these options (possibly none).
    Set(Vec<String>),
}

impl Shape {
    /// How many numbers a numeric answer has (0 for a choice or a set).
    #[must_use]
    pub fn cells(&self) -> usize {
        match self {
            Self::Scalar => 1,
            Self::Vector(n) => *n,
            Self::Quaternion => 4,
            Self::Matrix { rows, cols } => rows * cols,
            Self::Choice(_) | Self::Set(_) => 0,
        }
    }
}

//! The student's answer and the key: values by part id, and the worked solution.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// One part's value. Untagged in JSON: `[0.5, 1]` (numbers; matrices row by row, quaternions
/// a, b, c, d), `"yaw and roll"` (a choice), `["left", "far"]` (a set; `[]` is the empty set).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Value {
    /// Numbers, row by row.
    Numbers(Vec<f64>),
    /// One option of a choice.
    Choice(String),
    /// Options of a set.
    Set(Vec<String>),
}

/// A student's answer: part id → value. Parts left out are unanswered.
pub type Answer = BTreeMap<String, Value>;

/// The key of a variant: the right value of every part, and the solution step by step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// Part id → the right value, at full precision (computed from the rounded givens).
    pub values: BTreeMap<String, Value>,
    /// Every step of the solution, with its numbers.
    pub solution: Vec<SolutionStep>,
}

impl Key {
    /// The key's values as an answer, which [`super::check`] marks with full score.
    #[must_use]
    pub fn answer(&self) -> Answer {
        self.values.clone()
    }
}

/// One step of a worked solution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolutionStep {
    /// What the step computes: "Ry(120°)".
    pub title: String,
    /// How, with the numbers (matrix rows on lines of their own).
    pub text: String,
}

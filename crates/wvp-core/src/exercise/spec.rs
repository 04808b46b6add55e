//! A built variant: the exercise, the solution, and per part what is right and what each
//! mistake would give.

use std::collections::BTreeMap;

use super::answer::{Key, SolutionStep, Value};
use super::mistake::Mistake;
use super::question::{Exercise, Given, Part, Shape};
use super::topic::Topic;

/// What a numeric part expects: the values, each cell's tolerance, and what each mistake gives.
pub(super) struct Expected {
    /// The right values, row by row.
    pub values: Vec<f64>,
    /// Each cell's tolerance.
    pub tol: Vec<f64>,
    /// What each mistake gives instead.
    pub mistakes: Vec<(Mistake, Vec<f64>)>,
}

/// The expectation of one part.
pub(super) enum Expect {
    /// Numbers; for a rotation, −q is as right as q.
    Numbers {
        /// Values, tolerances and mistakes.
        expected: Expected,
        /// Whether q and −q are the same answer.
        rotation: bool,
    },
    /// One option.
    Choice {
        /// The right option.
        right: String,
        /// What each mistake picks instead.
        mistakes: Vec<(Mistake, String)>,
    },
    /// A subset of the options.
    Set {
        /// The right subset.
        right: Vec<String>,
        /// What each mistake picks instead.
        mistakes: Vec<(Mistake, Vec<String>)>,
    },
}

/// The student's earlier parts a part is also checked against (error carried forward), and
/// what this part should be given their values.
pub(super) struct Chain {
    /// The ids of the earlier parts, in the order `derive` takes them.
    pub previous: Vec<&'static str>,
    /// The expectation from the student's values of `previous`; `None` when they give none
    /// (a vertex behind the student's camera has no NDC).
    #[allow(clippy::type_complexity)]
    pub derive: Box<dyn Fn(&[&[f64]]) -> Option<Expected>>,
}

/// One part: what is shown, and what is expected.
pub(super) struct PartSpec {
    /// The part as shown.
    pub part: Part,
    /// The expectation.
    pub expect: Expect,
    /// The earlier parts it follows from, if any.
    pub chain: Option<Chain>,
}

/// A variant, built from its topic and seed.
pub(super) struct Variant {
    /// The topic.
    pub topic: Topic,
    /// The seed.
    pub seed: u64,
    /// The statement.
    pub statement: String,
    /// The givens, as shown.
    pub givens: Vec<Given>,
    /// The parts, in order.
    pub specs: Vec<PartSpec>,
    /// The solution, step by step.
    pub solution: Vec<SolutionStep>,
    /// The scene of a pipeline topic.
    pub scene: Option<crate::scene::Scene>,
}

impl Variant {
    /// The exercise as the student sees it.
    pub(super) fn exercise(&self) -> Exercise {
        Exercise {
            topic: self.topic,
            seed: self.seed,
            statement: self.statement.clone(),
            givens: self.givens.clone(),
            parts: self.specs.iter().map(|s| s.part.clone()).collect(),
            scene: self.scene.clone(),
        }
    }

    /// The key: every part's right value and the solution.
    pub(super) fn key(&self) -> Key {
        let values: BTreeMap<String, Value> = self
            .specs
            .iter()
            .map(|s| {
                let v = match &s.expect {
                    Expect::Numbers { expected, .. } => {
                        Value::Numbers(expected.values.iter().map(|v| tidy(*v)).collect())
                    }
                    Expect::Choice { right, .. } => Value::Choice(right.clone()),
                    Expect::Set { right, .. } => Value::Set(right.clone()),
                };
                (s.part.id.to_string(), v)
            })
            .collect();
        Key {
            values,
            solution: self.solution.clone(),
        }
    }

    /// The spec of part `id`.
    pub(super) fn spec(&self, id: &str) -> Option<&PartSpec> {
        self.specs.iter().find(|s| s.part.id == id)
    }
}

/// `v` without the noise of floating-point rounding where a short decimal lies within
/// 10⁻¹² (0.6000000000000001 is 0.6, 6e-17 is 0, −0 is 0), so that a key prints as the
/// numbers it means; far inside every tolerance.
fn tidy(v: f64) -> f64 {
    let r = (v * 1e9).round() / 1e9;
    if (r - v).abs() < 1e-12 { r + 0.0 } else { v }
}

/// A given.
pub(super) fn given(id: &'static str, label: &str, value: String, numbers: Vec<f64>) -> Given {
    Given {
        id,
        label: label.into(),
        value,
        numbers,
    }
}

/// A part.
pub(super) fn part(
    id: &'static str,
    label: &str,
    shape: Shape,
    decimals: usize,
    hint: &str,
) -> Part {
    Part {
        id,
        label: label.into(),
        shape,
        decimals,
        hint: hint.into(),
    }
}

/// A numeric part's spec without a chain.
pub(super) fn numbers(part: Part, expected: Expected, rotation: bool) -> PartSpec {
    PartSpec {
        part,
        expect: Expect::Numbers { expected, rotation },
        chain: None,
    }
}

/// A solution step.
pub(super) fn step(title: impl Into<String>, text: impl Into<String>) -> SolutionStep {
    SolutionStep {
        title: title.into(),
        text: text.into(),
    }
}

impl Variant {
    /// A variant with no parts, for the (never seen) case that no valid one could be drawn:
    /// the engine never panics instead.
    pub(super) fn unavailable(topic: Topic, seed: u64) -> Self {
        Self {
            topic,
            seed,
            statement: "This variant could not be built; try another seed".into(),
            givens: Vec::new(),
            specs: Vec::new(),
            solution: Vec::new(),
            scene: None,
        }
    }
}

//! The marking of an answer: per part and per cell, right or wrong, with the mistakes named.

use serde::Serialize;

use super::mistake::Mistake;
use super::topic::Topic;

/// The marking of a whole answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// The topic.
    pub topic: Topic,
    /// The variant's seed.
    pub seed: u64,
    /// One report per part, in the exercise's order.
    pub parts: Vec<PartReport>,
    /// The sum of the parts' scores.
    pub score: f64,
    /// The highest possible score (one point per part).
    pub max: f64,
    /// The first part that is not right (the step that went wrong first), if any.
    pub first_wrong: Option<&'static str>,
}

impl Report {
    /// The report of the part with this id, if any.
    #[must_use]
    pub fn part(&self, id: &str) -> Option<&PartReport> {
        self.parts.iter().find(|p| p.id == id)
    }
}

/// The marking of one part.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartReport {
    /// The part's id.
    pub id: &'static str,
    /// Whether the answer had a value for it.
    pub answered: bool,
    /// Whether every cell is right (for a rotation, q or −q).
    pub right: bool,
    /// Per cell (per number, or per option of a set), right or wrong.
    pub cells: Vec<bool>,
    /// The mistakes the answer matches, each recognised by what it would give.
    pub mistakes: Vec<Mistake>,
    /// Remarks: why a value could not be read, "−q is the same rotation as q", …
    pub notes: Vec<String>,
    /// Whether the part follows from the student's own earlier parts (error carried forward):
    /// true when those were answered and this one is what they give.
    pub consistent_with_previous: bool,
    /// The points given: all of them when right or consistent with the earlier parts,
    /// otherwise the share of right cells.
    pub score: f64,
    /// The points the part is worth.
    pub max: f64,
}

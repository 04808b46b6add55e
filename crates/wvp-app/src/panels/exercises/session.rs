//! One exercise in progress: the variant, what the student entered, the tries and the last
//! marks. Made when the tab (or the page's `wvp.exercise`) first needs it, never at start.

use wvp_core::exercise::{self, Answer, Exercise, Key, Report, Shape, Topic, Value};

use super::paste;

/// What the student entered for one part.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Entry {
    /// One text per cell, row by row.
    Cells(Vec<String>),
    /// The option picked, if any.
    Choice(Option<String>),
    /// Whether each option is ticked.
    Set(Vec<bool>),
}

/// The rows and columns of a numeric part's cells; `None` for a choice.
#[must_use]
pub fn grid_of(shape: &Shape) -> Option<(usize, usize)> {
    match shape {
        Shape::Scalar => Some((1, 1)),
        Shape::Vector(n) => Some((1, *n)),
        Shape::Quaternion => Some((1, 4)),
        Shape::Matrix { rows, cols } => Some((*rows, *cols)),
        Shape::Choice(_) | Shape::Set(_) => None,
    }
}

impl Entry {
    /// An empty entry for a part of `shape`.
    #[must_use]
    pub fn empty(shape: &Shape) -> Self {
        match shape {
            Shape::Choice(_) => Self::Choice(None),
            Shape::Set(options) => Self::Set(vec![false; options.len()]),
            other => {
                let (r, c) = grid_of(other).unwrap_or((1, 1));
                Self::Cells(vec![String::new(); r * c])
            }
        }
    }

    /// The entry that shows `value` for a part of `shape` (a submitted answer, or the key).
    #[must_use]
    pub fn of(shape: &Shape, value: &Value) -> Self {
        match (shape, value) {
            (Shape::Set(options), Value::Set(picked)) => {
                Self::Set(options.iter().map(|o| picked.contains(o)).collect())
            }
            (_, Value::Choice(c)) => Self::Choice(Some(c.clone())),
            (_, Value::Numbers(v)) => {
                let mut e = Self::empty(shape);
                if let Self::Cells(cells) = &mut e {
                    for (cell, x) in cells.iter_mut().zip(v) {
                        *cell = crate::format::plain(*x);
                    }
                }
                e
            }
            _ => Self::empty(shape),
        }
    }
}

/// A cell that could not be read at the last check, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unread {
    /// The part's index.
    pub part: usize,
    /// The cell's index, row by row.
    pub cell: usize,
    /// Why, in words.
    pub why: String,
    /// Whether it is empty (else it holds text that is not a number).
    pub empty: bool,
}

/// An exercise being worked on.
#[derive(Debug, Clone)]
pub struct Session {
    /// The variant.
    pub exercise: Exercise,
    /// What was entered, per part.
    pub entries: Vec<Entry>,
    /// How many checks found each part wrong.
    pub tries: Vec<u32>,
    /// The marks of the last check.
    pub report: Option<Report>,
    /// The cells the last check could not read.
    pub unread: Vec<Unread>,
    /// The entries as they were at the last check.
    pub checked: Vec<Entry>,
    /// Whether the worked solution is open.
    pub show_solution: bool,
    /// What the last paste into each part did, and whether that was a problem.
    pub pasted: Vec<Option<(String, bool)>>,
    key: Option<Key>,
}

impl Session {
    /// A fresh start on the variant `seed` of `topic`.
    #[must_use]
    pub fn new(topic: Topic, seed: u64) -> Self {
        let exercise = exercise::generate(topic, seed);
        let n = exercise.parts.len();
        Self {
            entries: exercise
                .parts
                .iter()
                .map(|p| Entry::empty(&p.shape))
                .collect(),
            tries: vec![0; n],
            report: None,
            unread: Vec::new(),
            checked: Vec::new(),
            show_solution: false,
            pasted: vec![None; n],
            key: None,
            exercise,
        }
    }

    /// Whether this is the variant `seed` of `topic`.
    #[must_use]
    pub fn is(&self, topic: Topic, seed: u64) -> bool {
        self.exercise.topic == topic && self.exercise.seed == seed
    }

    /// The key and the worked solution (computed when first asked for).
    pub fn key(&mut self) -> &Key {
        let (topic, seed) = (self.exercise.topic, self.exercise.seed);
        self.key.get_or_insert_with(|| exercise::key(topic, seed))
    }

    /// The answer the entries make; a numeric part with an empty or unreadable cell is left
    /// out of it, and its cells are listed in [`Self::unread`].
    pub fn answer(&mut self) -> Answer {
        let mut answer = Answer::new();
        self.unread.clear();
        for (i, (part, entry)) in self.exercise.parts.iter().zip(&self.entries).enumerate() {
            let value = match entry {
                Entry::Cells(cells) => {
                    let read: Vec<_> = cells.iter().map(|c| paste::cell(c)).collect();
                    if read.iter().all(|r| matches!(r, Ok(None))) {
                        continue;
                    }
                    let mut numbers = Vec::with_capacity(read.len());
                    for (cell, r) in read.into_iter().enumerate() {
                        match r {
                            Ok(Some(v)) => numbers.push(v),
                            Ok(None) => self.unread.push(Unread {
                                part: i,
                                cell,
                                why: "is empty".into(),
                                empty: true,
                            }),
                            Err(e) => self.unread.push(Unread {
                                part: i,
                                cell,
                                why: format!("is not read: {e}"),
                                empty: false,
                            }),
                        }
                    }
                    if numbers.len() != cells.len() {
                        continue;
                    }
                    Value::Numbers(numbers)
                }
                Entry::Choice(None) => continue,
                Entry::Choice(Some(c)) => Value::Choice(c.clone()),
                Entry::Set(ticks) => {
                    let Shape::Set(options) = &part.shape else {
                        continue;
                    };
                    Value::Set(
                        options
                            .iter()
                            .zip(ticks)
                            .filter(|(_, t)| **t)
                            .map(|(o, _)| o.clone())
                            .collect(),
                    )
                }
            };
            answer.insert(part.id.to_string(), value);
        }
        answer
    }

    /// Checks what was entered (the page's Check button).
    pub fn check(&mut self) -> Report {
        let answer = self.answer();
        self.mark(&answer)
    }

    /// Checks `answer` as the Check button would, and shows it in the cells (the page's
    /// `wvp.exercise.submit`).
    pub fn submit(&mut self, answer: &Answer) -> Report {
        for (part, entry) in self.exercise.parts.iter().zip(&mut self.entries) {
            *entry = answer
                .get(part.id)
                .map_or_else(|| Entry::empty(&part.shape), |v| Entry::of(&part.shape, v));
        }
        self.unread.clear();
        self.mark(answer)
    }

    fn mark(&mut self, answer: &Answer) -> Report {
        let report = exercise::check(self.exercise.topic, self.exercise.seed, answer);
        for (i, part) in self.exercise.parts.iter().enumerate() {
            let wrong = report
                .parts
                .iter()
                .any(|r| r.id == part.id && r.answered && !r.right);
            if wrong && let Some(t) = self.tries.get_mut(i) {
                *t += 1;
            }
        }
        self.report = Some(report.clone());
        self.checked.clone_from(&self.entries);
        report
    }

    /// Whether part `i`'s hint is shown: after two checks found it wrong, until it is right.
    #[must_use]
    pub fn hint_shown(&self, i: usize) -> bool {
        let right = self.report.as_ref().is_some_and(|r| {
            r.parts
                .iter()
                .any(|p| Some(p.id) == self.exercise.parts.get(i).map(|q| q.id) && p.right)
        });
        self.tries.get(i).is_some_and(|t| *t >= 2) && !right
    }
}

//! "Exercises": a seeded variant of a topic to compute by hand, entered cell by cell (or pasted
//! whole), checked cell by cell with the mistake named, a hint after two wrong tries, the worked
//! solution, and the variant's scene in the explorer. The check is for practice: the key is in
//! the page.
//!
//! Children: [`session`] (the variant and what was entered), [`inputs`] (the cells and the
//! paste), [`report`] (the marks in colour and in words, the key, the solution), [`paste`] (the
//! pure reader of typed and pasted numbers).

use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};
use wvp_core::Scene;
use wvp_core::exercise::{Report, Topic};

pub mod inputs;
pub mod paste;
pub mod report;
pub mod session;

use crate::panels::context::PanelCx;
use crate::theme;
use crate::widgets;
use session::Session;

/// The tab's part of the link: `#ex=world_matrix&seed=3&key=1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct State {
    /// The topic picked, by its stable id; none before one is picked.
    #[serde(with = "topic_id")]
    pub topic: Option<Topic>,
    /// The variant: the same seed gives the same numbers to everyone.
    pub seed: u64,
    /// Whether the key is shown beside the question (for the teacher).
    pub key: bool,
}

impl Default for State {
    fn default() -> Self {
        Self {
            topic: None,
            seed: 1,
            key: false,
        }
    }
}

/// The topic as its id in the link (`world_matrix`), so links stay stable.
mod topic_id {
    use serde::{Deserialize as _, Deserializer, Serializer};
    use wvp_core::exercise::Topic;

    // serde's `with` passes a reference to the field (`&Option<Topic>`).
    #[allow(clippy::ref_option)]
    pub fn serialize<S: Serializer>(t: &Option<Topic>, s: S) -> Result<S::Ok, S::Error> {
        match t {
            Some(t) => s.serialize_str(t.id()),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Topic>, D::Error> {
        let Some(id) = Option::<String>::deserialize(d)? else {
            return Ok(None);
        };
        Topic::from_id(&id).map(Some).ok_or_else(|| {
            let ids: Vec<String> = Topic::ALL.iter().map(|t| format!("`{}`", t.id())).collect();
            serde::de::Error::custom(format!(
                "unknown variant `{id}`, expected one of {}",
                ids.join(", ")
            ))
        })
    }
}

/// What the tab remembers between frames (not part of the link): the exercise in progress.
#[derive(Debug, Clone, Default)]
pub struct Transient {
    session: Option<Session>,
}

impl Transient {
    /// The exercise of `state`, made when first needed (and again when the variant changed);
    /// `None` before a topic is picked.
    pub fn session(&mut self, state: &State) -> Option<&mut Session> {
        let topic = state.topic?;
        if !self
            .session
            .as_ref()
            .is_some_and(|s| s.is(topic, state.seed))
        {
            self.session = Some(Session::new(topic, state.seed));
        }
        self.session.as_mut()
    }
}

/// What the panel reads and edits.
pub struct Cx<'a> {
    /// Display settings, notes, editability and the GPU.
    pub panel: PanelCx<'a>,
    /// The topic, the variant and whether the key is shown.
    pub state: &'a mut State,
    /// The exercise in progress.
    pub ui_state: &'a mut Transient,
}

/// What the user asked for that the app carries out.
#[derive(Debug, Clone, Default)]
pub struct Outcome {
    /// The marks of a check made in this frame (the page hears of each).
    pub checked: Option<Report>,
    /// The variant's scene, to show in the pipeline tab.
    pub open: Option<Scene>,
}

/// A new variant's seed, from 1 to 9999 and not `seed`: mixed with `salt` (the time the page has
/// been open), so that two students pressing "New variant" get different ones.
#[must_use]
pub fn next_seed(seed: u64, salt: u64) -> u64 {
    // SplitMix64's finalizer: nearby inputs give unrelated outputs.
    let mut z = seed ^ salt.rotate_left(29) ^ 0x9E37_79B9_7F4A_7C15;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    let next = z % 9999 + 1;
    if next == seed { next % 9999 + 1 } else { next }
}

/// The topic whose id is `id` (`world_matrix`).
///
/// # Errors
/// When `id` is not a topic's id, the message says which ids are.
pub fn topic_of(id: &str) -> Result<Topic, String> {
    Topic::from_id(id).ok_or_else(|| {
        let ids: Vec<&str> = Topic::ALL.iter().map(|t| t.id()).collect();
        let shown = wvp_core::format::escape_within(id, 60);
        format!("“{shown}” is not a topic: one of {}", ids.join(", "))
    })
}

/// The notice after "Open this variant in the explorer".
#[must_use]
pub fn opened(state: &State) -> String {
    let title = state.topic.map_or("", Topic::title);
    format!("The scene of the exercise {title}, variant {}", state.seed)
}

/// The words that say what the check is.
pub const PRACTICE: &str = "For practice: the key is in the page, so this check is not an exam";

/// Shows the tab.
pub fn ui(ui: &mut Ui, cx: &mut Cx<'_>) -> Outcome {
    let mut outcome = Outcome::default();
    crate::a11y::tab_panel(ui, None);
    crate::a11y::announce_edit(ui, String::new);
    crate::page::scroll_vertical(ui, "exercises", |ui| {
        // A line of text reads badly wider than this.
        ui.set_max_width(ui.available_width().min(980.0));
        widgets::heading_at(ui, 1, "Exercises to compute by hand");
        let warn = theme::of(ui).warn;
        widgets::tag(ui, PRACTICE, warn);
        picker(ui, cx);
        let state = *cx.state;
        let Some(session) = cx.ui_state.session(&state) else {
            ui.label("Pick a topic: each variant has its own numbers, the same for everyone");
            ui.horizontal_wrapped(|ui| {
                for t in Topic::ALL {
                    if ui.button(t.title()).clicked() {
                        cx.state.topic = Some(t);
                    }
                }
            });
            return;
        };
        ui.separator();
        question(ui, session, state.key, cx.panel.editable, &mut outcome);
    });
    outcome
}

/// The topic, "New variant" and the variant's number.
fn picker(ui: &mut Ui, cx: &mut Cx<'_>) {
    let s = &mut *cx.state;
    ui.horizontal_wrapped(|ui| {
        let l = ui.label("Topic");
        let shown = s.topic.map_or("Pick a topic", Topic::title);
        egui::ComboBox::from_id_salt("exercise-topic")
            .selected_text(shown)
            .width(260.0)
            .show_ui(ui, |ui| {
                for t in Topic::ALL {
                    ui.selectable_value(&mut s.topic, Some(t), t.title());
                }
            })
            .response
            .labelled_by(l.id);
        if s.topic.is_some() {
            if ui
                .button("New variant")
                .on_hover_text("Other numbers, the same task; the variant goes into the link")
                .clicked()
            {
                // Whole milliseconds since the page opened: different for each student.
                #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                let salt = (ui.input(|i| i.time) * 1000.0) as u64;
                s.seed = next_seed(s.seed, salt);
            }
            ui.label(RichText::new(format!("Variant {}", s.seed)).weak());
        }
    });
}

/// Below this width (points) the givens go under their labels instead of beside them.
const GIVENS_SIDE_BY_SIDE: f32 = 560.0;

/// The statement, the givens, the parts with their inputs and marks, and the actions.
fn question(ui: &mut Ui, session: &mut Session, show_key: bool, editable: bool, out: &mut Outcome) {
    ui.label(RichText::new(session.exercise.topic.title()).strong());
    ui.add(egui::Label::new(&session.exercise.statement).wrap());
    if !session.exercise.givens.is_empty() {
        // The engine writes its givens with the point; shown in the page's separator.
        let decimal = crate::number_input::decimal(ui.ctx());
        let value_of = |g: &wvp_core::exercise::Given| {
            let text = wvp_core::format::in_separator(&g.value, decimal);
            egui::Label::new(RichText::new(text.as_ref()).monospace()).wrap()
        };
        if ui.available_width() < GIVENS_SIDE_BY_SIDE {
            // Narrow (a phone): each value under its label, so that a matrix keeps its rows whole.
            for g in &session.exercise.givens {
                ui.label(&g.label);
                ui.indent(("given", g.id), |ui| ui.add(value_of(g)));
            }
        } else {
            egui::Grid::new("exercise-givens")
                .num_columns(2)
                .show(ui, |ui| {
                    for g in &session.exercise.givens {
                        ui.label(&g.label);
                        ui.add(value_of(g));
                        ui.end_row();
                    }
                });
        }
    }
    let key = show_key.then(|| session.key().clone());
    // The parts side by side where they fit (three 4 × 4 matrices at 1280 points), each with its
    // marks under it; Tab still goes through one part's cells before the next part's.
    let block = inputs::BLOCK_WIDTH * if show_key { 2.0 } else { 1.0 };
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // a small count, ≥ 0
    let per_row = ((ui.available_width() / block).floor() as usize).max(1);
    let n = session.exercise.parts.len();
    ui.separator();
    let mut enter = false;
    for first in (0..n).step_by(per_row) {
        let mut one = |ui: &mut Ui, i: usize| {
            let key_left = inputs::part(ui, session, i, editable, key.as_ref(), &mut enter);
            report::part_marks(ui, session, i);
            if key_left && let Some(k) = &key {
                inputs::key_under(ui, &session.exercise.parts[i], k);
            }
        };
        if per_row == 1 {
            one(ui, first);
        } else {
            ui.horizontal_top(|ui| {
                for i in first..(first + per_row).min(n) {
                    ui.vertical(|ui| {
                        ui.set_width(block - 24.0);
                        one(ui, i);
                    });
                    ui.add_space(16.0);
                }
            });
        }
        ui.separator();
    }
    ui.horizontal_wrapped(|ui| {
        let check = ui
            .add_enabled(editable, egui::Button::new("Check"))
            .on_hover_text("Marks each cell; for practice, nothing is recorded");
        if check.clicked() || (enter && editable) {
            out.checked = Some(session.check());
        }
        let solution = if session.show_solution {
            "Hide solution"
        } else {
            "Show solution"
        };
        if ui.button(solution).clicked() {
            session.show_solution = !session.show_solution;
        }
        if let Some(scene) = &session.exercise.scene
            && ui
                .button("Open this variant in the explorer")
                .on_hover_text("Its scene in the Starship pipeline tab, every matrix and stage")
                .clicked()
        {
            out.open = Some(scene.clone());
        }
    });
    report::summary(ui, session);
    if session.show_solution {
        let key = session.key().clone();
        report::solution(ui, &key);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_variant_is_another_seed_in_range() {
        for seed in [0, 1, 2, 9999, u64::MAX] {
            for salt in [0, 1, 1234, 99_999] {
                let n = next_seed(seed, salt);
                assert!((1..=9999).contains(&n), "{n}");
                assert_ne!(n, seed);
            }
        }
        assert_ne!(
            next_seed(1, 10),
            next_seed(1, 11),
            "the time makes a difference"
        );
    }
}

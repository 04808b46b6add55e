//! The tabs: each a parent module whose children are its sections; each shows data the core
//! computed and edits its own part of the state.

pub mod context;
pub mod euler;
pub mod exercises;
pub mod notes;
pub mod pipeline;
pub mod quaternions;

pub use context::PanelCx;

/// What the panels remember between frames that is not a user choice (it is not in the link).
#[derive(Debug, Clone, Default)]
pub struct UiState {
    /// The Starship pipeline tab's.
    pub pipeline: pipeline::Transient,
    /// The Euler angles tab's.
    pub euler: euler::Transient,
    /// The Quaternions tab's.
    pub quaternions: quaternions::Transient,
    /// The Exercises tab's: the exercise in progress.
    pub exercises: exercises::Transient,
}

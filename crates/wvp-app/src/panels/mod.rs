//! One panel per file.

pub mod editor;
pub mod euler;
pub mod notes;
pub mod pipeline;
pub mod quaternions;
pub mod screen_plot;

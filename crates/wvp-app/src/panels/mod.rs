//! One panel per file; each shows data the core computed and edits its part of the state.

pub mod axis_angle;
pub mod camera_image;
pub mod editor;
pub mod euler;
pub mod export;
pub mod gimbal;
pub mod motion;
pub mod notes;
pub mod observer;
pub mod pipeline;
pub mod quaternions;
pub mod slerp;
pub mod stages;

/// What the panels remember between frames that is not a user choice (it is not in the link).
#[derive(Debug, Clone, Default)]
pub struct UiState {
    /// Whether the inputs' side panel is closed (medium layout).
    pub inputs_closed: bool,
    /// The camera image's rect in this frame, in points, when it is wholly on screen (for "Save
    /// camera image"); `None` when it is not.
    pub plot_rect: Option<egui::Rect>,
    /// "Save camera image" was chosen.
    pub screenshot_requested: bool,
    /// The screenshot asked for, once the painter delivers it.
    pub screenshot: Option<export::PendingShot>,
    /// The stop the journey through the spaces is moving to.
    pub journey_target: Option<f64>,
    /// An angle on its way to a gimbal lock, and the ring being dragged.
    pub gimbal: gimbal::Transient,
    /// Whether the world and local steps are playing.
    pub motion: motion::Transient,
    /// Whether slerp and matrix lerp are playing.
    pub slerp: slerp::Transient,
}

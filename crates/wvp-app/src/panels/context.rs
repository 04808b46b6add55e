//! What every panel is given besides its own state: display settings, notes, editability, GPU.

use crate::display::Display;
use crate::notes::Notes;
use crate::views3d::Gpu;

/// The part of a panel's context that every tab shares.
pub struct PanelCx<'a> {
    /// How things are shown.
    pub display: Display,
    /// The seed notes, shown beside what they concern.
    pub notes: &'a Notes,
    /// Whether the inputs can be edited (not in a read-only embed).
    pub editable: bool,
    /// The GPU side of the 3D views, when eframe runs on wgpu.
    pub gpu: Option<&'a mut Gpu>,
}

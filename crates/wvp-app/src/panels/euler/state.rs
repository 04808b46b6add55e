//! The Euler angles tab's inputs, as the link and the JSON API hold them.

use serde::{Deserialize, Serialize};
use wvp_core::{EulerAngles, Quaternion};

/// The panel's inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct State {
    /// Yaw, pitch, roll in degrees.
    pub angles_deg: [f64; 3],
    /// The copy stepped in world space, q ← Δq · q.
    pub world: Quaternion,
    /// The copy stepped in local space, q ← q · Δq.
    pub local: Quaternion,
    /// Steps taken since both copies left the start.
    pub steps: u32,
    /// The angles both copies started from: when the angles change, they start again.
    pub started_from: [f64; 3],
    /// Δq's axis: 0 = x, 1 = y, 2 = z.
    pub delta_axis: usize,
    /// Δq's angle, degrees.
    pub delta_deg: f64,
    /// The last increment's problem, if any.
    #[serde(skip)]
    pub problem: Option<String>,
}

impl Default for State {
    fn default() -> Self {
        let start = EulerAngles::from_degrees(120.0, 45.0, 30.0).to_quaternion();
        Self {
            angles_deg: [120.0, 45.0, 30.0],
            world: start,
            local: start,
            steps: 0,
            started_from: [120.0, 45.0, 30.0],
            delta_axis: 1,
            delta_deg: 6.0,
            problem: None,
        }
    }
}

//! Why a step of the pipeline failed: the step that can overflow, and a rejected field or an overflow.

use crate::error::SceneError;

/// The steps that can overflow, in the order they are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Step {
    WorldMatrix,
    ViewMatrix,
    Projection,
    ViewProjection,
    ViewWorld,
    Wvp,
    Gpu,
    World,
    View,
    Clip,
}

impl Step {
    pub(super) fn name(self) -> &'static str {
        match self {
            Self::WorldMatrix => "M_W",
            Self::ViewMatrix => "M_V",
            Self::Projection => "M_P",
            Self::ViewProjection => "M_P · M_V",
            Self::ViewWorld => "M_V · M_W",
            Self::Wvp => "M_WVP",
            Self::Gpu => "C_wgpu · M_WVP",
            Self::World => "p_W = M_W × p_L",
            Self::View => "p_V = M_V × p_W",
            Self::Clip => "p_C = M_WVP × p_L",
        }
    }
}

/// Why the matrices could not be built: a rejected field, or a product beyond f64.
pub(super) enum Failure {
    Scene(SceneError),
    Overflow(Step),
}

impl From<SceneError> for Failure {
    fn from(e: SceneError) -> Self {
        Self::Scene(e)
    }
}

//! The per-vertex stages of the trace, each with its step, formula and convention.

use serde::Serialize;

use super::keys::StageKey;
use crate::projection::DepthRange;
use crate::scene::{Projection, Scene};

/// One stage of the per-vertex pipeline.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stage {
    /// Key of the stage in each vertex of the JSON: "object", "world", …
    pub key: StageKey,
    /// The slides' step: "Step I.b", …
    pub step: &'static str,
    /// Name of the space ([`StageKey::name`]).
    pub name: &'static str,
    /// The formula.
    pub formula: &'static str,
    /// The convention it follows.
    pub convention: String,
}

impl Stage {
    fn new(key: StageKey, step: &'static str, formula: &'static str, convention: String) -> Self {
        Self {
            key,
            step,
            name: key.name(),
            formula,
            convention,
        }
    }
}

/// The stages of `scene`, in order, with the conventions of its projection and depth range.
pub(super) fn stages(scene: &Scene) -> Vec<Stage> {
    let depth = scene.camera.depth;
    let persp = matches!(scene.camera.projection, Projection::Perspective { .. });
    vec![
        Stage::new(
            StageKey::Object,
            "Model",
            "p_M = (x, y, z)",
            "model space, right-handed, the ship modelled along −z".into(),
        ),
        Stage::new(
            StageKey::Local,
            "Step I.a",
            "p_L = (x, y, z, 1)",
            "a fourth component equal to one".into(),
        ),
        Stage::new(
            StageKey::World,
            "Step I.b",
            "p_W = M_W × p_L",
            "column vectors, M_W = T · R · S".into(),
        ),
        Stage::new(
            StageKey::View,
            "Step II",
            "p_V = M_V × p_W",
            "right-handed, camera at the origin looking down −z, y up".into(),
        ),
        Stage::new(
            StageKey::Clip,
            "Step III",
            "p_C = M_P × p_V = M_WVP × p_L",
            format!(
                "{}; inside when −w ≤ x, y ≤ w and {} ≤ z ≤ w",
                depth.label(),
                if depth == DepthRange::ZeroToOne {
                    "0"
                } else {
                    "−w"
                }
            ),
        ),
        Stage::new(
            StageKey::Ndc,
            "Step IV",
            "(x_n, y_n, z_n) = (x_C / w_C, y_C / w_C, z_C / w_C)",
            if persp {
                format!("needs w_C > 0; x, y ∈ [−1, 1], {}", depth.label())
            } else {
                format!("w_C = 1 for a parallel projection; {}", depth.label())
            },
        ),
        Stage::new(
            StageKey::Pixel,
            "Step V",
            "(x_s, y_s) = ((S_w − 1)/2 · (1 + x_n), (S_h − 1)/2 · (1 − y_n))",
            "as the slide's formula states: origin at the top-left pixel centre, y down".into(),
        ),
        Stage::new(
            StageKey::PixelYUp,
            "Step V (table)",
            "(x_s, y_s) = ((S_w − 1)/2 · (1 + x_n), (S_h − 1)/2 · (1 + y_n))",
            "as the slide's pixel table has it: origin at the bottom-left, y up".into(),
        ),
    ]
}

//! The keys of the trace's matrices and stages, with their JSON keys, symbols and names.

use serde::Serialize;

/// A matrix of the trace. [`MatrixKey::as_str`] is its key in the JSON and CSV exports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MatrixKey {
    /// T, the ship's translation.
    WorldTranslation,
    /// Ry, the ship's yaw.
    WorldYaw,
    /// Rx, the ship's pitch.
    WorldPitch,
    /// Rz, the ship's roll.
    WorldRoll,
    /// R(q), the ship's rotation given as a quaternion.
    WorldRotation,
    /// S, the ship's scaling.
    WorldScale,
    /// M_W = T · R · S.
    WorldFromObject,
    /// Rz(−ρ), the camera's roll undone.
    ViewRoll,
    /// Rx(−β), the camera's pitch undone.
    ViewPitch,
    /// Ry(−α), the camera's yaw undone.
    ViewYaw,
    /// R_c, the look-at camera's axes as rows.
    ViewRotation,
    /// T(−c), the camera's position undone.
    ViewTranslation,
    /// M_V.
    ViewFromWorld,
    /// M_P.
    ClipFromView,
    /// M_P · M_V.
    ClipFromWorld,
    /// M_WVP = M_P · M_V · M_W.
    ClipFromObject,
    /// C_wgpu, the depth conversion to wgpu's clip space.
    GpuClipFromClip,
    /// C_wgpu · M_WVP, what the renderer multiplies the vertices with.
    GpuClipFromObject,
}

impl MatrixKey {
    /// Every key, in pipeline order.
    pub const ALL: [Self; 18] = [
        Self::WorldTranslation,
        Self::WorldYaw,
        Self::WorldPitch,
        Self::WorldRoll,
        Self::WorldRotation,
        Self::WorldScale,
        Self::WorldFromObject,
        Self::ViewRoll,
        Self::ViewPitch,
        Self::ViewYaw,
        Self::ViewRotation,
        Self::ViewTranslation,
        Self::ViewFromWorld,
        Self::ClipFromView,
        Self::ClipFromWorld,
        Self::ClipFromObject,
        Self::GpuClipFromClip,
        Self::GpuClipFromObject,
    ];

    /// The stable key of the JSON and CSV exports: `world_from_object`, `world_translation`, …
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::WorldTranslation => "world_translation",
            Self::WorldYaw => "world_yaw",
            Self::WorldPitch => "world_pitch",
            Self::WorldRoll => "world_roll",
            Self::WorldRotation => "world_rotation",
            Self::WorldScale => "world_scale",
            Self::WorldFromObject => "world_from_object",
            Self::ViewRoll => "view_roll",
            Self::ViewPitch => "view_pitch",
            Self::ViewYaw => "view_yaw",
            Self::ViewRotation => "view_rotation",
            Self::ViewTranslation => "view_translation",
            Self::ViewFromWorld => "view_from_world",
            Self::ClipFromView => "clip_from_view",
            Self::ClipFromWorld => "clip_from_world",
            Self::ClipFromObject => "clip_from_object",
            Self::GpuClipFromClip => "gpu_clip_from_clip",
            Self::GpuClipFromObject => "gpu_clip_from_object",
        }
    }

    /// The key whose [`MatrixKey::as_str`] is `key`.
    #[must_use]
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.as_str() == key)
    }

    /// The slides' symbol: "T", "Ry", "M_W", "M_WVP", … For [`MatrixKey::ClipFromView`]
    /// "M_P"; [`super::MatrixInfo::symbol`] says which projection ("M_P-Persp", "M_P-Ort").
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::WorldTranslation | Self::ViewTranslation => "T",
            Self::WorldYaw | Self::ViewYaw => "Ry",
            Self::WorldPitch | Self::ViewPitch => "Rx",
            Self::WorldRoll | Self::ViewRoll => "Rz",
            Self::WorldRotation => "R(q)",
            Self::WorldScale => "S",
            Self::WorldFromObject => "M_W",
            Self::ViewRotation => "R_c",
            Self::ViewFromWorld => "M_V",
            Self::ClipFromView => "M_P",
            Self::ClipFromWorld => "M_VP",
            Self::ClipFromObject => "M_WVP",
            Self::GpuClipFromClip => "C_wgpu",
            Self::GpuClipFromObject => "C_wgpu · M_WVP",
        }
    }

    /// A short human name. For [`MatrixKey::ClipFromView`] "Projection matrix";
    /// [`super::MatrixInfo::name`] says which ("Perspective projection", "Parallel projection").
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::WorldTranslation => "Translation",
            Self::WorldYaw => "Yaw",
            Self::WorldPitch => "Pitch",
            Self::WorldRoll => "Roll",
            Self::WorldRotation => "Rotation",
            Self::WorldScale => "Scaling",
            Self::WorldFromObject => "World matrix",
            Self::ViewRoll => "Roll⁻¹",
            Self::ViewPitch => "Pitch⁻¹",
            Self::ViewYaw => "Yaw⁻¹",
            Self::ViewRotation => "Camera axes (rows u, v, w)",
            Self::ViewTranslation => "Translation⁻¹",
            Self::ViewFromWorld => "View matrix",
            Self::ClipFromView => "Projection matrix",
            Self::ClipFromWorld => "View-projection",
            Self::ClipFromObject => "World-View-Projection",
            Self::GpuClipFromClip => "Depth conversion for wgpu",
            Self::GpuClipFromObject => "Matrix fed to wgpu",
        }
    }
}

impl std::fmt::Display for MatrixKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Serialize for MatrixKey {
    /// As [`MatrixKey::as_str`].
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

/// A stage of the per-vertex pipeline. [`StageKey::as_str`] is its key in each vertex of the
/// JSON export and in the CSV.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum StageKey {
    /// p_M, the model's coordinates.
    Object,
    /// p_L = (p_M, 1), Step I.a.
    Local,
    /// p_W, Step I.b.
    World,
    /// p_V, Step II.
    View,
    /// p_C, Step III.
    Clip,
    /// Normalized coordinates, Step IV.
    Ndc,
    /// Pixels with y down, Step V as the formula states it.
    Pixel,
    /// Pixels with y up, Step V as the slide's table has it.
    PixelYUp,
}

impl StageKey {
    /// Every stage, in pipeline order.
    pub const ALL: [Self; 8] = [
        Self::Object,
        Self::Local,
        Self::World,
        Self::View,
        Self::Clip,
        Self::Ndc,
        Self::Pixel,
        Self::PixelYUp,
    ];

    /// The stable key of the exports: `object`, `local`, …, `pixel_y_up`.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Object => "object",
            Self::Local => "local",
            Self::World => "world",
            Self::View => "view",
            Self::Clip => "clip",
            Self::Ndc => "ndc",
            Self::Pixel => "pixel",
            Self::PixelYUp => "pixel_y_up",
        }
    }

    /// The key whose [`StageKey::as_str`] is `key`.
    #[must_use]
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.as_str() == key)
    }

    /// The slides' symbol of the point at this stage: "p_M", "p_W", …, "p_s".
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::Object => "p_M",
            Self::Local => "p_L",
            Self::World => "p_W",
            Self::View => "p_V",
            Self::Clip => "p_C",
            Self::Ndc => "p_n",
            Self::Pixel | Self::PixelYUp => "p_s",
        }
    }

    /// The name of the space, as the stage table shows it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Object => "Local coordinates",
            Self::Local => "Homogeneous local coordinates",
            Self::World => "World space",
            Self::View => "Camera space",
            Self::Clip => "Clipping coordinates",
            Self::Ndc => "Normalized screen coordinates",
            Self::Pixel => "Pixel coordinates (y down)",
            Self::PixelYUp => "Pixel coordinates (y up)",
        }
    }

    /// How many components the stage has: 3 for p_M and NDC, 2 for pixels, 4 for the
    /// homogeneous stages.
    #[must_use]
    pub const fn component_count(self) -> usize {
        match self {
            Self::Object | Self::Ndc => 3,
            Self::Pixel | Self::PixelYUp => 2,
            Self::Local | Self::World | Self::View | Self::Clip => 4,
        }
    }
}

impl std::fmt::Display for StageKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Serialize for StageKey {
    /// As [`StageKey::as_str`].
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_reads_back_and_none_repeats() {
        for k in MatrixKey::ALL {
            assert_eq!(MatrixKey::from_key(k.as_str()), Some(k));
        }
        for k in StageKey::ALL {
            assert_eq!(StageKey::from_key(k.as_str()), Some(k));
        }
        assert_eq!(MatrixKey::from_key("nope"), None);
        let mut m: Vec<_> = MatrixKey::ALL.iter().map(|k| k.as_str()).collect();
        m.sort_unstable();
        m.dedup();
        assert_eq!(m.len(), MatrixKey::ALL.len());
    }
}

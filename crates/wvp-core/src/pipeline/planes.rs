//! The six planes of the view volume, and which of them a clip-space point lies outside of.

use glam::DVec4;
use serde::Serialize;

use crate::projection::DepthRange;

/// A plane of the view volume.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Plane {
    /// x_C < −w_C.
    Left,
    /// x_C > w_C.
    Right,
    /// y_C < −w_C.
    Bottom,
    /// y_C > w_C.
    Top,
    /// z_C < −w_C (or < 0 for z ∈ [0, 1]).
    Near,
    /// z_C > w_C.
    Far,
}

impl Plane {
    /// All six, in the order of the tests.
    pub const ALL: [Self; 6] = [
        Self::Left,
        Self::Right,
        Self::Bottom,
        Self::Top,
        Self::Near,
        Self::Far,
    ];

    /// Lower-case name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
            Self::Bottom => "bottom",
            Self::Top => "top",
            Self::Near => "near",
            Self::Far => "far",
        }
    }

    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// A set of [`Plane`]s in one byte: what a vertex is outside of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Planes(u8);

impl Planes {
    /// No plane.
    pub const NONE: Self = Self(0);

    /// Whether `plane` is in the set.
    #[must_use]
    pub fn contains(self, plane: Plane) -> bool {
        self.0 & plane.bit() != 0
    }

    /// The set with `plane` added.
    #[must_use]
    pub fn with(self, plane: Plane) -> Self {
        Self(self.0 | plane.bit())
    }

    /// Whether the set is empty.
    #[must_use]
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// How many planes are in the set.
    #[must_use]
    pub fn len(self) -> usize {
        self.0.count_ones() as usize
    }

    /// The planes in the set, in [`Plane::ALL`] order.
    pub fn iter(self) -> impl Iterator<Item = Plane> {
        Plane::ALL.into_iter().filter(move |p| self.contains(*p))
    }
}

impl FromIterator<Plane> for Planes {
    fn from_iter<I: IntoIterator<Item = Plane>>(iter: I) -> Self {
        iter.into_iter().fold(Self::NONE, Self::with)
    }
}

impl Serialize for Planes {
    /// As the list of plane names, e.g. `["left", "far"]`.
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
    }
}

/// The planes of the view volume a clip-space point lies outside of.
///
/// Each test is written as the negation of "inside", so a NaN coordinate, which passes no
/// comparison, is outside every plane it takes part in and never inside.
#[must_use]
pub fn outside_planes(p_clip: DVec4, depth: DepthRange) -> Planes {
    let w = p_clip.w;
    let near_bound = match depth {
        DepthRange::NegativeOneToOne => -w,
        DepthRange::ZeroToOne => 0.0,
    };
    // `passes(a, b)` is a ≤ b, false for NaN; a plane's bit is set when its test does not pass.
    let passes = |a: f64, b: f64| a <= b;
    let bit = |pass: bool, plane: Plane| if pass { 0 } else { plane.bit() };
    Planes(
        bit(passes(-w, p_clip.x), Plane::Left)
            | bit(passes(p_clip.x, w), Plane::Right)
            | bit(passes(-w, p_clip.y), Plane::Bottom)
            | bit(passes(p_clip.y, w), Plane::Top)
            | bit(passes(near_bound, p_clip.z), Plane::Near)
            | bit(passes(p_clip.z, w), Plane::Far),
    )
}

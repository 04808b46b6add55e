//! How things are shown (decimals, decimal comma, theme, scale, embed modes): settings that
//! change no number.

use serde::{Deserialize, Serialize};
use wvp_core::format::Separator;

use crate::format::Digits;

/// How things are shown; none of it changes a number.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Display {
    /// Decimals shown (the slides show 2).
    pub decimals: usize,
    /// The decimal separator of every number shown (`decimal=comma` in a link); when a link
    /// does not say, the browser's language decides (`StartOptions::languages`). Inputs read
    /// both separators whatever it is; code (Copy as GLM code) always has the point.
    pub decimal: Separator,
    /// Whether matrices and tables are compared with the slide's printed values.
    pub compare: bool,
    /// Light, dark, or whatever the system prefers.
    pub theme: ThemeChoice,
    /// Text and widget size, 1 = 100 % (for projectors).
    #[serde(serialize_with = "shortest_f32")]
    pub scale: f32,
    /// No tab bar and no menus: one panel, for a small embed (`ui=compact` in a link).
    pub compact: bool,
    /// Inputs shown but not editable: a fixed illustration (`ui=readonly` in a link).
    pub readonly: bool,
}

impl Default for Display {
    fn default() -> Self {
        Self {
            decimals: 2,
            decimal: Separator::Point,
            compare: true,
            theme: ThemeChoice::System,
            scale: 1.0,
            compact: false,
            readonly: false,
        }
    }
}

impl Display {
    /// The smallest and largest [`Self::scale`].
    pub const SCALE_RANGE: std::ops::RangeInclusive<f32> = 0.5..=3.0;
    /// The largest [`Self::decimals`].
    pub const MAX_DECIMALS: usize = 8;

    /// How numbers are written: [`Self::decimals`] decimals with [`Self::decimal`].
    #[must_use]
    pub const fn digits(&self) -> Digits {
        Digits {
            decimals: self.decimals,
            decimal: self.decimal,
        }
    }

    /// The same settings with every value inside its range: a link or a script may ask for
    /// anything.
    #[must_use]
    pub fn clamped(self) -> Self {
        let scale = if self.scale.is_finite() {
            self.scale
                .clamp(*Self::SCALE_RANGE.start(), *Self::SCALE_RANGE.end())
        } else {
            1.0
        };
        Self {
            decimals: self.decimals.min(Self::MAX_DECIMALS),
            scale,
            ..self
        }
    }
}

/// Which colours the page uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThemeChoice {
    /// Follow the system's (or browser's) light/dark preference.
    #[default]
    System,
    /// Dark text on a light background.
    Light,
    /// Light text on a dark background.
    Dark,
}

/// An `f32` written as the shortest decimal that reads back as it (`1.1`, not the
/// `1.100000023841858` that its exact value as an `f64` prints), so that links and the state's
/// JSON carry no float noise. Deserializing that decimal as an `f32` gives the same value.
fn shortest_f32<S: serde::Serializer>(v: &f32, s: S) -> Result<S::Ok, S::Error> {
    // `f32`'s Display is the shortest round-trip decimal; read as an f64 it is the nearest f64.
    let decimal: f64 = v.to_string().parse().unwrap_or_else(|_| f64::from(*v));
    s.serialize_f64(decimal)
}

//! How the page arranges itself for the width it has, from a phone (360 CSS px) to a wide
//! monitor (2560): widths are in points, which are CSS pixels divided by the text size, so
//! browser zoom and the text-size control reflow the page as a narrower window would.

/// The arrangement of a panel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// One column: inputs, then the views, then the tables (phones, small embeds).
    Narrow,
    /// Inputs in a side panel that can be closed; views and tables in one column beside it.
    Medium,
    /// Three columns: inputs, tables, views.
    Wide,
}

impl Layout {
    /// Below this width, one column.
    pub const NARROW_BELOW: f32 = 900.0;
    /// From this width, three columns.
    pub const WIDE_FROM: f32 = 1200.0;

    /// The layout for `width` points.
    #[must_use]
    pub fn for_width(width: f32) -> Self {
        if width < Self::NARROW_BELOW {
            Self::Narrow
        } else if width < Self::WIDE_FROM {
            Self::Medium
        } else {
            Self::Wide
        }
    }
}

/// The width of the inputs' side panel.
#[must_use]
pub fn inputs_width(total: f32) -> f32 {
    (total * 0.22).clamp(270.0, 360.0)
}

/// The width of the views' side panel in the wide layout.
#[must_use]
pub fn views_width(total: f32) -> f32 {
    (total * 0.28).clamp(340.0, 820.0)
}

/// The frame of a panel of the page: its margins, no fill. The window is cleared to the
/// panels' colour (the app's `clear_color`), and a fill of the whole window would cost a
/// software renderer a tenth of its time per frame.
pub fn side_frame(style: &egui::Style) -> egui::Frame {
    egui::Frame::side_top_panel(style).fill(egui::Color32::TRANSPARENT)
}

/// The frame of a central panel inside the page: its margins, no fill (see [`side_frame`]).
pub fn central_frame(style: &egui::Style) -> egui::Frame {
    egui::Frame::central_panel(style).fill(egui::Color32::TRANSPARENT)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sizes_people_use_get_the_intended_layout() {
        // Laptop and monitor widths: three columns.
        for w in [1280.0, 1366.0, 1920.0, 2560.0] {
            assert_eq!(Layout::for_width(w), Layout::Wide, "{w}");
        }
        // A 1024 wide screen or window: the side panel.
        assert_eq!(Layout::for_width(1024.0), Layout::Medium);
        // A course page's iframe, 1280 × 800 at 150 % and 200 % browser zoom, a phone.
        for w in [800.0, 853.0, 640.0, 390.0, 360.0] {
            assert_eq!(Layout::for_width(w), Layout::Narrow, "{w}");
        }
    }

    #[test]
    fn at_1280_the_centre_keeps_room_for_the_stage_table() {
        let total = 1280.0;
        let centre = total - inputs_width(total) - views_width(total);
        assert!(centre >= 600.0, "centre {centre}");
    }
}

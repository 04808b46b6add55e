//! Every colour and text size of the explorer, in one place, designed twice: for a light and for a
//! dark background. Both must read on a classroom projector, so every text colour has a contrast
//! ratio of at least 4.5:1 (WCAG AA) against every background it is drawn on; the tests compute
//! the ratios.

use egui::{Color32, FontFamily, FontId, Stroke, TextStyle, Ui};

/// The colours of one theme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Palette {
    /// Whether this is the dark theme.
    pub dark: bool,
    /// Panels and windows.
    pub panel: Color32,
    /// Every other row of a striped table.
    pub faint: Color32,
    /// Text fields.
    pub extreme: Color32,
    /// Buttons and other widgets at rest.
    pub widget: Color32,
    /// A widget under the pointer.
    pub widget_hover: Color32,
    /// A widget being pressed or focused.
    pub widget_active: Color32,
    /// Selected tabs and options.
    pub selection: Color32,
    /// Text on a selected tab or option.
    pub selection_text: Color32,
    /// Separators, frames and widget outlines.
    pub line: Color32,
    /// Body text.
    pub text: Color32,
    /// Headings and emphasised text.
    pub strong: Color32,
    /// Captions and secondary text.
    pub weak: Color32,
    /// Links and the keyboard focus ring.
    pub accent: Color32,
    /// Agreement with the slide; vertices inside the view volume.
    pub ok: Color32,
    /// Disagreement, warnings; vertices outside the view volume.
    pub warn: Color32,
    /// Errors; vertices behind the camera.
    pub error: Color32,
    /// Seed notes.
    pub note: Color32,
    /// Pixel results and vertex markers.
    pub vertex: Color32,
    /// Wireframe edges.
    pub edge: Color32,
    /// Background of a matrix cell that differs from the slide.
    pub diff_bg: Color32,
    /// Background of the stage the 3D view shows.
    pub highlight_bg: Color32,
    /// Background of the plot and the 3D views.
    pub plot_bg: Color32,
    /// Grid lines of the plot and the 3D views.
    pub plot_grid: Color32,
    /// The screen frame of the plot.
    pub plot_frame: Color32,
    /// Labels on the plot and the 3D views.
    pub plot_text: Color32,
    /// The x axis (red), y axis (green) and z axis (blue).
    pub axes: [Color32; 3],
}

const fn rgb(hex: u32) -> Color32 {
    Color32::from_rgb((hex >> 16) as u8, (hex >> 8) as u8, hex as u8)
}

/// The dark theme: light text on charcoal, saturated accents.
pub const DARK: Palette = Palette {
    dark: true,
    panel: rgb(0x1b1d21),
    faint: rgb(0x24272c),
    extreme: rgb(0x111316),
    widget: rgb(0x30343a),
    widget_hover: rgb(0x3a3f46),
    widget_active: rgb(0x454b53),
    selection: rgb(0x1f4f7a),
    selection_text: rgb(0xffffff),
    line: rgb(0x4a5058),
    text: rgb(0xe8e8e8),
    strong: rgb(0xffffff),
    weak: rgb(0xaab0b8),
    accent: rgb(0x8cc4ff),
    ok: rgb(0x6fd07b),
    warn: rgb(0xf2b84b),
    error: rgb(0xff8a80),
    note: rgb(0xc7adff),
    vertex: rgb(0xffb74d),
    edge: rgb(0x4fc3f7),
    diff_bg: rgb(0x4a3a12),
    highlight_bg: rgb(0x203a55),
    plot_bg: rgb(0x12161c),
    plot_grid: rgb(0x2c3440),
    plot_frame: rgb(0x8a94a3),
    plot_text: rgb(0xc8cdd4),
    axes: [rgb(0xff6b6b), rgb(0x6fd07b), rgb(0x6fa8ff)],
};

/// The light theme: near-black text on warm white, dark accents (a light theme is not the dark
/// one inverted: pale accents vanish on white).
pub const LIGHT: Palette = Palette {
    dark: false,
    panel: rgb(0xf8f8f6),
    faint: rgb(0xecebe7),
    extreme: rgb(0xffffff),
    widget: rgb(0xe2e1dc),
    widget_hover: rgb(0xd6d5cf),
    widget_active: rgb(0xc9c8c1),
    selection: rgb(0x0a50c0),
    selection_text: rgb(0xffffff),
    line: rgb(0xa8a8a2),
    text: rgb(0x1a1a1a),
    strong: rgb(0x000000),
    weak: rgb(0x50555c),
    accent: rgb(0x0a50c0),
    ok: rgb(0x14692c),
    warn: rgb(0x8a4f00),
    error: rgb(0xa8201a),
    note: rgb(0x5d35a8),
    vertex: rgb(0x9a4500),
    edge: rgb(0x005f99),
    diff_bg: rgb(0xffe6a8),
    highlight_bg: rgb(0xd7e6fb),
    plot_bg: rgb(0xffffff),
    plot_grid: rgb(0xdde2e8),
    plot_frame: rgb(0x6b7280),
    plot_text: rgb(0x374151),
    axes: [rgb(0xc62828), rgb(0x2e7d32), rgb(0x1565c0)],
};

/// The palette of the theme `ui` is drawn in.
#[must_use]
pub fn of(ui: &Ui) -> &'static Palette {
    palette(ui.visuals().dark_mode)
}

/// The palette of the dark or the light theme.
#[must_use]
pub fn palette(dark: bool) -> &'static Palette {
    if dark { &DARK } else { &LIGHT }
}

/// How opaque disabled widgets (a read-only embed's inputs) are: enough for their text to keep
/// 4.5:1 on either theme.
pub const DISABLED_ALPHA: f32 = 0.8;

/// Text sizes in points (CSS pixels at 100 %): body text of 15, nothing under 12.5.
#[must_use]
pub fn text_styles() -> std::collections::BTreeMap<TextStyle, FontId> {
    [
        (
            TextStyle::Small,
            FontId::new(12.5, FontFamily::Proportional),
        ),
        (TextStyle::Body, FontId::new(15.0, FontFamily::Proportional)),
        (
            TextStyle::Button,
            FontId::new(15.0, FontFamily::Proportional),
        ),
        (
            TextStyle::Heading,
            FontId::new(20.0, FontFamily::Proportional),
        ),
        (
            TextStyle::Monospace,
            FontId::new(14.0, FontFamily::Monospace),
        ),
    ]
    .into()
}

/// The smallest text size used anywhere (labels on the plot and the views included).
pub const MIN_TEXT_SIZE: f32 = 12.5;

/// Installs both themes' styles: egui then picks one by the theme preference.
pub fn install(ctx: &egui::Context) {
    for (theme, p) in [(egui::Theme::Dark, &DARK), (egui::Theme::Light, &LIGHT)] {
        ctx.style_mut_of(theme, |style| apply(style, p));
    }
}

fn widget(bg: Color32, fg: Color32, outline: Color32) -> egui::style::WidgetVisuals {
    egui::style::WidgetVisuals {
        bg_fill: bg,
        weak_bg_fill: bg,
        bg_stroke: Stroke::new(1.0, outline),
        corner_radius: egui::CornerRadius::same(3),
        fg_stroke: Stroke::new(1.5, fg),
        expansion: 0.0,
    }
}

/// `style` with the palette's colours and the explorer's text sizes.
fn apply(style: &mut egui::Style, p: &Palette) {
    style.text_styles = text_styles();
    // Solid scroll bars: a floating bar that only shows on hover is easy to miss, and a
    // student has to see that a table goes on.
    style.spacing.scroll = egui::style::ScrollStyle::solid();
    // The handle in the widgets' text colour: in their fill it was 1.3:1 on the dark panel, and
    // a phone user did not see that a table scrolls sideways.
    style.spacing.scroll.foreground_color = true;
    style.spacing.interact_size.y = 22.0;
    let mut v = if p.dark {
        egui::Visuals::dark()
    } else {
        egui::Visuals::light()
    };
    v.panel_fill = p.panel;
    v.window_fill = p.panel;
    v.window_stroke = Stroke::new(1.0, p.line);
    v.faint_bg_color = p.faint;
    v.extreme_bg_color = p.extreme;
    v.text_edit_bg_color = Some(p.extreme);
    v.code_bg_color = p.faint;
    v.hyperlink_color = p.accent;
    v.warn_fg_color = p.warn;
    v.error_fg_color = p.error;
    v.override_text_color = None;
    v.weak_text_color = Some(p.weak);
    v.disabled_alpha = DISABLED_ALPHA;
    v.selection.bg_fill = p.selection;
    v.selection.stroke = Stroke::new(1.0, p.selection_text);
    v.widgets.noninteractive = widget(p.panel, p.text, p.line);
    v.widgets.inactive = widget(p.widget, p.text, p.line);
    v.widgets.hovered = widget(p.widget_hover, p.strong, p.accent);
    v.widgets.active = widget(p.widget_active, p.strong, p.accent);
    v.widgets.open = widget(p.widget_active, p.strong, p.line);
    v.text_cursor.stroke = Stroke::new(2.0, p.accent);
    // No TrueType hinting: running each font's hinting program was about a third of the first
    // frame's glyph rasterization in the browser (skrifa's bytecode interpreter, again for every
    // size), and at these sizes the glyphs look the same either way (compared side by side in
    // headless Chromium at 100 %). Sub-pixel binning stays: without it spacing turns uneven
    // ("valu es").
    v.text_options.font_hinting = false;
    style.visuals = v;
}

/// A colour as RGBA in [0, 1] for wgpu (egui's targets are not sRGB: gamma values as they are).
#[must_use]
pub fn rgba(c: Color32) -> [f32; 4] {
    c.to_normalized_gamma_f32()
}

/// The WCAG 2 relative luminance of an opaque colour.
#[must_use]
pub fn luminance(c: Color32) -> f64 {
    let lin = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.040_45 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b())
}

/// The WCAG 2 contrast ratio of two opaque colours, from 1 to 21.
#[must_use]
pub fn contrast(a: Color32, b: Color32) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    let (hi, lo) = if la > lb { (la, lb) } else { (lb, la) };
    (hi + 0.05) / (lo + 0.05)
}

/// `fg` drawn at `alpha` over `bg`, as the eye sees it (blended in gamma space, as egui does).
#[must_use]
pub fn over(fg: Color32, alpha: f32, bg: Color32) -> Color32 {
    let mix = |f: u8, b: u8| {
        let v = f32::from(f) * alpha + f32::from(b) * (1.0 - alpha);
        v.round().clamp(0.0, 255.0) as u8
    };
    Color32::from_rgb(
        mix(fg.r(), bg.r()),
        mix(fg.g(), bg.g()),
        mix(fg.b(), bg.b()),
    )
}

/// Every pair of a text colour and a background it is drawn on, named for the test report.
#[must_use]
pub fn text_pairs(p: &Palette) -> Vec<(&'static str, Color32, Color32)> {
    let mut pairs = Vec::new();
    // Text of the panels, in tables (striped rows, highlighted stage row, differing cells) and
    // in text fields.
    let page_backgrounds = [
        ("panel", p.panel),
        ("striped row", p.faint),
        ("text field", p.extreme),
        ("highlighted stage", p.highlight_bg),
        ("differing cell", p.diff_bg),
    ];
    let page_texts = [
        ("text", p.text),
        ("strong", p.strong),
        ("weak", p.weak),
        ("accent", p.accent),
        ("ok", p.ok),
        ("warn", p.warn),
        ("error", p.error),
        ("note", p.note),
        ("vertex", p.vertex),
        ("edge", p.edge),
        ("disabled text", over(p.text, DISABLED_ALPHA, p.panel)),
    ];
    for (_, fg) in page_texts {
        for (_, bg) in page_backgrounds {
            pairs.push(("page", fg, bg));
        }
    }
    // Widgets: their text on their own fill, in every state.
    for bg in [p.widget, p.widget_hover, p.widget_active] {
        pairs.push(("widget text", p.text, bg));
        pairs.push(("widget strong text", p.strong, bg));
    }
    pairs.push((
        "disabled widget text",
        over(p.text, DISABLED_ALPHA, p.widget),
        p.widget,
    ));
    pairs.push(("selected option", p.selection_text, p.selection));
    pairs.push(("selected text", p.text, over(p.selection, 0.35, p.panel)));
    // The 3D views' legends: the axis colours as text on the panel.
    for fg in p.axes {
        pairs.push(("legend", fg, p.panel));
    }
    // Labels on the plot and the 3D views.
    for fg in [
        p.plot_text,
        p.vertex,
        p.edge,
        p.note,
        p.ok,
        p.warn,
        p.error,
        p.axes[0],
        p.axes[1],
        p.axes[2],
    ] {
        pairs.push(("plot label", fg, p.plot_bg));
    }
    pairs
}

/// Every background the keyboard focus ring (the accent, see [`crate::page::paint_focus_ring`]
/// and the 3D views' own ring) is drawn against, named for the test report: the page around a
/// control, and the picture inside a view.
#[must_use]
pub fn focus_ring_backgrounds(p: &Palette) -> Vec<(&'static str, Color32)> {
    vec![
        ("panel", p.panel),
        ("striped row", p.faint),
        ("text field", p.extreme),
        ("highlighted stage", p.highlight_bg),
        ("differing cell", p.diff_bg),
        ("3D view", p.plot_bg),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contrast_of_black_on_white_is_21_and_of_equal_colours_1() {
        assert!((contrast(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-9);
        assert!((contrast(Color32::from_gray(119), Color32::from_gray(119)) - 1.0).abs() < 1e-12);
        // A published value: #777 on white is 4.48:1, just under AA.
        assert!((contrast(rgb(0x777777), Color32::WHITE) - 4.48).abs() < 0.01);
    }

    #[test]
    fn every_text_colour_reads_on_every_background_it_is_drawn_on() {
        let mut failures = Vec::new();
        for p in [&DARK, &LIGHT] {
            for (what, fg, bg) in text_pairs(p) {
                let ratio = contrast(fg, bg);
                if ratio < 4.5 {
                    failures.push(format!(
                        "{} theme, {what}: {fg:?} on {bg:?} is {ratio:.2}:1",
                        if p.dark { "dark" } else { "light" }
                    ));
                }
            }
        }
        assert!(failures.is_empty(), "below 4.5:1:\n{}", failures.join("\n"));
    }

    #[test]
    fn the_focus_ring_has_3_to_1_against_all_it_is_drawn_on() {
        let mut failures = Vec::new();
        for p in [&DARK, &LIGHT] {
            for (what, bg) in focus_ring_backgrounds(p) {
                let ratio = contrast(p.accent, bg);
                if ratio < 3.0 {
                    failures.push(format!("dark {}: ring on {what} is {ratio:.2}:1", p.dark));
                }
            }
        }
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }

    #[test]
    fn scroll_bar_handles_stand_out_from_their_track() {
        for p in [&DARK, &LIGHT] {
            let mut style = egui::Style::default();
            apply(&mut style, p);
            assert!(style.spacing.scroll.foreground_color);
            let handle = style.visuals.widgets.inactive.fg_stroke.color;
            let track = style.visuals.extreme_bg_color;
            // WCAG's 3:1 for the parts of a control, against the track and the panel.
            for bg in [track, p.panel] {
                let ratio = contrast(handle, bg);
                assert!(
                    ratio >= 3.0,
                    "dark {}: handle {handle:?} on {bg:?} is {ratio:.2}:1",
                    p.dark
                );
            }
        }
    }

    #[test]
    fn the_styles_use_the_palettes() {
        for p in [&DARK, &LIGHT] {
            let mut style = egui::Style::default();
            apply(&mut style, p);
            assert_eq!(style.visuals.dark_mode, p.dark);
            assert_eq!(style.visuals.text_color(), p.text);
            assert_eq!(style.visuals.weak_text_color(), p.weak);
            assert_eq!(style.visuals.panel_fill, p.panel);
            let smallest = style
                .text_styles
                .values()
                .map(|f| f.size)
                .fold(f32::INFINITY, f32::min);
            assert!(smallest >= MIN_TEXT_SIZE && MIN_TEXT_SIZE >= 12.0);
            assert!(style.text_styles[&TextStyle::Body].size >= 14.0);
        }
    }

    #[test]
    fn the_themes_are_designed_each_not_one_inverted() {
        // Each theme's accents are darker (light theme) or lighter (dark theme) than its panel.
        for (p, brighter) in [(&DARK, true), (&LIGHT, false)] {
            for c in [p.ok, p.warn, p.error, p.note, p.vertex, p.edge, p.accent] {
                assert_eq!(luminance(c) > luminance(p.panel), brighter, "{c:?}");
            }
        }
    }
}

//! How eframe is set up for the explorer: window and web options, fonts, the theme preference,
//! reduced motion.

use crate::display::ThemeChoice;

/// The eframe options the app needs on the web (the 3D views draw into textures of their
/// own, so eframe's pass needs no depth buffer).
#[cfg(target_arch = "wasm32")]
#[must_use]
pub fn web_options() -> eframe::WebOptions {
    eframe::WebOptions::default()
}

/// The eframe options the app needs natively.
#[cfg(not(target_arch = "wasm32"))]
#[must_use]
pub fn native_options() -> eframe::NativeOptions {
    eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("wvp-explorer")
            .with_inner_size([1400.0, 900.0]),
        ..Default::default()
    }
}

/// egui's proportional font lacks maths symbols the notes use (∈, ⇔, ‖, ∓, ⁻¹); the monospace
/// Hack, already bundled, has them, so it becomes the proportional fallback at no extra size.
/// Both fonts are drawn without sub-pixel binning.
pub(crate) fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        let at = family.len().min(1);
        family.insert(at, "Hack".to_owned());
    }
    // No sub-pixel binning: each glyph is rasterized once per size instead of at up to four
    // horizontal offsets. For the monospace font, whose glyphs all have one advance, whole
    // pixels keep the matrices' columns even (compared side by side in headless Chromium); for
    // the proportional one, the difference is hard to see beside the page with it (screenshots
    // at 1280 × 800), and the first frame rasterizes half the glyph area (the atlas fill) and
    // takes about an eighth less processor time natively (README, "Performance").
    for name in ["Hack", "Ubuntu-Light"] {
        if let Some(data) = fonts.font_data.get_mut(name) {
            let mut font = (**data).clone();
            font.tweak.subpixel_binning = Some(false);
            *data = std::sync::Arc::new(font);
        }
    }
    ctx.set_fonts(fonts);
}

pub(crate) fn theme_preference(choice: ThemeChoice) -> egui::ThemePreference {
    match choice {
        ThemeChoice::System => egui::ThemePreference::System,
        ThemeChoice::Light => egui::ThemePreference::Light,
        ThemeChoice::Dark => egui::ThemePreference::Dark,
    }
}

/// For a reader who asked for less motion (`prefers-reduced-motion: reduce`): egui's own
/// animations (scrolling to a focused control, opening sections, fading) jump to their end, in
/// both themes. The explorer's animations (the Euler steps, slerp's t) never start by themselves:
/// they play only after the Play button.
pub fn reduce_motion(ctx: &egui::Context) {
    for theme in [egui::Theme::Dark, egui::Theme::Light] {
        ctx.style_mut_of(theme, |style| {
            style.animation_time = 0.0;
            style.scroll_animation = egui::style::ScrollAnimation::none();
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduced_motion_turns_egui_animations_off_in_both_themes() {
        let ctx = egui::Context::default();
        crate::theme::install(&ctx);
        reduce_motion(&ctx);
        for theme in [egui::Theme::Dark, egui::Theme::Light] {
            let style = ctx.style_of(theme);
            assert_eq!(style.animation_time.to_bits(), 0.0_f32.to_bits());
            assert_eq!(style.scroll_animation, egui::style::ScrollAnimation::none());
        }
    }
}

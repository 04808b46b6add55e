//! The bar above the panels: the tabs, the file and share menus, the theme, the decimal
//! separator and the text size.
//! It wraps onto more lines on a narrow screen instead of squeezing its labels.

use egui::{RichText, Ui};
use wvp_core::format::Separator;

use crate::display::{Display, ThemeChoice};
use crate::host::Notice;
use crate::state::{AppState, Tab};
use crate::theme;

/// What the user asked for in the bar, carried out by the app after the bar is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Close the notice.
    DismissNotice,
    /// Put a link to this state on the clipboard.
    CopyLink,
    /// Load a scene file.
    OpenScene,
    /// Save the scene as JSON.
    SaveScene,
    /// Export the trace as CSV.
    ExportCsv,
    /// Save the camera image as PNG.
    SavePlot,
    /// Show the trace as HTML tables.
    TextView,
    /// Every input back to the slide's values.
    ResetAll,
}

const SCALE_STEP: f32 = 0.1;

fn text_size(ui: &mut Ui, d: &mut Display) {
    let smaller = ui
        .add_enabled(
            d.scale > *Display::SCALE_RANGE.start() + 1e-3,
            egui::Button::new("A−"),
        )
        .on_hover_text("Smaller text");
    if smaller.clicked() {
        d.scale = (d.scale - SCALE_STEP).max(*Display::SCALE_RANGE.start());
    }
    let pct = format!("{:.0} %", d.scale * 100.0);
    if ui
        .button(pct)
        .on_hover_text("Text size; click for 100 %")
        .clicked()
    {
        d.scale = 1.0;
    }
    let larger = ui
        .add_enabled(
            d.scale < *Display::SCALE_RANGE.end() - 1e-3,
            egui::Button::new("A+"),
        )
        .on_hover_text("Larger text, for a projector");
    if larger.clicked() {
        d.scale = (d.scale + SCALE_STEP).min(*Display::SCALE_RANGE.end());
    }
}

fn theme_menu(ui: &mut Ui, d: &mut Display) {
    let label = match d.theme {
        ThemeChoice::System => "Theme: system",
        ThemeChoice::Light => "Theme: light",
        ThemeChoice::Dark => "Theme: dark",
    };
    ui.menu_button(label, |ui| {
        for (choice, text) in [
            (ThemeChoice::System, "Follow the system"),
            (ThemeChoice::Light, "Light"),
            (ThemeChoice::Dark, "Dark"),
        ] {
            if ui.selectable_value(&mut d.theme, choice, text).clicked() {
                ui.close();
            }
        }
    });
}

/// The decimal separator of every number on the page (inputs read both whatever it is).
fn decimal_menu(ui: &mut Ui, d: &mut Display) {
    let label = match d.decimal {
        // One word, so that the bar still fits a 1280-pixel window on one line.
        Separator::Point => "Point",
        Separator::Comma => "Comma",
    };
    ui.menu_button(label, |ui| {
        for (choice, text) in [
            (Separator::Point, "Point: 0.5"),
            (Separator::Comma, "Comma: 0,5"),
        ] {
            if ui.selectable_value(&mut d.decimal, choice, text).clicked() {
                ui.close();
            }
        }
    })
    .response
    .on_hover_text(
        "The decimal separator: how numbers are written; inputs take 0,5 and 0.5 either way",
    );
}

/// Draws the bar and the notice below it; returns what was asked for. `page` tells whether a
/// page hosts the app (the browser), which the file items need.
pub fn ui(ui: &mut Ui, state: &mut AppState, notice: Option<&Notice>, page: bool) -> Vec<Action> {
    let mut actions = Vec::new();
    let compact = state.display.compact;
    egui::Panel::top("toolbar")
        .frame(crate::layout::side_frame(ui.style()))
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                if !compact {
                    ui.label(RichText::new("wvp-explorer").heading().strong());
                    ui.separator();
                    let tabs = Tab::ALL
                        .map(|(tab, label)| (ui.selectable_value(&mut state.tab, tab, label), tab));
                    let tabs = tabs.each_ref().map(|(r, tab)| (r, *tab == state.tab));
                    crate::a11y::tab_list(ui, "Tabs", &tabs);
                    ui.separator();
                    ui.menu_button("File", |ui| {
                        let editable = !state.display.readonly;
                        if page
                            && ui
                                .add_enabled(editable, egui::Button::new("Load scene…"))
                                .on_hover_text("Or drop a scene file (JSON) on the page")
                                .clicked()
                        {
                            actions.push(Action::OpenScene);
                        }
                        if page && ui.button("Save scene (JSON)").clicked() {
                            actions.push(Action::SaveScene);
                        }
                        if page && ui.button("Export trace (CSV)").clicked() {
                            actions.push(Action::ExportCsv);
                        }
                        if page && ui.button("Save camera image (PNG)").clicked() {
                            actions.push(Action::SavePlot);
                        }
                        if ui
                            .add_enabled(editable, egui::Button::new("Reset everything"))
                            .on_hover_text("Every input back to the slide's values")
                            .clicked()
                        {
                            actions.push(Action::ResetAll);
                        }
                    });
                    if ui
                        .button("Copy link")
                        .on_hover_text("A link to exactly this view")
                        .clicked()
                    {
                        actions.push(Action::CopyLink);
                    }
                    if page && ui
                        .button("Text view")
                        .on_hover_text(
                            "Every matrix and stage as text: for screen readers, search and print",
                        )
                        .clicked()
                    {
                        actions.push(Action::TextView);
                    }
                    ui.separator();
                }
                theme_menu(ui, &mut state.display);
                decimal_menu(ui, &mut state.display);
                text_size(ui, &mut state.display);
            });
            if let Some(n) = notice {
                let p = theme::of(ui);
                ui.horizontal_wrapped(|ui| {
                    let colour = if n.problem { p.error } else { p.ok };
                    let r = ui.add(egui::Label::new(RichText::new(&n.text).color(colour)).wrap());
                    // Said when it appears: at once for a problem, else after what is being said.
                    let live = if n.problem {
                        egui::accesskit::Live::Assertive
                    } else {
                        egui::accesskit::Live::Polite
                    };
                    crate::a11y::live(ui, &r, live);
                    if ui.small_button("Dismiss").clicked() {
                        actions.push(Action::DismissNotice);
                    }
                });
            }
            // What the last edit changed, for a screen reader (nothing is drawn).
            crate::a11y::announcer(ui);
        });
    actions
}

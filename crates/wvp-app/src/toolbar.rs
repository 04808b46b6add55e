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
    crate::widgets::menu(ui, label, &mut |ui| {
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
    crate::widgets::menu(ui, label, &mut |ui| {
        for (choice, text) in [
            (Separator::Point, "Point: 0.5"),
            (Separator::Comma, "Comma: 0,5"),
        ] {
            if ui.selectable_value(&mut d.decimal, choice, text).clicked() {
                ui.close();
            }
        }
    })
    .on_hover_text(
        "The decimal separator: how numbers are written; inputs take 0,5 and 0.5 either way",
    );
}

/// The tabs, one Tab stop: only the selected tab takes the keyboard focus, and while it has it
/// Left and Right (Home and End) select the tab before or after it (the first, the last) and
/// move the focus there, as a WAI-ARIA tablist does. The pointer clicks any tab.
pub fn tab_bar(ui: &mut Ui, current: &mut Tab) {
    let mut go = None;
    let last = Tab::ALL.len() - 1;
    let at = Tab::ALL.iter().position(|(t, _)| t == current).unwrap_or(0);
    let focus_key = egui::Id::unique(TAB_FOCUS);
    let focus_now: Option<usize> = ui.data_mut(|d| d.remove_temp(focus_key));
    // The responses only for the tab list's semantics, which need them when AccessKit is on.
    let a11y = crate::a11y::on(ui);
    let mut responses = Vec::new();
    for (i, (tab, label)) in Tab::ALL.into_iter().enumerate() {
        let selected = *current == tab;
        let sense = if selected {
            egui::Sense::click()
        } else {
            egui::Sense::CLICK
        };
        let r = ui.add(egui::Button::selectable(selected, label).sense(sense));
        if a11y {
            responses.push(r.clone());
        }
        if r.clicked() {
            go = Some((i, false));
        }
        if selected && focus_now == Some(i) {
            r.request_focus();
        }
        if selected && r.has_focus() {
            ui.memory_mut(|m| {
                m.set_focus_lock_filter(
                    r.id,
                    egui::EventFilter {
                        horizontal_arrows: true,
                        ..egui::EventFilter::default()
                    },
                );
            });
            let key = |k| ui.input(|inp| inp.key_pressed(k) && !inp.modifiers.any());
            if key(egui::Key::ArrowRight) {
                go = Some(((at + 1).min(last), true));
            } else if key(egui::Key::ArrowLeft) {
                go = Some((at.saturating_sub(1), true));
            } else if key(egui::Key::Home) {
                go = Some((0, true));
            } else if key(egui::Key::End) {
                go = Some((last, true));
            }
        }
    }
    if let Some((i, keyboard)) = go
        && let Some((tab, _)) = Tab::ALL.get(i)
    {
        *current = *tab;
        if keyboard && i != at {
            // The new tab takes the focus as it is drawn, selected, in the next frame.
            ui.data_mut(|d| d.insert_temp(focus_key, i));
            ui.ctx().request_repaint();
        }
    }
    // The tab list's semantics (a screen reader's "tab, 2 of 5, selected").
    let tabs: Vec<(&egui::Response, bool)> = responses
        .iter()
        .zip(Tab::ALL)
        .map(|(r, (tab, _))| (r, tab == *current))
        .collect();
    crate::a11y::tab_list(ui, "Tabs", &tabs);
}

/// Where the tab to focus in the next frame is kept, after an arrow key.
const TAB_FOCUS: &str = "wvp-tab-focus";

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
                    tab_bar(ui, &mut state.tab);
                    ui.separator();
                    crate::widgets::menu(ui, "File", &mut |ui| {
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

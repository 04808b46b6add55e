//! "Seed notes": every place the slides disagree with themselves, with GLM or with the maths.

use egui::{RichText, Ui};
use wvp_core::notes::{SeedNote, Severity};

use crate::theme;
use crate::widgets::note_body;

/// Lists all notes, the ones that change numbers first.
pub fn ui(ui: &mut Ui, notes: &[SeedNote]) {
    crate::a11y::tab_panel(ui, None);
    crate::a11y::announce_edit(ui, String::new);
    crate::page::scroll_vertical(ui, "notes", |ui| {
        crate::widgets::heading_at(ui, 1, "Where the slides are wrong or easy to misread");
        ui.add(egui::Label::new("Each note shows what the slide printed, what is correct, and numbers computed by the explorer that show the difference").wrap());
        for sev in [
            Severity::ChangesNumbers,
            Severity::Clarification,
            Severity::Notation,
        ] {
            let group: Vec<&SeedNote> = notes.iter().filter(|n| n.severity == sev).collect();
            ui.add_space(8.0);
            let r = ui.label(
                RichText::new(format!("{} ({})", sev.label(), group.len()))
                    .heading()
                    .color(theme::of(ui).note),
            );
            crate::a11y::heading(ui, &r, 3);
            for n in group {
                crate::widgets::collapsing(
                    ui,
                    ("notes_tab", n.id),
                    RichText::new(n.title).strong(),
                    sev == Severity::ChangesNumbers,
                    |ui| note_body(ui, n),
                );
            }
        }
    });
}

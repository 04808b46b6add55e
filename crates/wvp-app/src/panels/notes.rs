//! "Seed notes": every place the slides disagree with themselves, with GLM or with the maths.

use egui::{RichText, Ui};
use wvp_core::notes::{SeedNote, Severity};

use crate::theme;
use crate::widgets::note_body;

/// Lists all notes, the ones that change numbers first.
pub fn ui(ui: &mut Ui, notes: &[SeedNote]) {
    crate::page::scroll_vertical(ui, "notes", |ui| {
        ui.add(
            egui::Label::new(
                RichText::new("Where the slides are wrong or easy to misread").heading(),
            )
            .wrap(),
        );
        ui.add(egui::Label::new("Each note shows what the slide printed, what is correct, and numbers computed by the explorer that show the difference").wrap());
        for sev in [
            Severity::ChangesNumbers,
            Severity::Clarification,
            Severity::Notation,
        ] {
            let group: Vec<&SeedNote> = notes.iter().filter(|n| n.severity == sev).collect();
            ui.add_space(8.0);
            ui.label(
                RichText::new(format!("{} ({})", sev.label(), group.len()))
                    .heading()
                    .color(theme::of(ui).note),
            );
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

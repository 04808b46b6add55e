//! "Seed notes": every place the slides disagree with themselves, with GLM or with the maths.

use egui::{RichText, Ui};
use wvp_core::notes::{SeedNote, Severity};

use crate::theme;
use crate::widgets::note_body;

/// Lists all notes, the ones that change numbers first.
pub fn ui(ui: &mut Ui, notes: &[SeedNote]) {
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.heading("Where the slides are wrong or easy to misread");
        ui.label("Each note shows what the slide printed, what is correct, and numbers computed by the explorer that show the difference.");
        for sev in [Severity::ChangesNumbers, Severity::Clarification, Severity::Notation] {
            let group: Vec<&SeedNote> = notes.iter().filter(|n| n.severity == sev).collect();
            ui.add_space(8.0);
            ui.label(RichText::new(format!("{} ({})", sev.label(), group.len())).heading().color(theme::NOTE));
            for n in group {
                egui::CollapsingHeader::new(RichText::new(n.title).strong())
                    .id_salt(("notes_tab", n.id))
                    .default_open(sev == Severity::ChangesNumbers)
                    .show(ui, |ui| note_body(ui, n));
            }
        }
    });
}

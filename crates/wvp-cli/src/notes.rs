//! `wvp notes`: the seed's disagreements with itself, with GLM or with the mathematics.

use std::fmt::Write as _;

use wvp_core::notes::SeedNote;

use crate::text::wrap;

/// Prose lines wrap at this many columns.
const LINE: usize = 100;

/// The notes for a person.
#[must_use]
pub fn render(notes: &[SeedNote]) -> String {
    let mut out = format!(
        "{} notes on the seed, in the order of the slides\n",
        notes.len()
    );
    let label_width = 12;
    for (i, n) in notes.iter().enumerate() {
        let _ = writeln!(
            out,
            "\n[{}/{}] {}  ({})",
            i + 1,
            notes.len(),
            n.id,
            n.severity.label()
        );
        let indent = 2 + label_width;
        for (label, text) in [
            ("where", n.location),
            ("title", n.title),
            ("slide says", n.slide_says.as_str()),
            ("correct", n.correct.as_str()),
            ("why", n.explanation.as_str()),
        ] {
            let _ = writeln!(
                out,
                "  {label:<label_width$}{}",
                wrap(text, indent, indent, LINE)
            );
        }
        if !n.evidence.is_empty() {
            let _ = writeln!(out, "  evidence");
            for e in &n.evidence {
                let text = format!("{}: {} → {}", e.label, e.slide, e.correct);
                let _ = writeln!(out, "    - {}", wrap(&text, 6, 6, LINE));
            }
        }
    }
    out
}

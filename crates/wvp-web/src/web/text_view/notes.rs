//! The Seed notes tab as text: every note under its severity, with where it is, what the
//! slide says, what is correct, why, and its evidence as a table (in the page's decimal
//! separator, as the tab shows it).

use wasm_bindgen::prelude::JsValue;
use wvp_app::format::{Digits, localize};
use wvp_core::notes::{self, SeedNote, Severity};

use super::html::{self, Row};

/// Writes the tab into `c`.
///
/// # Errors
/// When the document refuses an element.
pub fn render(c: &web_sys::Element, digits: Digits) -> Result<(), JsValue> {
    html::para(
        c,
        None,
        "Where the slides are wrong or easy to misread. Each note shows what the slide printed, \
         what is correct, and numbers computed by the explorer that show the difference",
    )?;
    let all = notes::all();
    for sev in [
        Severity::ChangesNumbers,
        Severity::Clarification,
        Severity::Notation,
    ] {
        let group: Vec<&SeedNote> = all.iter().filter(|n| n.severity == sev).collect();
        let sec = html::section(c, 2, &format!("{} ({})", sev.label(), group.len()))?;
        for n in group {
            note(&sec, n, digits)?;
        }
    }
    Ok(())
}

fn note(parent: &web_sys::Element, n: &SeedNote, digits: Digits) -> Result<(), JsValue> {
    let sec = html::section(parent, 3, n.title)?;
    sec.set_class_name("seed-note");
    html::para(&sec, Some("text-view-note"), n.location)?;
    html::para(&sec, None, &format!("Slide says: {}", n.slide_says))?;
    html::para(&sec, None, &format!("Correct: {}", n.correct))?;
    html::para(&sec, None, &n.explanation)?;
    if !n.evidence.is_empty() {
        let rows: Vec<Row> = n
            .evidence
            .iter()
            .map(|e| Row {
                head: e.label.clone(),
                cells: vec![
                    localize(&e.slide, digits.decimal).into_owned(),
                    localize(&e.correct, digits.decimal).into_owned(),
                ],
            })
            .collect();
        html::table(
            &sec,
            &format!("Evidence: {}", n.title),
            &["Evidence", "Following the slide", "Correct"],
            &rows,
        )?;
    }
    Ok(())
}

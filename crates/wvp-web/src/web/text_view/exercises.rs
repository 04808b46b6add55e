//! The Exercises tab as text: the topics to pick from, or the variant's statement, its givens
//! (in the page's decimal separator, as the tab shows them), each part with what was entered
//! cell by cell, and the last check's marks in the tab's words (cells not read, wrong cells,
//! the mistake named, notes, the hint), and the score.

use wasm_bindgen::prelude::JsValue;
use wvp_app::ExplorerApp;
use wvp_app::format::{Digits, plain};
use wvp_app::panels::exercises::inputs::cell_name;
use wvp_app::panels::exercises::report::wrong_cells_in_words;
use wvp_app::panels::exercises::session::{Entry, Session};
use wvp_core::exercise::{Shape, Topic};
use wvp_core::format::in_separator;

use super::html::{self, Row};

/// Writes the tab into `c`.
///
/// # Errors
/// When the document refuses an element.
pub fn render(c: &web_sys::Element, app: &mut ExplorerApp, digits: Digits) -> Result<(), JsValue> {
    let key_shown = app.state.exercises.key;
    let Some(session) = app.exercise_session() else {
        let sec = html::section(c, 2, "Pick a topic")?;
        html::para(
            &sec,
            None,
            "Each variant has its own numbers, the same for everyone. The topics:",
        )?;
        let topics: Vec<String> = Topic::ALL.iter().map(|t| t.title().to_owned()).collect();
        html::list(&sec, &topics)?;
        return html::errors(c, &[]);
    };
    let e = &session.exercise;
    let sec = html::section(c, 2, &format!("{} · variant {}", e.topic.title(), e.seed))?;
    html::para(&sec, None, &e.statement)?;
    let givens: Vec<Row> = e
        .givens
        .iter()
        .map(|g| Row::pair(g.label.clone(), in_separator(&g.value, digits.decimal)))
        .collect();
    html::table(&sec, "The givens", &["Given", "Value"], &givens)?;
    if key_shown {
        html::para(
            &sec,
            Some("text-view-note"),
            "The key is shown beside the question in the tab",
        )?;
    }
    let mut errors = Vec::new();
    for i in 0..e.parts.len() {
        part(c, session, i, &mut errors)?;
    }
    if let Some(r) = &session.report {
        let sec = html::section(c, 2, "Score")?;
        html::para(
            &sec,
            None,
            &format!(
                "Score {} of {}",
                plain((r.score * 100.0).round() / 100.0),
                plain(r.max)
            ),
        )?;
        if let Some(first) = r.first_wrong {
            let label = e
                .parts
                .iter()
                .find(|p| p.id == first)
                .map_or(first, |p| p.label.as_str());
            html::para(&sec, None, &format!("The first wrong step: {label}"))?;
        }
    }
    html::errors(c, &errors)
}

/// What to enter for a part of `shape`, in words.
fn shape_in_words(shape: &Shape, decimals: usize) -> String {
    let d = format!("{decimals} decimal{}", if decimals == 1 { "" } else { "s" });
    match shape {
        Shape::Scalar => format!("One number, {d}"),
        Shape::Vector(n) => format!("A vector of {n} numbers, {d}"),
        Shape::Quaternion => format!("A quaternion a, b, c, d, {d}"),
        Shape::Matrix { rows, cols } => format!("A {rows} × {cols} matrix, row by row, {d}"),
        Shape::Choice(options) => format!("One of: {}", options.join("; ")),
        Shape::Set(options) => format!("Any of: {}", options.join("; ")),
    }
}

/// A cell's text as entered, "empty" for none.
fn shown(text: &str) -> &str {
    if text.trim().is_empty() {
        "empty"
    } else {
        text
    }
}

/// Part `i`: what to enter, what was entered, and the marks in words.
fn part(
    c: &web_sys::Element,
    session: &Session,
    i: usize,
    errors: &mut Vec<String>,
) -> Result<(), JsValue> {
    let p = &session.exercise.parts[i];
    let sec = html::section(c, 3, &p.label)?;
    html::para(&sec, None, &shape_in_words(&p.shape, p.decimals))?;
    let caption = format!("Entered for {}", p.label);
    match (session.entries.get(i), &p.shape) {
        (Some(Entry::Cells(cells)), _) if cells.iter().all(|c| c.trim().is_empty()) => {
            html::para(&sec, None, "Nothing entered yet")?;
        }
        (Some(Entry::Cells(cells)), Shape::Matrix { cols, .. }) => {
            let rows: Vec<Vec<String>> = cells
                .chunks((*cols).max(1))
                .map(|r| r.iter().map(|c| shown(c).to_owned()).collect())
                .collect();
            html::matrix(&sec, &caption, true, &rows)?;
        }
        (Some(Entry::Cells(cells)), shape) => {
            let rows: Vec<Row> = cells
                .iter()
                .enumerate()
                .map(|(k, text)| Row::pair(cell_name(shape, k), shown(text)))
                .collect();
            html::table(&sec, &caption, &["Cell", "Entered"], &rows)?;
        }
        (Some(Entry::Choice(picked)), _) => {
            let picked = picked.as_deref().unwrap_or("nothing yet");
            html::para(&sec, None, &format!("Picked: {picked}"))?;
        }
        (Some(Entry::Set(ticked)), Shape::Set(options)) => {
            let rows: Vec<Row> = options
                .iter()
                .zip(ticked)
                .map(|(o, t)| Row::pair(o.clone(), if *t { "ticked" } else { "not ticked" }))
                .collect();
            html::table(&sec, &caption, &["Option", "Ticked"], &rows)?;
        }
        _ => {}
    }

    let mut marks = Vec::new();
    let mine: Vec<_> = session.unread.iter().filter(|u| u.part == i).collect();
    if !mine.is_empty() {
        let unread: Vec<String> = mine
            .iter()
            .map(|u| format!("{} {}", cell_name(&p.shape, u.cell), u.why))
            .collect();
        errors.push(format!("{}: not checked: {}", p.label, unread.join("; ")));
    }
    if let Some(r) = session
        .report
        .as_ref()
        .and_then(|r| r.parts.iter().find(|r| r.id == p.id))
    {
        if r.answered && r.right {
            marks.push(format!("{} is right", p.id));
        } else if r.answered {
            marks.push(
                wrong_cells_in_words(&p.shape, &r.cells)
                    .unwrap_or_else(|| format!("{} is wrong", p.id)),
            );
        }
        marks.extend(r.mistakes.iter().map(|m| m.sentence().to_owned()));
        marks.extend(r.notes.iter().cloned());
        if r.answered && !r.right && r.consistent_with_previous {
            marks.push(
                "Consistent with your earlier answer: the mistake is carried forward, not made \
                 again"
                    .into(),
            );
        }
    }
    if session.hint_shown(i) {
        marks.push(format!("Hint: {}", p.hint));
    }
    if !marks.is_empty() {
        html::para(&sec, None, "The last check")?;
        html::list(&sec, &marks)?;
    }
    Ok(())
}

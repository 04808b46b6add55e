//! The marks of a check in words beside the colours: which cells are wrong, the mistake that
//! explains them, the notes, the error carried forward, the hint after two tries; the score and
//! the worked solution.

use egui::{RichText, Ui};
use wvp_core::exercise::{Key, Shape};

use super::inputs::cell_name;
use super::session::Session;
use crate::theme;
use crate::widgets;

/// "a", "a and b", "a, b and c".
fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// "Row 2, column 3 is wrong", "Components x and z are wrong"; `None` when every cell is right.
#[must_use]
pub fn wrong_cells_in_words(shape: &Shape, cells: &[bool]) -> Option<String> {
    let wrong: Vec<String> = cells
        .iter()
        .enumerate()
        .filter(|(_, right)| !**right)
        .map(|(i, _)| cell_name(shape, i))
        .collect();
    if wrong.is_empty() {
        return None;
    }
    if wrong.len() == cells.len() && cells.len() > 1 {
        return Some(format!("All {} cells are wrong", cells.len()));
    }
    let verb = if wrong.len() == 1 { "is" } else { "are" };
    // Semicolons between matrix cells, whose names hold commas.
    let list = match wrong.split_last() {
        Some((last, rest)) if matches!(shape, Shape::Matrix { .. }) && !rest.is_empty() => {
            format!("{} and {last}", rest.join("; "))
        }
        _ => and_list(&wrong),
    };
    let text = match shape {
        Shape::Vector(_) | Shape::Quaternion if wrong.len() == 1 => {
            format!("component {list} {verb} wrong")
        }
        Shape::Vector(_) | Shape::Quaternion => format!("components {list} {verb} wrong"),
        _ => format!("{list} {verb} wrong"),
    };
    Some(capitalized(&text))
}

fn capitalized(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}

/// Under part `i`: its marks in words, mistakes, notes and, after two wrong tries, its hint.
pub fn part_marks(ui: &mut Ui, session: &Session, i: usize) {
    let p = theme::of(ui);
    let part = &session.exercise.parts[i];
    let mine: Vec<_> = session.unread.iter().filter(|u| u.part == i).collect();
    let empty = mine.iter().filter(|u| u.empty).count();
    // Many empty cells are counted, not listed: the list would be a wall of text.
    let mut unread: Vec<String> = mine
        .iter()
        .filter(|u| !u.empty || empty <= 3)
        .map(|u| format!("{} {}", cell_name(&part.shape, u.cell), u.why))
        .collect();
    if empty > 3 {
        unread.insert(0, format!("{empty} cells are empty"));
    }
    if !unread.is_empty() {
        let text = format!("Not checked: {}", unread.join("; "));
        widgets::tag(ui, &capitalized(&text), p.error);
    }
    let Some(r) = session
        .report
        .as_ref()
        .and_then(|r| r.parts.iter().find(|r| r.id == part.id))
    else {
        return;
    };
    // An unanswered part's note says so.
    if r.answered && r.right {
        widgets::tag(ui, &format!("{} is right", part.id), p.ok);
    } else if r.answered {
        let words = wrong_cells_in_words(&part.shape, &r.cells)
            .unwrap_or_else(|| format!("{} is wrong", part.id));
        widgets::tag(ui, &words, p.error);
    }
    for m in &r.mistakes {
        ui.add(egui::Label::new(RichText::new(m.sentence()).color(p.warn)).wrap());
    }
    for n in &r.notes {
        widgets::caption(ui, n);
    }
    if r.answered && !r.right && r.consistent_with_previous {
        widgets::tag(
            ui,
            "Consistent with your earlier answer: the mistake is carried forward, not made again",
            p.weak,
        );
    }
    if session.hint_shown(i) {
        ui.add(
            egui::Label::new(RichText::new(format!("Hint: {}", part.hint)).color(p.accent)).wrap(),
        );
    }
}

/// The score of the last check and the step that went wrong first.
pub fn summary(ui: &mut Ui, session: &Session) {
    let Some(r) = &session.report else {
        return;
    };
    let p = theme::of(ui);
    let all = (r.score - r.max).abs() < 1e-9;
    let colour = if all { p.ok } else { p.text };
    ui.label(
        RichText::new(format!(
            "Score {} of {}",
            crate::format::plain((r.score * 100.0).round() / 100.0),
            crate::format::plain(r.max)
        ))
        .strong()
        .color(colour),
    );
    if let Some(first) = r.first_wrong {
        let label = session
            .exercise
            .parts
            .iter()
            .find(|p| p.id == first)
            .map_or(first, |p| p.label.as_str());
        widgets::tag(ui, &format!("The first wrong step: {label}"), p.error);
    }
}

/// Every step of the worked solution.
pub fn solution(ui: &mut Ui, key: &Key) {
    widgets::heading_at(ui, 3, "Solution");
    for (n, step) in key.solution.iter().enumerate() {
        ui.label(RichText::new(format!("{}. {}", n + 1, step.title)).strong());
        ui.add(egui::Label::new(RichText::new(&step.text).monospace()).wrap());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrong_cells_are_named_in_words() {
        let m = Shape::Matrix { rows: 4, cols: 4 };
        let mut cells = vec![true; 16];
        assert_eq!(wrong_cells_in_words(&m, &cells), None);
        cells[6] = false;
        assert_eq!(
            wrong_cells_in_words(&m, &cells).as_deref(),
            Some("Row 2, column 3 is wrong")
        );
        cells[15] = false;
        assert_eq!(
            wrong_cells_in_words(&m, &cells).as_deref(),
            Some("Row 2, column 3 and row 4, column 4 are wrong")
        );
        cells[0] = false;
        assert_eq!(
            wrong_cells_in_words(&m, &cells).as_deref(),
            Some("Row 1, column 1; row 2, column 3 and row 4, column 4 are wrong")
        );
        let v = Shape::Vector(4);
        assert_eq!(
            wrong_cells_in_words(&v, &[true, false, true, false]).as_deref(),
            Some("Components y and w are wrong")
        );
        assert_eq!(
            wrong_cells_in_words(&Shape::Quaternion, &[false; 4]).as_deref(),
            Some("All 4 cells are wrong")
        );
        assert_eq!(
            wrong_cells_in_words(&Shape::Scalar, &[false]).as_deref(),
            Some("The value is wrong")
        );
    }
}

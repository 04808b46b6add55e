//! `wvp exercise list|new|key|check`: the engine's exercises as text for people or as its own
//! types serialized (`--format json`); the CLI computes and marks nothing itself.

use std::fmt::Write as _;

use serde::Serialize;
use wvp_core::exercise::{self, Exercise, Key, Part, Report, Shape, Topic, Value};

use crate::answer;
use crate::error::CliError;
use crate::exercise_args::{ExerciseCommand, ExerciseFormat};
use crate::text::{Align, Grid, fixed, wrap};

/// Lines of prose wrap at this width.
const WIDTH: usize = 92;

/// One topic in `wvp exercise list --format json`.
#[derive(Debug, Serialize)]
struct TopicEntry {
    id: &'static str,
    title: &'static str,
}

/// The output of one `wvp exercise` command.
///
/// # Errors
/// [`CliError::AnswerRead`] or [`CliError::Answer`] for `check`; [`CliError::Serialize`] cannot
/// happen for the engine's types but is not unwrapped.
pub fn run(command: &ExerciseCommand) -> Result<String, CliError> {
    Ok(match command {
        ExerciseCommand::List(args) => match args.format {
            ExerciseFormat::Text => list_text(),
            ExerciseFormat::Json => {
                let topics: Vec<TopicEntry> = Topic::ALL
                    .into_iter()
                    .map(|t| TopicEntry {
                        id: t.id(),
                        title: t.title(),
                    })
                    .collect();
                json(&topics)?
            }
        },
        ExerciseCommand::New(v) => {
            let ex = exercise::generate(v.topic, v.seed);
            match v.format {
                ExerciseFormat::Text => question_text(&ex),
                ExerciseFormat::Json => json(&ex)?,
            }
        }
        ExerciseCommand::Key(v) => {
            let key = exercise::key(v.topic, v.seed);
            match v.format {
                ExerciseFormat::Text => key_text(&exercise::generate(v.topic, v.seed), &key),
                ExerciseFormat::Json => json(&key)?,
            }
        }
        ExerciseCommand::Check(c) => {
            let v = &c.variant;
            let ex = exercise::generate(v.topic, v.seed);
            let answer = answer::read(&c.source(), &ex.parts)?;
            let report = exercise::check(v.topic, v.seed, &answer);
            match v.format {
                ExerciseFormat::Text => report_text(&ex, &report),
                ExerciseFormat::Json => json(&report)?,
            }
        }
    })
}

fn json(value: &impl Serialize) -> Result<String, CliError> {
    let mut s = serde_json::to_string_pretty(value)?;
    s.push('\n');
    Ok(s)
}

fn list_text() -> String {
    let mut grid = Grid::new(&[Align::Left, Align::Left]);
    grid.row(vec!["id".into(), "title".into()]);
    for t in Topic::ALL {
        grid.row(vec![t.id().into(), t.title().into()]);
    }
    grid.render(0)
}

/// The heading of a variant: its title, id and seed.
#[must_use]
pub fn heading(ex: &Exercise) -> String {
    format!("{} ({}, seed {})", ex.topic.title(), ex.topic.id(), ex.seed)
}

/// The statement, the givens and the parts, as `wvp exercise new` prints them.
#[must_use]
pub fn question_text(ex: &Exercise) -> String {
    let mut out = format!("{}\n\n{}\n", heading(ex), wrap(&ex.statement, 0, 0, WIDTH));
    if !ex.givens.is_empty() {
        out.push_str("\nGiven\n");
        let mut grid = Grid::new(&[Align::Left, Align::Left]);
        for g in &ex.givens {
            // A matrix is given as several lines: each its own row, under the label.
            for (n, line) in g.value.lines().enumerate() {
                let label = if n == 0 {
                    g.label.clone()
                } else {
                    String::new()
                };
                grid.row(vec![label, line.to_owned()]);
            }
        }
        out.push_str(&grid.render(2));
    }
    out.push_str("\nAnswer\n");
    let mut grid = Grid::new(&[Align::Left, Align::Left, Align::Left]);
    for p in &ex.parts {
        grid.row(vec![p.id.into(), p.label.clone(), part_format(p)]);
    }
    out.push_str(&grid.render(2));
    if ex.scene.is_some() {
        let _ = writeln!(
            out,
            "\nThe variant's scene: wvp exercise new --topic {} --seed {} --format json (field \"scene\")",
            ex.topic.id(),
            ex.seed
        );
    }
    out
}

/// What a part asks for: its shape and, for numbers, the decimals ("a 4×4 matrix, row by row,
/// 2 decimals").
#[must_use]
pub fn part_format(p: &Part) -> String {
    let shape = match &p.shape {
        Shape::Choice(_) | Shape::Set(_) => return answer::shape_text(&p.shape),
        Shape::Scalar => "a number".to_owned(),
        Shape::Vector(n) => format!("a vector of {n}"),
        Shape::Quaternion => "a quaternion a, b, c, d".to_owned(),
        Shape::Matrix { rows, cols } => format!("a {rows}×{cols} matrix, row by row"),
    };
    match p.decimals {
        1 => format!("{shape}, 1 decimal"),
        n => format!("{shape}, {n} decimals"),
    }
}

/// A value as lines of text, numbers at the part's decimals; matrices as aligned rows.
#[must_use]
pub fn value_lines(part: Option<&Part>, value: &Value) -> Vec<String> {
    let decimals = part.map_or(4, |p| p.decimals);
    match value {
        Value::Choice(c) => vec![c.clone()],
        Value::Set(items) if items.is_empty() => vec!["none".into()],
        Value::Set(items) => vec![items.join(", ")],
        Value::Numbers(numbers) => {
            let cells: Vec<String> = numbers.iter().map(|&x| fixed(x, decimals)).collect();
            match part.map(|p| &p.shape) {
                Some(Shape::Matrix { cols, .. }) if *cols > 0 => {
                    let mut grid = Grid::new(&vec![Align::Right; *cols]);
                    for row in cells.chunks(*cols) {
                        grid.row(row.to_vec());
                    }
                    grid.render(0).lines().map(str::to_owned).collect()
                }
                Some(Shape::Scalar) if cells.len() == 1 => cells,
                _ => vec![format!("({})", cells.join(", "))],
            }
        }
    }
}

/// The key's values in the order of the parts, then any value of no part (none, today).
#[must_use]
pub fn ordered_values<'a>(
    ex: &'a Exercise,
    key: &'a Key,
) -> Vec<(&'a str, Option<&'a Part>, &'a Value)> {
    let mut out: Vec<(&str, Option<&Part>, &Value)> = ex
        .parts
        .iter()
        .filter_map(|p| key.values.get(p.id).map(|v| (p.id, Some(p), v)))
        .collect();
    for (id, value) in &key.values {
        if ex.part(id).is_none() {
            out.push((id.as_str(), None, value));
        }
    }
    out
}

/// Every part's value and the worked solution, as `wvp exercise key` prints them.
#[must_use]
pub fn key_text(ex: &Exercise, key: &Key) -> String {
    let mut out = format!("Key: {}\n", heading(ex));
    for (id, part, value) in ordered_values(ex, key) {
        let label = part.map_or(String::new(), |p| format!("  {}", p.label));
        let _ = writeln!(out, "\n{id}{label}");
        for line in value_lines(part, value) {
            let _ = writeln!(out, "  {line}");
        }
    }
    if !key.solution.is_empty() {
        out.push_str("\nSolution\n");
        for (n, step) in key.solution.iter().enumerate() {
            let first = format!("  {}. {}: ", n + 1, step.title);
            let used = crate::text::width(&first);
            // The first line is prose; the lines after it are laid out already (matrix rows).
            let mut lines = step.text.lines();
            let prose = lines.next().unwrap_or_default();
            let _ = writeln!(out, "{first}{}", wrap(prose, 5, used, WIDTH));
            for line in lines {
                let _ = writeln!(out, "     {line}");
            }
        }
    }
    out
}

/// Cells as marks laid out like the part: a row per matrix row, otherwise one row.
fn cell_lines(part: Option<&Part>, cells: &[bool]) -> Vec<String> {
    let marks: Vec<String> = cells
        .iter()
        .map(|&right| if right { "✓" } else { "✗" }.to_owned())
        .collect();
    let cols = match part.map(|p| &p.shape) {
        Some(Shape::Matrix { cols, .. }) if *cols > 0 => *cols,
        _ => marks.len().max(1),
    };
    marks.chunks(cols).map(|row| row.join(" ")).collect()
}

fn score(x: f64) -> String {
    crate::check::short(x, 2)
}

/// The marks of an answer, as `wvp exercise check` prints them.
#[must_use]
pub fn report_text(ex: &Exercise, report: &Report) -> String {
    let mut out = format!(
        "{}: {} of {}\n",
        heading(ex),
        score(report.score),
        score(report.max)
    );
    for p in &report.parts {
        let part = ex.part(p.id);
        let verdict = match (p.answered, p.right) {
            (false, _) => "not answered",
            (true, true) => "right",
            (true, false) => "wrong",
        };
        let _ = writeln!(
            out,
            "\n{}  {verdict}  {} of {}",
            p.id,
            score(p.score),
            score(p.max)
        );
        if p.answered && !p.cells.is_empty() && !p.right {
            for line in cell_lines(part, &p.cells) {
                let _ = writeln!(out, "  {line}");
            }
        }
        for m in &p.mistakes {
            let first = format!("  mistake {}: ", m.id());
            let used = crate::text::width(&first);
            let _ = writeln!(out, "{first}{}", wrap(m.sentence(), 4, used, WIDTH));
        }
        for note in &p.notes {
            let _ = writeln!(out, "  note: {}", wrap(note, 4, 8, WIDTH));
        }
        if p.answered && !p.right && p.consistent_with_previous {
            out.push_str("  consistent with your previous part (error carried forward)\n");
        }
    }
    if let Some(first) = report.first_wrong {
        let _ = writeln!(out, "\nFirst wrong part: {first}");
    }
    out
}

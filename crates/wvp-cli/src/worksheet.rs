//! `wvp worksheet`: a printable sheet of variants of one topic, or its answer key, in HTML (one
//! variant per printed page) or Markdown.
//!
//! The sheet and the key are separate documents (`--key` writes the key) so that a teacher can
//! hand out one and keep the other. Both number each variant by its seed, the same number that
//! `wvp exercise check --seed N` and the page's `#ex=TOPIC&seed=N` take.

use std::fmt::Write as _;

use wvp_core::exercise::{self, Exercise, Key, Shape};

use crate::exercise::{heading, ordered_values, part_format, value_lines};
use crate::exercise_args::{WorksheetArgs, WorksheetFormat};

/// Text for HTML: `&`, `<`, `>` and `"` as entities (the engine's text holds no markup).
fn html(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// Text for a Markdown table cell or line: `|` and the characters that start markup escaped.
fn md(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if matches!(c, '|' | '*' | '_' | '`' | '<' | '[' | ']' | '\\') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

const STYLE: &str = "\
body { font-family: system-ui, sans-serif; max-width: 46rem; margin: 2rem auto; padding: 0 1rem;
       color: #111; line-height: 1.4 }
h1 { font-size: 1.4rem }
h2 { font-size: 1.15rem; border-bottom: 1px solid #999 }
table { border-collapse: collapse; margin: 0.4rem 0 }
td, th { padding: 0.15rem 0.6rem; text-align: left }
table.givens td:first-child { font-weight: 600; vertical-align: top }
table.givens td { white-space: pre }
table.cells td { border: 1px solid #555; width: 4.5rem; height: 1.8rem }
table.values td { text-align: right; font-variant-numeric: tabular-nums }
ol.solution li { white-space: pre-wrap; margin-bottom: 0.4rem }
.name { margin: 1rem 0 }
@media print { section.variant { break-after: page } body { margin: 0 } }";

/// The sheet or the key the options ask for.
#[must_use]
pub fn render(args: &WorksheetArgs) -> String {
    let variants: Vec<(Exercise, Option<Key>)> = args
        .seeds
        .seeds()
        .map(|seed| {
            let ex = exercise::generate(args.topic, seed);
            let key = args.key.then(|| exercise::key(args.topic, seed));
            (ex, key)
        })
        .collect();
    let what = if args.key { "Key" } else { "Worksheet" };
    let seeds = if args.seeds.start == args.seeds.end {
        format!("seed {}", args.seeds.start)
    } else {
        format!("seeds {}–{}", args.seeds.start, args.seeds.end)
    };
    let title = format!("{what}: {}, {seeds}", args.topic.title());
    match args.format {
        WorksheetFormat::Html => render_html(&title, &variants),
        WorksheetFormat::Md => render_md(&title, &variants),
    }
}

fn render_html(title: &str, variants: &[(Exercise, Option<Key>)]) -> String {
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
         <title>{t}</title>\n<style>\n{STYLE}\n</style>\n</head>\n<body>\n<h1>{t}</h1>\n",
        t = html(title)
    );
    for (ex, key) in variants {
        let _ = writeln!(
            out,
            "<section class=\"variant\" id=\"seed-{s}\">\n<h2>Variant {s}</h2>\n<p class=\"topic\">{}</p>",
            html(&heading(ex)),
            s = ex.seed
        );
        if key.is_none() {
            out.push_str("<p class=\"name\">Name ________________________________</p>\n");
        }
        let _ = writeln!(out, "<p class=\"statement\">{}</p>", html(&ex.statement));
        if !ex.givens.is_empty() {
            out.push_str("<table class=\"givens\">\n");
            for g in &ex.givens {
                let _ = writeln!(
                    out,
                    "<tr><td>{}</td><td>{}</td></tr>",
                    html(&g.label),
                    html(&g.value)
                );
            }
            out.push_str("</table>\n");
        }
        match key {
            None => html_parts(&mut out, ex),
            Some(key) => html_key(&mut out, ex, key),
        }
        out.push_str("</section>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// The parts with an empty box per cell to write in.
fn html_parts(out: &mut String, ex: &Exercise) {
    out.push_str("<ol class=\"parts\">\n");
    for p in &ex.parts {
        let _ = write!(
            out,
            "<li><b>{}</b> {} <i>({})</i>",
            html(p.id),
            html(&p.label),
            html(&part_format(p))
        );
        let (rows, cols) = match p.shape {
            Shape::Scalar => (1, 1),
            Shape::Vector(n) => (1, n),
            Shape::Quaternion => (1, 4),
            Shape::Matrix { rows, cols } => (rows, cols),
            Shape::Choice(_) | Shape::Set(_) => (1, 1),
        };
        out.push_str("\n<table class=\"cells\">\n");
        for _ in 0..rows {
            let _ = writeln!(out, "<tr>{}</tr>", "<td></td>".repeat(cols));
        }
        out.push_str("</table></li>\n");
    }
    out.push_str("</ol>\n");
}

fn html_key(out: &mut String, ex: &Exercise, key: &Key) {
    out.push_str("<ol class=\"parts\">\n");
    for (id, part, value) in ordered_values(ex, key) {
        let label = part.map_or(String::new(), |p| p.label.clone());
        let _ = writeln!(
            out,
            "<li><b>{}</b> {}\n<table class=\"values\">",
            html(id),
            html(&label)
        );
        for line in value_lines(part, value) {
            let cells: String = line
                .split_whitespace()
                .map(|c| format!("<td>{}</td>", html(c)))
                .collect();
            let _ = writeln!(out, "<tr>{cells}</tr>");
        }
        out.push_str("</table></li>\n");
    }
    out.push_str("</ol>\n");
    if !key.solution.is_empty() {
        out.push_str("<h3>Solution</h3>\n<ol class=\"solution\">\n");
        for step in &key.solution {
            let _ = writeln!(
                out,
                "<li><b>{}</b>\n{}</li>",
                html(&step.title),
                html(&step.text)
            );
        }
        out.push_str("</ol>\n");
    }
}

fn render_md(title: &str, variants: &[(Exercise, Option<Key>)]) -> String {
    let mut out = format!("# {}\n", md(title));
    for (ex, key) in variants {
        let _ = write!(
            out,
            "\n## Variant {}\n\n{}\n\n{}\n",
            ex.seed,
            md(&heading(ex)),
            md(&ex.statement)
        );
        if !ex.givens.is_empty() {
            // A list rather than a table: a given matrix is several lines, kept in a code block.
            out.push('\n');
            for g in &ex.givens {
                if g.value.contains('\n') {
                    let _ = writeln!(out, "- {}\n\n  ```", md(&g.label));
                    for line in g.value.lines() {
                        let _ = writeln!(out, "  {line}");
                    }
                    out.push_str("  ```\n");
                } else {
                    let _ = writeln!(out, "- {}: {}", md(&g.label), md(&g.value));
                }
            }
        }
        match key {
            None => {
                out.push('\n');
                for (n, p) in ex.parts.iter().enumerate() {
                    let _ = writeln!(
                        out,
                        "{}. **{}** {} ({}): ________",
                        n + 1,
                        md(p.id),
                        md(&p.label),
                        md(&part_format(p))
                    );
                }
            }
            Some(key) => {
                for (id, part, value) in ordered_values(ex, key) {
                    let _ = write!(out, "\n**{}**\n\n```\n", md(id));
                    for line in value_lines(part, value) {
                        let _ = writeln!(out, "{line}");
                    }
                    out.push_str("```\n");
                }
                if !key.solution.is_empty() {
                    out.push_str("\nSolution\n\n");
                    // A step's text may hold laid-out lines (matrix rows): a code block keeps them.
                    for (n, step) in key.solution.iter().enumerate() {
                        let _ = write!(out, "{}. **{}**\n\n   ```\n", n + 1, md(&step.title));
                        for line in step.text.lines() {
                            let _ = writeln!(out, "   {line}");
                        }
                        out.push_str("   ```\n");
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes() {
        assert_eq!(html("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
        assert_eq!(md("q·v·q* | M_W"), "q·v·q\\* \\| M\\_W");
    }
}

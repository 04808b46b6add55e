//! Reading a student's answer: JSON with the part ids as names, checked against the parts'
//! shapes so that a wrong count or an unknown name is named rather than marked wrong.
//!
//! Besides the engine's own forms (`[numbers]`, `"choice"`, `["a", "b"]`) a bare number is read
//! as a one-number answer, a matrix may be written as a list of rows and a number as text with a
//! decimal comma (`"-0,87"`), as the slides print it.

use std::io::Read;

use serde_json::Value as Json;
use wvp_core::exercise::{Answer, Part, Shape, Value};

use crate::error::CliError;
use crate::exercise_args::AnswerSource;

/// The largest answer file `wvp` reads: a full answer is a few hundred bytes.
const MAX_ANSWER_BYTES: u64 = 1 << 20;

/// How the source is named in messages.
#[must_use]
pub fn source_name(source: &AnswerSource) -> String {
    match source {
        AnswerSource::Stdin => "<stdin>".into(),
        AnswerSource::File(path) => path.display().to_string(),
    }
}

/// Reads and parses the answer to a variant with these `parts`.
///
/// # Errors
/// [`CliError::AnswerRead`] when the bytes cannot be had, [`CliError::Answer`] when they are not
/// an answer to these parts.
pub fn read(source: &AnswerSource, parts: &[Part]) -> Result<Answer, CliError> {
    let name = source_name(source);
    let failed = |reason: String| CliError::AnswerRead {
        source_name: name.clone(),
        reason,
    };
    let mut bytes = Vec::new();
    let read = match source {
        AnswerSource::Stdin => std::io::stdin()
            .lock()
            .take(MAX_ANSWER_BYTES + 1)
            .read_to_end(&mut bytes),
        AnswerSource::File(path) => {
            let meta = std::fs::metadata(path).map_err(|e| failed(e.to_string()))?;
            if !meta.is_file() {
                return Err(failed(
                    "not a regular file (give a pipe or a device on standard input: --answer -)"
                        .into(),
                ));
            }
            std::fs::File::open(path)
                .and_then(|f| f.take(MAX_ANSWER_BYTES + 1).read_to_end(&mut bytes))
        }
    };
    read.map_err(|e| failed(e.to_string()))?;
    if u64::try_from(bytes.len()).map_or(true, |n| n > MAX_ANSWER_BYTES) {
        return Err(failed(format!(
            "larger than {} KiB, the most wvp reads",
            MAX_ANSWER_BYTES >> 10
        )));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        failed(format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })?;
    parse(&text, parts).map_err(|message| CliError::Answer {
        source_name: name,
        message,
    })
}

/// Parses answer text for these `parts`; the error names the part at fault.
///
/// # Errors
/// Text that is not a JSON object, a name that is no part's id, a value of the wrong kind or
/// count.
pub fn parse(text: &str, parts: &[Part]) -> Result<Answer, String> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(format!(
            "the answer is empty; it is a JSON object such as {{\"{}\": …}}",
            parts.first().map_or("M_W", |p| p.id)
        ));
    }
    let json: Json = serde_json::from_str(text).map_err(|e| format!("invalid JSON: {e}"))?;
    let Json::Object(entries) = json else {
        return Err("the answer must be a JSON object of part ids and values".into());
    };
    let ids: Vec<&str> = parts.iter().map(|p| p.id).collect();
    let mut answer = Answer::new();
    for (name, value) in entries {
        let Some(part) = parts.iter().find(|p| p.id == name.as_str()) else {
            return Err(format!(
                "there is no part \"{name}\" in this exercise; its parts are {}",
                ids.join(", ")
            ));
        };
        let value = value_for(part, value).map_err(|e| format!("{name}: {e}"))?;
        answer.insert(name, value);
    }
    Ok(answer)
}

/// What a part's answer looks like, for messages.
#[must_use]
pub fn shape_text(shape: &Shape) -> String {
    match shape {
        Shape::Scalar => "a number".into(),
        Shape::Vector(n) => format!("{n} numbers"),
        Shape::Quaternion => "4 numbers (a, b, c, d)".into(),
        Shape::Matrix { rows, cols } => {
            format!(
                "{} numbers (a {rows}×{cols} matrix, row by row)",
                rows * cols
            )
        }
        Shape::Choice(options) => format!("one of {}", quoted(options)),
        Shape::Set(options) => format!("a list of any of {}", quoted(options)),
    }
}

fn quoted(options: &[String]) -> String {
    options
        .iter()
        .map(|o| format!("\"{o}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

fn value_for(part: &Part, value: Json) -> Result<Value, String> {
    let expected = || format!("expected {}", shape_text(&part.shape));
    match &part.shape {
        Shape::Choice(options) => match value {
            Json::String(s) if options.contains(&s) => Ok(Value::Choice(s)),
            Json::String(s) => Err(format!("\"{s}\" is not an option; {}", expected())),
            _ => Err(expected()),
        },
        Shape::Set(options) => {
            let Json::Array(items) = value else {
                return Err(expected());
            };
            let mut chosen = Vec::with_capacity(items.len());
            for item in items {
                match item {
                    Json::String(s) if options.contains(&s) => chosen.push(s),
                    Json::String(s) => {
                        return Err(format!("\"{s}\" is not an option; {}", expected()));
                    }
                    _ => return Err(expected()),
                }
            }
            Ok(Value::Set(chosen))
        }
        shape => {
            let want = shape.cells();
            let mut numbers = Vec::with_capacity(want);
            flatten(&value, &mut numbers).map_err(|why| {
                if why.is_empty() {
                    expected()
                } else {
                    format!("{why}; {}", expected())
                }
            })?;
            if numbers.len() != want {
                return Err(format!("{}, got {}", expected(), numbers.len()));
            }
            Ok(Value::Numbers(numbers))
        }
    }
}

/// The numbers of a number, a list of numbers or a list of rows, in order. A number may also be
/// text as a student types it, with a decimal point or comma and either minus: `"-0,87"`.
fn flatten(value: &Json, out: &mut Vec<f64>) -> Result<(), String> {
    match value {
        Json::Number(n) => {
            out.push(n.as_f64().ok_or_else(|| format!("{n} is not a number"))?);
            Ok(())
        }
        Json::String(s) => {
            let x = number_text(s).ok_or_else(|| format!("\"{s}\" is not a number"))?;
            out.push(x);
            Ok(())
        }
        Json::Array(items) => items.iter().try_for_each(|item| match item {
            Json::Number(_) | Json::String(_) => flatten(item, out),
            Json::Array(row) => row.iter().try_for_each(|x| match x {
                Json::Number(_) | Json::String(_) => flatten(x, out),
                _ => Err(String::new()),
            }),
            _ => Err(String::new()),
        }),
        _ => Err(String::new()),
    }
}

/// A number typed as text: `0.87`, `0,87`, `−0,87` (typographic minus), `1e-3`; finite only.
fn number_text(s: &str) -> Option<f64> {
    let t = s.trim().replace('\u{2212}', "-").replace(',', ".");
    t.parse::<f64>().ok().filter(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    #[test]
    fn numbers_as_students_type_them() {
        assert_eq!(number_text("0,87"), Some(0.87));
        assert_eq!(number_text(" \u{2212}0,5 "), Some(-0.5));
        assert_eq!(number_text("1e-3"), Some(0.001));
        assert_eq!(number_text("1,2,3"), None);
        assert_eq!(number_text("inf"), None);
        assert_eq!(number_text(""), None);
        let mut out = Vec::new();
        let rows: Json = serde_json::from_str(r#"[[1, "0,5"], [2, -3]]"#).unwrap();
        flatten(&rows, &mut out).unwrap();
        assert_eq!(out, vec![1.0, 0.5, 2.0, -3.0]);
        let bad: Json = serde_json::from_str(r#"[1, "x"]"#).unwrap();
        assert_eq!(
            flatten(&bad, &mut out).unwrap_err(),
            "\"x\" is not a number"
        );
        let nested: Json = serde_json::from_str("[[[1]]]").unwrap();
        assert_eq!(flatten(&nested, &mut out).unwrap_err(), "");
    }
}

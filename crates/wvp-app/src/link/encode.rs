//! Writing a link: the leaves of the state that differ from the defaults, as `key=value` pairs.

use percent_encoding::{AsciiSet, NON_ALPHANUMERIC, utf8_percent_encode};
use serde_json::Value;

use crate::state::{AppState, Tab};

/// The link fragment (without `#`) of `state`: only what differs from [`AppState::default`].
/// The default state gives an empty string.
#[must_use]
pub fn encode(state: &AppState) -> String {
    encode_over(state, &AppState::default())
}

/// [`encode`] of what differs from `defaults`, the state that [`super::decode_over`] starts
/// from: a reader whose language writes the decimal comma gets no `decimal=comma` in every link,
/// and one who chose the point against it gets `decimal=point`.
#[must_use]
pub fn encode_over(state: &AppState, defaults: &AppState) -> String {
    // The page opened without a link: nothing to write, and no JSON trees to build for it
    // before the first frame.
    if state == defaults {
        return String::new();
    }
    let (Ok(current), Ok(defaults)) = (serde_json::to_value(state), serde_json::to_value(defaults))
    else {
        return String::new();
    };
    let mut pairs = Vec::new();
    diff(&current, Some(&defaults), &mut Vec::new(), &mut pairs);
    let exercise = exercise_pairs(state);
    if !exercise.is_empty() {
        pairs.retain(|(path, _)| {
            !matches!(path.first().map(String::as_str), Some("exercises" | "tab"))
        });
    }
    exercise
        .into_iter()
        .chain(pairs.into_iter().map(|(path, value)| {
            format!("{}={}", escape(&key_of(&path)), escape(&value_text(&value)))
        }))
        .collect::<Vec<_>>()
        .join("&")
}

/// An exercise as the link's shorthand, first: `ex=world_matrix&seed=3`, `&key=1` when the key is
/// shown, and the tab when it is another than the Exercises tab (which `ex=` opens).
fn exercise_pairs(state: &AppState) -> Vec<String> {
    let e = &state.exercises;
    let Some(topic) = e.topic else {
        return Vec::new();
    };
    let mut out = vec![format!("ex={}", topic.id()), format!("seed={}", e.seed)];
    if e.key {
        out.push("key=1".into());
    }
    if state.tab != Tab::Exercises
        && let Ok(Value::String(tab)) = serde_json::to_value(state.tab)
    {
        out.push(format!("tab={tab}"));
    }
    out
}

fn is_scalar(v: &Value) -> bool {
    !matches!(v, Value::Array(_) | Value::Object(_))
}

/// Appends the leaves of `current` that differ from `default` (or have no default).
fn diff(
    current: &Value,
    default: Option<&Value>,
    path: &mut Vec<String>,
    out: &mut Vec<(Vec<String>, Value)>,
) {
    if default == Some(current) {
        return;
    }
    match current {
        Value::Object(map) => {
            for (k, v) in map {
                path.push(k.clone());
                diff(v, default.and_then(|d| d.get(k)), path, out);
                path.pop();
            }
        }
        Value::Array(items) if !items.iter().all(is_scalar) => {
            let same_length = default
                .and_then(Value::as_array)
                .is_some_and(|d| d.len() == items.len());
            if same_length {
                for (i, v) in items.iter().enumerate() {
                    path.push(i.to_string());
                    diff(v, default.and_then(|d| d.get(i)), path, out);
                    path.pop();
                }
            } else {
                out.push((path.clone(), current.clone()));
            }
        }
        _ => out.push((path.clone(), current.clone())),
    }
}

fn key_of(path: &[String]) -> String {
    let skip = match path.first().map(String::as_str) {
        Some("scene" | "display") => 1,
        _ => 0,
    };
    path[skip..].join(".")
}

fn number_text(n: &serde_json::Number) -> String {
    let s = n.to_string();
    // serde_json writes 90.0 for a float; 90 reads back the same and reads better.
    s.strip_suffix(".0").map_or(s.clone(), str::to_string)
}

fn value_text(v: &Value) -> String {
    match v {
        Value::Number(n) => number_text(n),
        Value::String(s) => s.clone(),
        Value::Bool(b) => b.to_string(),
        Value::Null => "null".into(),
        Value::Array(items)
            if items.iter().all(|i| match i {
                Value::Number(_) => true,
                Value::String(s) => !s.contains(',') && s.parse::<f64>().is_err(),
                _ => false,
            }) =>
        {
            items.iter().map(value_text).collect::<Vec<_>>().join(",")
        }
        other => other.to_string(),
    }
}

/// What a link percent-encodes: everything but letters, digits and `-._~,:` (which keep a link
/// readable).
const ESCAPED: &AsciiSet = &NON_ALPHANUMERIC
    .remove(b'-')
    .remove(b'.')
    .remove(b'_')
    .remove(b'~')
    .remove(b',')
    .remove(b':');

/// `s` percent-encoded for a link.
pub(super) fn escape(s: &str) -> String {
    utf8_percent_encode(s, ESCAPED).to_string()
}

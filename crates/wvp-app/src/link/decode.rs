//! Reading a link: each pair applied to the defaults' JSON tree, or set aside with the reason.

use percent_encoding::percent_decode_str;
use serde_json::{Map, Value};

use super::words::plain;
use crate::display::Display;
use crate::state::AppState;

/// A pair of a link that was not applied as written (left out, or clamped), and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ignored {
    /// The pair as it appeared (decoded, control characters escaped).
    pub pair: String,
    /// Why it was left out.
    pub reason: String,
}

/// The state a link describes, and what of it was left out.
#[derive(Debug, Clone, PartialEq)]
pub struct Decoded {
    /// The defaults with every valid pair applied.
    pub state: AppState,
    /// The pairs that were not applied.
    pub ignored: Vec<Ignored>,
    /// The settings that were applied but brought into their range, and to what.
    pub clamped: Vec<Ignored>,
}

/// The first keys of scene paths, which a link writes without `scene.`.
const SCENE_FIELDS: [&str; 4] = ["model", "ship", "camera", "screen"];
/// The keys of display settings, which a link writes without `display.`.
const DISPLAY_FIELDS: [&str; 7] = [
    "decimals", "decimal", "compare", "theme", "scale", "compact", "readonly",
];

/// Keys the page reads itself and the state does not hold: `a11y=on` turns the screen reader
/// layer on at start (crates/wvp-web).
const PAGE_KEYS: [&str; 1] = ["a11y"];

/// The exercise's keys, which a link writes short: `ex=world_matrix&seed=3&key=1`.
const EXERCISE_SHORTHANDS: [(&str, &str); 3] = [("ex", "topic"), ("seed", "seed"), ("key", "key")];

/// The state of a page opened with `query` (`location.search`) and `fragment`
/// (`location.hash`), either with or without its leading `?` / `#`. Pairs of the fragment
/// come after, and so win over, those of the query.
#[must_use]
pub fn decode(query: &str, fragment: &str) -> Decoded {
    decode_over(query, fragment, &AppState::default())
}

/// [`decode`] with every pair applied to `defaults` instead of [`AppState::default`]: what the
/// link does not say stays as there (the reader's decimal separator, for one).
#[must_use]
pub fn decode_over(query: &str, fragment: &str, defaults: &AppState) -> Decoded {
    let text = [
        query.strip_prefix('?').unwrap_or(query),
        fragment.strip_prefix('#').unwrap_or(fragment),
    ];
    let key_is =
        |p: &&str, names: &[&str]| names.contains(&p.split_once('=').map_or(*p, |(k, _)| k));
    let mut pairs: Vec<&str> = text
        .iter()
        .flat_map(|t| t.split('&'))
        .filter(|p| !p.is_empty() && !key_is(p, &PAGE_KEYS))
        .collect();
    // `ex=` opens the Exercises tab, unless the link names another.
    if pairs.iter().any(|p| key_is(p, &["ex"]))
        && !pairs.iter().any(|p| key_is(p, &["tab", "panel"]))
    {
        pairs.push("tab=exercises");
    }
    let mut state = defaults.clone();
    if pairs.is_empty() {
        // The page opened without a link: the defaults, without a JSON tree.
        return Decoded {
            state,
            ignored: Vec::new(),
            clamped: Vec::new(),
        };
    }
    let mut tree = serde_json::to_value(&state).unwrap_or(Value::Null);
    let mut ignored = Vec::new();
    // A variant switch (e.g. Euler angles to a quaternion) needs several pairs before the state
    // is whole again: those pairs are applied as one group.
    let mut pending: Option<Pending> = None;
    for pair in pairs {
        let shown = sanitize(&unescape(pair));
        if let Some(group) = pending.as_mut() {
            if pair_path(pair).is_some_and(|p| p.starts_with(&group.prefix)) {
                match apply_pair(&group.tree, pair) {
                    Ok((candidate, _)) => {
                        group.tree = candidate;
                        group.pairs.push(shown);
                        match state_of(&group.tree) {
                            Ok(s) => {
                                tree = group.tree.clone();
                                state = s;
                                pending = None;
                            }
                            Err(e) => {
                                group.error = sanitize(&plain(&e, &shown_pair(pair), state.tab));
                            }
                        }
                    }
                    Err(reason) => ignored.push(Ignored {
                        pair: shown,
                        reason,
                    }),
                }
                continue;
            }
            if let Some(group) = pending.take() {
                group.reject(&mut ignored);
            }
        }
        match apply_pair(&tree, pair) {
            Ok((candidate, switched)) => match state_of(&candidate) {
                Ok(s) => {
                    tree = candidate;
                    state = s;
                }
                Err(e) => {
                    let error = sanitize(&plain(&e, &shown_pair(pair), state.tab));
                    match switched {
                        Some(prefix) => {
                            pending = Some(Pending {
                                prefix,
                                tree: candidate,
                                pairs: vec![shown],
                                error,
                            });
                        }
                        None => ignored.push(Ignored {
                            pair: shown,
                            reason: error,
                        }),
                    }
                }
            },
            Err(reason) => ignored.push(Ignored {
                pair: shown,
                reason,
            }),
        }
    }
    if let Some(group) = pending.take() {
        group.reject(&mut ignored);
    }
    let clamped = clamped_settings(&state.display);
    state.display = state.display.clamped();
    Decoded {
        state,
        ignored,
        clamped,
    }
}

/// The pair as the user wrote it, for a message (decoded, control characters escaped).
fn shown_pair(pair: &str) -> String {
    sanitize(&unescape(pair))
}

/// Each display setting outside its range, and what it was clamped to.
fn clamped_settings(d: &Display) -> Vec<Ignored> {
    let to = d.clamped();
    let (lo, hi) = (Display::SCALE_RANGE.start(), Display::SCALE_RANGE.end());
    let mut out = Vec::new();
    if to.scale.to_bits() != d.scale.to_bits() {
        let pair = format!("scale={}", d.scale);
        out.push(Ignored {
            reason: format!(
                "{pair} was clamped to {} (the scale is {lo} to {hi})",
                to.scale
            ),
            pair,
        });
    }
    if to.decimals != d.decimals {
        let pair = format!("decimals={}", d.decimals);
        out.push(Ignored {
            reason: format!(
                "{pair} was clamped to {} (at most {} decimals are shown)",
                to.decimals,
                Display::MAX_DECIMALS
            ),
            pair,
        });
    }
    out
}

/// Pairs that switch a variant and are applied together.
struct Pending {
    /// The path of the new variant, e.g. `scene.ship.rotation.quaternion`.
    prefix: Vec<String>,
    /// The tree with the group's pairs applied.
    tree: Value,
    /// The pairs, as shown.
    pairs: Vec<String>,
    /// Why the tree is not a valid state yet.
    error: String,
}

impl Pending {
    fn reject(self, ignored: &mut Vec<Ignored>) {
        for pair in self.pairs {
            ignored.push(Ignored {
                pair,
                reason: self.error.clone(),
            });
        }
    }
}

/// One line on what a link left out and what it clamped, for the page's notice; `None` when
/// it was applied as written.
#[must_use]
pub fn describe(decoded: &Decoded) -> Option<String> {
    // A reason that names its pair is a sentence of its own.
    let item = |i: &Ignored| {
        if i.reason.starts_with(&i.pair) {
            i.reason.clone()
        } else {
            format!("“{}”: {}", i.pair, i.reason)
        }
    };
    let mut parts = Vec::new();
    if !decoded.ignored.is_empty() {
        let items: Vec<String> = decoded.ignored.iter().map(item).collect();
        parts.push(format!(
            "The link was opened without {} of its settings: {}",
            decoded.ignored.len(),
            items.join("; ")
        ));
    }
    if !decoded.clamped.is_empty() {
        let items: Vec<String> = decoded.clamped.iter().map(item).collect();
        parts.push(items.join("; "));
    }
    (!parts.is_empty()).then(|| parts.join(". "))
}

/// Undoes [`super::encode::escape`]; a malformed `%` sequence is kept as it is, bytes that are
/// not UTF-8 become U+FFFD.
pub(super) fn unescape(s: &str) -> String {
    percent_decode_str(s).decode_utf8_lossy().into_owned()
}

/// Control characters shown as escapes, so a hostile link cannot write on the page.
fn sanitize(s: &str) -> String {
    wvp_core::format::escape_within(s, 200)
}

/// The JSON path a link key stands for.
fn path_of(key: &str) -> Result<Vec<String>, String> {
    if key.is_empty() {
        return Err("the key is empty".into());
    }
    let parts: Vec<String> = key.split('.').map(str::to_string).collect();
    if parts.iter().any(String::is_empty) {
        return Err(format!(
            "“{}” is not a key: it has an empty part",
            sanitize(key)
        ));
    }
    let first = parts[0].as_str();
    let prefix = if SCENE_FIELDS.contains(&first) {
        Some("scene")
    } else if DISPLAY_FIELDS.contains(&first) {
        Some("display")
    } else if first == "panel" {
        return Ok(vec!["tab".into()]);
    } else if let Some(field) = EXERCISE_SHORTHANDS
        .iter()
        .find(|(k, _)| *k == key)
        .map(|(_, f)| *f)
    {
        return Ok(vec!["exercises".into(), field.into()]);
    } else {
        None
    };
    Ok(prefix
        .map(str::to_string)
        .into_iter()
        .chain(parts)
        .collect())
}

/// The JSON path of a pair's key, if it has one.
fn pair_path(pair: &str) -> Option<Vec<String>> {
    let (key, _) = pair.split_once('=')?;
    path_of(&unescape(key)).ok()
}

/// `tree` with one `key=value` pair applied, and the path of the variant it switched to, if
/// any; or why it cannot be applied.
fn apply_pair(tree: &Value, pair: &str) -> Result<(Value, Option<Vec<String>>), String> {
    let Some((key, value)) = pair.split_once('=') else {
        return Err("expected key=value".into());
    };
    let (key, value) = (unescape(key), unescape(value));
    let mut tree = tree.clone();
    if key == "ui" {
        let Some(display) = tree.get_mut("display").and_then(Value::as_object_mut) else {
            return Err("the state has no display settings".into());
        };
        for mode in value.split(',').filter(|m| !m.is_empty()) {
            match mode {
                "compact" | "readonly" => {
                    display.insert(mode.into(), Value::Bool(true));
                }
                "full" => {
                    display.insert("compact".into(), Value::Bool(false));
                    display.insert("readonly".into(), Value::Bool(false));
                }
                other => {
                    return Err(format!(
                        "ui is compact, readonly or full, not “{}”",
                        sanitize(other)
                    ));
                }
            }
        }
        return Ok((tree, None));
    }
    let path = path_of(&key)?;
    let switched = set(&mut tree, &path, &value)?;
    Ok((tree, switched))
}

/// Sets the leaf at `path` from its text. Walking into an object that holds a single key (an
/// enum variant such as `{"euler": {…}}`) with another key switches the variant; the path of the
/// new variant is returned then.
fn set(tree: &mut Value, path: &[String], text: &str) -> Result<Option<Vec<String>>, String> {
    let mut node = tree;
    let mut switched = None;
    for (depth, part) in path.iter().enumerate() {
        let last = depth + 1 == path.len();
        node = match node {
            Value::Object(map) => {
                if !map.contains_key(part) && map.len() == 1 && !last {
                    // A variant switch: the other variant's fields do not carry over.
                    *map = Map::new();
                    switched = Some(path[..=depth].to_vec());
                }
                if last {
                    let leaf = parse_value(map.get(part), text)?;
                    map.insert(part.clone(), leaf);
                    return Ok(switched);
                }
                map.entry(part.clone())
                    .or_insert_with(|| Value::Object(Map::new()))
            }
            Value::Array(items) => {
                let i: usize = part
                    .parse()
                    .map_err(|_| format!("“{}” is not a list index", sanitize(part)))?;
                let len = items.len();
                let item = items
                    .get_mut(i)
                    .ok_or_else(|| format!("index {i} is past the end of a list of {len}"))?;
                if last {
                    *item = parse_value(Some(item), text)?;
                    return Ok(switched);
                }
                item
            }
            _ => {
                return Err(format!(
                    "“{}” has no field “{}”",
                    path[..depth].join("."),
                    sanitize(part)
                ));
            }
        };
    }
    Err("the key names no value".into())
}

fn parse_number(text: &str) -> Result<Value, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("“{}” is not a number", sanitize(text)))?;
    if !v.is_finite() {
        return Err(format!("“{}” is not a finite number", sanitize(text)));
    }
    // Integers stay integers, so that fields such as the screen width accept them.
    if v.fract() == 0.0 && v.abs() < 9.0e15 && !text.contains(['.', 'e', 'E']) {
        #[expect(clippy::cast_possible_truncation)] // integral and within i64, checked above
        return Ok(Value::from(v as i64));
    }
    serde_json::Number::from_f64(v)
        .map(Value::Number)
        .ok_or_else(|| format!("“{}” is not a number", sanitize(text)))
}

/// The state that `tree` describes, or serde's message why it describes none.
///
/// Read from the tree's JSON text, with the path tracked, as the core reads the page's scenes
/// ([`wvp_core::Scene::from_json`]): the state's scene then shares its reading code with them,
/// and the page holds one copy of it rather than three (text, tracked text and
/// `serde_json::Value`: about 20 kB of its WebAssembly). The message loses the position
/// serde_json appends to it ("… at line 1 column 57"), which would point into a text the reader
/// never saw.
fn state_of(tree: &Value) -> Result<AppState, String> {
    let text = tree.to_string();
    let mut de = serde_json::Deserializer::from_str(&text);
    let e = match serde_path_to_error::deserialize::<_, AppState>(&mut de) {
        Ok(state) => return Ok(state),
        Err(e) => e.into_inner(),
    };
    let message = e.to_string();
    let position = format!(" at line {} column {}", e.line(), e.column());
    Err(match message.strip_suffix(&position) {
        Some(bare) => bare.to_owned(),
        None => message,
    })
}

/// The value of `text`, shaped like the `current` value at that place (when there is one).
fn parse_value(current: Option<&Value>, text: &str) -> Result<Value, String> {
    let looks_like_json = text.starts_with(['[', '{']);
    match current {
        _ if looks_like_json => {
            serde_json::from_str(text).map_err(|e| format!("not valid JSON: {e}"))
        }
        Some(Value::Number(_)) => parse_number(text),
        Some(Value::Bool(_)) => match text {
            "true" | "1" | "yes" | "on" => Ok(Value::Bool(true)),
            "false" | "0" | "no" | "off" => Ok(Value::Bool(false)),
            _ => Err(format!("“{}” is not true or false", sanitize(text))),
        },
        Some(Value::String(_)) => Ok(Value::String(text.into())),
        Some(Value::Array(items)) => {
            let parts: Vec<&str> = text.split(',').collect();
            let numeric = items.iter().all(Value::is_number);
            parts
                .iter()
                .map(|p| {
                    if numeric {
                        parse_number(p)
                    } else {
                        Ok(Value::String((*p).into()))
                    }
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Value::Array)
        }
        // A new variant's field (or an unknown key, which the state will refuse by name).
        _ => Ok(if text.contains(',') {
            Value::Array(
                text.split(',')
                    .map(|p| parse_number(p).unwrap_or_else(|_| Value::String(p.into())))
                    .collect(),
            )
        } else if let Ok(n) = parse_number(text) {
            n
        } else {
            match text {
                "true" => Value::Bool(true),
                "false" => Value::Bool(false),
                _ => Value::String(text.into()),
            }
        }),
    }
}

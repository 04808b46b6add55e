//! The explorer's state as a link: `#ship.rotation.euler.yaw_deg=90&tab=euler`.
//!
//! A link holds only what differs from the starship's defaults, one `key=value` pair per leaf of
//! the [`AppState`] JSON, in the JSON's order, so it stays short and a person can read and edit
//! it. Keys are the JSON paths with the `scene.` and `display.` prefixes left out (`ship.position`,
//! `camera.projection.perspective.near`, `theme`, `scale`), lists of numbers are written with
//! commas (`ship.position=3,-1,-5`), and a list of another length than the default's is written
//! as JSON. Two embed shorthands are read as well: `panel=` for `tab=`, and
//! `ui=compact`, `ui=readonly` or `ui=compact,readonly`.
//!
//! Reading never fails: a pair that is malformed, names an unknown key (a typo, or a link from
//! another version) or holds an invalid value is left out, and the reason is returned beside the
//! state so the page can say what it ignored.

use serde_json::{Map, Value};

use crate::state::AppState;

/// A pair of a link that was not applied, and why.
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
}

/// The first keys of scene paths, which a link writes without `scene.`.
const SCENE_FIELDS: [&str; 4] = ["model", "ship", "camera", "screen"];
/// The keys of display settings, which a link writes without `display.`.
const DISPLAY_FIELDS: [&str; 6] = [
    "decimals", "compare", "theme", "scale", "compact", "readonly",
];

/// The link fragment (without `#`) of `state`: only what differs from [`AppState::default`].
/// The default state gives an empty string.
#[must_use]
pub fn encode(state: &AppState) -> String {
    // The page opened without a link: nothing to write, and no JSON trees to build for it
    // before the first frame.
    if *state == AppState::default() {
        return String::new();
    }
    let (Ok(current), Ok(defaults)) = (
        serde_json::to_value(state),
        serde_json::to_value(AppState::default()),
    ) else {
        return String::new();
    };
    let mut pairs = Vec::new();
    diff(&current, Some(&defaults), &mut Vec::new(), &mut pairs);
    pairs
        .into_iter()
        .map(|(path, value)| format!("{}={}", escape(&key_of(&path)), escape(&value_text(&value))))
        .collect::<Vec<_>>()
        .join("&")
}

/// The state of a page opened with `query` (`location.search`) and `fragment`
/// (`location.hash`), either with or without its leading `?` / `#`. Pairs of the fragment
/// come after, and so win over, those of the query.
#[must_use]
pub fn decode(query: &str, fragment: &str) -> Decoded {
    let text = [
        query.strip_prefix('?').unwrap_or(query),
        fragment.strip_prefix('#').unwrap_or(fragment),
    ];
    let pairs: Vec<&str> = text
        .iter()
        .flat_map(|t| t.split('&'))
        .filter(|p| !p.is_empty())
        .collect();
    let mut state = AppState::default();
    if pairs.is_empty() {
        // The page opened without a link: the defaults, without a JSON tree.
        return Decoded {
            state,
            ignored: Vec::new(),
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
                        match serde_json::from_value::<AppState>(group.tree.clone()) {
                            Ok(s) => {
                                tree = group.tree.clone();
                                state = s;
                                pending = None;
                            }
                            Err(e) => group.error = sanitize(&e.to_string()),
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
            Ok((candidate, switched)) => {
                match serde_json::from_value::<AppState>(candidate.clone()) {
                    Ok(s) => {
                        tree = candidate;
                        state = s;
                    }
                    Err(e) => {
                        let error = sanitize(&e.to_string());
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
                }
            }
            Err(reason) => ignored.push(Ignored {
                pair: shown,
                reason,
            }),
        }
    }
    if let Some(group) = pending.take() {
        group.reject(&mut ignored);
    }
    let clamped = state.display.clamped();
    if clamped != state.display {
        ignored.push(Ignored {
            pair: format!(
                "scale={}, decimals={}",
                state.display.scale, state.display.decimals
            ),
            reason: format!(
                "out of range: the scale is kept within {}–{} and decimals at most {}",
                crate::display::Display::SCALE_RANGE.start(),
                crate::display::Display::SCALE_RANGE.end(),
                crate::display::Display::MAX_DECIMALS
            ),
        });
        state.display = clamped;
    }
    Decoded { state, ignored }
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

/// A one-line summary of what a link left out, for the page's notice.
#[must_use]
pub fn describe(ignored: &[Ignored]) -> Option<String> {
    if ignored.is_empty() {
        return None;
    }
    let items: Vec<String> = ignored
        .iter()
        .map(|i| format!("“{}”: {}", i.pair, i.reason))
        .collect();
    Some(format!(
        "The link was opened without {} of its settings: {}",
        ignored.len(),
        items.join("; ")
    ))
}

// --- Encoding ------------------------------------------------------------------------------------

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

/// Percent-encodes everything but letters, digits and `-._~,:` (which keep a link readable).
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~,:".contains(&b) {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

// --- Decoding ------------------------------------------------------------------------------------

/// Undoes [`escape`]; a malformed `%` sequence is kept as it is.
fn unescape(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%'
            && let Some(h) = bytes.get(i + 1..i + 3)
            && let Ok(h) = std::str::from_utf8(h)
            && let Ok(b) = u8::from_str_radix(h, 16)
        {
            out.push(b);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Control characters shown as escapes, so a hostile link cannot write on the page.
fn sanitize(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars().take(200) {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    if s.chars().count() > 200 {
        out.push('…');
    }
    out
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

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::display::ThemeChoice;
    use crate::state::Tab;
    use wvp_core::Quaternion;
    use wvp_core::scene::{Projection, Rotation};

    fn roundtrip(state: &AppState) -> Decoded {
        decode("", &encode(state))
    }

    #[test]
    fn the_default_state_is_the_empty_link() {
        assert_eq!(encode(&AppState::default()), "");
        let d = decode("", "");
        assert_eq!(d.state, AppState::default());
        assert!(d.ignored.is_empty());
        // Only separators: the defaults too, and nothing to report.
        for (query, fragment) in [("?", "#"), ("?&", "#&&"), ("", "&")] {
            let d = decode(query, fragment);
            assert_eq!(d.state, AppState::default(), "{query} {fragment}");
            assert!(d.ignored.is_empty(), "{query} {fragment}: {:?}", d.ignored);
        }
        // A changed value gives its pair; changed back, none.
        let mut s = AppState::default();
        s.scene.ship.position[0] = 4.0;
        assert_eq!(encode(&s), "ship.position=4,-1,-5");
        s.scene.ship.position[0] = AppState::default().scene.ship.position[0];
        assert_eq!(encode(&s), "");
    }

    #[test]
    fn a_changed_angle_is_one_readable_pair() {
        let mut s = AppState::default();
        s.scene.ship.rotation = Rotation::Euler {
            yaw_deg: 90.0,
            pitch_deg: 45.0,
            roll_deg: 0.0,
        };
        s.tab = Tab::Euler;
        // Pairs come in the order of their full JSON paths (scene.…, tab).
        assert_eq!(encode(&s), "ship.rotation.euler.yaw_deg=90&tab=euler");
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn lists_of_numbers_use_commas_and_display_settings_have_short_keys() {
        let mut s = AppState::default();
        s.scene.ship.position = [1.5, -2.0, 1e-7];
        s.display.theme = ThemeChoice::Dark;
        s.display.scale = 1.5;
        let link = encode(&s);
        assert_eq!(link, "scale=1.5&theme=dark&ship.position=1.5,-2,1e-7");
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn a_variant_switch_round_trips() {
        let mut s = AppState::default();
        s.scene.ship.rotation = Rotation::Quaternion(Quaternion::new(0.5, 0.5, -0.5, 0.5));
        s.scene.camera.projection = s.scene.camera.projection.as_parallel();
        s.scene.camera.view = s.scene.camera.view.as_look_at().unwrap();
        let d = roundtrip(&s);
        assert!(d.ignored.is_empty(), "{:?}", d.ignored);
        assert_eq!(d.state, s);
    }

    #[test]
    fn full_precision_survives() {
        let mut s = AppState::default();
        s.scene.ship.position = [0.1 + 0.2, std::f64::consts::PI, -1.0 / 3.0];
        s.quaternions.angle_deg = 1.0e-300;
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn a_model_of_another_size_is_written_as_json() {
        let mut s = AppState::default();
        s.scene.model.vertices.pop();
        s.scene.model.edges.retain(|[a, b]| a != "D" && b != "D");
        let link = encode(&s);
        assert!(link.contains("model.vertices=%5B%7B"), "{link}");
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn query_and_embed_shorthands() {
        let d = decode(
            "?panel=quaternions&ui=compact,readonly&theme=light",
            "#scale=2",
        );
        assert!(d.ignored.is_empty(), "{:?}", d.ignored);
        assert_eq!(d.state.tab, Tab::Quaternions);
        assert!(d.state.display.compact && d.state.display.readonly);
        assert_eq!(d.state.display.theme, ThemeChoice::Light);
        assert!((d.state.display.scale - 2.0).abs() < 1e-6);
        // The fragment wins over the query.
        let d = decode("theme=light", "theme=dark");
        assert_eq!(d.state.display.theme, ThemeChoice::Dark);
    }

    #[test]
    fn bad_pairs_are_ignored_with_a_reason_and_the_rest_applies() {
        let d = decode(
            "",
            "ship.position=1,2,x&tab=nowhere&wobble=3&camera.projection.perspective.near=0.25\
             &novalue&ship.rotation.quaternion.a=1&screen.width=-5&scale=1e999&decimals=99",
        );
        let reasons: Vec<String> = d
            .ignored
            .iter()
            .map(|i| format!("{} → {}", i.pair, i.reason))
            .collect();
        let Projection::Perspective { near, .. } = d.state.scene.camera.projection else {
            panic!("perspective expected")
        };
        assert!((near - 0.25).abs() < 1e-15, "the valid pair applies");
        assert_eq!(d.state.tab, Tab::Pipeline);
        let mut expected = wvp_core::Scene::starship();
        if let Projection::Perspective { near, .. } = &mut expected.camera.projection {
            *near = 0.25;
        }
        assert_eq!(d.state.scene, expected, "only near changed");
        assert_eq!(
            d.state.display.decimals,
            crate::display::Display::MAX_DECIMALS
        );
        let all = reasons.join("\n");
        for expected in [
            "ship.position=1,2,x → “x” is not a number",
            "tab=nowhere → unknown variant",
            "wobble=3 → unknown field `wobble`",
            "novalue → expected key=value",
            // A variant needs all its fields: a lone `a` is refused, the Euler angles stay.
            "ship.rotation.quaternion.a=1 → missing field",
            "screen.width=-5 → invalid value",
            "scale=1e999 → “1e999” is not a finite number",
            "decimals=99",
        ] {
            assert!(all.contains(expected), "missing “{expected}” in:\n{all}");
        }
        assert!(
            describe(&d.ignored)
                .unwrap()
                .contains("without 8 of its settings")
        );
    }

    #[test]
    fn hostile_text_is_escaped_in_messages() {
        let d = decode("", "ti%1B%5B2Jtle=1&tab=%0Aeuler");
        for i in &d.ignored {
            assert!(!i.pair.chars().any(char::is_control), "{i:?}");
            assert!(!i.reason.chars().any(char::is_control), "{i:?}");
        }
        assert_eq!(d.ignored.len(), 2);
    }

    #[test]
    fn escaping_round_trips_any_text() {
        for s in ["a b&c=d#e%f", "ünïcödé → ∞", "", "%%%", "%zz"] {
            assert_eq!(unescape(&escape(s)), s, "{s}");
        }
    }
}

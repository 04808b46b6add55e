//! The parse errors of a scene file: the JSON path of the value at fault, its line and column,
//! and serde's message in plain words.

use serde::de::DeserializeOwned;
use serde_json::error::Category;

use crate::error::SceneError;

/// The longest key shown in a path; a longer one is cut with "…" (the message quotes it whole).
const MAX_KEY_CHARS: usize = 40;

/// `text` parsed as a `T` (a scene) with the path tracked, so that a failure names the value
/// at fault. Slower than a plain parse on a large model, but the only parse the page needs:
/// one copy of each type's reading code in its WebAssembly instead of two (see
/// [`super::Scene::from_json`]).
pub(super) fn tracked<T: DeserializeOwned>(text: &str) -> Result<T, SceneError> {
    let mut de = serde_json::Deserializer::from_str(text);
    match serde_path_to_error::deserialize::<_, T>(&mut de) {
        Err(e) => Err(error_at(text, &path_text(e.path()), e.inner())),
        // Text after the scene (`{…} x`): the document itself is at fault.
        Ok(value) => match de.end() {
            Ok(()) => Ok(value),
            Err(e) => Err(error_at(text, "", &e)),
        },
    }
}

/// The [`SceneError::Parse`] for `text`, which serde_json rejected with `plain` as a `T` (a
/// scene): parsed again with the path tracked.
#[cfg(not(target_arch = "wasm32"))]
pub(super) fn error<T: DeserializeOwned>(text: &str, plain: &serde_json::Error) -> SceneError {
    // Both parses see the same text, so the tracked one fails where the plain one did (text
    // after the scene, `{…} x`, included); `plain` is only a fallback.
    match tracked::<T>(text) {
        Err(e) => e,
        Ok(_) => error_at(text, "", &plain_copy(plain)),
    }
}

/// A serde_json error with `e`'s message and position (serde_json's errors are not `Clone`).
#[cfg(not(target_arch = "wasm32"))]
fn plain_copy(e: &serde_json::Error) -> serde_json::Error {
    <serde_json::Error as serde::de::Error>::custom(e.to_string())
}

/// `path` as the scene's field paths are written: `camera.projection.perspective.near`,
/// `model.vertices[2].position[0]`, keys escaped and cut at [`MAX_KEY_CHARS`].
fn path_text(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut out = String::new();
    for segment in path {
        let key = match segment {
            Segment::Seq { index } => {
                out.push_str(&format!("[{index}]"));
                continue;
            }
            Segment::Map { key } | Segment::Enum { variant: key } => {
                crate::format::escape_within(key, MAX_KEY_CHARS)
            }
            // A key that was never read (the text ends inside an object): nothing to name.
            Segment::Unknown => continue,
        };
        if !out.is_empty() {
            out.push('.');
        }
        out.push_str(&key);
    }
    out
}

fn error_at(text: &str, path: &str, e: &serde_json::Error) -> SceneError {
    let full = e.to_string();
    // serde_json's text ends with its position, which the error carries as numbers instead.
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    let bare = full.strip_suffix(&suffix).unwrap_or(&full);
    let message = match e.classify() {
        // serde_json words a fixed-size array with extra elements as a syntax error.
        Category::Syntax if !path.is_empty() && bare.starts_with("trailing characters") =>
        {
            "the list is longer than the field takes: 3 numbers for a position or a scale, 2 vertex names for an edge".into()
        }
        // serde_json words a number or a list where a kind's name is due ("depth": 1) as a
        // syntax error, though the text is JSON.
        Category::Syntax if bare == "expected value" && is_json(text) => {
            "expected a name in quotes (or, for a kind with fields, an object)".into()
        }
        Category::Syntax | Category::Eof => format!("invalid JSON: {bare}"),
        Category::Data | Category::Io => plain_words(bare).unwrap_or_else(|| bare.to_string()),
    };
    // Escaped last: the input's keys and variant names are quoted in the message.
    let message = crate::format::escape(&message).into_owned();
    SceneError::Parse {
        path: path.to_string(),
        line: e.line(),
        column: e.column(),
        message,
    }
}

/// Whether `text` is JSON at all (of any shape).
fn is_json(text: &str) -> bool {
    serde_json::from_str::<serde::de::IgnoredAny>(text).is_ok()
}

/// serde's data errors in plain words: `expected a number, found the string "abc"` rather than
/// `invalid type: string "abc", expected f64`. `None` for a message of another form.
fn plain_words(m: &str) -> Option<String> {
    if let Some(rest) = m
        .strip_prefix("invalid type: ")
        .or_else(|| m.strip_prefix("invalid value: "))
    {
        // The expected part is the scene type's, so the last ", expected " separates them.
        let (found, expected) = rest.rsplit_once(", expected ")?;
        return Some(format!(
            "expected {}, found {}",
            expected_words(expected),
            found_words(found)
        ));
    }
    if let Some(rest) = m.strip_prefix("invalid length ") {
        let (n, expected) = rest.split_once(", expected ")?;
        let noun = if n == "1" { "element" } else { "elements" };
        return Some(format!(
            "expected {}, found a list of {n} {noun}",
            expected_words(expected)
        ));
    }
    if let Some(name) = m
        .strip_prefix("missing field `")
        .and_then(|r| r.strip_suffix('`'))
    {
        return Some(format!("the field \"{name}\" is missing"));
    }
    // The list of names is the scene type's, so the last "`, expected" ends the input's name.
    if let Some(rest) = m.strip_prefix("unknown field `") {
        if let Some((name, list)) = rest.rsplit_once("`, expected one of ") {
            return Some(format!(
                "there is no field \"{name}\" here; the fields are {}",
                names(list)
            ));
        }
        if let Some((name, only)) = rest.rsplit_once("`, expected ") {
            return Some(format!(
                "there is no field \"{name}\" here; the only field is {}",
                names(only)
            ));
        }
        let name = rest.strip_suffix("`, there are no fields")?;
        return Some(format!("there is no field \"{name}\" here"));
    }
    if let Some(rest) = m.strip_prefix("unknown variant `") {
        let (name, list) = rest
            .rsplit_once("`, expected one of ")
            .or_else(|| rest.rsplit_once("`, expected "))?;
        return Some(format!("\"{name}\" is not one of {}", names(list)));
    }
    None
}

/// "`a`, `b`, `c`" or "`a` or `b`" as "a, b, c" and "a or b".
fn names(list: &str) -> String {
    list.replace('`', "")
}

/// What serde expected, in the scene's words.
fn expected_words(e: &str) -> String {
    match e {
        "f64" => "a number".into(),
        "u32" => "a whole number from 0 to 4294967295".into(),
        "a sequence" => "a list".into(),
        _ if e.starts_with("struct ") || e.starts_with("enum ") => "an object".into(),
        _ => match e.strip_prefix("an array of length ") {
            Some(n) => format!("a list of {n} elements"),
            None => e.into(),
        },
    }
}

/// What serde found, in the scene's words.
fn found_words(f: &str) -> String {
    let ticked = |prefix: &str| {
        f.strip_prefix(prefix)
            .and_then(|r| r.strip_prefix('`'))
            .and_then(|r| r.strip_suffix('`'))
            .map(str::to_string)
    };
    if let Some(s) = f.strip_prefix("string ") {
        return format!("the string {s}");
    }
    if let Some(n) = ticked("integer ").or_else(|| ticked("floating point ")) {
        return format!("the number {n}");
    }
    if let Some(b) = ticked("boolean ") {
        return b;
    }
    match f {
        "map" => "an object".into(),
        "sequence" => "a list".into(),
        "unit value" | "null" => "null".into(),
        _ => f.into(),
    }
}

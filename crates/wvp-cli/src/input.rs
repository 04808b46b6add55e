//! Reading a scene file, with errors that name the file and the field.
//!
//! The core parses and validates; this module only reads the bytes and, when serde rejects the
//! JSON, adds the dotted path of the field at the reported line and column (serde_json names an
//! unknown or missing field but not where it sits, and `position` occurs in three places).
//!
//! Reading is bounded: a scene holds at most [`MAX_SCENE_MIB`] MiB, so `/dev/zero` or an endless
//! pipe on standard input ends with a message rather than with the memory. A path must name a
//! regular file, checked before opening: opening a FIFO waits for a writer, possibly forever.

use std::fs::FileType;
use std::io::Read;
use std::path::Path;

use wvp_core::{Scene, SceneError, Trace};

use crate::args::SceneSource;
use crate::error::CliError;

/// The largest scene `wvp` reads, in MiB (2^20 bytes). A million vertices in `wvp scene`'s layout
/// take about 150 MB, the scale the core is built for; the limit leaves room for that.
pub const MAX_SCENE_MIB: u64 = 256;

/// [`MAX_SCENE_MIB`] in bytes.
const MAX_SCENE_BYTES: u64 = MAX_SCENE_MIB << 20;

/// How the source is named in messages.
#[must_use]
pub fn source_name(source: &SceneSource) -> String {
    match source {
        SceneSource::Starship => "the built-in starship".into(),
        SceneSource::Stdin => "<stdin>".into(),
        SceneSource::File(path) => path.display().to_string(),
    }
}

/// Reads the scene, parsing it with the core.
///
/// # Errors
/// [`CliError::Read`], [`CliError::NotAFile`], [`CliError::TooLarge`], [`CliError::NotUtf8`],
/// [`CliError::Empty`] or [`CliError::Scene`], each naming the source.
pub fn read_scene(source: &SceneSource) -> Result<Scene, CliError> {
    let name = source_name(source);
    let bytes = match source {
        SceneSource::Starship => return Ok(Scene::starship()),
        SceneSource::Stdin => read_bounded(std::io::stdin().lock(), &name)?,
        SceneSource::File(path) => read_file(path, &name)?,
    };
    let text = decode(&name, bytes)?;
    parse_scene(&name, &text)
}

fn read_error(name: &str) -> impl FnOnce(std::io::Error) -> CliError + '_ {
    move |error| CliError::Read {
        source_name: name.into(),
        error,
    }
}

/// The bytes of the regular file at `path`.
fn read_file(path: &Path, name: &str) -> Result<Vec<u8>, CliError> {
    let meta = std::fs::metadata(path).map_err(read_error(name))?;
    if let Some((what, hint)) = not_a_file(&meta.file_type()) {
        return Err(CliError::NotAFile {
            source_name: name.into(),
            what,
            hint,
        });
    }
    if meta.len() > MAX_SCENE_BYTES {
        return Err(CliError::TooLarge {
            source_name: name.into(),
            limit_mib: MAX_SCENE_MIB,
            size: Some(meta.len()),
        });
    }
    // The file may still grow between the check and the read: the read is bounded as well.
    read_bounded(std::fs::File::open(path).map_err(read_error(name))?, name)
}

/// What a file type other than a regular file is, and what to do instead; `None` for a regular
/// file.
fn not_a_file(file_type: &FileType) -> Option<(&'static str, &'static str)> {
    if file_type.is_file() {
        return None;
    }
    let use_stdin = "to read a scene from a pipe or a device, give it on standard input: \
                     wvp trace --scene - < PATH";
    if file_type.is_dir() {
        return Some(("a directory", "name a scene file in it"));
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if file_type.is_fifo() {
            return Some((
                "a named pipe (FIFO), which may wait forever for a writer",
                use_stdin,
            ));
        }
        if file_type.is_char_device() || file_type.is_block_device() {
            return Some(("a device, which may never end (like /dev/zero)", use_stdin));
        }
        if file_type.is_socket() {
            return Some(("a socket", use_stdin));
        }
    }
    Some(("something else", use_stdin))
}

/// Everything `reader` gives, up to [`MAX_SCENE_BYTES`].
fn read_bounded(reader: impl Read, name: &str) -> Result<Vec<u8>, CliError> {
    let mut bytes = Vec::new();
    // One byte past the limit tells a scene of exactly the limit from a longer one.
    reader
        .take(MAX_SCENE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(read_error(name))?;
    if u64::try_from(bytes.len()).map_or(true, |n| n > MAX_SCENE_BYTES) {
        return Err(CliError::TooLarge {
            source_name: name.into(),
            limit_mib: MAX_SCENE_MIB,
            size: None,
        });
    }
    Ok(bytes)
}

/// The scene text in `bytes`, without the UTF-8 byte order mark that some Windows editors write.
fn decode(name: &str, bytes: Vec<u8>) -> Result<String, CliError> {
    // PowerShell's `>` writes UTF-16 with a byte order mark: say so rather than "byte 0 is bad".
    let utf16 = bytes.starts_with(&[0xff, 0xfe]) || bytes.starts_with(&[0xfe, 0xff]);
    let mut text = String::from_utf8(bytes).map_err(|e| CliError::NotUtf8 {
        source_name: name.into(),
        offset: e.utf8_error().valid_up_to(),
        hint: if utf16 {
            "it starts with a UTF-16 byte order mark: save it as UTF-8"
        } else {
            "a scene file is JSON"
        },
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// Parses scene text that came from `name`.
///
/// # Errors
/// [`CliError::Empty`] or [`CliError::Scene`].
pub fn parse_scene(name: &str, text: &str) -> Result<Scene, CliError> {
    if text.trim().is_empty() {
        return Err(CliError::Empty {
            source_name: name.into(),
        });
    }
    Scene::from_json(text).map_err(|e| CliError::Scene {
        source_name: name.into(),
        message: match e {
            SceneError::Parse(message) => parse_message(text, &message),
            other => other.to_string(),
        },
    })
}

/// Traces a scene that came from `name`.
///
/// # Errors
/// [`CliError::Scene`] with the core's message, which names the field.
pub fn trace_scene(name: &str, scene: &Scene) -> Result<Trace, CliError> {
    wvp_core::trace(scene).map_err(|e| CliError::Scene {
        source_name: name.into(),
        message: e.to_string(),
    })
}

/// serde's message, prefixed with the field path at the position it reports.
fn parse_message(text: &str, message: &str) -> String {
    // The core keeps serde's error as text; parse again for the typed error and its position.
    // Text that is not JSON at all gets the JSON parser's own error, whose position is the
    // syntax error rather than the first field that failed to deserialize.
    let (error, valid_json) = match serde_json::from_str::<serde_json::Value>(text) {
        Err(e) => (e, false),
        Ok(_) => match serde_json::from_str::<Scene>(text) {
            Err(e) => (e, true),
            Ok(_) => return format!("malformed scene file: {message}"),
        },
    };
    let path = path_at(text, byte_offset(text, error.line(), error.column()));
    let path = if path.is_empty() {
        "the top level".to_string()
    } else {
        path
    };
    if !valid_json {
        return format!("invalid JSON in {path}: {error}");
    }
    // serde_json words a fixed-size array with extra elements as a syntax error.
    let hint = if error.to_string().starts_with("trailing characters") {
        " (the list is longer than the field takes: 3 numbers for a position or a scale, 2 vertex names for an edge)"
    } else {
        ""
    };
    format!("{path}: {error}{hint}")
}

/// The byte offset of serde_json's (1-based line, 0-based byte column).
fn byte_offset(text: &str, line: usize, column: usize) -> usize {
    let line_start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    line_start.saturating_add(column).min(text.len())
}

/// An open JSON container while scanning.
enum Frame {
    /// An object and the last key read in it.
    Object {
        key: Option<String>,
        expecting_key: bool,
    },
    /// An array and the index of the element being read.
    Array { index: usize },
}

/// A key as shown in a path: cut at a control character (an unterminated string runs on into
/// the next lines) and at 40 characters.
fn key_text(raw: &[u8]) -> String {
    let text = String::from_utf8_lossy(raw);
    let mut key: String = text.chars().take_while(|c| !c.is_control()).collect();
    if key.chars().count() > 40 {
        key = key.chars().take(40).collect::<String>() + "…";
    }
    key
}

/// The dotted path (`camera.projection.perspective.near`, `model.vertices[2]`) of the value
/// being read at byte `offset` of `text`.
///
/// A lenient scan that tolerates malformed JSON: it only tracks strings, brackets, commas and
/// colons. After a value ends the path still names it, which is where serde reports type
/// errors; after an object closes, the path names that object, which is where serde reports its
/// missing fields.
#[must_use]
pub fn path_at(text: &str, offset: usize) -> String {
    let bytes = text.as_bytes();
    let end = offset.min(bytes.len());
    let mut stack: Vec<Frame> = Vec::new();
    let mut i = 0;
    while i < end {
        match bytes[i] {
            b'"' => {
                let start = i + 1;
                i = start;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                let stop = i.min(bytes.len());
                if let Some(Frame::Object { key, expecting_key }) = stack.last_mut()
                    && *expecting_key
                {
                    *key = Some(key_text(&bytes[start..stop]));
                    *expecting_key = false;
                }
            }
            b'{' => stack.push(Frame::Object {
                key: None,
                expecting_key: true,
            }),
            b'[' => stack.push(Frame::Array { index: 0 }),
            b'}' | b']' => {
                stack.pop();
            }
            b',' => match stack.last_mut() {
                Some(Frame::Array { index }) => *index += 1,
                Some(Frame::Object { expecting_key, .. }) => *expecting_key = true,
                None => {}
            },
            _ => {}
        }
        i += 1;
    }
    let mut path = String::new();
    for frame in &stack {
        match frame {
            Frame::Object { key: Some(k), .. } => {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
            }
            Frame::Object { key: None, .. } => {}
            Frame::Array { index } => path.push_str(&format!("[{index}]")),
        }
    }
    path
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    fn message(text: &str) -> String {
        match parse_scene("s.json", text) {
            Err(CliError::Scene { message, .. }) => message,
            other => panic!("expected a scene error, got {other:?}"),
        }
    }

    fn starship() -> String {
        Scene::starship().to_json()
    }

    #[test]
    fn paths_of_positions() {
        let t = r#"{"a": {"b": [1, {"c": 2}], "d": "x"}}"#;
        let at = |needle: &str| path_at(t, t.find(needle).unwrap() + needle.len());
        assert_eq!(at(r#""b""#), "a.b");
        assert_eq!(at(r#"[1"#), "a.b[0]");
        assert_eq!(at(r#""c": 2"#), "a.b[1].c");
        assert_eq!(at(r#"2}"#), "a.b[1]");
        assert_eq!(at(r#""x""#), "a.d");
        assert_eq!(path_at(t, t.len()), "");
        assert_eq!(path_at("{\"a\\\"b\": 1", 10), "a\\\"b");
        assert_eq!(path_at("{\"wid960,\n  \"x", 14), "wid960,");
        assert_eq!(
            path_at(&format!("{{\"{}\"", "k".repeat(50)), 53)
                .chars()
                .count(),
            41
        );
    }

    #[test]
    fn unknown_field_names_its_path() {
        let m = message(&starship().replace("\"near\"", "\"nearr\""));
        assert!(
            m.starts_with("camera.projection.perspective.nearr: unknown field `nearr`"),
            "{m}"
        );
    }

    #[test]
    fn missing_field_names_the_object() {
        let m = message(&starship().replace("\"far\": 9.5", "\"farr\": 9.5"));
        assert!(m.contains("farr"), "{m}");
        let t = starship().replace(",\n        \"far\": 9.5", "");
        let m = message(&t);
        assert!(
            m.starts_with("camera.projection.perspective: missing field `far`"),
            "{m}"
        );
    }

    #[test]
    fn type_errors_name_the_value() {
        let t = starship().replacen("\"width\": 960", "\"width\": -960", 1);
        assert!(
            message(&t).starts_with("screen.width: invalid value"),
            "{}",
            message(&t)
        );
        let t = starship().replacen("\"near\": 0.5", "\"near\": \"NaN\"", 1);
        assert!(
            message(&t).starts_with("camera.projection.perspective.near: invalid type: string"),
            "{}",
            message(&t)
        );
        let t = starship().replacen("\"near\": 0.5", "\"near\": 1e999", 1);
        assert!(
            message(&t).starts_with("invalid JSON in camera.projection.perspective.near"),
            "{}",
            message(&t)
        );
    }

    #[test]
    fn validation_errors_come_from_the_core() {
        let t = starship().replacen("\"near\": 0.5", "\"near\": 0", 1);
        let scene = parse_scene("s.json", &t).unwrap();
        let Err(CliError::Scene { message, .. }) = trace_scene("s.json", &scene) else {
            panic!("near = 0 traced");
        };
        assert_eq!(
            message,
            "camera.projection.perspective.near: near must be greater than 0 (got 0)"
        );
    }

    #[test]
    fn byte_offsets() {
        assert_eq!(byte_offset("ab\ncd", 2, 1), 4);
        assert_eq!(byte_offset("ab\ncd", 1, 0), 0);
        assert_eq!(byte_offset("ab", 9, 9), 2);
    }
}

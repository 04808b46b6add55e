//! Reading a scene file, with errors that name the file and the field.
//!
//! The core parses and validates, and its parse errors name the JSON path of the value at fault
//! with its line and column; this module only reads the bytes.
//!
//! Reading is bounded: a scene holds at most [`MAX_SCENE_MIB`] MiB, so `/dev/zero` or an endless
//! pipe on standard input ends with a message rather than with the memory. A path must name a
//! regular file, checked before opening: opening a FIFO waits for a writer, possibly forever.

use std::fs::FileType;
use std::io::Read;
use std::path::Path;

use wvp_core::{Scene, Trace};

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
        message: e.to_string(),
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
    fn unknown_field_names_its_path() {
        let m = message(&starship().replace("\"near\"", "\"nearr\""));
        assert!(
            m.starts_with("camera.projection.perspective.nearr: there is no field \"nearr\" here"),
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
            m.starts_with("camera.projection.perspective: the field \"far\" is missing"),
            "{m}"
        );
    }

    #[test]
    fn type_errors_name_the_value() {
        let t = starship().replacen("\"width\": 960", "\"width\": -960", 1);
        assert!(
            message(&t).starts_with("screen.width: expected a whole number"),
            "{}",
            message(&t)
        );
        let t = starship().replacen("\"near\": 0.5", "\"near\": \"NaN\"", 1);
        assert!(
            message(&t).starts_with(
                "camera.projection.perspective.near: expected a number, found the string"
            ),
            "{}",
            message(&t)
        );
        let t = starship().replacen("\"near\": 0.5", "\"near\": 1e999", 1);
        assert!(
            message(&t).starts_with("camera.projection.perspective.near: invalid JSON"),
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
}

//! What can go wrong, and which exit code each failure gets.

use std::io;

use thiserror::Error;

/// A failure of one `wvp` invocation once its command line parsed (clap reports usage errors).
///
/// Input errors exit with 2, like usage errors and like most Unix tools; an output error exits
/// with 1. Messages quote file names, keys and values as given: `main` escapes their control
/// characters before they reach the terminal.
#[derive(Debug, Error)]
pub enum CliError {
    /// The scene file could not be read at all.
    #[error("{source_name}: cannot read the scene file: {error}")]
    Read {
        /// The file as the user named it (`<stdin>` for `-`).
        source_name: String,
        /// Why reading failed.
        error: io::Error,
    },
    /// The path names something other than a regular file, which may never end (`/dev/zero`) or
    /// block on opening until a writer comes (a FIFO).
    #[error("{source_name}: not a regular file but {what}; {hint}")]
    NotAFile {
        /// The file as the user named it.
        source_name: String,
        /// What it is instead ("a directory", "a named pipe (FIFO)", …).
        what: &'static str,
        /// What to do instead.
        hint: &'static str,
    },
    /// The scene is larger than [`MAX_SCENE_MIB`](crate::input::MAX_SCENE_MIB).
    #[error(
        "{source_name}: the scene is larger than {limit_mib} MiB{}, the most wvp reads",
        .size.map_or_else(String::new, |s| format!(" ({s} bytes)"))
    )]
    TooLarge {
        /// The file as the user named it.
        source_name: String,
        /// The limit.
        limit_mib: u64,
        /// The file's size where known before reading (not for standard input).
        size: Option<u64>,
    },
    /// The scene file's bytes are not UTF-8 text, so they cannot be JSON.
    #[error(
        "{source_name}: the scene file is not UTF-8 text (invalid byte at offset {offset}); {hint}"
    )]
    NotUtf8 {
        /// The file as the user named it.
        source_name: String,
        /// Byte offset of the first invalid byte.
        offset: usize,
        /// What to do.
        hint: &'static str,
    },
    /// The scene file holds nothing but whitespace.
    #[error("{source_name}: the scene file is empty; `wvp scene` prints one to start from")]
    Empty {
        /// The file as the user named it.
        source_name: String,
    },
    /// The scene file is not valid scene JSON, or describes a scene that cannot be traced.
    ///
    /// `message` starts with the dotted path of the field at fault where one is known.
    #[error("{source_name}: {message}")]
    Scene {
        /// The file as the user named it.
        source_name: String,
        /// What is wrong, naming the field.
        message: String,
    },
    /// The answer file could not be read, is not a regular file, is too large or not UTF-8.
    #[error("{source_name}: cannot read the answer: {reason}")]
    AnswerRead {
        /// The file as the user named it (`<stdin>` for `-`).
        source_name: String,
        /// Why, in words.
        reason: String,
    },
    /// The answer is not JSON, or not an object of part ids and values of the parts' shapes.
    ///
    /// `message` starts with the part id at fault where there is one.
    #[error("{source_name}: {message}")]
    Answer {
        /// The file as the user named it.
        source_name: String,
        /// What is wrong, naming the part.
        message: String,
    },
    /// Serializing the output failed (it cannot for the core's types, but it is not unwrapped).
    #[error("cannot serialize the output: {0}")]
    Serialize(#[from] serde_json::Error),
    /// Writing the CSV into memory failed (it cannot, but it is not unwrapped).
    #[error("cannot write the CSV: {0}")]
    Csv(#[from] csv::Error),
    /// Writing to standard output failed for a reason other than a closed pipe.
    #[error("cannot write the output: {0}")]
    Output(io::Error),
}

impl CliError {
    /// The process exit code for this error.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Read { .. }
            | Self::NotAFile { .. }
            | Self::TooLarge { .. }
            | Self::NotUtf8 { .. }
            | Self::Empty { .. }
            | Self::Scene { .. }
            | Self::AnswerRead { .. }
            | Self::Answer { .. } => 2,
            Self::Serialize(_) | Self::Csv(_) | Self::Output(_) => 1,
        }
    }
}

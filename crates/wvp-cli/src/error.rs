//! What can go wrong, and which exit code each failure gets.

use std::io;

use thiserror::Error;

/// A failure of one `wvp` invocation.
///
/// Usage and input errors exit with 2, like most Unix tools; an output error exits with 1.
#[derive(Debug, Error)]
pub enum CliError {
    /// The command line itself is wrong: an unknown command or flag, a missing or bad value.
    #[error("{0}")]
    Usage(String),
    /// The scene file could not be read at all.
    #[error("{source_name}: cannot read the scene file: {error}")]
    Read {
        /// The file as the user named it (`<stdin>` for `-`).
        source_name: String,
        /// Why reading failed.
        error: io::Error,
    },
    /// The scene file's bytes are not UTF-8 text, so they cannot be JSON.
    #[error(
        "{source_name}: the scene file is not UTF-8 text (invalid byte at offset {offset}); a scene file is JSON"
    )]
    NotUtf8 {
        /// The file as the user named it.
        source_name: String,
        /// Byte offset of the first invalid byte.
        offset: usize,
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
    /// Serializing the output failed (it cannot for the core's types, but it is not unwrapped).
    #[error("cannot serialize the output: {0}")]
    Serialize(#[from] serde_json::Error),
    /// Writing to standard output failed for a reason other than a closed pipe.
    #[error("cannot write the output: {0}")]
    Output(io::Error),
}

impl CliError {
    /// The process exit code for this error.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Usage(_)
            | Self::Read { .. }
            | Self::NotUtf8 { .. }
            | Self::Empty { .. }
            | Self::Scene { .. } => 2,
            Self::Serialize(_) | Self::Output(_) => 1,
        }
    }

    /// Whether the short usage text should follow the message.
    #[must_use]
    pub fn shows_usage(&self) -> bool {
        matches!(self, Self::Usage(_))
    }
}

//! Hand-rolled argument parsing: four commands with a handful of flags do not need a parser
//! dependency, and the build stays small.
//!
//! Flags take their value as the next argument (`--format json`) or after `=`
//! (`--format=json`). A flag given twice is an error rather than "last one wins", so a typo in a
//! script is not silently ignored.

use std::ffi::OsString;
use std::path::PathBuf;

use wvp_core::PixelY;

use crate::error::CliError;

/// The largest `--precision`: f64 carries about 17 significant digits, more decimals would only
/// print noise.
pub const MAX_PRECISION: usize = 17;

/// Where the scene comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SceneSource {
    /// The seed's starship, `Scene::starship()`.
    Starship,
    /// Standard input (`--scene -`).
    Stdin,
    /// A file.
    File(PathBuf),
}

/// `wvp trace`'s output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TraceFormat {
    /// For people: matrices and per-stage tables, rounded.
    #[default]
    Table,
    /// `Trace::to_json()`, full precision.
    Json,
    /// One CSV table of vertex stages and matrix rows, full precision.
    Csv,
}

/// `wvp notes`' output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NotesFormat {
    /// For people.
    #[default]
    Table,
    /// The serialized `Vec<SeedNote>`.
    Json,
}

/// The options of `wvp trace`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TraceOptions {
    /// The scene to trace.
    pub scene: SceneSource,
    /// The output format.
    pub format: TraceFormat,
    /// Decimals in the table format.
    pub precision: usize,
    /// Overrides the scene's `screen.pixel_y` when given.
    pub pixel_y: Option<PixelY>,
}

/// What to do.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Command {
    /// Print the trace of a scene.
    Trace(TraceOptions),
    /// Print the starship scene file.
    Scene,
    /// Print the seed notes.
    Notes(NotesFormat),
    /// Compare the seed's printed numbers with the computed trace.
    Check,
    /// Print the help, for one command or for all.
    Help(Option<HelpTopic>),
    /// Print the version.
    Version,
}

/// A command with its own help text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HelpTopic {
    /// `wvp trace`.
    Trace,
    /// `wvp scene`.
    Scene,
    /// `wvp notes`.
    Notes,
    /// `wvp check`.
    Check,
}

impl HelpTopic {
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "trace" => Some(Self::Trace),
            "scene" => Some(Self::Scene),
            "notes" => Some(Self::Notes),
            "check" => Some(Self::Check),
            _ => None,
        }
    }
}

fn usage(message: impl Into<String>) -> CliError {
    CliError::Usage(message.into())
}

fn utf8(arg: OsString) -> Result<String, CliError> {
    arg.into_string()
        .map_err(|a| usage(format!("the argument {a:?} is not valid UTF-8")))
}

/// The arguments after the command name, one flag at a time.
struct Flags {
    args: std::vec::IntoIter<OsString>,
    command: &'static str,
}

/// One flag, split from its inline `=value` if it had one.
struct Flag {
    name: String,
    inline: Option<String>,
}

impl Flags {
    fn next_flag(&mut self) -> Result<Option<Flag>, CliError> {
        let Some(arg) = self.args.next() else {
            return Ok(None);
        };
        let arg = utf8(arg)?;
        if !arg.starts_with('-') || arg == "-" {
            return Err(usage(format!(
                "wvp {} takes no argument {arg:?} (flags start with --)",
                self.command
            )));
        }
        Ok(Some(match arg.split_once('=') {
            Some((name, value)) if name.starts_with("--") => Flag {
                name: name.to_string(),
                inline: Some(value.to_string()),
            },
            _ => Flag {
                name: arg,
                inline: None,
            },
        }))
    }

    fn value(&mut self, flag: &Flag) -> Result<OsString, CliError> {
        if let Some(v) = &flag.inline {
            return Ok(v.into());
        }
        self.args
            .next()
            .ok_or_else(|| usage(format!("{} needs a value", flag.name)))
    }

    fn text_value(&mut self, flag: &Flag) -> Result<String, CliError> {
        utf8(self.value(flag)?)
    }

    fn unknown(&self, flag: &Flag) -> CliError {
        usage(format!(
            "wvp {} has no flag {} (see wvp help {})",
            self.command, flag.name, self.command
        ))
    }
}

fn once<T>(slot: &mut Option<T>, flag: &Flag, value: T) -> Result<(), CliError> {
    if slot.is_some() {
        return Err(usage(format!("{} is given more than once", flag.name)));
    }
    *slot = Some(value);
    Ok(())
}

fn is_help(flag: &Flag) -> bool {
    flag.inline.is_none() && (flag.name == "--help" || flag.name == "-h")
}

fn bad_value(flag: &Flag, value: &str, expected: &str) -> CliError {
    usage(format!(
        "{} {value:?} is not valid: expected {expected}",
        flag.name
    ))
}

fn parse_trace(mut flags: Flags) -> Result<Command, CliError> {
    let mut scene = None;
    let mut format = None;
    let mut precision = None;
    let mut pixel_y = None;
    while let Some(flag) = flags.next_flag()? {
        match flag.name.as_str() {
            _ if is_help(&flag) => return Ok(Command::Help(Some(HelpTopic::Trace))),
            "--scene" => {
                let value = flags.value(&flag)?;
                let source = if value.is_empty() {
                    return Err(bad_value(&flag, "", "a file name, or - for stdin"));
                } else if value == "-" {
                    SceneSource::Stdin
                } else {
                    SceneSource::File(PathBuf::from(value))
                };
                once(&mut scene, &flag, source)?;
            }
            "--format" => {
                let value = flags.text_value(&flag)?;
                let f = match value.as_str() {
                    "table" => TraceFormat::Table,
                    "json" => TraceFormat::Json,
                    "csv" => TraceFormat::Csv,
                    _ => return Err(bad_value(&flag, &value, "table, json or csv")),
                };
                once(&mut format, &flag, f)?;
            }
            "--precision" => {
                let value = flags.text_value(&flag)?;
                let expected = format!("a whole number from 0 to {MAX_PRECISION}");
                let n = value
                    .parse::<usize>()
                    .ok()
                    .filter(|n| *n <= MAX_PRECISION)
                    .ok_or_else(|| bad_value(&flag, &value, &expected))?;
                once(&mut precision, &flag, n)?;
            }
            "--pixel-y" => {
                let value = flags.text_value(&flag)?;
                let y = match value.as_str() {
                    "down" => PixelY::Down,
                    "up" => PixelY::Up,
                    _ => return Err(bad_value(&flag, &value, "down or up")),
                };
                once(&mut pixel_y, &flag, y)?;
            }
            _ => return Err(flags.unknown(&flag)),
        }
    }
    Ok(Command::Trace(TraceOptions {
        scene: scene.unwrap_or(SceneSource::Starship),
        format: format.unwrap_or_default(),
        // The slides print two decimals.
        precision: precision.unwrap_or(2),
        pixel_y,
    }))
}

fn parse_notes(mut flags: Flags) -> Result<Command, CliError> {
    let mut format = None;
    while let Some(flag) = flags.next_flag()? {
        match flag.name.as_str() {
            _ if is_help(&flag) => return Ok(Command::Help(Some(HelpTopic::Notes))),
            "--format" => {
                let value = flags.text_value(&flag)?;
                let f = match value.as_str() {
                    "table" => NotesFormat::Table,
                    "json" => NotesFormat::Json,
                    _ => return Err(bad_value(&flag, &value, "table or json")),
                };
                once(&mut format, &flag, f)?;
            }
            _ => return Err(flags.unknown(&flag)),
        }
    }
    Ok(Command::Notes(format.unwrap_or_default()))
}

/// A command without flags: only `--help` is accepted.
fn parse_bare(mut flags: Flags, command: Command, topic: HelpTopic) -> Result<Command, CliError> {
    match flags.next_flag()? {
        None => Ok(command),
        Some(flag) if is_help(&flag) => Ok(Command::Help(Some(topic))),
        Some(flag) => Err(flags.unknown(&flag)),
    }
}

/// Parses the arguments after the program name.
///
/// # Errors
/// [`CliError::Usage`] for a missing or unknown command, an unknown flag, a missing or invalid
/// value, a flag given twice, or an argument that is not UTF-8 where text is expected.
pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Command, CliError> {
    let mut args = args.into_iter();
    let Some(first) = args.next() else {
        return Err(usage("no command given"));
    };
    let first = utf8(first)?;
    let rest: Vec<OsString> = args.collect();
    let flags = |command| Flags {
        args: rest.clone().into_iter(),
        command,
    };
    match first.as_str() {
        "trace" => parse_trace(flags("trace")),
        "scene" => parse_bare(flags("scene"), Command::Scene, HelpTopic::Scene),
        "notes" => parse_notes(flags("notes")),
        "check" => parse_bare(flags("check"), Command::Check, HelpTopic::Check),
        "help" | "--help" | "-h" => match rest.as_slice() {
            [] => Ok(Command::Help(None)),
            [topic] => {
                let name = utf8(topic.clone())?;
                HelpTopic::from_name(&name)
                    .map(|t| Command::Help(Some(t)))
                    .ok_or_else(|| usage(format!("there is no command {name:?} to explain")))
            }
            _ => Err(usage("help takes at most one command name")),
        },
        "--version" | "-V" | "version" => {
            if rest.is_empty() {
                Ok(Command::Version)
            } else {
                Err(usage(format!("{first} takes no arguments")))
            }
        }
        _ if first.starts_with('-') => Err(usage(format!(
            "unknown flag {first} (a command comes first: trace, scene, notes, check, help)"
        ))),
        _ => Err(usage(format!(
            "unknown command {first:?} (commands: trace, scene, notes, check, help)"
        ))),
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    fn p(args: &[&str]) -> Result<Command, CliError> {
        parse(args.iter().map(OsString::from))
    }

    fn trace_opts(args: &[&str]) -> TraceOptions {
        match p(args).unwrap() {
            Command::Trace(o) => o,
            other => panic!("expected trace, got {other:?}"),
        }
    }

    #[test]
    fn trace_defaults() {
        let o = trace_opts(&["trace"]);
        assert_eq!(o.scene, SceneSource::Starship);
        assert_eq!(o.format, TraceFormat::Table);
        assert_eq!(o.precision, 2);
        assert_eq!(o.pixel_y, None);
    }

    #[test]
    fn trace_flags_both_spellings() {
        let o = trace_opts(&[
            "trace",
            "--scene",
            "-",
            "--format=csv",
            "--precision",
            "4",
            "--pixel-y=up",
        ]);
        assert_eq!(o.scene, SceneSource::Stdin);
        assert_eq!(o.format, TraceFormat::Csv);
        assert_eq!(o.precision, 4);
        assert_eq!(o.pixel_y, Some(PixelY::Up));
        let o = trace_opts(&["trace", "--scene=a=b.json"]);
        assert_eq!(o.scene, SceneSource::File("a=b.json".into()));
    }

    #[test]
    fn usage_errors() {
        for args in [
            &[][..],
            &["frobnicate"],
            &["--frobnicate"],
            &["trace", "--format"],
            &["trace", "--format", "xml"],
            &["trace", "--precision", "-1"],
            &["trace", "--precision", "18"],
            &["trace", "--precision", "two"],
            &["trace", "--pixel-y", "left"],
            &["trace", "--format", "json", "--format", "csv"],
            &["trace", "extra"],
            &["trace", "--scene", ""],
            &["scene", "--format", "json"],
            &["notes", "--format", "csv"],
            &["check", "-x"],
            &["help", "nothing"],
            &["--version", "extra"],
        ] {
            let r = p(args);
            assert!(matches!(r, Err(CliError::Usage(_))), "{args:?} gave {r:?}");
        }
    }

    #[test]
    fn help_and_version() {
        assert_eq!(p(&["--help"]).unwrap(), Command::Help(None));
        assert_eq!(p(&["help"]).unwrap(), Command::Help(None));
        assert_eq!(
            p(&["help", "trace"]).unwrap(),
            Command::Help(Some(HelpTopic::Trace))
        );
        assert_eq!(
            p(&["notes", "--help"]).unwrap(),
            Command::Help(Some(HelpTopic::Notes))
        );
        assert_eq!(p(&["--version"]).unwrap(), Command::Version);
        assert_eq!(p(&["-V"]).unwrap(), Command::Version);
    }
}

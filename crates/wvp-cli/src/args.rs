//! The command line, declared once with clap's derive: the parser, `--help`, `--version`, the
//! suggestions for misspelt flags and the shell completions all come from this declaration.
//!
//! Flags take their value as the next argument (`--format json`) or after `=`
//! (`--format=json`). A flag given twice is an error rather than "last one wins" (clap's rule for
//! single values), so a typo in a script is not silently ignored. Usage errors exit with 2, help
//! and version with 0.

use std::ffi::OsString;
use std::path::PathBuf;

use clap::error::{ContextValue, ErrorKind};
use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum, ValueHint};
use wvp_core::PixelY;

use crate::exercise_args::{ExerciseCommand, WORKSHEET_ABOUT, WorksheetArgs};
use wvp_core::format::escape;

/// The largest `--precision`: f64 carries about 17 significant digits, more decimals would only
/// print noise.
pub const MAX_PRECISION: u8 = 17;

const EXIT_STATUS: &str =
    "Exit status: 0 success, 2 usage error or bad input (scene or answer file), 1 output error";

/// `wvp`: the parsed command line.
#[derive(Debug, Parser)]
#[command(
    name = "wvp",
    bin_name = "wvp",
    version,
    about = "The World-View-Projection pipeline of the slides' starship example, step by step",
    after_help = EXIT_STATUS,
    subcommand_required = true
)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// What to do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Every matrix and every vertex through every stage (default: the seed's starship)
    #[command(
        long_about = "Traces a scene through the pipeline: Step I (world), II (view), III (clip), \
                      IV (NDC), V (pixels)"
    )]
    Trace(TraceArgs),
    /// Print the starship as a scene file, to edit and feed back with trace --scene
    #[command(long_about = SCENE_ABOUT, after_long_help = SCENE_FIELDS)]
    Scene,
    /// Where the slides are wrong or easy to misread, with computed evidence
    #[command(long_about = NOTES_ABOUT)]
    Notes(NotesArgs),
    /// Compare every number the seed's complete example prints with the computed trace
    #[command(long_about = CHECK_ABOUT)]
    Check,
    /// Exercises with seeded variants: list the topics, print a variant, its key, check an answer
    #[command(subcommand)]
    Exercise(ExerciseCommand),
    /// A printable sheet of variants of one topic, or (with --key) its answer key
    #[command(long_about = WORKSHEET_ABOUT)]
    Worksheet(WorksheetArgs),
    /// Print a shell completion script
    #[command(after_long_help = COMPLETIONS_HELP)]
    Completions(CompletionsArgs),
    /// Print the version (as --version does)
    #[command(hide = true)]
    Version,
}

const SCENE_ABOUT: &str = "\
Prints the seed's starship as a scene file (JSON): a starting point for your own scenes
  wvp scene > my.json      edit my.json, then
  wvp trace --scene my.json";

const SCENE_FIELDS: &str = "\
Fields (angles in degrees; unknown fields are rejected)
  model.vertices     [{\"name\": \"A\", \"position\": [x, y, z]}, ...]  local coordinates
  model.edges        [[\"A\", \"B\"], ...]  pairs of vertex names
  ship.position      [x, y, z]  world units
  ship.rotation      {\"euler\": {\"yaw_deg\", \"pitch_deg\", \"roll_deg\"}}  R = Ry · Rx · Rz
                     or {\"quaternion\": {\"a\", \"b\", \"c\", \"d\"}}  a + ib + jc + kd, normalized
  ship.scale         [sx, sy, sz]
  camera.view        {\"look_in_direction\": {\"position\", \"yaw_deg\", \"pitch_deg\", \"roll_deg\"}}
                     or {\"look_at\": {\"eye\", \"target\", \"up\"}}
  camera.projection  {\"perspective\": {\"fov_y_deg\", \"aspect\", \"near\", \"far\"}}
                     or {\"parallel\": {\"half_height\", \"aspect\", \"near\", \"far\"}}
  camera.depth       \"negative_one_to_one\" (OpenGL) or \"zero_to_one\" (Vulkan, WebGPU)
  screen             {\"width\", \"height\"} in pixels (at least 2), \"pixel_y\": \"down\" or \"up\"

A scene file is UTF-8 JSON (a byte order mark is allowed), a regular file or standard input, of at
most 256 MiB.";

const NOTES_ABOUT: &str = "\
Lists where the seed disagrees with itself, with GLM or with the mathematics: id, severity,
location, what the slide says, what is correct, why, and evidence computed by the core";

const CHECK_ABOUT: &str = "\
Compares every number the seed's complete example prints (matrices, clipping coordinates,
NDC, pixels) with the starship's computed trace, once reading the pixel table with y up and
once with y down, and lists the mismatches. Always exits 0: mismatches are findings, not
failures";

const COMPLETIONS_HELP: &str = "\
Install
  bash  wvp completions bash > ~/.local/share/bash-completion/completions/wvp
  zsh   wvp completions zsh > ~/.zfunc/_wvp   (with fpath+=(~/.zfunc) before compinit in ~/.zshrc)
  fish  wvp completions fish > ~/.config/fish/completions/wvp.fish";

/// The options of `wvp trace`.
#[derive(Debug, Clone, PartialEq, Eq, Args)]
pub struct TraceArgs {
    /// The scene file (JSON, see `wvp scene`); - reads standard input [default: the seed's
    /// starship]
    #[arg(long, value_name = "FILE", value_hint = ValueHint::FilePath)]
    pub scene: Option<PathBuf>,
    /// The output format
    #[arg(long, value_enum, value_name = "FORMAT", default_value_t)]
    pub format: TraceFormat,
    /// Decimals in the table, 0 to 17 (the slides print 2)
    #[arg(
        long,
        value_name = "N",
        default_value_t = 2,
        value_parser = clap::value_parser!(u8).range(0..=i64::from(MAX_PRECISION))
    )]
    pub precision: u8,
    /// The pixel convention to select [default: the scene's screen.pixel_y]
    ///
    /// Both are always computed; this selects one (JSON: screen.pixel_y).
    #[arg(long, value_enum, value_name = "Y")]
    pub pixel_y: Option<PixelYArg>,
}

impl TraceArgs {
    /// Where the scene comes from.
    #[must_use]
    pub fn source(&self) -> SceneSource {
        match &self.scene {
            None => SceneSource::Starship,
            Some(path) if path.as_os_str() == "-" => SceneSource::Stdin,
            Some(path) => SceneSource::File(path.clone()),
        }
    }
}

/// The options of `wvp notes`.
#[derive(Debug, Clone, PartialEq, Eq, Args)]
pub struct NotesArgs {
    /// The output format
    #[arg(long, value_enum, value_name = "FORMAT", default_value_t)]
    pub format: NotesFormat,
}

/// The options of `wvp completions`.
#[derive(Debug, Clone, PartialEq, Eq, Args)]
pub struct CompletionsArgs {
    /// The shell to complete in
    #[arg(value_enum)]
    pub shell: Shell,
}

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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum TraceFormat {
    /// For people: matrices and per-stage tables, rounded to --precision decimals
    #[default]
    Table,
    /// Trace::to_json(), full precision; the documented export shape
    Json,
    /// Columns kind,name,stage_or_row,x,y,z,w: a row per vertex and stage, then a row per matrix
    /// row; full precision
    Csv,
}

/// `wvp notes`' output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum NotesFormat {
    /// For people
    #[default]
    Table,
    /// The list of notes, serialized
    Json,
}

/// `--pixel-y`: the core's [`PixelY`], named for the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PixelYArg {
    /// The Step V formula: row 0 at the top
    Down,
    /// The slide's pixel table: row 0 at the bottom
    Up,
}

impl From<PixelYArg> for PixelY {
    fn from(y: PixelYArg) -> Self {
        match y {
            PixelYArg::Down => Self::Down,
            PixelYArg::Up => Self::Up,
        }
    }
}

/// The shells `wvp completions` writes scripts for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Shell {
    Bash,
    Zsh,
    Fish,
}

impl From<Shell> for clap_complete::Shell {
    fn from(shell: Shell) -> Self {
        match shell {
            Shell::Bash => Self::Bash,
            Shell::Zsh => Self::Zsh,
            Shell::Fish => Self::Fish,
        }
    }
}

/// The completion script for `shell`.
#[must_use]
pub fn completions(shell: Shell) -> Vec<u8> {
    let mut script = Vec::new();
    clap_complete::generate(
        clap_complete::Shell::from(shell),
        &mut Cli::command(),
        "wvp",
        &mut script,
    );
    script
}

/// Parses the arguments after the program name.
///
/// # Errors
/// clap's error for a missing or unknown command, an unknown flag, a missing or invalid value, a
/// flag given twice or an argument that is not UTF-8 where text is expected; also for `--help`
/// and `--version` (kinds [`ErrorKind::DisplayHelp`] and [`ErrorKind::DisplayVersion`]), whose
/// text goes to stdout. [`render_error`] writes any of them.
pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Cli, clap::Error> {
    Cli::try_parse_from(std::iter::once(OsString::from("wvp")).chain(args))
}

/// The user's text in `value` with its control characters escaped, or `None` for values that
/// hold none of the user's text (numbers, the usage line, which comes from the declaration).
fn escaped(value: &ContextValue) -> Option<ContextValue> {
    let text = |s: &String| escape(s).into_owned();
    match value {
        ContextValue::String(s) => Some(ContextValue::String(text(s))),
        ContextValue::Strings(v) => Some(ContextValue::Strings(v.iter().map(text).collect())),
        // Tips such as "to pass '--x' as a value, use '-- --x'" quote the argument.
        ContextValue::StyledStrs(v) => Some(ContextValue::StyledStrs(
            v.iter()
                .map(|s| escape(&s.to_string()).into_owned().into())
                .collect(),
        )),
        _ => None,
    }
}

/// clap's message for `error`, with every quoted argument's control characters escaped
/// (`unexpected argument '--x\u{1b}[2J' found`), and whether it is help or version text for
/// stdout (exit 0) rather than an error for stderr (exit 2).
#[must_use]
pub fn render_error(mut error: clap::Error) -> (String, bool) {
    let to_stdout = matches!(
        error.kind(),
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion
    );
    // clap keeps what it quotes as context and builds the message from it when rendering, so
    // escaping the context escapes every quotation while keeping clap's layout and tips.
    let context: Vec<_> = error.context().map(|(k, v)| (k, v.clone())).collect();
    for (kind, value) in context {
        if let Some(value) = escaped(&value) {
            error.insert(kind, value);
        }
    }
    let text = error.render().to_string();
    if to_stdout {
        return (text, true);
    }
    // A value parser's own reason is not context; none of ours quotes input, but keep any control
    // character other than clap's line breaks off the terminal all the same.
    let text = text
        .split('\n')
        .map(|line| escape(line).into_owned())
        .collect::<Vec<_>>()
        .join("\n");
    (text, false)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    fn p(args: &[&str]) -> Result<Cli, clap::Error> {
        parse(args.iter().map(OsString::from))
    }

    fn trace_opts(args: &[&str]) -> TraceArgs {
        match p(args).unwrap().command {
            Command::Trace(o) => o,
            other => panic!("expected trace, got {other:?}"),
        }
    }

    #[test]
    fn the_declaration_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn trace_defaults() {
        let o = trace_opts(&["trace"]);
        assert_eq!(o.source(), SceneSource::Starship);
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
        assert_eq!(o.source(), SceneSource::Stdin);
        assert_eq!(o.format, TraceFormat::Csv);
        assert_eq!(o.precision, 4);
        assert_eq!(o.pixel_y, Some(PixelYArg::Up));
        assert_eq!(PixelY::from(PixelYArg::Up), PixelY::Up);
        let o = trace_opts(&["trace", "--scene=a=b.json"]);
        assert_eq!(o.source(), SceneSource::File("a=b.json".into()));
        assert_eq!(trace_opts(&["trace", "--precision", "17"]).precision, 17);
        assert_eq!(trace_opts(&["trace", "--precision=0"]).precision, 0);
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
            &["completions"],
            &["completions", "tcsh"],
            &["help", "nothing"],
        ] {
            let e = p(args).expect_err(&format!("{args:?} parsed"));
            assert!(e.use_stderr(), "{args:?} gave {:?}", e.kind());
            assert_eq!(e.exit_code(), 2, "{args:?}");
            assert!(!render_error(e).1, "{args:?}");
        }
    }

    #[test]
    fn help_and_version_are_for_stdout() {
        for args in [
            &["--help"][..],
            &["-h"],
            &["help"],
            &["help", "trace"],
            &["notes", "--help"],
            &["--version"],
            &["-V"],
        ] {
            let e = p(args).expect_err(&format!("{args:?} parsed"));
            assert_eq!(e.exit_code(), 0, "{args:?}");
            assert!(render_error(e).1, "{args:?}");
        }
        assert!(matches!(p(&["version"]).unwrap().command, Command::Version));
    }

    #[test]
    fn clap_errors_escape_what_they_quote() {
        let (text, to_stdout) = render_error(p(&["trace", "--x\u{1b}[2J\nfake=1"]).unwrap_err());
        assert!(!to_stdout);
        assert!(text.contains("'--x\\u{1b}[2J\\nfake'"), "{text}");
        assert!(!text.contains('\u{1b}'), "{text}");
        let (text, _) = render_error(p(&["trace", "--format", "j\u{1b}]0;x\u{7}"]).unwrap_err());
        assert!(text.contains("'j\\u{1b}]0;x\\u{7}'"), "{text}");
        assert!(!text.chars().any(|c| c.is_control() && c != '\n'), "{text}");
    }

    #[test]
    fn help_lists_every_command() {
        let help = Cli::command().render_long_help().to_string();
        for command in [
            "trace",
            "scene",
            "notes",
            "check",
            "exercise",
            "worksheet",
            "completions",
        ] {
            assert!(help.contains(command), "{command} not in {help}");
        }
        assert!(
            !help.contains("version  "),
            "the version command is hidden: {help}"
        );
    }

    #[test]
    fn exercise_commands_parse() {
        use crate::exercise_args::{ExerciseFormat, SeedRange};
        use wvp_core::exercise::Topic;
        match p(&["exercise", "new", "--topic", "world_matrix", "--seed=3"])
            .unwrap()
            .command
        {
            Command::Exercise(ExerciseCommand::New(v)) => {
                assert_eq!(v.topic, Topic::WorldMatrix);
                assert_eq!(v.seed, 3);
                assert_eq!(v.format, ExerciseFormat::Text);
            }
            other => panic!("{other:?}"),
        }
        match p(&[
            "worksheet",
            "--topic",
            "view_matrix",
            "--seeds",
            "1-30",
            "--key",
        ])
        .unwrap()
        .command
        {
            Command::Worksheet(w) => {
                assert_eq!(w.seeds, SeedRange { start: 1, end: 30 });
                assert!(w.key);
            }
            other => panic!("{other:?}"),
        }
        for args in [
            &["exercise"][..],
            &["exercise", "new", "--topic", "world", "--seed", "1"],
            &["exercise", "new", "--topic", "world_matrix"],
            &["exercise", "key", "--topic", "world_matrix", "--seed", "x"],
            &[
                "exercise",
                "check",
                "--topic",
                "world_matrix",
                "--seed",
                "1",
            ],
            &["worksheet", "--topic", "world_matrix", "--seeds", "9-1"],
            &[
                "worksheet",
                "--topic",
                "world_matrix",
                "--seeds",
                "1-5",
                "--format",
                "pdf",
            ],
        ] {
            let e = p(args).expect_err(&format!("{args:?} parsed"));
            assert_eq!(e.exit_code(), 2, "{args:?}");
        }
        let (text, _) = render_error(
            p(&["exercise", "key", "--topic", "wrld_matrix", "--seed", "1"]).unwrap_err(),
        );
        assert!(text.contains("world_matrix"), "{text}");
    }

    #[test]
    fn scene_help_states_the_size_limit() {
        let limit = format!("at most {} MiB", crate::input::MAX_SCENE_MIB);
        assert!(
            SCENE_FIELDS.replace('\n', " ").contains(&limit),
            "{SCENE_FIELDS}"
        );
    }
}

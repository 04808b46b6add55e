//! `wvp`: the World-View-Projection pipeline on the command line.
//!
//! Parses arguments (clap), reads scene files and formats what `wvp-core` computes; it does no
//! mathematics of its own, so its tables and exports agree with the explorer's.
//!
//! Output is written through a locked stdout; a closed pipe (`wvp trace | head -1`) ends the
//! program quietly with success. Every message goes to the terminal with the control characters
//! of the input it quotes escaped.

mod answer;
mod args;
mod check;
mod csv;
mod error;
mod exercise;
mod exercise_args;
mod input;
mod notes;
mod table;
mod text;
mod worksheet;

use std::io::{self, Write};
use std::process::ExitCode;

use args::{Cli, Command, NotesFormat, TraceArgs, TraceFormat};
use error::CliError;
use wvp_core::Scene;

/// The exit status of a usage error, as clap and most Unix tools have it.
const USAGE_ERROR: u8 = 2;

fn main() -> ExitCode {
    let cli = match args::parse(std::env::args_os().skip(1)) {
        Ok(cli) => cli,
        Err(e) => {
            let (text, to_stdout) = args::render_error(e);
            return if to_stdout {
                finish(write_stdout(text.as_bytes()))
            } else {
                // Errors while reporting an error have nowhere left to go: ignore them.
                let _ = io::stderr().lock().write_all(text.as_bytes());
                ExitCode::from(USAGE_ERROR)
            };
        }
    };
    finish(run(cli))
}

fn finish(result: Result<(), CliError>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let message = wvp_core::format::escape(&e.to_string()).into_owned();
            let _ = writeln!(io::stderr().lock(), "wvp: {message}");
            ExitCode::from(e.exit_code())
        }
    }
}

fn run(cli: Cli) -> Result<(), CliError> {
    let bytes = match cli.command {
        Command::Trace(options) => trace(&options)?,
        Command::Scene => lines(Scene::starship().to_json()),
        Command::Notes(options) => {
            let notes = wvp_core::notes::all();
            match options.format {
                NotesFormat::Table => notes::render(&notes).into_bytes(),
                NotesFormat::Json => lines(serde_json::to_string_pretty(&notes)?),
            }
        }
        Command::Check => {
            let trace = input::trace_scene("the built-in starship", &Scene::starship())?;
            check::render(&trace).into_bytes()
        }
        Command::Exercise(command) => exercise::run(&command)?.into_bytes(),
        Command::Worksheet(options) => worksheet::render(&options).into_bytes(),
        Command::Completions(options) => args::completions(options.shell),
        Command::Version => format!("wvp {}\n", env!("CARGO_PKG_VERSION")).into_bytes(),
    };
    write_stdout(&bytes)
}

fn trace(options: &TraceArgs) -> Result<Vec<u8>, CliError> {
    let source = options.source();
    let name = input::source_name(&source);
    let mut scene = input::read_scene(&source)?;
    if let Some(y) = options.pixel_y {
        scene.screen.pixel_y = y.into();
    }
    let trace = input::trace_scene(&name, &scene)?;
    Ok(match options.format {
        TraceFormat::Table => table::render(&trace, usize::from(options.precision)).into_bytes(),
        TraceFormat::Json => lines(trace.to_json()),
        TraceFormat::Csv => csv::render(&trace)?,
    })
}

/// `s` and a final line break, as bytes for stdout.
fn lines(mut s: String) -> Vec<u8> {
    s.push('\n');
    s.into_bytes()
}

/// Writes `bytes` to stdout; a reader that went away (`| head`) is not an error.
fn write_stdout(bytes: &[u8]) -> Result<(), CliError> {
    let mut out = io::stdout().lock();
    match out.write_all(bytes).and_then(|()| out.flush()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => Err(CliError::Output(e)),
        _ => Ok(()),
    }
}

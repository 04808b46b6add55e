//! `wvp`: the World-View-Projection pipeline on the command line.
//!
//! Parses arguments, reads scene files and formats what `wvp-core` computes; it does no
//! mathematics of its own, so its tables and exports agree with the explorer's.
//!
//! Output is written through a locked stdout; a closed pipe (`wvp trace | head -1`) ends the
//! program quietly with success.

mod args;
mod check;
mod csv;
mod error;
mod help;
mod input;
mod notes;
mod table;
mod text;
mod values;

use std::io::{self, Write};
use std::process::ExitCode;

use args::{Command, NotesFormat, TraceFormat, TraceOptions};
use error::CliError;
use wvp_core::Scene;

fn main() -> ExitCode {
    match run(std::env::args_os().skip(1)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // Errors while reporting an error have nowhere left to go: ignore them.
            let mut err = io::stderr().lock();
            let _ = writeln!(err, "wvp: {e}");
            if e.shows_usage() {
                let _ = writeln!(err, "\n{}\n\nRun `wvp --help` for more.", help::USAGE);
            }
            ExitCode::from(e.exit_code())
        }
    }
}

fn run(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<(), CliError> {
    let text = match args::parse(args)? {
        Command::Trace(options) => trace(&options)?,
        Command::Scene => with_newline(Scene::starship().to_json()),
        Command::Notes(format) => {
            let notes = wvp_core::notes::all();
            match format {
                NotesFormat::Table => notes::render(&notes),
                NotesFormat::Json => with_newline(serde_json::to_string_pretty(&notes)?),
            }
        }
        Command::Check => {
            let trace = input::trace_scene("the built-in starship", &Scene::starship())?;
            check::render(&trace)
        }
        Command::Help(topic) => help::text(topic),
        Command::Version => format!("wvp {}\n", env!("CARGO_PKG_VERSION")),
    };
    write_stdout(&text)
}

fn trace(options: &TraceOptions) -> Result<String, CliError> {
    let name = input::source_name(&options.scene);
    let mut scene = input::read_scene(&options.scene)?;
    if let Some(y) = options.pixel_y {
        scene.screen.pixel_y = y;
    }
    let trace = input::trace_scene(&name, &scene)?;
    Ok(match options.format {
        TraceFormat::Table => table::render(&trace, options.precision),
        TraceFormat::Json => with_newline(trace.to_json()),
        TraceFormat::Csv => csv::render(&trace),
    })
}

fn with_newline(mut s: String) -> String {
    s.push('\n');
    s
}

/// Writes `text` to stdout; a reader that went away (`| head`) is not an error.
fn write_stdout(text: &str) -> Result<(), CliError> {
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => Err(CliError::Output(e)),
        _ => Ok(()),
    }
}

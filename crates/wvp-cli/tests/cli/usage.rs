//! The command line itself: usage errors, help and version, suggestions, control characters
//! escaped in messages, shell completions.

use std::process::Command;

use super::*;

#[test]
fn usage_errors_exit_2_with_the_usage() {
    for args in [
        &["frobnicate"][..],
        &["--frobnicate"],
        &["trace", "--frobnicate"],
        &["trace", "--format"],
        &["trace", "--format", "xml"],
        &["trace", "--precision", "many"],
        &["trace", "--precision", "18"],
        &["trace", "--pixel-y", "sideways"],
        &["trace", "--format", "json", "--format", "csv"],
        &["trace", "--scene", ""],
        &["notes", "--format", "csv"],
        &["check", "extra"],
        &["scene", "--scene", "x"],
        &["completions", "tcsh"],
        &["help", "nothing"],
    ] {
        let out = wvp(args);
        assert_eq!(out.code, 2, "wvp {args:?}");
        assert!(out.stdout.is_empty(), "wvp {args:?}");
        assert!(
            out.stderr.starts_with("error: "),
            "wvp {args:?}: {}",
            out.stderr
        );
        assert!(
            out.stderr
                .ends_with("For more information, try '--help'.\n"),
            "wvp {args:?}: {}",
            out.stderr
        );
    }
    // No command at all: the help, on stderr since it is an error.
    let out = wvp(&[]);
    assert_eq!(out.code, 2);
    assert!(out.stdout.is_empty());
    assert!(
        out.stderr.contains("Usage: wvp <COMMAND>"),
        "{}",
        out.stderr
    );
    assert!(out.stderr.contains("completions"), "{}", out.stderr);
    let out = wvp(&["check", "extra"]);
    assert!(
        out.stderr.contains("\nUsage: wvp check\n"),
        "{}",
        out.stderr
    );
}

#[test]
fn help_and_version() {
    let help = ok(&["--help"]);
    assert_eq!(ok(&["help"]), help);
    assert!(
        help.starts_with("The World-View-Projection pipeline"),
        "{help}"
    );
    for command in ["trace", "scene", "notes", "check", "completions"] {
        assert!(
            help.contains(&format!("\n  {command} ")),
            "{command} in {help}"
        );
    }
    assert!(
        help.contains("Exit status: 0 success, 2 usage error"),
        "{help}"
    );
    let trace = ok(&["help", "trace"]);
    for flag in [
        "--scene <FILE>",
        "--format <FORMAT>",
        "--precision <N>",
        "--pixel-y <Y>",
    ] {
        assert!(trace.contains(flag), "{flag} in {trace}");
    }
    assert_eq!(ok(&["trace", "--help"]), trace);
    // -h is the summary: one line a flag.
    let short = ok(&["trace", "-h"]);
    assert!(
        short.len() < trace.len() && short.contains("--pixel-y <Y>"),
        "{short}"
    );
    assert!(ok(&["help", "scene"]).contains("camera.projection"));
    let version = format!("wvp {}\n", env!("CARGO_PKG_VERSION"));
    assert_eq!(ok(&["--version"]), version);
    assert_eq!(ok(&["-V"]), version);
    assert_eq!(ok(&["version"]), version);
}

#[test]
fn a_misspelt_flag_or_command_gets_a_suggestion() {
    for (args, tip) in [
        (
            &["trace", "--formt", "json"][..],
            "tip: a similar argument exists: '--format'",
        ),
        (
            &["trace", "--pixely", "up"],
            "tip: a similar argument exists: '--pixel-y'",
        ),
        (&["tarce"], "tip: a similar subcommand exists: 'trace'"),
        (
            &["trace", "--format", "jsn"],
            "tip: a similar value exists: 'json'",
        ),
    ] {
        let out = wvp(args);
        assert_eq!(out.code, 2, "wvp {args:?}");
        assert!(out.stderr.contains(tip), "wvp {args:?}: {}", out.stderr);
    }
}

/// stderr has no control character but its line breaks.
fn assert_no_controls(stderr: &str) {
    assert!(
        !stderr.chars().any(|c| c.is_control() && c != '\n'),
        "raw control characters in {stderr:?}"
    );
}

#[test]
fn unknown_flags_with_control_characters_are_escaped() {
    let out = wvp(&["trace", "--x\u{1b}[2J"]);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr
            .contains("unexpected argument '--x\\u{1b}[2J' found"),
        "{:?}",
        out.stderr
    );
    assert_no_controls(&out.stderr);
    // A line break in a flag must not start a line of its own in the message.
    let out = wvp(&["trace", "--a\nerror: fake", "--b"]);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr.contains("'--a\\nerror: fake'"),
        "{:?}",
        out.stderr
    );
    assert!(!out.stderr.contains("\nerror: fake"), "{:?}", out.stderr);
    let out = wvp(&["notes", "--format", "\u{1b}]0;title\u{7}"]);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr.contains("'\\u{1b}]0;title\\u{7}'"),
        "{:?}",
        out.stderr
    );
    assert_no_controls(&out.stderr);
    // Our own messages quote the file name.
    let out = wvp(&["trace", "--scene", "/nonexistent/a\u{1b}[2J\rb.json"]);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr
            .starts_with("wvp: /nonexistent/a\\u{1b}[2J\\rb.json: cannot read"),
        "{:?}",
        out.stderr
    );
    assert_no_controls(&out.stderr);
}

#[test]
fn json_keys_with_control_characters_are_escaped() {
    // serde quotes the decoded key: a real line break and escape, unless escaped on the way out.
    let text = ok(&["scene"]).replacen("\"width\"", "\"wid\\nth\\u001b[2J\"", 1);
    let e = rejected(text.as_bytes());
    assert!(
        e.contains("there is no field \"wid\\nth\\u{1b}[2J\" here; the fields are width"),
        "{e:?}"
    );
    assert_eq!(e.matches('\n').count(), 1, "one line: {e:?}");
    assert_no_controls(&e);
    // A vertex name the core quotes in its own message.
    let mut s = starship_json();
    s["model"]["edges"][0] = serde_json::json!(["A", "Z\u{1b}[31m\u{202e}"]);
    let e = rejected_json(&s);
    assert!(e.contains("Z\\u{1b}[31m\\u{202e}"), "{e:?}");
    assert_no_controls(&e);
    assert!(!e.contains('\u{202e}'), "{e:?}");
}

#[test]
fn completions_for_each_shell() {
    let bash = ok(&["completions", "bash"]);
    // Load the script into bash and ask it what it completes.
    let complete = |line: &[&str]| -> Vec<String> {
        let script = format!(
            "{bash}\nCOMP_WORDS=({words}); COMP_CWORD={cword}; COMP_LINE=\"${{COMP_WORDS[*]}}\"; \
             COMP_POINT=${{#COMP_LINE}}; _wvp wvp \"${{COMP_WORDS[COMP_CWORD]}}\" \
             \"${{COMP_WORDS[COMP_CWORD-1]}}\"; printf '%s\\n' \"${{COMPREPLY[@]}}\"",
            words = line
                .iter()
                .map(|w| format!("'{w}'"))
                .collect::<Vec<_>>()
                .join(" "),
            cword = line.len() - 1,
        );
        let out = Command::new("bash").args(["-c", &script]).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .map(str::to_string)
            .collect()
    };
    assert_eq!(complete(&["wvp", "tr"]), ["trace"]);
    assert_eq!(complete(&["wvp", "co"]), ["completions"]);
    assert_eq!(complete(&["wvp", "trace", "--pi"]), ["--pixel-y"]);
    assert_eq!(
        complete(&["wvp", "trace", "--format", ""]),
        ["table", "json", "csv"]
    );
    assert_eq!(complete(&["wvp", "completions", "f"]), ["fish"]);

    // Neither zsh nor fish is part of a Debian base system: check the scripts' content.
    let zsh = ok(&["completions", "zsh"]);
    assert!(zsh.starts_with("#compdef wvp\n"), "{zsh}");
    for part in [
        "'--pixel-y=[",
        ":Y:((down\\:",
        ":FORMAT:((table\\:",
        ":FILE:_files",
        ":shell -- The shell to complete in:(bash zsh fish)",
        "'completions:Print a shell completion script'",
    ] {
        assert!(zsh.contains(part), "{part} not in the zsh script");
    }
    let fish = ok(&["completions", "fish"]);
    for part in [
        "complete -c wvp -n \"__fish_wvp_needs_command\" -f -a \"trace\"",
        "complete -c wvp -n \"__fish_wvp_needs_command\" -f -a \"completions\"",
        // --scene completes file names (-F), the other values from their lists.
        "-l scene -d 'The scene file (JSON, see `wvp scene`); - reads standard input [default: the seed\\'s starship]' -r -F",
        "-l pixel-y",
        "-a \"down\\t'The Step V formula: row 0 at the top'",
    ] {
        assert!(fish.contains(part), "{part} not in the fish script");
    }
}

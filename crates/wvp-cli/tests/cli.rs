//! The `wvp` binary, run as a user would: exit codes, stdout and stderr.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use serde_json::Value;

mod support;

use support::{Output, wvp_with};

fn wvp(args: &[&str]) -> Output {
    wvp_with(args, None)
}

fn ok(args: &[&str]) -> String {
    let out = wvp(args);
    assert_eq!(out.code, 0, "wvp {args:?} failed: {}", out.stderr);
    assert!(out.stderr.is_empty(), "wvp {args:?} wrote {}", out.stderr);
    out.stdout
}

/// A file under the test target's temporary directory, removed when dropped.
struct TempFile(PathBuf);

impl std::ops::Deref for TempFile {
    type Target = PathBuf;
    fn deref(&self) -> &PathBuf {
        &self.0
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// A fresh file under the test target's temporary directory.
fn temp_file(contents: &[u8]) -> TempFile {
    static N: AtomicUsize = AtomicUsize::new(0);
    let n = N.fetch_add(1, Ordering::Relaxed);
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("wvp-cli-{}-{n}.json", std::process::id()));
    std::fs::write(&path, contents).unwrap();
    TempFile(path)
}

fn starship_json() -> Value {
    serde_json::from_str(&ok(&["scene"])).unwrap()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"))
}

fn json_trace(args: &[&str]) -> Value {
    let mut all = vec!["trace", "--format", "json"];
    all.extend_from_slice(args);
    serde_json::from_str(&ok(&all)).unwrap()
}

fn vertex<'a>(trace: &'a Value, name: &str) -> &'a Value {
    trace["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["name"] == name)
        .unwrap_or_else(|| panic!("no vertex {name}"))
}

fn assert_vec(v: &Value, expected: &[f64], tol: f64) {
    let got: Vec<f64> = v.as_array().unwrap().iter().map(num).collect();
    assert_eq!(got.len(), expected.len(), "{v}");
    for (g, e) in got.iter().zip(expected) {
        assert!(close(*g, *e, tol), "{got:?} vs {expected:?}");
    }
}

// The JSON export: the contract.

#[test]
fn json_reproduces_the_seed_example() {
    let t = json_trace(&[]);
    let a = vertex(&t, "A");
    assert_vec(&a["pixel"], &[343.16, 274.55], 0.01);
    assert_vec(&a["pixel_y_up"], &[343.16, 264.45], 0.01);
    assert_vec(&a["ndc"], &[-0.2843, -0.0188, 0.9004], 1e-4);
    assert_vec(&a["clip"], &[-1.4242, -0.0939, 4.5098, 5.0089], 1e-4);
    assert_eq!(a["behind_camera"], false);
    assert_eq!(a["inside"], true);
    let m = &t["matrices"];
    for key in [
        "world_from_object",
        "view_from_world",
        "clip_from_view",
        "clip_from_object",
        "world_translation",
        "world_yaw",
        "world_pitch",
        "world_roll",
        "world_scale",
        "view_roll",
        "view_pitch",
        "view_yaw",
        "view_translation",
    ] {
        let rows = m[key]["rows"]
            .as_array()
            .unwrap_or_else(|| panic!("matrices.{key}.rows is missing"));
        assert_eq!(rows.len(), 4, "{key}");
        for r in rows {
            assert_eq!(r.as_array().unwrap().len(), 4, "{key}");
        }
    }
    assert_vec(
        &m["clip_from_object"]["rows"][0],
        &[-0.7727, 0.1464, 0.1464, -1.1314],
        1e-4,
    );
    assert_eq!(
        m["world_from_object"]["factors"],
        serde_json::json!([
            "world_translation",
            "world_yaw",
            "world_pitch",
            "world_roll",
            "world_scale"
        ])
    );
    assert_eq!(t["vertices"].as_array().unwrap().len(), 4);
}

#[test]
fn pixel_y_flag_selects_the_convention_in_the_export() {
    assert_eq!(json_trace(&[])["screen"]["pixel_y"], "down");
    let up = json_trace(&["--pixel-y", "up"]);
    assert_eq!(up["screen"]["pixel_y"], "up");
    // Both conventions are always there, whichever is selected.
    assert_vec(&vertex(&up, "A")["pixel"], &[343.16, 274.55], 0.01);
}

// Scene files.

#[test]
fn scene_round_trips_through_stdin_and_a_file() {
    let scene = ok(&["scene"]);
    let file = temp_file(scene.as_bytes());
    let file = file.to_str().unwrap();
    for format in ["table", "json", "csv"] {
        let default = ok(&["trace", "--format", format]);
        let piped = wvp_with(
            &["trace", "--scene", "-", "--format", format],
            Some(scene.as_bytes()),
        );
        assert_eq!(piped.code, 0, "{}", piped.stderr);
        assert_eq!(piped.stdout, default, "{format} from stdin");
        assert_eq!(
            ok(&["trace", "--scene", file, "--format", format]),
            default,
            "{format} from a file"
        );
    }
}

/// Runs `wvp trace` on `scene` (from a file) and returns stderr, asserting exit code 2.
fn rejected(scene: &[u8]) -> String {
    let file = temp_file(scene);
    let out = wvp(&["trace", "--scene", file.to_str().unwrap()]);
    assert_eq!(out.code, 2, "accepted: {}", String::from_utf8_lossy(scene));
    assert!(out.stdout.is_empty());
    assert!(
        out.stderr.contains(file.to_str().unwrap()),
        "the message names the file: {}",
        out.stderr
    );
    assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
    out.stderr
}

fn rejected_json(scene: &Value) -> String {
    rejected(serde_json::to_string_pretty(scene).unwrap().as_bytes())
}

fn assert_names(stderr: &str, parts: &[&str]) {
    for p in parts {
        assert!(stderr.contains(p), "{p:?} not in {stderr:?}");
    }
}

#[test]
fn bad_json_is_reported_with_its_position() {
    let e = rejected(br#"{"model": {"vertices": [}"#);
    assert_names(&e, &["invalid JSON", "model.vertices", "line 1 column"]);
    let e = rejected(ok(&["scene"]).replacen('}', "},", 1).as_bytes());
    assert_names(&e, &["invalid JSON", "line"]);
}

#[test]
fn a_string_for_a_number_is_named_with_its_path_line_and_column() {
    let scene = ok(&["scene"]);
    let text = scene.replacen("-5.0", "\"abc\"", 1);
    let line = text.lines().position(|l| l.contains("\"abc\"")).unwrap() + 1;
    let column = text.lines().nth(line - 1).unwrap().find("\"abc\"").unwrap() + 5;
    let e = rejected(text.as_bytes());
    assert_names(
        &e,
        &[&format!(
            ": ship.position[2]: expected a number, found the string \"abc\" at line {line} column {column}\n"
        )],
    );
}

#[test]
fn unknown_field_is_named_with_its_path() {
    let text = ok(&["scene"]).replace("\"near\"", "\"nearr\"");
    let e = rejected(text.as_bytes());
    assert_names(
        &e,
        &[
            "camera.projection.perspective.nearr",
            "there is no field \"nearr\" here",
        ],
    );
}

#[test]
fn missing_field_is_named_with_its_object() {
    let mut s = starship_json();
    s["screen"].as_object_mut().unwrap().remove("height");
    let e = rejected_json(&s);
    assert_names(&e, &["screen: the field \"height\" is missing"]);
}

#[test]
fn near_zero_and_near_beyond_far_are_rejected() {
    let mut s = starship_json();
    s["camera"]["projection"]["perspective"]["near"] = 0.into();
    let e = rejected_json(&s);
    assert_names(
        &e,
        &["camera.projection.perspective.near: near must be greater than 0 (got 0)"],
    );
    s["camera"]["projection"]["perspective"]["near"] = 10.into();
    let e = rejected_json(&s);
    assert_names(
        &e,
        &[
            "camera.projection.perspective.near",
            "must be less than far",
        ],
    );
}

#[test]
fn fov_of_180_degrees_is_rejected() {
    let mut s = starship_json();
    s["camera"]["projection"]["perspective"]["fov_y_deg"] = 180.into();
    let e = rejected_json(&s);
    assert_names(
        &e,
        &[
            "camera.projection.perspective.fov_y_deg",
            "strictly between 0° and 180°",
        ],
    );
}

#[test]
fn look_at_with_eye_on_target_is_rejected() {
    let mut s = starship_json();
    s["camera"]["view"] = serde_json::json!({
        "look_at": { "eye": [1.0, 2.0, 3.0], "target": [1.0, 2.0, 3.0], "up": [0.0, 1.0, 0.0] }
    });
    let e = rejected_json(&s);
    assert_names(
        &e,
        &[
            "camera.view.look_at.target",
            "the eye and the target are the same point",
        ],
    );
}

#[test]
fn edge_naming_an_unknown_vertex_is_rejected() {
    let mut s = starship_json();
    s["model"]["edges"][2] = serde_json::json!(["A", "Z"]);
    let e = rejected_json(&s);
    assert_names(&e, &["model.edges[2]", "no vertex named \"Z\""]);
}

#[test]
fn empty_missing_and_binary_files_are_rejected() {
    assert_names(&rejected(b""), &["empty"]);
    assert_names(&rejected(b"  \n\t"), &["empty"]);
    assert_names(&rejected(b"\xff\xfe{\x00"), &["not UTF-8"]);
    let out = wvp(&["trace", "--scene", "/nonexistent/wvp/scene.json"]);
    assert_eq!(out.code, 2);
    assert_names(
        &out.stderr,
        &["/nonexistent/wvp/scene.json", "cannot read the scene file"],
    );
    let out = wvp_with(&["trace", "--scene", "-"], Some(b""));
    assert_eq!(out.code, 2);
    assert_names(&out.stderr, &["<stdin>", "empty"]);
}

#[test]
fn odd_values_are_rejected_without_panicking() {
    let base = ok(&["scene"]);
    for (from, to, expect) in [
        (
            "\"near\": 0.5",
            "\"near\": \"NaN\"",
            "camera.projection.perspective.near: expected a number, found the string \"NaN\"",
        ),
        (
            "\"far\": 9.5",
            "\"far\": 1e999",
            "camera.projection.perspective.far",
        ),
        ("\"width\": 960", "\"width\": 1e30", "screen.width"),
        ("\"width\": 960", "\"width\": -960", "screen.width"),
        (
            "\"width\": 960",
            "\"width\": 1",
            "screen: the screen must be at least 2 × 2",
        ),
        (
            "\"pixel_y\": \"down\"",
            "\"pixel_y\": \"sideways\"",
            "screen.pixel_y: \"sideways\" is not one of down or up",
        ),
        (
            "\"depth\": \"negative_one_to_one\"",
            "\"depth\": \"zero\"",
            "camera.depth",
        ),
        (
            "\"scale\": [\n      1.0,",
            "\"scale\": [\n      1.0, 2.0,",
            "ship.scale",
        ),
    ] {
        assert!(base.contains(from), "the starship has {from}");
        let e = rejected(base.replacen(from, to, 1).as_bytes());
        assert_names(&e, &[expect]);
    }
}

#[test]
fn huge_but_finite_numbers_trace_without_panicking() {
    let mut s = starship_json();
    s["ship"]["scale"] = serde_json::json!([1e300, 1e300, 1e300]);
    s["ship"]["position"] = serde_json::json!([1e308, -1e308, 1e308]);
    let file = temp_file(serde_json::to_string(&s).unwrap().as_bytes());
    for format in ["table", "json", "csv"] {
        let out = wvp(&[
            "trace",
            "--scene",
            file.to_str().unwrap(),
            "--format",
            format,
        ]);
        assert!(out.code == 0 || out.code == 2, "{format}: {}", out.stderr);
        assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
    }
}

#[test]
fn quaternion_rotation_and_parallel_projection_trace() {
    let mut s = starship_json();
    s["ship"]["rotation"] =
        serde_json::json!({"quaternion": {"a": 1.0, "b": 0.0, "c": 0.0, "d": 0.0}});
    s["camera"]["projection"] = serde_json::json!({"parallel": {"half_height": 4.0, "aspect": 1.25, "near": 0.5, "far": 9.5}});
    s["camera"]["depth"] = "zero_to_one".into();
    let file = temp_file(serde_json::to_string(&s).unwrap().as_bytes());
    let t = json_trace(&["--scene", file.to_str().unwrap()]);
    assert!(t["matrices"]["world_rotation"]["rows"].is_array());
    let table = ok(&["trace", "--scene", file.to_str().unwrap()]);
    assert!(table.contains("Parallel projection"), "{table}");
}

// A camera turned away from the ship.

fn behind_scene() -> TempFile {
    let mut s = starship_json();
    s["camera"]["view"] = serde_json::json!({
        "look_in_direction": { "position": [0.0, 3.0, 0.0], "yaw_deg": 135.0, "pitch_deg": 30.0, "roll_deg": 0.0 }
    });
    temp_file(serde_json::to_string_pretty(&s).unwrap().as_bytes())
}

#[test]
fn a_ship_behind_the_camera_traces_and_says_so() {
    let file = behind_scene();
    let file = file.to_str().unwrap();
    let t = json_trace(&["--scene", file]);
    for v in t["vertices"].as_array().unwrap() {
        assert_eq!(v["behind_camera"], true, "{v}");
        assert!(v["ndc"].is_null());
        assert!(v["pixel"].is_null());
        let error = v["error"].as_str().unwrap();
        assert!(error.contains("≤ 0 at the divide by w"), "{error}");
    }
    let table = ok(&["trace", "--scene", file]);
    assert!(table.contains("≤ 0 at the divide by w"), "{table}");
    assert!(table.contains("behind camera"));
    let csv = ok(&["trace", "--scene", file, "--format", "csv"]);
    assert!(csv.contains("\nvertex,A,ndc,,,,\n"), "{csv}");
}

// The table and CSV formats.

#[test]
fn table_shows_the_pixels_of_both_conventions() {
    let down = ok(&["trace"]);
    for text in [
        "343",
        "275",
        "M_WVP",
        "World-View-Projection",
        "-0.77",
        "Edges",
        "AB",
    ] {
        assert!(down.contains(text), "{text} not in the table");
    }
    let up = ok(&["trace", "--pixel-y", "up"]);
    assert!(up.contains("264"));
    assert!(up.contains("[selected: --pixel-y up]"));
    assert!(down.contains("[selected: --pixel-y down]"));
    let fine = ok(&["trace", "--precision", "4"]);
    assert!(fine.contains("-0.7727"), "precision 4");
    assert!(fine.contains("343.1617"));
}

#[test]
fn csv_is_one_table_with_vertex_and_matrix_rows() {
    let csv = ok(&["trace", "--format", "csv"]);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "kind,name,stage_or_row,x,y,z,w");
    for l in &lines {
        assert_eq!(l.split(',').count(), 7, "{l}");
    }
    let t = json_trace(&[]);
    let stages = t["stages"].as_array().unwrap().len();
    let vertex_rows: Vec<&&str> = lines.iter().filter(|l| l.starts_with("vertex,")).collect();
    assert_eq!(vertex_rows.len(), 4 * stages);
    let matrices = t["matrices"].as_object().unwrap().len();
    let matrix_rows = lines.iter().filter(|l| l.starts_with("matrix,")).count();
    assert_eq!(matrix_rows, 4 * matrices);
    assert_eq!(lines.len(), 1 + 4 * stages + 4 * matrices);
    // Full precision: the values read back to the JSON's.
    let ndc: Vec<f64> = lines
        .iter()
        .find(|l| l.starts_with("vertex,A,ndc,"))
        .unwrap()
        .split(',')
        .skip(3)
        .take(3)
        .map(|c| c.parse().unwrap())
        .collect();
    let json_ndc: Vec<f64> = vertex(&t, "A")["ndc"]
        .as_array()
        .unwrap()
        .iter()
        .map(num)
        .collect();
    // serde_json's default float parser may land one ulp off; Rust's `parse` is exact.
    for (c, j) in ndc.iter().zip(&json_ndc) {
        assert!(close(*c, *j, 1e-15), "{ndc:?} vs {json_ndc:?}");
    }
    assert!(lines.contains(&"vertex,A,object,0.0,0.0,-2.0,"));
    let row0: Vec<f64> = lines
        .iter()
        .find(|l| l.starts_with("matrix,clip_from_object,0,"))
        .unwrap()
        .split(',')
        .skip(3)
        .map(|c| c.parse().unwrap())
        .collect();
    for (g, e) in row0.iter().zip([-0.7727, 0.1464, 0.1464, -1.1314]) {
        assert!(close(*g, e, 1e-4), "{row0:?}");
    }
}

// Notes and check.

#[test]
fn notes_list_the_known_disagreements() {
    let table = ok(&["notes"]);
    for id in [
        "pixel-y-direction",
        "rq-transposed",
        "euler-quaternion-signs",
    ] {
        assert!(table.contains(id), "{id} not in the notes");
    }
    assert!(table.contains("slide says"));
    let json: Value = serde_json::from_str(&ok(&["notes", "--format", "json"])).unwrap();
    let notes = json.as_array().unwrap();
    assert!(notes.len() >= 10, "{} notes", notes.len());
    assert!(notes.iter().any(|n| n["id"] == "pixel-y-direction"));
    assert_eq!(ok(&["notes", "--format", "table"]), table);
}

#[test]
fn check_compares_both_pixel_conventions() {
    let out = ok(&["check"]);
    assert!(out.contains("With pixel y up"), "{out}");
    assert!(out.contains("With pixel y down"), "{out}");
    assert!(
        out.contains("vertex A, y: printed 264, computed 275"),
        "{out}"
    );
}

// Usage.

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
fn a_byte_order_mark_is_accepted() {
    let mut text = "\u{feff}".to_string();
    text.push_str(&ok(&["scene"]));
    let file = temp_file(text.as_bytes());
    assert_eq!(
        ok(&[
            "trace",
            "--scene",
            file.to_str().unwrap(),
            "--format",
            "json"
        ]),
        ok(&["trace", "--format", "json"])
    );
    let piped = wvp_with(&["trace", "--scene", "-"], Some(text.as_bytes()));
    assert_eq!(piped.code, 0, "{}", piped.stderr);
    assert_eq!(piped.stdout, ok(&["trace"]));
    // Positions in messages still count from the text after the mark.
    let e = rejected("\u{feff}{\"model\": 1}".as_bytes());
    assert_names(
        &e,
        &[
            "model: expected an object, found the number 1",
            "line 1 column 11",
        ],
    );
    // A UTF-16 file (PowerShell's `>`) is named as such.
    assert_names(&rejected(b"\xff\xfe{\x00"), &["UTF-16", "save it as UTF-8"]);
}

/// `wvp` with `stdin`, killed and failed when it runs longer than `seconds`: a read that blocks
/// must fail the test, not hang it.
fn wvp_within(seconds: u64, args: &[&str], stdin: Stdio) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_wvp"))
        .args(args)
        .stdin(stdin)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the wvp binary starts");
    let mut stdout = child.stdout.take().unwrap();
    let mut stderr = child.stderr.take().unwrap();
    let out = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut stdout, &mut s).unwrap();
        s
    });
    let err = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut stderr, &mut s).unwrap();
        s
    });
    let deadline = Instant::now() + Duration::from_secs(seconds);
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("wvp {args:?} still ran after {seconds} s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        code: status.code().expect("wvp exits, not killed by a signal"),
        stdout: out.join().unwrap(),
        stderr: err.join().unwrap(),
    }
}

#[test]
fn a_scene_over_the_size_limit_is_refused() {
    // Sparse: no disk space, and wvp must refuse it from its size without reading it.
    let file = temp_file(b"");
    std::fs::File::options()
        .write(true)
        .open(&*file)
        .unwrap()
        .set_len((256 << 20) + 1)
        .unwrap();
    let out = wvp_within(
        10,
        &["trace", "--scene", file.to_str().unwrap()],
        Stdio::null(),
    );
    assert_eq!(out.code, 2);
    assert_names(
        &out.stderr,
        &[
            file.to_str().unwrap(),
            "larger than 256 MiB (268435457 bytes)",
        ],
    );
}

#[test]
fn dev_zero_is_refused_as_a_file_and_cut_off_on_stdin() {
    let out = wvp_within(10, &["trace", "--scene", "/dev/zero"], Stdio::null());
    assert_eq!(out.code, 2);
    assert_names(
        &out.stderr,
        &["/dev/zero: not a regular file but a device", "--scene -"],
    );
    let zero = std::fs::File::open("/dev/zero").unwrap();
    let out = wvp_within(30, &["trace", "--scene", "-"], Stdio::from(zero));
    assert_eq!(out.code, 2);
    assert_names(&out.stderr, &["<stdin>: the scene is larger than 256 MiB"]);
}

#[test]
fn a_fifo_is_refused_without_waiting_for_a_writer() {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("wvp-cli-{}-fifo", std::process::id()));
    let _ = std::fs::remove_file(&path);
    let made = Command::new("mkfifo").arg(&path).status().unwrap();
    assert!(made.success(), "mkfifo {}", path.display());
    let fifo = TempFile(path);
    // Nobody ever writes: opening it for reading would block for good.
    let out = wvp_within(
        10,
        &["trace", "--scene", fifo.to_str().unwrap()],
        Stdio::null(),
    );
    assert_eq!(out.code, 2);
    assert_names(&out.stderr, &["named pipe (FIFO)", "--scene -"]);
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

#[test]
fn a_closed_pipe_is_not_an_error() {
    // Enough vertices that the output overflows any pipe buffer, so the write meets the closed
    // reader.
    let mut s = starship_json();
    let vertices: Vec<Value> = (0..4000)
        .map(|i| serde_json::json!({"name": format!("V{i}"), "position": [0.0, 0.0, -2.0]}))
        .collect();
    s["model"]["vertices"] = vertices.into();
    s["model"]["edges"] = serde_json::json!([]);
    let file = temp_file(serde_json::to_string(&s).unwrap().as_bytes());
    let mut child = Command::new(env!("CARGO_BIN_EXE_wvp"))
        .args(["trace", "--scene", file.to_str().unwrap()])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
}

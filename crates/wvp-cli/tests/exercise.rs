//! `wvp exercise` and `wvp worksheet`, run as a teacher would: the binary, its exit codes,
//! stdout and stderr.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use serde_json::{Value, json};

mod support;

use support::wvp_with;

fn ok_with(args: &[&str], stdin: Option<&[u8]>) -> String {
    let out = wvp_with(args, stdin);
    assert_eq!(out.code, 0, "wvp {args:?} failed: {}", out.stderr);
    assert!(out.stderr.is_empty(), "wvp {args:?} wrote {}", out.stderr);
    out.stdout
}

fn ok(args: &[&str]) -> String {
    ok_with(args, None)
}

fn ok_json(args: &[&str]) -> Value {
    serde_json::from_str(&ok(args)).unwrap()
}

/// A usage or input error: exit 2, nothing on stdout; returns stderr.
fn refused(args: &[&str], stdin: Option<&[u8]>) -> String {
    let out = wvp_with(args, stdin);
    assert_eq!(out.code, 2, "wvp {args:?}: {}{}", out.stdout, out.stderr);
    assert!(out.stdout.is_empty(), "wvp {args:?} printed {}", out.stdout);
    assert!(
        !out.stderr.chars().any(|c| c.is_control() && c != '\n'),
        "{}",
        out.stderr
    );
    out.stderr
}

/// The topics `wvp exercise list --format json` names.
fn topic_ids() -> Vec<String> {
    ok_json(&["exercise", "list", "--format", "json"])
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["id"].as_str().unwrap().to_owned())
        .collect()
}

/// The key's values: an answer that must score full marks.
fn key_values(topic: &str, seed: &str) -> Value {
    let key = ok_json(&[
        "exercise", "key", "--topic", topic, "--seed", seed, "--format", "json",
    ]);
    key["values"].clone()
}

fn check_json(topic: &str, seed: &str, answer: &Value) -> Value {
    let text = ok_with(
        &[
            "exercise", "check", "--topic", topic, "--seed", seed, "--answer", "-", "--format",
            "json",
        ],
        Some(answer.to_string().as_bytes()),
    );
    serde_json::from_str(&text).unwrap()
}

fn part<'a>(report: &'a Value, id: &str) -> &'a Value {
    report["parts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["id"] == id)
        .unwrap_or_else(|| panic!("no part {id} in {report}"))
}

#[test]
fn list_names_every_topic() {
    let ids = topic_ids();
    for id in [
        "quaternion_algebra",
        "axis_angle",
        "quaternion_to_matrix",
        "rotate_vector",
        "euler_to_quaternion",
        "gimbal_lock",
        "world_local",
        "world_matrix",
        "view_matrix",
        "projection",
        "vertex_pipeline",
        "clip_planes",
    ] {
        assert!(ids.iter().any(|i| i == id), "{id} not in {ids:?}");
    }
    let text = ok(&["exercise", "list"]);
    for id in &ids {
        assert!(text.contains(id.as_str()), "{id} not in {text}");
    }
    assert!(text.contains("World matrix"), "{text}");
}

#[test]
fn the_key_checked_gives_full_score_for_every_topic() {
    for topic in topic_ids() {
        for seed in ["1", "2", "17"] {
            let question = ok_json(&[
                "exercise", "new", "--topic", &topic, "--seed", seed, "--format", "json",
            ]);
            let values = key_values(&topic, seed);
            let ids: Vec<&str> = question["parts"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| p["id"].as_str().unwrap())
                .collect();
            // The key names the same parts the question asks for.
            for id in &ids {
                assert!(values.get(*id).is_some(), "{topic} {seed}: key lacks {id}");
            }
            let report = check_json(&topic, seed, &values);
            let (score, max) = (
                report["score"].as_f64().unwrap(),
                report["max"].as_f64().unwrap(),
            );
            assert!(max > 0.0, "{topic} {seed}: {report}");
            assert!((score - max).abs() < 1e-9, "{topic} {seed}: {report}");
            assert!(report["first_wrong"].is_null(), "{topic} {seed}: {report}");
            for id in &ids {
                assert_eq!(part(&report, id)["right"], true, "{topic} {seed} {id}");
            }
            let text = ok_with(
                &[
                    "exercise", "check", "--topic", &topic, "--seed", seed, "--answer", "-",
                ],
                Some(values.to_string().as_bytes()),
            );
            let first = text.lines().next().unwrap();
            assert!(first.ends_with(&format!(": {max} of {max}")), "{first}");
            assert!(!text.contains("wrong"), "{topic} {seed}: {text}");
        }
    }
}

#[test]
fn new_and_key_as_text() {
    let q = ok(&["exercise", "new", "--topic", "world_matrix", "--seed", "3"]);
    assert!(q.contains("World matrix"), "{q}");
    assert!(q.contains("seed 3"), "{q}");
    assert!(q.contains("M_W"), "{q}");
    assert!(q.contains("a 4×4 matrix, row by row, 2 decimals"), "{q}");
    let k = ok(&["exercise", "key", "--topic", "world_matrix", "--seed", "3"]);
    assert!(k.starts_with("Key: "), "{k}");
    assert!(k.contains("Solution"), "{k}");
    // A matrix prints as four aligned rows.
    let values = key_values("world_matrix", "3");
    let last_row = values["M_W"].as_array().unwrap()[12..]
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect::<Vec<_>>();
    assert_eq!(last_row, vec![0.0, 0.0, 0.0, 1.0], "{values}");
}

#[test]
fn pipeline_variants_carry_their_scene() {
    let q = ok_json(&[
        "exercise",
        "new",
        "--topic",
        "vertex_pipeline",
        "--seed",
        "7",
        "--format",
        "json",
    ]);
    let scene = &q["scene"];
    assert!(scene.is_object(), "{q}");
    // In the format of `wvp scene`: the same fields, and `wvp trace` takes it.
    let starship: Value = serde_json::from_str(&ok(&["scene"])).unwrap();
    let keys = |v: &Value| v.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
    assert_eq!(keys(scene), keys(&starship));
    let trace = ok_with(
        &["trace", "--scene", "-", "--format", "json"],
        Some(scene.to_string().as_bytes()),
    );
    assert!(trace.contains("\"clip_from_object\""));
    let q = ok_json(&[
        "exercise",
        "new",
        "--topic",
        "quaternion_algebra",
        "--seed",
        "7",
        "--format",
        "json",
    ]);
    assert!(q["scene"].is_null(), "{q}");
}

#[test]
fn a_transposed_world_matrix_is_named() {
    let mut values = key_values("world_matrix", "5");
    let m: Vec<f64> = values["M_W"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let transposed: Vec<f64> = (0..16).map(|i| m[(i % 4) * 4 + i / 4]).collect();
    values["M_W"] = json!(transposed);
    let report = check_json("world_matrix", "5", &values);
    let m_w = part(&report, "M_W");
    assert_eq!(m_w["right"], false, "{report}");
    assert!(
        m_w["mistakes"].to_string().contains("transposed"),
        "{report}"
    );
    // The translation column is wrong, the diagonal right.
    let cells: Vec<bool> = m_w["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_bool().unwrap())
        .collect();
    assert_eq!(cells.len(), 16);
    assert!(cells[0] && cells[5] && cells[10] && cells[15], "{cells:?}");
    assert!(!cells[3], "{cells:?}");
    assert!(report["score"].as_f64().unwrap() < report["max"].as_f64().unwrap());
    let text = ok_with(
        &[
            "exercise",
            "check",
            "--topic",
            "world_matrix",
            "--seed",
            "5",
            "--answer",
            "-",
        ],
        Some(values.to_string().as_bytes()),
    );
    assert!(text.contains("mistake transposed: "), "{text}");
    assert!(text.contains("M_W  wrong"), "{text}");
    assert!(text.contains("✗"), "{text}");
}

#[test]
fn an_answer_as_rows_or_from_a_file() {
    let values = key_values("world_matrix", "4");
    let m = values["M_W"].as_array().unwrap();
    let rows: Vec<Value> = m.chunks(4).map(|r| json!(r)).collect();
    let mut answer = values.clone();
    answer["M_W"] = json!(rows);
    let path = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("wvp-answer-{}.json", std::process::id()));
    std::fs::write(&path, answer.to_string()).unwrap();
    let text = ok(&[
        "exercise",
        "check",
        "--topic",
        "world_matrix",
        "--seed",
        "4",
        "--answer",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let _ = std::fs::remove_file(&path);
    let report: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(part(&report, "M_W")["right"], true, "{report}");
    // Numbers as text with a decimal comma, as the slides print them.
    let mut answer = values.clone();
    answer["M_W"] = json!(
        m.iter()
            .map(|x| format!("{}", x.as_f64().unwrap()).replace('.', ","))
            .collect::<Vec<_>>()
    );
    let report = check_json("world_matrix", "4", &answer);
    assert_eq!(part(&report, "M_W")["right"], true, "{report}");
    // A part left out is not answered, and scores nothing.
    let report = check_json("world_matrix", "4", &json!({}));
    assert_eq!(part(&report, "M_W")["answered"], false, "{report}");
    assert_eq!(report["score"].as_f64(), Some(0.0), "{report}");
}

/// Checks that `doc` opens and closes its elements in order (void elements excepted), and
/// returns how many elements have `class="variant"`.
fn balanced_variants(doc: &str) -> usize {
    const VOID: [&str; 3] = ["meta", "br", "hr"];
    let body = doc.strip_prefix("<!DOCTYPE html>\n").expect("a doctype");
    let mut stack: Vec<String> = Vec::new();
    let mut variants = 0;
    let mut rest = body;
    let mut in_raw: Option<&str> = None;
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').expect("a tag ends") + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if let Some(raw) = in_raw {
            if tag == format!("/{raw}") {
                in_raw = None;
                stack.pop();
            }
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(
                stack.pop().as_deref(),
                Some(name),
                "</{name}> closes nothing open"
            );
            continue;
        }
        let name = tag.split([' ', '/']).next().unwrap().to_ascii_lowercase();
        assert!(
            name.chars().all(|c| c.is_ascii_alphanumeric()),
            "tag <{tag}>"
        );
        if tag.contains("class=\"variant\"") {
            variants += 1;
        }
        if VOID.contains(&name.as_str()) || tag.ends_with('/') {
            continue;
        }
        if name == "style" || name == "script" {
            in_raw = Some(if name == "style" { "style" } else { "script" });
        }
        stack.push(name);
    }
    assert!(stack.is_empty(), "left open: {stack:?}");
    variants
}

#[test]
fn worksheet_html_has_a_variant_per_seed_and_a_separate_key() {
    let args = [
        "worksheet",
        "--topic",
        "world_matrix",
        "--seeds",
        "1-30",
        "--format",
        "html",
    ];
    let sheet = ok(&args);
    assert_eq!(balanced_variants(&sheet), 30);
    assert!(sheet.contains("id=\"seed-30\""));
    assert!(sheet.contains("break-after: page"));
    let mut key_args = args.to_vec();
    key_args.push("--key");
    let key = ok(&key_args);
    assert_eq!(balanced_variants(&key), 30);
    // The key holds the values, the sheet does not.
    let m_w = key_values("world_matrix", "1")["M_W"].as_array().unwrap()[3]
        .as_f64()
        .unwrap();
    let shown = format!("<td>{}</td>", format!("{m_w:.2}").replace("-0.00", "0.00"));
    assert!(key.contains(&shown), "{shown} not in the key");
    assert!(key.contains("Solution"));
    assert!(!sheet.contains("Solution"));
}

#[test]
fn worksheet_markdown() {
    let md = ok(&[
        "worksheet",
        "--topic",
        "view_matrix",
        "--seeds",
        "2-4",
        "--format",
        "md",
    ]);
    assert!(md.starts_with("# Worksheet: "), "{md}");
    assert_eq!(md.matches("\n## Variant ").count(), 3, "{md}");
    assert!(md.contains("## Variant 4"), "{md}");
    let key = ok(&[
        "worksheet",
        "--topic",
        "view_matrix",
        "--seeds",
        "7",
        "--format",
        "md",
        "--key",
    ]);
    assert!(key.starts_with("# Key: "), "{key}");
    assert!(key.contains("```"), "{key}");
}

#[test]
fn bad_input_is_refused_with_a_reason() {
    let e = refused(
        &["exercise", "new", "--topic", "world_matrx", "--seed", "1"],
        None,
    );
    assert!(e.contains("world_matrix"), "{e}");
    let e = refused(
        &["exercise", "new", "--topic", "world_matrix", "--seed", "-1"],
        None,
    );
    assert!(e.contains("--seed"), "{e}");
    refused(&["exercise", "new", "--topic", "world_matrix"], None);
    let e = refused(
        &["worksheet", "--topic", "world_matrix", "--seeds", "30-1"],
        None,
    );
    assert!(e.contains("empty"), "{e}");
    let e = refused(
        &[
            "worksheet",
            "--topic",
            "world_matrix",
            "--seeds",
            "1-100000",
        ],
        None,
    );
    assert!(e.contains("at most 500"), "{e}");
    refused(
        &["worksheet", "--topic", "world_matrix", "--seeds", "a-b"],
        None,
    );

    let check = [
        "exercise",
        "check",
        "--topic",
        "world_matrix",
        "--seed",
        "1",
        "--answer",
        "-",
    ];
    let e = refused(&check, Some(b"{\"M_W\": [1, 2,"));
    assert!(e.contains("<stdin>: invalid JSON"), "{e}");
    let e = refused(&check, Some(b"[1, 2]"));
    assert!(e.contains("JSON object"), "{e}");
    let e = refused(&check, Some(b""));
    assert!(e.contains("empty"), "{e}");
    let e = refused(&check, Some(b"{\"M_w\": [1]}"));
    assert!(e.contains("no part \"M_w\""), "{e}");
    assert!(e.contains("M_W"), "{e}");
    let e = refused(&check, Some(b"{\"M_W\": [1, 2, 3]}"));
    assert!(e.contains("M_W: expected 16 numbers"), "{e}");
    assert!(e.contains("got 3"), "{e}");
    let e = refused(&check, Some(b"{\"M_W\": \"yes\"}"));
    assert!(
        e.contains("M_W: \"yes\" is not a number; expected 16 numbers"),
        "{e}"
    );
    let e = refused(&check, Some(b"{\"M_W\": {\"rows\": 4}}"));
    assert!(e.contains("M_W: expected 16 numbers"), "{e}");
    let e = refused(&check, Some(b"{\"M\\u001b[2J\": [1]}"));
    assert!(e.contains("\\u{1b}[2J"), "{e}");
    let e = refused(&check, Some(&[0xff, 0xfe, 0x7b]));
    assert!(e.contains("not UTF-8"), "{e}");
    let mut missing = check.to_vec();
    missing[7] = "/nonexistent/answer.json";
    let e = refused(&missing, None);
    assert!(
        e.contains("/nonexistent/answer.json: cannot read the answer"),
        "{e}"
    );
    missing[7] = "/";
    let e = refused(&missing, None);
    assert!(e.contains("not a regular file"), "{e}");
}

#[test]
fn help_names_the_exercise_commands_and_the_key_option() {
    let help = ok(&["exercise", "--help"]);
    for command in ["list", "new", "key", "check"] {
        assert!(help.contains(command), "{help}");
    }
    let help = ok(&["worksheet", "--help"]);
    assert!(help.contains("--key"), "{help}");
    assert!(help.contains("> key.html"), "{help}");
    let help = ok(&["exercise", "check", "--help"]);
    assert!(help.contains("Answer format"), "{help}");
}

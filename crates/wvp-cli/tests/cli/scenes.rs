//! Scene files: read from stdin and from a file, and every way one can be refused, each
//! named with its path, line and column.

use super::*;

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

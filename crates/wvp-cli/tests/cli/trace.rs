//! The trace of a scene as the JSON export (the contract), the table and the CSV; a ship
//! behind the camera; the notes and `wvp check`.

use super::*;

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

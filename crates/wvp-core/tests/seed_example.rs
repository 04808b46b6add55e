//! The seed's complete projection example, number by number, and its worked quaternion examples.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::DVec3;
use wvp_core::scene::PixelY;
use wvp_core::seed::TableKey;
use wvp_core::{Quaternion, Scene, seed, trace};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn every_printed_number_of_the_complete_example_is_reproduced_with_the_tables_convention() {
    let t = trace(&Scene::starship()).unwrap();
    let cmp = seed::compare(&t, PixelY::Up);
    // 13 matrices × 16 cells + clip 16 + ndc 12 + pixels 8.
    assert_eq!(cmp.len(), 13 * 16 + 16 + 12 + 8);
    let bad: Vec<_> = cmp.iter().filter(|c| !c.matches).collect();
    assert!(bad.is_empty(), "mismatches: {bad:#?}");
}

#[test]
fn the_step_v_formula_differs_from_the_table_only_in_pixel_y() {
    let t = trace(&Scene::starship()).unwrap();
    let bad: Vec<_> = seed::compare(&t, PixelY::Down)
        .into_iter()
        .filter(|c| !c.matches)
        .collect();
    assert_eq!(bad.len(), 4, "{bad:#?}");
    assert!(
        bad.iter()
            .all(|c| c.table == TableKey::ClosestPixel && c.row == 1)
    );
    let ys: Vec<i64> = t
        .vertices()
        .iter()
        .map(|v| v.pixel_rounded(PixelY::Down).unwrap()[1])
        .collect();
    assert_eq!(ys, [275, 295, 268, 306]);
}

#[test]
fn full_precision_values_of_the_starship() {
    let t = trace(&Scene::starship()).unwrap();
    let a = t.vertex("A").unwrap();
    // Independent hand computation: Mw·(0,0,−2,1) = (3 − 2·0.6124, −1 + 2·0.7071, −5 + 2·0.3536).
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let sin120 = 3f64.sqrt() / 2.0;
    assert!(close(a.world.x, 3.0 - 2.0 * sin120 * s, 1e-12));
    assert!(close(a.world.y, -1.0 + 2.0 * s, 1e-12));
    assert!(close(a.world.z, -5.0 + 2.0 * 0.5 * s, 1e-12));
    // w_C = −z_V for a perspective projection.
    for v in &t.vertices() {
        assert!(close(v.clip.w, -v.view.z, 1e-12));
        assert!(v.inside && !v.behind_camera && v.outside.is_empty());
    }
    let ndc = a.ndc.clone().unwrap();
    assert!(close(ndc.x, -1.424_2 / 5.008_9, 1e-4));
    let p = a.pixel.unwrap();
    assert!(close(p.x, 479.5 * (1.0 + ndc.x), 1e-9));
    assert!(close(p.y, 269.5 * (1.0 - ndc.y), 1e-9));
    assert!(close(a.pixel_y_up.unwrap().y, 269.5 * (1.0 + ndc.y), 1e-9));
    assert_eq!(t.edge_names(), ["AB", "AC", "AD", "BC", "CD", "DB"]);
}

#[test]
fn json_export_has_the_documented_shape() {
    let t = trace(&Scene::starship()).unwrap();
    let v: serde_json::Value = serde_json::from_str(&t.to_json()).unwrap();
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
        "gpu_clip_from_clip",
        "gpu_clip_from_object",
    ] {
        let rows = v["matrices"][key]["rows"]
            .as_array()
            .unwrap_or_else(|| panic!("{key}"));
        assert_eq!(rows.len(), 4);
        assert!(rows.iter().all(|r| r.as_array().unwrap().len() == 4));
    }
    assert_eq!(
        v["matrices"]["world_from_object"]["factors"],
        serde_json::json!([
            "world_translation",
            "world_yaw",
            "world_pitch",
            "world_roll",
            "world_scale"
        ])
    );
    // Translation in the last column.
    assert_eq!(v["matrices"]["world_from_object"]["rows"][0][3], 3.0);
    let verts = v["vertices"].as_array().unwrap();
    assert_eq!(verts.len(), 4);
    let a = &verts[0];
    assert_eq!(a["name"], "A");
    for stage in [
        "object",
        "world",
        "view",
        "clip",
        "ndc",
        "pixel",
        "pixel_y_up",
    ] {
        assert!(a[stage].is_array(), "{stage}");
    }
    assert_eq!(a["pixel_rounded"], serde_json::json!([343, 275]));
    assert_eq!(a["pixel_y_up_rounded"], serde_json::json!([343, 264]));
    assert_eq!(a["inside"], true);
    assert_eq!(a["behind_camera"], false);
}

#[test]
fn worked_quaternion_examples_of_the_slides() {
    // 90° about the xy-plane axis at 30° from x: 0.707 + 0.612i + 0.354j.
    let axis = DVec3::new(30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0);
    let q = Quaternion::from_axis_angle(axis, 90f64.to_radians()).unwrap();
    assert!(close(q.a, 0.707, 5e-4) && close(q.b, 0.612, 5e-4) && close(q.c, 0.354, 5e-4));
    assert!(close(q.d, 0.0, 1e-15));
    // 30° about the box diagonal from A(3,3,0) to B(0,3,0): v = (−1, 0, 0), q = 0.966 − 0.259i.
    let v = DVec3::new(0.0, 3.0, 0.0) - DVec3::new(3.0, 3.0, 0.0);
    let q = Quaternion::from_axis_angle(v, 30f64.to_radians()).unwrap();
    assert!(close(q.a, 0.966, 5e-4) && close(q.b, -0.259, 5e-4));
    // The 6° Δq about y: 0.9986 + 0.0523j.
    let dq = wvp_core::incremental::delta(DVec3::Y, 6f64.to_radians()).unwrap();
    assert!(close(dq.a, 0.9986, 5e-5) && close(dq.c, 0.0523, 5e-5));
}

#[test]
fn notes_list_every_disagreement_with_evidence() {
    use wvp_core::notes::{Severity, all};
    let notes = all();
    let changing: Vec<_> = notes
        .iter()
        .filter(|n| n.severity == Severity::ChangesNumbers)
        .collect();
    assert!(changing.len() >= 5, "{}", changing.len());
    let mut ids: Vec<_> = notes.iter().map(|n| n.id).collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), notes.len(), "ids are unique");
    for n in &changing {
        assert!(!n.evidence.is_empty(), "{}", n.id);
        // The evidence is computed, and the slide's reading really gives other numbers.
        assert!(
            n.evidence
                .iter()
                .any(|e| e.slide != e.correct && !e.slide.is_empty()),
            "{}",
            n.id
        );
    }
    for n in &notes {
        assert!(
            !n.slide_says.is_empty() && !n.correct.is_empty() && !n.explanation.is_empty(),
            "{}",
            n.id
        );
    }
    let pixel = notes.iter().find(|n| n.id == "pixel-y-direction").unwrap();
    assert!(pixel.evidence[0].slide.contains("A (343, 264)"));
    assert!(pixel.evidence[0].correct.contains("A (343, 275)"));
}

//! The Quaternions tab: rotating any vector both ways.

use super::*;

#[test]
fn the_quaternion_tab_rotates_any_vector_both_ways_and_shows_the_normalization() {
    let mut h = harness_at(egui::Vec2::new(1280.0, 1600.0), "tab=quaternions");
    h.run();
    h.get_by_label("Δq: 6° about y").click();
    h.run();
    h.get_by_label("vx").set_value_accesskit(2.0);
    h.run();
    // 6° about y turns (2, 0, 0) into 2·(cos 6°, 0, −sin 6°), by q·v·q* and by R(q)·v.
    save(&mut h, "quaternions-vector");
    let expected = "(1.989, 0.000, −0.209)";
    let found: Vec<String> = h
        .query_all_by_label_contains("1.989")
        .map(|n| format!("{n:?}"))
        .collect();
    assert_eq!(
        h.query_all_by_label(expected).count(),
        2,
        "v' and R(q)·v, each {expected}; found {found:?}"
    );
    assert!(h.query_all_by_label_contains("q · p · q*").next().is_some());
    h.get_by_label("30° about B − A = (−3, 0, 0)").click();
    h.run();
    assert!(
        h.query_all_by_label_contains("has length 3.000")
            .next()
            .is_some(),
        "a non-unit axis is normalized visibly"
    );
}

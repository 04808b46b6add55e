//! The exercise engine: every key passes its own check, each named mistake is recognised when
//! produced by the mistake itself, tolerance is per cell, −q is right, errors carry forward,
//! and no answer makes it panic.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::DMat4;
use wvp_core::exercise::{
    Answer, Exercise, Key, Mistake, PartReport, Report, Topic, Value, check, generate, key,
};
use wvp_core::quaternion::Quaternion;

mod marking;
mod mistakes;

const SEEDS: u64 = 200;

fn numbers(v: Option<&Value>) -> Vec<f64> {
    match v {
        Some(Value::Numbers(n)) => n.clone(),
        _ => Vec::new(),
    }
}

fn given(ex: &Exercise, id: &str) -> Vec<f64> {
    ex.givens
        .iter()
        .find(|g| g.id == id)
        .map(|g| g.numbers.clone())
        .unwrap_or_default()
}

fn report_of<'a>(r: &'a Report, id: &str) -> &'a PartReport {
    r.parts
        .iter()
        .find(|p| p.id == id)
        .unwrap_or_else(|| panic!("no part {id} in {r:?}"))
}

fn only(id: &str, v: Vec<f64>) -> Answer {
    Answer::from([(id.to_string(), Value::Numbers(v))])
}

fn mat(cells: &[f64]) -> DMat4 {
    let a: [f64; 16] = cells.try_into().expect("16 cells");
    DMat4::from_cols_array(&a).transpose()
}

fn cells(m: DMat4) -> Vec<f64> {
    m.transpose().to_cols_array().to_vec()
}

fn key_mat(k: &Key, id: &str) -> DMat4 {
    mat(&numbers(k.values.get(id)))
}

fn q_of(v: &[f64]) -> Quaternion {
    Quaternion::new(v[0], v[1], v[2], v[3])
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn ids_are_stable_and_round_trip() {
    assert_eq!(Topic::ALL.len(), 12);
    for t in Topic::ALL {
        assert_eq!(Topic::from_id(t.id()), Some(t));
        assert!(!t.title().is_empty());
        assert_eq!(serde_json::to_value(t).expect("json"), t.id());
    }
    assert_eq!(Topic::WorldMatrix.id(), "world_matrix");
    assert_eq!(Topic::WorldMatrix.title(), "Step I · World matrix");
    assert_eq!(Topic::from_id("nope"), None);
    let ids: Vec<&str> = Mistake::ALL.iter().map(|m| m.id()).collect();
    assert_eq!(
        ids,
        [
            "transposed",
            "reversed_order",
            "degrees_for_radians",
            "full_angle",
            "euler_order",
            "no_divide",
            "depth_range",
            "pixel_y",
            "pixel_centres"
        ]
    );
    for m in Mistake::ALL {
        assert!(m.sentence().ends_with('.'), "{m:?}");
        assert_eq!(serde_json::to_value(m).expect("json"), m.id());
    }
}

#[test]
fn every_key_passes_its_own_check_with_full_score() {
    for topic in Topic::ALL {
        for seed in 0..SEEDS {
            let ex = generate(topic, seed);
            assert!(!ex.parts.is_empty(), "{topic:?} seed {seed}: no parts");
            assert_eq!(
                ex.scene.is_some(),
                matches!(
                    topic,
                    Topic::WorldMatrix
                        | Topic::ViewMatrix
                        | Topic::Projection
                        | Topic::VertexPipeline
                        | Topic::ClipPlanes
                )
            );
            let k = key(topic, seed);
            assert!(!k.solution.is_empty());
            for p in &ex.parts {
                let v = k.values.get(p.id).expect("a key value per part");
                if let Value::Numbers(n) = v {
                    assert_eq!(n.len(), p.shape.cells(), "{topic:?} {}", p.id);
                    assert!(n.iter().all(|x| x.is_finite()));
                }
            }
            let r = check(topic, seed, &k.answer());
            assert!(close(r.score, r.max), "{topic:?} seed {seed}: {r:?}");
            assert!(close(r.max, ex.parts.len() as f64));
            assert_eq!(r.first_wrong, None, "{topic:?} seed {seed}");
            for p in &r.parts {
                assert!(
                    p.right && p.answered && p.mistakes.is_empty(),
                    "{topic:?} {seed} {p:?}"
                );
                assert!(p.cells.iter().all(|c| *c));
            }
        }
    }
}

#[test]
fn variants_are_deterministic_and_differ_by_seed() {
    for topic in Topic::ALL {
        assert_eq!(generate(topic, 7), generate(topic, 7));
        assert_eq!(key(topic, 7), key(topic, 7));
        let distinct: std::collections::BTreeSet<String> = (0..20)
            .map(|s| format!("{:?}", generate(topic, s).givens))
            .collect();
        assert!(
            distinct.len() >= 10,
            "{topic:?}: {} distinct of 20",
            distinct.len()
        );
    }
}

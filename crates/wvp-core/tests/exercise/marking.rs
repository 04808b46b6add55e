//! Marking: tolerance per cell, −q, error carried forward, unanswered and unreadable answers.

use glam::{DMat4, DVec3, DVec4};
use wvp_core::exercise::{Answer, Exercise, Mistake, Shape, Topic, Value, check, generate, key};
use wvp_core::pipeline::{perspective_divide, pixel_from_ndc};
use wvp_core::scene::{PixelY, Projection, Rotation};

use crate::rng::Rng;

use super::{SEEDS, cells, close, given, key_mat, mat, numbers, only, q_of, report_of};

/// The last numeric part (no later part builds on it) and a cell of it.
fn last_numeric(ex: &Exercise) -> Option<(&'static str, usize, usize)> {
    ex.parts
        .iter()
        .rev()
        .find(|p| p.shape.cells() > 0)
        .map(|p| (p.id, p.shape.cells(), p.decimals))
}

#[test]
fn one_cell_off_fails_that_cell_only() {
    let mut rng = Rng::new(20);
    for topic in Topic::ALL {
        for seed in 0..SEEDS {
            let ex = generate(topic, seed);
            let Some((id, n, decimals)) = last_numeric(&ex) else {
                continue;
            };
            let cell = rng.below(n);
            let k = key(topic, seed);
            // Far beyond any tolerance of that part (pixels carry a few pixels of NDC rounding).
            let off = if id == "pixel" {
                200.0
            } else {
                0.5 + 10f64.powi(-(decimals as i32)) * 5.0
            };
            let mut a = k.answer();
            let mut v = numbers(k.values.get(id));
            v[cell] += off;
            a.insert(id.into(), Value::Numbers(v.clone()));
            let r = check(topic, seed, &a);
            let p = report_of(&r, id);
            assert!(!p.right, "{topic:?} {seed}: {p:?}");
            for (i, c) in p.cells.iter().enumerate() {
                assert_eq!(*c, i != cell, "{topic:?} seed {seed} {id} cell {i}: {p:?}");
            }
            assert!(close(p.score, (n - 1) as f64 / n as f64));
            assert_eq!(r.first_wrong, Some(id));
            for other in r.parts.iter().filter(|o| o.id != id) {
                assert!(other.right, "{topic:?} {seed}: {other:?}");
            }
            // Within half a unit of the asked digit it still passes.
            v[cell] -= off - 0.9 * 0.5 * 10f64.powi(-(decimals as i32));
            a.insert(id.into(), Value::Numbers(v));
            assert!(
                report_of(&check(topic, seed, &a), id).right,
                "{topic:?} {seed}"
            );
        }
    }
}

#[test]
fn the_slides_two_decimal_values_pass() {
    // A world matrix with yaw 120° and pitch 45°, as the slides' example, written with the
    // slides' 0.87 and 0.71 and their products.
    for seed in 0..2000 {
        let ex = generate(Topic::WorldMatrix, seed);
        let s = ex.scene.as_ref().expect("scene");
        let Rotation::Euler {
            yaw_deg, pitch_deg, ..
        } = s.ship.rotation
        else {
            continue;
        };
        if !(close(yaw_deg, 120.0) && close(pitch_deg, 45.0)) {
            continue;
        }
        let k = key(Topic::WorldMatrix, seed);
        let round2 = |m: DMat4| {
            cells(m)
                .iter()
                .map(|v| (v * 100.0).round() / 100.0)
                .collect::<Vec<_>>()
        };
        let ry = round2(key_mat(&k, "Ry"));
        let rx = round2(key_mat(&k, "Rx"));
        assert!(ry.contains(&0.87) && rx.contains(&0.71), "{ry:?} {rx:?}");
        let mut a = k.answer();
        a.insert("Ry".into(), Value::Numbers(ry.clone()));
        a.insert("Rx".into(), Value::Numbers(rx.clone()));
        let product = key_mat(&k, "T") * mat(&ry) * mat(&rx) * key_mat(&k, "Rz") * key_mat(&k, "S");
        a.insert("M_W".into(), Value::Numbers(round2(product)));
        let r = check(Topic::WorldMatrix, seed, &a);
        assert!(close(r.score, r.max), "{r:?}");
        return;
    }
    panic!("no variant with yaw 120° and pitch 45°");
}

#[test]
fn minus_q_is_the_same_rotation() {
    for (topic, id) in [
        (Topic::AxisAngle, "q"),
        (Topic::EulerToQuaternion, "q"),
        (Topic::EulerToQuaternion, "q_y"),
        (Topic::WorldLocal, "world"),
    ] {
        for seed in 0..SEEDS {
            let k = key(topic, seed);
            let mut a = k.answer();
            let neg: Vec<f64> = numbers(k.values.get(id)).iter().map(|v| -v).collect();
            a.insert(id.into(), Value::Numbers(neg));
            let r = check(topic, seed, &a);
            let p = report_of(&r, id);
            assert!(p.right, "{topic:?} {seed}: {p:?}");
            assert!(p.notes.iter().any(|n| n.contains("same rotation")));
            assert!(close(r.score, r.max));
        }
    }
    // A product of quaternions is no rotation here: −(q₁ · q₂) is wrong.
    let k = key(Topic::QuaternionAlgebra, 3);
    let neg: Vec<f64> = numbers(k.values.get("q1_q2")).iter().map(|v| -v).collect();
    assert!(
        !report_of(
            &check(Topic::QuaternionAlgebra, 3, &only("q1_q2", neg)),
            "q1_q2"
        )
        .right
    );
}

#[test]
fn an_error_is_carried_forward_through_the_vertex_pipeline() {
    let t = Topic::VertexPipeline;
    for seed in 0..SEEDS {
        let ex = generate(t, seed);
        let (m_w, m_v, m_p) = (
            mat(&given(&ex, "M_W")),
            mat(&given(&ex, "M_V")),
            mat(&given(&ex, "M_P")),
        );
        let s = ex.scene.as_ref().expect("scene");
        let p = given(&ex, "vertex");
        // A slip in p_W's x, then every later step done right from it.
        let mut p_w = m_w * DVec4::new(p[0], p[1], p[2], 1.0);
        p_w.x += 0.5;
        let p_v = m_v * p_w;
        let p_c = m_p * p_v;
        let Ok(ndc) = perspective_divide(p_c) else {
            continue;
        };
        let pixel = pixel_from_ndc(ndc, s.screen.width, s.screen.height, PixelY::Down);
        let a = Answer::from([
            (
                "p_world".to_string(),
                Value::Numbers(p_w.to_array().to_vec()),
            ),
            (
                "p_view".to_string(),
                Value::Numbers(p_v.to_array().to_vec()),
            ),
            (
                "p_clip".to_string(),
                Value::Numbers(p_c.to_array().to_vec()),
            ),
            ("p_ndc".to_string(), Value::Numbers(ndc.to_array().to_vec())),
            (
                "pixel".to_string(),
                Value::Numbers(pixel.to_array().to_vec()),
            ),
        ]);
        let r = check(t, seed, &a);
        assert_eq!(r.first_wrong, Some("p_world"), "seed {seed}: {r:?}");
        let first = report_of(&r, "p_world");
        assert_eq!(first.cells, [false, true, true, true]);
        for id in ["p_view", "p_clip", "p_ndc", "pixel"] {
            let part = report_of(&r, id);
            assert!(part.consistent_with_previous, "seed {seed} {id}: {part:?}");
            assert!(close(part.score, 1.0));
        }
        assert!(close(r.score, r.max - 0.25), "seed {seed}: {r:?}");
        // A mistake on top of a carried error is still named: NDC without the divide of the
        // student's own p_C.
        let mut b = a.clone();
        let undivided = p_c.truncate();
        b.insert(
            "p_ndc".into(),
            Value::Numbers(undivided.to_array().to_vec()),
        );
        let pixel = pixel_from_ndc(undivided, s.screen.width, s.screen.height, PixelY::Down);
        b.insert("pixel".into(), Value::Numbers(pixel.to_array().to_vec()));
        let r = check(t, seed, &b);
        let part = report_of(&r, "p_ndc");
        if (p_c.w - 1.0).abs() > 0.1 {
            assert!(
                part.mistakes.contains(&Mistake::NoDivide),
                "seed {seed}: {part:?}"
            );
            assert!(!part.consistent_with_previous);
            // The pixel follows from the student's (wrong) NDC.
            assert!(report_of(&r, "pixel").consistent_with_previous);
        }
    }
}

#[test]
fn an_error_is_carried_forward_into_products() {
    let t = Topic::WorldMatrix;
    for seed in 0..50 {
        let k = key(t, seed);
        let mut a = k.answer();
        let mut ry = numbers(k.values.get("Ry"));
        ry[2] = -ry[2]; // sin θ with the wrong sign
        let m =
            key_mat(&k, "T") * mat(&ry) * key_mat(&k, "Rx") * key_mat(&k, "Rz") * key_mat(&k, "S");
        a.insert("Ry".into(), Value::Numbers(ry));
        a.insert("M_W".into(), Value::Numbers(cells(m)));
        let r = check(t, seed, &a);
        let ry_part = report_of(&r, "Ry");
        if ry_part.right {
            continue; // sin θ = 0
        }
        assert_eq!(r.first_wrong, Some("Ry"));
        let mw = report_of(&r, "M_W");
        assert!(
            mw.consistent_with_previous && close(mw.score, 1.0),
            "{mw:?}"
        );
    }
    // Near the key but not what the student's own factors give: a cell computed elsewhere.
    let k = key(t, 4);
    let mut a = k.answer();
    let mut t_cells = numbers(k.values.get("T"));
    t_cells[3] += 2.0;
    a.insert("T".into(), Value::Numbers(t_cells));
    let r = check(t, 4, &a);
    let mw = report_of(&r, "M_W");
    assert!(!mw.right && !mw.consistent_with_previous, "{mw:?}");
    assert!(!mw.cells[3] && mw.cells[0]);
}

#[test]
fn unanswered_parts_score_zero() {
    for topic in Topic::ALL {
        for seed in 0..20 {
            let r = check(topic, seed, &Answer::new());
            assert!(close(r.score, 0.0));
            assert!(r.max > 0.0);
            assert_eq!(
                r.first_wrong,
                generate(topic, seed).parts.first().map(|p| p.id)
            );
            assert!(
                r.parts
                    .iter()
                    .all(|p| !p.answered && !p.right && close(p.score, 0.0))
            );
        }
    }
}

#[test]
fn malformed_answers_are_wrong_with_a_reason() {
    for topic in Topic::ALL {
        for seed in 0..20 {
            let ex = generate(topic, seed);
            for part in &ex.parts {
                let bad = match &part.shape {
                    Shape::Choice(_) => vec![
                        Value::Numbers(vec![1.0]),
                        Value::Choice("none of these".into()),
                        Value::Set(vec!["a".into(), "b".into()]),
                    ],
                    Shape::Set(_) => vec![
                        Value::Numbers(vec![f64::NAN]),
                        Value::Set(vec!["nowhere".into()]),
                        Value::Choice("\u{1b}[2J".into()),
                    ],
                    shape => {
                        let n = shape.cells();
                        vec![
                            Value::Numbers(vec![0.5; n + 1]),
                            Value::Numbers(Vec::new()),
                            Value::Numbers(vec![f64::NAN; n]),
                            Value::Numbers(vec![f64::INFINITY; n]),
                            Value::Choice("yaw and roll".into()),
                            Value::Set(vec!["x".into(); n]),
                        ]
                    }
                };
                for v in bad {
                    let a = Answer::from([(part.id.to_string(), v.clone())]);
                    let r = check(topic, seed, &a);
                    let p = report_of(&r, part.id);
                    assert!(
                        p.answered && !p.right && close(p.score, 0.0),
                        "{topic:?} {v:?}: {p:?}"
                    );
                    assert!(!p.notes.is_empty(), "{topic:?} {v:?}: no reason");
                    assert!(!p.notes.iter().any(|n| n.contains('\u{1b}')), "escaped");
                }
            }
        }
    }
}

#[test]
fn answers_read_from_json_and_with_decimal_commas() {
    let t = Topic::QuaternionToMatrix;
    let k = key(t, 5);
    let r: Vec<String> = numbers(k.values.get("R"))
        .iter()
        .map(|v| format!("{v:.2}").replace('.', ","))
        .collect();
    let a = Answer::from([("R".to_string(), Value::Set(r))]);
    assert!(report_of(&check(t, 5, &a), "R").right);
    let json = serde_json::to_string(&k.values).expect("json");
    let back: Answer = serde_json::from_str(&json).expect("answer");
    assert!(close(check(t, 5, &back).score, 1.0));
    // `[]` is the empty set where a set is asked.
    let a: Answer = serde_json::from_str(r#"{"outside": []}"#).expect("answer");
    for seed in 0..SEEDS {
        let inside =
            key(Topic::ClipPlanes, seed).values.get("outside") == Some(&Value::Set(Vec::new()));
        assert_eq!(
            report_of(&check(Topic::ClipPlanes, seed, &a), "outside").right,
            inside
        );
    }
}

/// The time `check` takes: run with
/// `cargo test --release -p wvp-core --test core exercise::marking::check_timing -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement, not a test"]
fn check_timing() {
    for topic in Topic::ALL {
        let answers: Vec<Answer> = (0..100).map(|s| key(topic, s).answer()).collect();
        let start = std::time::Instant::now();
        for (s, a) in answers.iter().enumerate() {
            std::hint::black_box(check(topic, s as u64, a));
        }
        let per = start.elapsed().as_secs_f64() / 100.0;
        println!("{:<22} check: {:8.1} µs", topic.id(), per * 1e6);
    }
}

fn round(v: f64, d: usize) -> f64 {
    let s = 10f64.powi(d as i32);
    (v * s).round() / s
}

fn rounded(v: &[f64], d: usize) -> Vec<f64> {
    v.iter().map(|x| round(*x, d)).collect()
}

/// A student who writes every step at the decimals asked and computes the next step from
/// those written numbers, as the slides do, gets full marks: the tolerance carries the
/// rounding of the earlier steps.
#[test]
fn rounding_each_step_as_asked_gets_full_marks() {
    let full = |topic: Topic, seed: u64, a: &Answer| {
        let r = check(topic, seed, a);
        assert!(close(r.score, r.max), "{topic:?} seed {seed}: {r:?}");
        assert_eq!(r.first_wrong, None, "{topic:?} seed {seed}: {r:?}");
    };
    for seed in 0..SEEDS {
        // Steps I and II: factors at 2 decimals, their product at 2.
        for (topic, ids, product) in [
            (Topic::WorldMatrix, vec!["T", "Ry", "Rx", "Rz", "S"], "M_W"),
            (Topic::ViewMatrix, vec!["Rz", "Rx", "Ry", "T"], "M_V"),
        ] {
            let k = key(topic, seed);
            let mut a = Answer::new();
            let mut m = DMat4::IDENTITY;
            for id in ids {
                let f = rounded(&numbers(k.values.get(id)), 2);
                m *= mat(&f);
                a.insert(id.into(), Value::Numbers(f));
            }
            a.insert(product.into(), Value::Numbers(rounded(&cells(m), 2)));
            full(topic, seed, &a);
        }
        // Step III: tan(fovy/2) at 2 decimals.
        let ex = generate(Topic::Projection, seed);
        let k = key(Topic::Projection, seed);
        let mut m = rounded(&numbers(k.values.get("M_P")), 2);
        if let Some(Projection::Perspective {
            fov_y_deg, aspect, ..
        }) = ex.scene.as_ref().map(|s| s.camera.projection)
        {
            let t = round((fov_y_deg / 2.0).to_radians().tan(), 2);
            m[0] = round(1.0 / (aspect * t), 2);
            m[5] = round(1.0 / t, 2);
        }
        full(
            Topic::Projection,
            seed,
            &Answer::from([("M_P".to_string(), Value::Numbers(m))]),
        );
        // Euler angles: factors at 3 decimals, their product at 3.
        let k = key(Topic::EulerToQuaternion, seed);
        let f: Vec<Vec<f64>> = ["q_y", "q_x", "q_z"]
            .iter()
            .map(|id| rounded(&numbers(k.values.get(*id)), 3))
            .collect();
        let q = q_of(&f[0]) * q_of(&f[1]) * q_of(&f[2]);
        let a = Answer::from([
            ("q_y".to_string(), Value::Numbers(f[0].clone())),
            ("q_x".to_string(), Value::Numbers(f[1].clone())),
            ("q_z".to_string(), Value::Numbers(f[2].clone())),
            ("q".to_string(), Value::Numbers(rounded(&q.to_array(), 3))),
        ]);
        full(Topic::EulerToQuaternion, seed, &a);
        // Axis and angle: the unit axis at 3 decimals, then q from it.
        let ex = generate(Topic::AxisAngle, seed);
        let k = key(Topic::AxisAngle, seed);
        let n = rounded(&numbers(k.values.get("axis_unit")), 3);
        let h = given(&ex, "angle_deg")[0].to_radians() / 2.0;
        let q = [h.cos(), h.sin() * n[0], h.sin() * n[1], h.sin() * n[2]];
        let a = Answer::from([
            ("axis_unit".to_string(), Value::Numbers(n)),
            ("q".to_string(), Value::Numbers(rounded(&q, 3))),
        ]);
        full(Topic::AxisAngle, seed, &a);
        // The norm at 2 decimals, the inverse from it.
        let k = key(Topic::QuaternionAlgebra, seed);
        let mut a = k.answer();
        let n = round(numbers(k.values.get("norm"))[0], 2);
        let conj = numbers(k.values.get("conjugate"));
        a.insert("norm".into(), Value::Numbers(vec![n]));
        a.insert(
            "inverse".into(),
            Value::Numbers(conj.iter().map(|c| round(c / (n * n), 3)).collect()),
        );
        full(Topic::QuaternionAlgebra, seed, &a);
        // One vertex: each step at its decimals, the next from the written one.
        let ex = generate(Topic::VertexPipeline, seed);
        let s = ex.scene.as_ref().expect("scene");
        let p = given(&ex, "vertex");
        let p_w = DVec4::from_slice(&rounded(
            &(mat(&given(&ex, "M_W")) * DVec4::new(p[0], p[1], p[2], 1.0)).to_array(),
            2,
        ));
        let p_v = DVec4::from_slice(&rounded(&(mat(&given(&ex, "M_V")) * p_w).to_array(), 2));
        let p_c = DVec4::from_slice(&rounded(&(mat(&given(&ex, "M_P")) * p_v).to_array(), 2));
        let ndc = DVec3::from_slice(&rounded(&(p_c.truncate() / p_c.w).to_array(), 4));
        let pixel = rounded(
            &pixel_from_ndc(ndc, s.screen.width, s.screen.height, PixelY::Down).to_array(),
            1,
        );
        let a = Answer::from([
            (
                "p_world".to_string(),
                Value::Numbers(p_w.to_array().to_vec()),
            ),
            (
                "p_view".to_string(),
                Value::Numbers(p_v.to_array().to_vec()),
            ),
            (
                "p_clip".to_string(),
                Value::Numbers(p_c.to_array().to_vec()),
            ),
            ("p_ndc".to_string(), Value::Numbers(ndc.to_array().to_vec())),
            ("pixel".to_string(), Value::Numbers(pixel)),
        ]);
        full(Topic::VertexPipeline, seed, &a);
    }
}

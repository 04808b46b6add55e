//! The exercise engine: every key passes its own check, each named mistake is recognised when
//! produced by the mistake itself, tolerance is per cell, −q is right, errors carry forward,
//! and no answer makes it panic.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::{DMat4, DVec3, DVec4};
use wvp_core::euler::EulerAngles;
use wvp_core::exercise::{
    Answer, Exercise, Key, Mistake, PartReport, Report, Shape, Topic, Value, check, generate, key,
};
use wvp_core::pipeline::{outside_planes, perspective_divide, pixel_from_ndc};
use wvp_core::projection::{DepthRange, parallel, perspective_deg};
use wvp_core::quaternion::Quaternion;
use wvp_core::scene::{PixelY, Projection, Rotation, View};
use wvp_core::transform::{rotation_x, rotation_y, rotation_z, translation};

use crate::rng::Rng;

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

/// Over the seeds, `make` produces the answer a mistake gives; wherever that answer is wrong
/// (the mistake changes something in the variant), the part must name the mistake. It must
/// show in at least a quarter of the seeds, so the test cannot pass on nothing.
fn expect_named(
    topic: Topic,
    id: &str,
    mistake: Mistake,
    make: impl Fn(&Exercise, &Key) -> Option<Vec<f64>>,
) {
    let mut shown = 0;
    for seed in 0..SEEDS {
        let ex = generate(topic, seed);
        let k = key(topic, seed);
        let Some(v) = make(&ex, &k) else { continue };
        let r = check(topic, seed, &only(id, v));
        let p = report_of(&r, id);
        if !p.right {
            assert!(
                p.mistakes.contains(&mistake),
                "{topic:?} seed {seed}: {mistake:?} not named in {p:?}"
            );
            shown += 1;
        }
    }
    assert!(
        shown >= SEEDS / 4,
        "{topic:?} {mistake:?}: shows in {shown} seeds only"
    );
}

fn transpose4(k: &Key, id: &str) -> Vec<f64> {
    cells(key_mat(k, id).transpose())
}

#[test]
fn world_matrix_mistakes_are_named() {
    let t = Topic::WorldMatrix;
    expect_named(t, "M_W", Mistake::Transposed, |_, k| {
        Some(transpose4(k, "M_W"))
    });
    expect_named(t, "T", Mistake::Transposed, |_, k| Some(transpose4(k, "T")));
    expect_named(t, "M_W", Mistake::ReversedOrder, |_, k| {
        let f = |id| key_mat(k, id);
        Some(cells(f("S") * f("Rz") * f("Rx") * f("Ry") * f("T")))
    });
    expect_named(t, "M_W", Mistake::EulerOrder, |_, k| {
        let f = |id| key_mat(k, id);
        Some(cells(f("T") * f("Rz") * f("Rx") * f("Ry") * f("S")))
    });
    let pose = |ex: &Exercise| {
        let s = ex.scene.as_ref()?;
        let Rotation::Euler {
            yaw_deg,
            pitch_deg,
            roll_deg,
        } = s.ship.rotation
        else {
            return None;
        };
        Some((
            s.ship.position,
            [yaw_deg, pitch_deg, roll_deg],
            s.ship.scale,
        ))
    };
    expect_named(t, "M_W", Mistake::DegreesForRadians, |ex, _| {
        let (p, [y, x, z], s) = pose(ex)?;
        // The degrees go in as if they were radians.
        let m = wvp_core::transform::world_matrix_euler(
            DVec3::from_array(p),
            EulerAngles::new(y, x, z),
            DVec3::from_array(s),
        );
        Some(cells(m))
    });
    expect_named(t, "Ry", Mistake::DegreesForRadians, |ex, _| {
        Some(cells(rotation_y(pose(ex)?.1[0])))
    });
}

#[test]
fn view_matrix_mistakes_are_named() {
    let t = Topic::ViewMatrix;
    expect_named(t, "M_V", Mistake::Transposed, |_, k| {
        Some(transpose4(k, "M_V"))
    });
    expect_named(t, "M_V", Mistake::ReversedOrder, |_, k| {
        let f = |id| key_mat(k, id);
        Some(cells(f("T") * f("Ry") * f("Rx") * f("Rz")))
    });
    expect_named(t, "M_V", Mistake::DegreesForRadians, |ex, _| {
        let View::LookInDirection {
            position,
            yaw_deg,
            pitch_deg,
            roll_deg,
        } = ex.scene.as_ref()?.camera.view
        else {
            return None;
        };
        let m = rotation_z(-roll_deg)
            * rotation_x(-pitch_deg)
            * rotation_y(-yaw_deg)
            * translation(-DVec3::from_array(position));
        Some(cells(m))
    });
}

#[test]
fn projection_mistakes_are_named() {
    let t = Topic::Projection;
    expect_named(t, "M_P", Mistake::Transposed, |_, k| {
        Some(transpose4(k, "M_P"))
    });
    expect_named(t, "M_P", Mistake::DepthRange, |ex, _| {
        let s = ex.scene.as_ref()?;
        let other = match s.camera.depth {
            DepthRange::NegativeOneToOne => DepthRange::ZeroToOne,
            DepthRange::ZeroToOne => DepthRange::NegativeOneToOne,
        };
        let m = match s.camera.projection {
            Projection::Perspective {
                fov_y_deg,
                aspect,
                near,
                far,
            } => perspective_deg(fov_y_deg, aspect, near, far, other),
            Projection::Parallel {
                half_height,
                aspect,
                near,
                far,
            } => parallel(half_height, aspect, near, far, other),
        };
        m.ok().map(cells)
    });
    // tan of the wrong angle in the two scale entries, the rest as in the key.
    let scaled = |ex: &Exercise, k: &Key, t_of: fn(f64) -> f64| {
        let Projection::Perspective {
            fov_y_deg, aspect, ..
        } = ex.scene.as_ref()?.camera.projection
        else {
            return None;
        };
        let mut m = numbers(k.values.get("M_P"));
        let t = t_of(fov_y_deg);
        m[0] = 1.0 / (aspect * t);
        m[5] = 1.0 / t;
        Some(m)
    };
    expect_named(t, "M_P", Mistake::DegreesForRadians, |ex, k| {
        scaled(ex, k, |fov| (fov / 2.0).tan())
    });
    expect_named(t, "M_P", Mistake::FullAngle, |ex, k| {
        scaled(ex, k, |fov| fov.to_radians().tan())
    });
}

#[test]
fn quaternion_mistakes_are_named() {
    expect_named(
        Topic::QuaternionAlgebra,
        "q1_q2",
        Mistake::ReversedOrder,
        |ex, _| {
            let (q1, q2) = (q_of(&given(ex, "q1")), q_of(&given(ex, "q2")));
            Some((q2 * q1).to_array().to_vec())
        },
    );
    let axis_angle = |ex: &Exercise| {
        let a = given(ex, "axis");
        (DVec3::new(a[0], a[1], a[2]), given(ex, "angle_deg")[0])
    };
    expect_named(Topic::AxisAngle, "q", Mistake::FullAngle, |ex, _| {
        let (axis, angle) = axis_angle(ex);
        Quaternion::from_axis_angle(axis, 2.0 * angle.to_radians())
            .ok()
            .map(|q| q.to_array().to_vec())
    });
    expect_named(
        Topic::AxisAngle,
        "q",
        Mistake::DegreesForRadians,
        |ex, _| {
            let (axis, angle) = axis_angle(ex);
            Quaternion::from_axis_angle(axis, angle)
                .ok()
                .map(|q| q.to_array().to_vec())
        },
    );
    expect_named(
        Topic::QuaternionToMatrix,
        "R",
        Mistake::Transposed,
        |_, k| {
            let r = numbers(k.values.get("R"));
            Some(vec![r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]])
        },
    );
    expect_named(
        Topic::RotateVector,
        "v_rot",
        Mistake::ReversedOrder,
        |ex, _| {
            let (q, v) = (q_of(&given(ex, "q")), given(ex, "v"));
            Some(
                q.conjugate()
                    .rotate(DVec3::new(v[0], v[1], v[2]))
                    .to_array()
                    .to_vec(),
            )
        },
    );
    expect_named(
        Topic::WorldLocal,
        "world",
        Mistake::ReversedOrder,
        |ex, _| {
            let (q, d) = (q_of(&given(ex, "q")), q_of(&given(ex, "delta")));
            Some((q * d).to_array().to_vec())
        },
    );
    expect_named(
        Topic::WorldLocal,
        "local",
        Mistake::ReversedOrder,
        |ex, _| {
            let (q, d) = (q_of(&given(ex, "q")), q_of(&given(ex, "delta")));
            Some((d * q).to_array().to_vec())
        },
    );
}

#[test]
fn euler_mistakes_are_named() {
    let t = Topic::EulerToQuaternion;
    let angles = |ex: &Exercise| {
        (
            given(ex, "yaw_deg")[0],
            given(ex, "pitch_deg")[0],
            given(ex, "roll_deg")[0],
        )
    };
    expect_named(t, "q", Mistake::EulerOrder, |ex, _| {
        let (y, p, r) = angles(ex);
        let [qy, qx, qz, _] = EulerAngles::from_degrees(y, p, r).to_quaternion_by_factors();
        Some((qz * qx * qy).to_array().to_vec())
    });
    expect_named(t, "q", Mistake::FullAngle, |ex, _| {
        let (y, p, r) = angles(ex);
        Some(
            EulerAngles::from_degrees(2.0 * y, 2.0 * p, 2.0 * r)
                .to_quaternion()
                .to_array()
                .to_vec(),
        )
    });
    expect_named(t, "q", Mistake::DegreesForRadians, |ex, _| {
        let (y, p, r) = angles(ex);
        Some(
            EulerAngles::new(y, p, r)
                .to_quaternion()
                .to_array()
                .to_vec(),
        )
    });
    expect_named(t, "q_y", Mistake::FullAngle, |ex, _| {
        let y = angles(ex).0.to_radians();
        Some(vec![y.cos(), 0.0, y.sin(), 0.0])
    });
}

#[test]
fn gimbal_lock_mistakes_are_named() {
    let t = Topic::GimbalLock;
    let mut shown = 0;
    for seed in 0..SEEDS {
        let ex = generate(t, seed);
        // Reading the middle angle as yaw's, as R = Rz · Ry · Rx would.
        let wrong: Vec<String> = ex
            .givens
            .iter()
            .filter(|g| close(g.numbers[0].abs(), 90.0))
            .map(|g| g.value.clone())
            .collect();
        let answer = Answer::from([
            ("locked".to_string(), Value::Set(wrong)),
            ("axes".to_string(), Value::Choice("pitch and roll".into())),
        ]);
        let r = check(t, seed, &answer);
        let locked = report_of(&r, "locked");
        if !locked.right {
            assert!(
                locked.mistakes.contains(&Mistake::EulerOrder),
                "seed {seed}: {locked:?}"
            );
            shown += 1;
        }
        let axes = report_of(&r, "axes");
        assert!(
            !axes.right && axes.mistakes == [Mistake::EulerOrder],
            "{axes:?}"
        );
    }
    assert!(shown >= SEEDS / 2);
    // The right axes.
    let k = key(t, 1);
    assert_eq!(
        k.values.get("axes"),
        Some(&Value::Choice("yaw and roll".into()))
    );
}

#[test]
fn vertex_pipeline_mistakes_are_named() {
    let t = Topic::VertexPipeline;
    expect_named(t, "p_W", Mistake::Transposed, |ex, _| {
        let p = given(ex, "vertex");
        Some(
            cells(mat(&given(ex, "M_W")).transpose())
                .chunks(4)
                .map(|r| r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + r[3])
                .collect(),
        )
    });
    expect_named(t, "ndc", Mistake::NoDivide, |_, k| {
        Some(numbers(k.values.get("p_C"))[..3].to_vec())
    });
    expect_named(t, "ndc", Mistake::DepthRange, |ex, k| {
        let mut n = numbers(k.values.get("ndc"));
        n[2] = match ex.scene.as_ref()?.camera.depth {
            DepthRange::NegativeOneToOne => (n[2] + 1.0) / 2.0,
            DepthRange::ZeroToOne => 2.0 * n[2] - 1.0,
        };
        Some(n)
    });
    let screen = |ex: &Exercise| {
        let s = ex.scene.as_ref().map(|s| s.screen)?;
        Some((s.width, s.height))
    };
    expect_named(t, "pixel", Mistake::PixelY, |ex, k| {
        let (w, h) = screen(ex)?;
        let n = numbers(k.values.get("ndc"));
        Some(
            pixel_from_ndc(DVec3::new(n[0], n[1], n[2]), w, h, PixelY::Up)
                .to_array()
                .to_vec(),
        )
    });
    // With NDC answered right, pixel centres are told apart from the key within a pixel.
    let mut shown = 0;
    for seed in 0..SEEDS {
        let (ex, k) = (generate(t, seed), key(t, seed));
        let Some((w, h)) = screen(&ex) else { continue };
        let n = numbers(k.values.get("ndc"));
        let pixel = vec![
            f64::from(w) / 2.0 * (1.0 + n[0]),
            f64::from(h) / 2.0 * (1.0 - n[1]),
        ];
        let mut a = k.answer();
        a.insert("pixel".into(), Value::Numbers(pixel));
        let r = check(t, seed, &a);
        let p = report_of(&r, "pixel");
        assert!(
            !p.right && p.mistakes.contains(&Mistake::PixelCentres),
            "seed {seed}: {p:?}"
        );
        shown += 1;
    }
    assert_eq!(shown, SEEDS);
}

#[test]
fn clip_plane_mistakes_are_named() {
    let t = Topic::ClipPlanes;
    let mut shown = 0;
    for seed in 0..SEEDS {
        let ex = generate(t, seed);
        let p = given(&ex, "p_C");
        let depth = ex.scene.as_ref().map(|s| s.camera.depth).expect("a scene");
        let other = match depth {
            DepthRange::NegativeOneToOne => DepthRange::ZeroToOne,
            DepthRange::ZeroToOne => DepthRange::NegativeOneToOne,
        };
        let planes = |d| -> Vec<String> {
            outside_planes(DVec4::new(p[0], p[1], p[2], p[3]), d)
                .iter()
                .map(|p| p.name().to_string())
                .collect()
        };
        assert_eq!(
            key(t, seed).values.get("outside"),
            Some(&Value::Set(planes(depth)))
        );
        let r = check(
            t,
            seed,
            &Answer::from([("outside".to_string(), Value::Set(planes(other)))]),
        );
        let part = report_of(&r, "outside");
        if !part.right {
            assert_eq!(part.mistakes, [Mistake::DepthRange], "seed {seed}");
            shown += 1;
        }
    }
    assert!(
        shown >= 3,
        "depth range decides the near plane in {shown} seeds only"
    );
}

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
            ("p_W".to_string(), Value::Numbers(p_w.to_array().to_vec())),
            ("p_V".to_string(), Value::Numbers(p_v.to_array().to_vec())),
            ("p_C".to_string(), Value::Numbers(p_c.to_array().to_vec())),
            ("ndc".to_string(), Value::Numbers(ndc.to_array().to_vec())),
            (
                "pixel".to_string(),
                Value::Numbers(pixel.to_array().to_vec()),
            ),
        ]);
        let r = check(t, seed, &a);
        assert_eq!(r.first_wrong, Some("p_W"), "seed {seed}: {r:?}");
        let first = report_of(&r, "p_W");
        assert_eq!(first.cells, [false, true, true, true]);
        for id in ["p_V", "p_C", "ndc", "pixel"] {
            let part = report_of(&r, id);
            assert!(part.consistent_with_previous, "seed {seed} {id}: {part:?}");
            assert!(close(part.score, 1.0));
        }
        assert!(close(r.score, r.max - 0.25), "seed {seed}: {r:?}");
        // A mistake on top of a carried error is still named: NDC without the divide of the
        // student's own p_C.
        let mut b = a.clone();
        let undivided = p_c.truncate();
        b.insert("ndc".into(), Value::Numbers(undivided.to_array().to_vec()));
        let pixel = pixel_from_ndc(undivided, s.screen.width, s.screen.height, PixelY::Down);
        b.insert("pixel".into(), Value::Numbers(pixel.to_array().to_vec()));
        let r = check(t, seed, &b);
        let part = report_of(&r, "ndc");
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
/// `cargo test --release -p wvp-core --test core exercise::check_timing -- --ignored --nocapture`.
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
            ("p_W".to_string(), Value::Numbers(p_w.to_array().to_vec())),
            ("p_V".to_string(), Value::Numbers(p_v.to_array().to_vec())),
            ("p_C".to_string(), Value::Numbers(p_c.to_array().to_vec())),
            ("ndc".to_string(), Value::Numbers(ndc.to_array().to_vec())),
            ("pixel".to_string(), Value::Numbers(pixel)),
        ]);
        full(Topic::VertexPipeline, seed, &a);
    }
}

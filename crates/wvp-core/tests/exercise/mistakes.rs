//! Each named mistake, produced from the variant by the mistake itself, is named by its id.

use glam::{DVec3, DVec4};
use wvp_core::euler::EulerAngles;
use wvp_core::exercise::{Answer, Exercise, Key, Mistake, Topic, Value, check, generate, key};
use wvp_core::pipeline::{outside_planes, pixel_from_ndc};
use wvp_core::projection::{DepthRange, parallel, perspective_deg};
use wvp_core::quaternion::Quaternion;
use wvp_core::scene::{PixelY, Projection, Rotation, View};
use wvp_core::transform::{rotation_x, rotation_y, rotation_z, translation};

use crate::rng::Rng;

use super::{SEEDS, cells, close, given, key_mat, mat, numbers, only, q_of, report_of};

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
    expect_named(t, "p_world", Mistake::Transposed, |ex, _| {
        let p = given(ex, "vertex");
        Some(
            cells(mat(&given(ex, "M_W")).transpose())
                .chunks(4)
                .map(|r| r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + r[3])
                .collect(),
        )
    });
    expect_named(t, "p_clip", Mistake::DepthRange, |ex, k| {
        let to01 = wvp_core::projection::zero_to_one_from(DepthRange::NegativeOneToOne);
        let convert = match ex.scene.as_ref()?.camera.depth {
            DepthRange::NegativeOneToOne => to01,
            DepthRange::ZeroToOne => to01.inverse(),
        };
        let v = numbers(k.values.get("p_view"));
        let p = convert * mat(&given(ex, "M_P")) * DVec4::new(v[0], v[1], v[2], v[3]);
        Some(p.to_array().to_vec())
    });
    expect_named(t, "p_view", Mistake::Transposed, |ex, k| {
        let w = numbers(k.values.get("p_world"));
        let p = mat(&given(ex, "M_V")).transpose() * DVec4::new(w[0], w[1], w[2], w[3]);
        Some(p.to_array().to_vec())
    });
    expect_named(t, "p_ndc", Mistake::NoDivide, |_, k| {
        Some(numbers(k.values.get("p_clip"))[..3].to_vec())
    });
    expect_named(t, "p_ndc", Mistake::DepthRange, |ex, k| {
        let mut n = numbers(k.values.get("p_ndc"));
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
        let n = numbers(k.values.get("p_ndc"));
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
        let n = numbers(k.values.get("p_ndc"));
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
        let p = given(&ex, "p_clip");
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

/// Numbers that follow no mistake are wrong and name none; large seeds build variants too.
#[test]
fn arbitrary_numbers_name_no_mistake() {
    let mut rng = Rng::new(2020);
    for topic in Topic::ALL {
        for _ in 0..100 {
            let seed = rng.next_u64();
            let ex = generate(topic, seed);
            assert!(!ex.parts.is_empty(), "{topic:?} seed {seed}");
            let a: Answer = ex
                .parts
                .iter()
                .filter(|p| p.shape.cells() > 0)
                .map(|p| {
                    let v = (0..p.shape.cells())
                        .map(|_| rng.range(-50.0, 50.0))
                        .collect();
                    (p.id.to_string(), Value::Numbers(v))
                })
                .collect();
            let r = check(topic, seed, &a);
            for p in r.parts.iter().filter(|p| p.answered) {
                assert!(!p.right && p.mistakes.is_empty(), "{topic:?} {seed}: {p:?}");
            }
            assert!(close(
                check(topic, seed, &key(topic, seed).answer()).score,
                r.max
            ));
        }
    }
}

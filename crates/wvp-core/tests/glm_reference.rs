//! Compares the core with the real GLM, the library the slides teach.
//!
//! Compiles `tests/glm/reference.cpp` with the system C++ compiler against Debian's
//! `libglm-dev`. When either is missing the test fails and says what to install: it never skips.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

use glam::{DMat3, DMat4, DVec3};
use wvp_core::camera::look_at;
use wvp_core::projection::{DepthRange, parallel, perspective};
use wvp_core::transform::world_matrix_euler;
use wvp_core::{EulerAngles, Quaternion, glm};

/// What the GLM program prints, compiled and run once for all the tests of this file (they run
/// in parallel and would otherwise write the same executable at once).
fn glm_output() -> &'static HashMap<String, Vec<f64>> {
    static OUTPUT: OnceLock<HashMap<String, Vec<f64>>> = OnceLock::new();
    OUTPUT.get_or_init(run_glm)
}

fn run_glm() -> HashMap<String, Vec<f64>> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/glm");
    let src = root.join("reference.cpp");
    let out_dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let exe = out_dir.join("glm_reference");
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "g++".into());
    let status = Command::new(&cxx)
        .args(["-std=c++17", "-O1", "-o"])
        .arg(&exe)
        .arg(&src)
        .output()
        .unwrap_or_else(|e| panic!("cannot run the C++ compiler {cxx:?} ({e}): install it (Debian: apt-get install g++)"));
    assert!(
        status.status.success(),
        "compiling {} failed; is GLM installed (Debian: apt-get install libglm-dev)?\n{}",
        src.display(),
        String::from_utf8_lossy(&status.stderr)
    );
    let run = Command::new(&exe)
        .output()
        .expect("run the GLM reference program");
    assert!(run.status.success());
    String::from_utf8(run.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            let mut it = l.split_whitespace();
            let name = it.next().unwrap().to_string();
            // printf writes NaN as "nan" or "-nan".
            let parse = |v: &str| {
                if v.trim_start_matches('-').eq_ignore_ascii_case("nan") {
                    f64::NAN
                } else {
                    v.parse().unwrap()
                }
            };
            (name, it.map(parse).collect())
        })
        .collect()
}

fn assert_q(name: &str, glm: &[f64], q: Quaternion) {
    let ours = q.to_array();
    assert_eq!(glm.len(), 4, "{name}");
    for (g, o) in glm.iter().zip(ours) {
        assert!((g - o).abs() < 1e-12, "{name}: GLM {glm:?}, ours {ours:?}");
    }
}

fn assert_m(name: &str, glm: &[f64], m: DMat4) {
    let ours: Vec<f64> = wvp_core::pipeline::rows(m).into_iter().flatten().collect();
    assert_eq!(glm.len(), 16, "{name}");
    for (g, o) in glm.iter().zip(&ours) {
        assert!((g - o).abs() < 1e-12, "{name}: GLM {glm:?}, ours {ours:?}");
    }
}

#[test]
fn core_agrees_with_glm() {
    let g = glm_output();
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    assert_q(
        "quat_vec3",
        &g["quat_vec3"],
        glm::quat_from_euler_vec3(e.pitch, e.yaw, e.roll),
    );
    assert_q("quat_course", &g["quat_course"], e.to_quaternion());
    assert_m(
        "mat4_course",
        &g["mat4_course"],
        e.to_quaternion().to_mat4(),
    );
    assert_m(
        "mat4_course vs Euler matrix",
        &g["mat4_course"],
        DMat4::from_mat3(e.to_mat3()),
    );
    let q45 = Quaternion::from_axis_angle(DVec3::Y, 45f64.to_radians()).unwrap();
    for k in ["qe45", "qv45", "qa45"] {
        assert_q(k, &g[k], q45);
    }
    let qb = glm::quat_from_euler_vec3(30f64.to_radians(), 0.0, 0.0);
    assert_q("qp", &g["qp"], qb * q45);
    assert_q(
        "qnn",
        &g["qnn"],
        Quaternion::new(-1.0, 0.0, 2.0, 3.0)
            .try_normalize()
            .unwrap(),
    );
    assert_q(
        "rotate_local",
        &g["rotate_local"],
        glm::rotate(e.to_quaternion(), 6f64.to_radians(), DVec3::Y).unwrap(),
    );
    let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    assert_q("inverse", &g["inverse"], q.try_inverse().unwrap());
    assert_q("conjugate", &g["conjugate"], q.conjugate());
    assert!((g["dot"][0] - q.dot(Quaternion::new(5.0, 6.0, 7.0, 8.0))).abs() < 1e-12);
    assert!((g["length"][0] - q.norm()).abs() < 1e-12);
    let fov = 90f64.to_radians();
    assert_m(
        "perspective_no",
        &g["perspective_no"],
        perspective(fov, 1.25, 0.5, 9.5, DepthRange::NegativeOneToOne).unwrap(),
    );
    assert_m(
        "perspective_zo",
        &g["perspective_zo"],
        perspective(fov, 1.25, 0.5, 9.5, DepthRange::ZeroToOne).unwrap(),
    );
    assert_m(
        "ortho_no",
        &g["ortho_no"],
        parallel(2.0, 1.25, 0.5, 9.5, DepthRange::NegativeOneToOne).unwrap(),
    );
    assert_m(
        "ortho_zo",
        &g["ortho_zo"],
        parallel(2.0, 1.25, 0.5, 9.5, DepthRange::ZeroToOne).unwrap(),
    );
    let la = look_at(
        DVec3::new(0.0, 3.0, 0.0),
        DVec3::new(3.0, -1.0, -5.0),
        DVec3::Y,
    )
    .unwrap();
    assert_m("look_at", &g["look_at"], la.view_from_world);
    assert_m(
        "world",
        &g["world"],
        world_matrix_euler(
            DVec3::new(3.0, -1.0, -5.0),
            EulerAngles::from_degrees(120.0, 45.0, 0.0),
            DVec3::ONE,
        ),
    );
}

fn quat(g: &[f64]) -> Quaternion {
    Quaternion::new(g[0], g[1], g[2], g[3])
}

fn q_diff(a: Quaternion, b: Quaternion) -> f64 {
    a.sum(-b)
        .to_array()
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()))
}

#[test]
fn glm_rotate_and_angle_axis_normalize_as_glm_does() {
    let g = glm_output();
    // GLM's own course quaternion, so both sides start from the same bits.
    let qc = quat(&g["quat_course"]);
    let angle = 50f64.to_radians();
    let dir = DVec3::new(0.48, 0.6, 0.64);
    for (name, len, glm_normalizes) in [
        ("1.0005", 1.0005, false),
        ("0.9995", 0.9995, false),
        ("1.002", 1.002, true),
    ] {
        let axis = dir * len;
        let glm_rotate = quat(&g[&format!("rotate_len_{name}")]);
        let ours = glm::rotate(qc, angle, axis).unwrap();
        assert!(
            q_diff(ours, glm_rotate) <= 1e-15,
            "rotate, |axis| = {name}: GLM {glm_rotate:.17}, ours {ours:.17}"
        );
        // Always normalizing (the course's definition) agrees only where GLM normalizes too.
        let normalized = qc * Quaternion::from_axis_angle(axis, angle).unwrap();
        if glm_normalizes {
            assert!(q_diff(normalized, glm_rotate) <= 1e-15, "{name}");
        } else {
            assert!(q_diff(normalized, glm_rotate) > 1e-5, "{name}");
            assert!((glm_rotate.norm() - 1.0).abs() > 1e-5, "{name}");
        }
        let glm_angle_axis = quat(&g[&format!("angle_axis_len_{name}")]);
        let ours = glm::angle_axis(angle, axis).unwrap();
        assert!(
            q_diff(ours, glm_angle_axis) <= 1e-15,
            "angleAxis, |axis| = {name}"
        );
        assert!(
            (ours.norm() - 1.0).abs() > 1e-5,
            "angleAxis never normalizes"
        );
    }
    // The zero axis: GLM's rotate computes 0 · (1/0) = NaN; ours says why instead.
    assert!(g["rotate_len_0"].iter().all(|v| v.is_nan()));
    assert_eq!(
        glm::rotate(qc, angle, DVec3::ZERO),
        Err(wvp_core::MathError::ZeroAxis)
    );
    // angleAxis with the zero axis is finite in GLM: cos(angle/2) + 0.
    let glm_zero = quat(&g["angle_axis_len_0"]);
    assert!(q_diff(glm::angle_axis(angle, DVec3::ZERO).unwrap(), glm_zero) <= 1e-15);
}

#[test]
fn euler_extraction_agrees_with_glm_near_the_lock() {
    let g = glm_output();
    for name in ["89.999", "89.9999999", "-89.9999999"] {
        let r = &g[&format!("euler_yxz_{name}")];
        let row = |i: usize| DVec3::new(r[4 * i], r[4 * i + 1], r[4 * i + 2]);
        let m = DMat3::from_cols(row(0), row(1), row(2)).transpose();
        let [gy, gp, gr] = g[&format!("extract_yxz_{name}")][..] else {
            panic!("extract_yxz_{name}")
        };
        let ours = wvp_core::euler::extract_course_order(m).unwrap().primary();
        for (what, a, b) in [
            ("yaw", ours.yaw, gy),
            ("pitch", ours.pitch, gp),
            ("roll", ours.roll, gr),
        ] {
            assert!((a - b).abs() <= 1e-12, "{name}°: {what} GLM {b}, ours {a}");
        }
        let err = (ours.to_mat3() - m)
            .to_cols_array()
            .iter()
            .fold(0.0_f64, |acc, v| acc.max(v.abs()));
        assert!(err <= 1e-12, "{name}°: rebuilt matrix off by {err:e}");
    }
}

//! Compares the core with the real GLM, the library the slides teach.
//!
//! Compiles `tests/glm/reference.cpp` with the system C++ compiler against Debian's
//! `libglm-dev`. When either is missing the test fails and says what to install: it never skips.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;

use glam::{DMat4, DVec3};
use wvp_core::camera::look_at;
use wvp_core::projection::{DepthRange, parallel, perspective};
use wvp_core::transform::world_matrix_euler;
use wvp_core::{EulerAngles, Quaternion, glm};

fn glm_output() -> HashMap<String, Vec<f64>> {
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
            (name, it.map(|v| v.parse().unwrap()).collect())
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

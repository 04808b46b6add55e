//! "Copy as GLM code" gives code that GLM reads as the very matrix shown: every matrix of the
//! starship is pasted into a C++ program, compiled against Debian's `libglm-dev` and printed
//! back. When g++ or GLM is missing the test fails and says what to install: it never skips.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::Command;

use wvp_app::format::copy_glm;
use wvp_core::Scene;

#[test]
fn glm_reads_the_copied_code_as_the_matrix() {
    let t = wvp_core::trace(&Scene::starship()).unwrap();
    let mut program = String::from("#include <cstdio>\n#include <glm/glm.hpp>\nint main() {\n");
    let matrices = t.matrices.all();
    for m in &matrices {
        let code = copy_glm(m.name, m.symbol, &m.rows());
        let ident: String = m
            .symbol
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        // Rows as printed: GLM indexes m[column][row].
        let _ = writeln!(
            program,
            "  {{\n{code}\n    std::printf(\"{}\");\n    for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) std::printf(\" %.9g\", {ident}[c][r]);\n    std::printf(\"\\n\");\n  }}",
            m.key
        );
    }
    program.push_str("  return 0;\n}\n");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let src = dir.join("glm_copy.cpp");
    let exe = dir.join("glm_copy");
    std::fs::write(&src, &program).unwrap();
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "g++".into());
    let out = Command::new(&cxx)
        .args(["-std=c++17", "-o"])
        .arg(&exe)
        .arg(&src)
        .output()
        .unwrap_or_else(|e| {
            panic!("cannot run {cxx:?} ({e}): install it (Debian: apt-get install g++)")
        });
    assert!(
        out.status.success(),
        "the copied code does not compile with GLM (Debian: apt-get install libglm-dev):\n{}\n{program}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&exe).output().unwrap();
    let text = String::from_utf8(run.stdout).unwrap();
    let mut seen = 0;
    for line in text.lines() {
        let mut parts = line.split_whitespace();
        let key = parts.next().unwrap();
        let values: Vec<f64> = parts.map(|v| v.parse().unwrap()).collect();
        let m = t
            .matrices
            .get(wvp_core::pipeline::MatrixKey::from_key(key).unwrap())
            .unwrap();
        let ours: Vec<f64> = m.rows().into_iter().flatten().collect();
        assert_eq!(values.len(), 16, "{key}");
        for (g, o) in values.iter().zip(&ours) {
            // glm::mat4 holds floats.
            assert!(
                (g - o).abs() <= 1e-6 * o.abs().max(1.0),
                "{key}: GLM {values:?}, shown {ours:?}"
            );
        }
        seen += 1;
    }
    assert_eq!(seen, matrices.len());
}

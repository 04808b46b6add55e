//! The `wvp` binary, run as a user would: exit codes, stdout and stderr.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use serde_json::Value;

#[path = "../support/mod.rs"]
mod support;

mod scenes;
mod streams;
mod trace;
mod usage;

use support::{Output, wvp_with};

fn wvp(args: &[&str]) -> Output {
    wvp_with(args, None)
}

fn ok(args: &[&str]) -> String {
    let out = wvp(args);
    assert_eq!(out.code, 0, "wvp {args:?} failed: {}", out.stderr);
    assert!(out.stderr.is_empty(), "wvp {args:?} wrote {}", out.stderr);
    out.stdout
}

/// A file under the test target's temporary directory, removed when dropped.
struct TempFile(PathBuf);

impl std::ops::Deref for TempFile {
    type Target = PathBuf;
    fn deref(&self) -> &PathBuf {
        &self.0
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// A fresh file under the test target's temporary directory.
fn temp_file(contents: &[u8]) -> TempFile {
    static N: AtomicUsize = AtomicUsize::new(0);
    let n = N.fetch_add(1, Ordering::Relaxed);
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("wvp-cli-{}-{n}.json", std::process::id()));
    std::fs::write(&path, contents).unwrap();
    TempFile(path)
}

fn starship_json() -> Value {
    serde_json::from_str(&ok(&["scene"])).unwrap()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"))
}

fn json_trace(args: &[&str]) -> Value {
    let mut all = vec!["trace", "--format", "json"];
    all.extend_from_slice(args);
    serde_json::from_str(&ok(&all)).unwrap()
}

fn vertex<'a>(trace: &'a Value, name: &str) -> &'a Value {
    trace["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["name"] == name)
        .unwrap_or_else(|| panic!("no vertex {name}"))
}

fn assert_vec(v: &Value, expected: &[f64], tol: f64) {
    let got: Vec<f64> = v.as_array().unwrap().iter().map(num).collect();
    assert_eq!(got.len(), expected.len(), "{v}");
    for (g, e) in got.iter().zip(expected) {
        assert!(close(*g, *e, tol), "{got:?} vs {expected:?}");
    }
}

// Shared by the tests of refused scenes.

/// Runs `wvp trace` on `scene` (from a file) and returns stderr, asserting exit code 2.
fn rejected(scene: &[u8]) -> String {
    let file = temp_file(scene);
    let out = wvp(&["trace", "--scene", file.to_str().unwrap()]);
    assert_eq!(out.code, 2, "accepted: {}", String::from_utf8_lossy(scene));
    assert!(out.stdout.is_empty());
    assert!(
        out.stderr.contains(file.to_str().unwrap()),
        "the message names the file: {}",
        out.stderr
    );
    assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
    out.stderr
}

fn rejected_json(scene: &Value) -> String {
    rejected(serde_json::to_string_pretty(scene).unwrap().as_bytes())
}

fn assert_names(stderr: &str, parts: &[&str]) {
    for p in parts {
        assert!(stderr.contains(p), "{p:?} not in {stderr:?}");
    }
}

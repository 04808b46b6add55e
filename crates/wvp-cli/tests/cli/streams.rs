//! Input that is not a plain scene file (a byte order mark, too large, /dev/zero, a FIFO) and
//! output into a closed pipe.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::*;

#[test]
fn a_byte_order_mark_is_accepted() {
    let mut text = "\u{feff}".to_string();
    text.push_str(&ok(&["scene"]));
    let file = temp_file(text.as_bytes());
    assert_eq!(
        ok(&[
            "trace",
            "--scene",
            file.to_str().unwrap(),
            "--format",
            "json"
        ]),
        ok(&["trace", "--format", "json"])
    );
    let piped = wvp_with(&["trace", "--scene", "-"], Some(text.as_bytes()));
    assert_eq!(piped.code, 0, "{}", piped.stderr);
    assert_eq!(piped.stdout, ok(&["trace"]));
    // Positions in messages still count from the text after the mark.
    let e = rejected("\u{feff}{\"model\": 1}".as_bytes());
    assert_names(
        &e,
        &[
            "model: expected an object, found the number 1",
            "line 1 column 11",
        ],
    );
    // A UTF-16 file (PowerShell's `>`) is named as such.
    assert_names(&rejected(b"\xff\xfe{\x00"), &["UTF-16", "save it as UTF-8"]);
}

/// `wvp` with `stdin`, killed and failed when it runs longer than `seconds`: a read that blocks
/// must fail the test, not hang it.
fn wvp_within(seconds: u64, args: &[&str], stdin: Stdio) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_wvp"))
        .args(args)
        .stdin(stdin)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the wvp binary starts");
    let mut stdout = child.stdout.take().unwrap();
    let mut stderr = child.stderr.take().unwrap();
    let out = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut stdout, &mut s).unwrap();
        s
    });
    let err = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut stderr, &mut s).unwrap();
        s
    });
    let deadline = Instant::now() + Duration::from_secs(seconds);
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("wvp {args:?} still ran after {seconds} s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        code: status.code().expect("wvp exits, not killed by a signal"),
        stdout: out.join().unwrap(),
        stderr: err.join().unwrap(),
    }
}

#[test]
fn a_scene_over_the_size_limit_is_refused() {
    // Sparse: no disk space, and wvp must refuse it from its size without reading it.
    let file = temp_file(b"");
    std::fs::File::options()
        .write(true)
        .open(&*file)
        .unwrap()
        .set_len((256 << 20) + 1)
        .unwrap();
    let out = wvp_within(
        10,
        &["trace", "--scene", file.to_str().unwrap()],
        Stdio::null(),
    );
    assert_eq!(out.code, 2);
    assert_names(
        &out.stderr,
        &[
            file.to_str().unwrap(),
            "larger than 256 MiB (268435457 bytes)",
        ],
    );
}

#[test]
fn dev_zero_is_refused_as_a_file_and_cut_off_on_stdin() {
    let out = wvp_within(10, &["trace", "--scene", "/dev/zero"], Stdio::null());
    assert_eq!(out.code, 2);
    assert_names(
        &out.stderr,
        &["/dev/zero: not a regular file but a device", "--scene -"],
    );
    let zero = std::fs::File::open("/dev/zero").unwrap();
    let out = wvp_within(30, &["trace", "--scene", "-"], Stdio::from(zero));
    assert_eq!(out.code, 2);
    assert_names(&out.stderr, &["<stdin>: the scene is larger than 256 MiB"]);
}

#[test]
fn a_fifo_is_refused_without_waiting_for_a_writer() {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("wvp-cli-{}-fifo", std::process::id()));
    let _ = std::fs::remove_file(&path);
    let made = Command::new("mkfifo").arg(&path).status().unwrap();
    assert!(made.success(), "mkfifo {}", path.display());
    let fifo = TempFile(path);
    // Nobody ever writes: opening it for reading would block for good.
    let out = wvp_within(
        10,
        &["trace", "--scene", fifo.to_str().unwrap()],
        Stdio::null(),
    );
    assert_eq!(out.code, 2);
    assert_names(&out.stderr, &["named pipe (FIFO)", "--scene -"]);
}

#[test]
fn a_closed_pipe_is_not_an_error() {
    // Enough vertices that the output overflows any pipe buffer, so the write meets the closed
    // reader.
    let mut s = starship_json();
    let vertices: Vec<Value> = (0..4000)
        .map(|i| serde_json::json!({"name": format!("V{i}"), "position": [0.0, 0.0, -2.0]}))
        .collect();
    s["model"]["vertices"] = vertices.into();
    s["model"]["edges"] = serde_json::json!([]);
    let file = temp_file(serde_json::to_string(&s).unwrap().as_bytes());
    let mut child = Command::new(env!("CARGO_BIN_EXE_wvp"))
        .args(["trace", "--scene", file.to_str().unwrap()])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
}

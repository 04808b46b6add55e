//! Build tasks that run on the host, as `cargo run -p xtask -- TASK ...`:
//!
//! - `bindgen [--keep-names] IN.wasm OUT_DIR` does what `wasm-bindgen IN.wasm --out-dir OUT_DIR
//!   --target web --no-typescript --remove-name-section --remove-producers-section` does, with
//!   wasm-bindgen's own library (`wasm-bindgen-cli-support`). The function names are a tenth of
//!   the gzipped download and only a profiler shows them: `--keep-names` keeps them for one.
//!
//! The library is a dependency of this workspace, so Cargo.lock pins it next to the `wasm-bindgen`
//! that `wvp-web` links: nothing is `cargo install`ed, and the two cannot drift apart unnoticed
//! (the test below fails when the lock file lists different versions). This crate is a host tool:
//! nothing in the explorer depends on it (`scripts/test.sh` checks), so it never enters the wasm
//! build.

use std::ffi::OsString;
use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "usage: xtask bindgen [--keep-names] IN.wasm OUT_DIR";

fn main() -> ExitCode {
    let args: Vec<OsString> = std::env::args_os().skip(1).collect();
    let (keep_names, rest) = match args.as_slice() {
        [task, flag, rest @ ..] if task == "bindgen" && flag == "--keep-names" => (true, rest),
        [task, rest @ ..] if task == "bindgen" => (false, rest),
        _ => (false, &[][..]),
    };
    match rest {
        [input, out_dir] => {
            match bindgen(PathBuf::from(input), PathBuf::from(out_dir), keep_names) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("xtask bindgen: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        _ => {
            eprintln!("{USAGE}");
            ExitCode::from(2)
        }
    }
}

/// Writes `OUT_DIR/<stem>.js` and `OUT_DIR/<stem>_bg.wasm` for an ES-module page, without the
/// name and producers sections unless `keep_names`.
///
/// # Errors
/// The library's error with its causes, e.g. when the module was built against a different
/// wasm-bindgen schema (the message names both versions).
fn bindgen(input: PathBuf, out_dir: PathBuf, keep_names: bool) -> Result<(), String> {
    let mut bindgen = wasm_bindgen_cli_support::Bindgen::new();
    // The CLI's defaults where the library's differ: without the default module path the page's
    // `init()` has no URL to fetch the .wasm from; the CLI also ignores WASM_BINDGEN_EXTERNREF
    // (reference types are detected from the module's target features either way).
    #[allow(deprecated)]
    bindgen
        .input_path(input)
        .typescript(false)
        .omit_default_module_path(false)
        .reference_types(false);
    bindgen
        .remove_name_section(!keep_names)
        .remove_producers_section(!keep_names)
        .web(true)
        .and_then(|b| b.generate(out_dir))
        // The library's errors are anyhow's, which `{:#}` prints with their causes.
        .map_err(|e| format!("{e:#}"))
}

#[cfg(test)]
mod tests {
    /// The only version of `name` in a Cargo.lock, or why there is not exactly one.
    fn locked_version(lock: &str, name: &str) -> Result<String, String> {
        let wanted = format!("name = \"{name}\"");
        let versions: Vec<&str> = lock
            .split("[[package]]")
            .filter(|package| package.lines().any(|line| line.trim() == wanted))
            .filter_map(|package| {
                package
                    .lines()
                    .find_map(|line| line.trim().strip_prefix("version = "))
                    .map(|v| v.trim_matches('"'))
            })
            .collect();
        match versions.as_slice() {
            [version] => Ok((*version).to_owned()),
            [] => Err(format!("Cargo.lock has no {name}")),
            _ => Err(format!(
                "Cargo.lock has several {name}: {}",
                versions.join(", ")
            )),
        }
    }

    /// Ok when the bindgen library is locked at exactly the wasm-bindgen the web crate links.
    fn check_bindgen_matches(lock: &str) -> Result<String, String> {
        let linked = locked_version(lock, "wasm-bindgen")?;
        let bindgen = locked_version(lock, "wasm-bindgen-cli-support")?;
        if linked == bindgen {
            Ok(linked)
        } else {
            Err(format!(
                "Cargo.lock pins wasm-bindgen {linked} but wasm-bindgen-cli-support {bindgen}: \
                 set both to the same =version in the workspace Cargo.toml"
            ))
        }
    }

    #[test]
    fn bindgen_library_is_the_locked_wasm_bindgen() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../Cargo.lock");
        let lock = std::fs::read_to_string(path).unwrap();
        let version = check_bindgen_matches(&lock).unwrap_or_else(|e| panic!("{e}"));
        // The workspace pins it; a bare "0.2" here would mean the lock was not read right.
        assert_eq!(version.split('.').count(), 3, "{version}");
    }

    const LOCK: &str = r#"
version = 4

[[package]]
name = "wasm-bindgen"
version = "0.2.130"
source = "registry+https://github.com/rust-lang/crates.io-index"
dependencies = [
 "wasm-bindgen-shared",
]

[[package]]
name = "wasm-bindgen-cli-support"
version = "VERSION"
source = "registry+https://github.com/rust-lang/crates.io-index"
dependencies = [
 "wasm-bindgen",
]
"#;

    #[test]
    fn a_matching_lock_passes() {
        assert_eq!(
            check_bindgen_matches(&LOCK.replace("VERSION", "0.2.130")),
            Ok("0.2.130".to_owned())
        );
    }

    #[test]
    fn a_different_bindgen_version_fails_and_names_both() {
        let err = check_bindgen_matches(&LOCK.replace("VERSION", "0.2.129")).unwrap_err();
        assert!(err.contains("wasm-bindgen 0.2.130"), "{err}");
        assert!(err.contains("wasm-bindgen-cli-support 0.2.129"), "{err}");
    }

    #[test]
    fn a_missing_or_doubled_package_fails() {
        let missing = LOCK.replace("wasm-bindgen-cli-support", "something-else");
        assert_eq!(
            check_bindgen_matches(&missing),
            Err("Cargo.lock has no wasm-bindgen-cli-support".to_owned())
        );
        let doubled = format!(
            "{}\n[[package]]\nname = \"wasm-bindgen\"\nversion = \"0.2.129\"\n",
            LOCK.replace("VERSION", "0.2.130")
        );
        assert_eq!(
            check_bindgen_matches(&doubled),
            Err("Cargo.lock has several wasm-bindgen: 0.2.130, 0.2.129".to_owned())
        );
    }
}

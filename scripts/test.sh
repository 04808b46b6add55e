#!/usr/bin/env bash
# Everything CI checks, in the order CI runs it: setup, formatting, lints (native and wasm), the
# dependency direction, the native tests, the web build and the browser test.
# Exits non-zero at the first failure, after a summary of each step's time.
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$REPO_ROOT"

# --- Steps ---------------------------------------------------------------------------------------

# The crates that build for the browser; wvp-app without its native window.
WASM_CRATES=(-p wvp-core -p wvp-render -p wvp-app -p wvp-web -p egui-a11y-dom)

# Native lints without a second build of the dependency tree: clippy's driver compiles the
# workspace's own crates (RUSTC_WORKSPACE_WRAPPER, as `cargo clippy` does, but in build mode), and
# plain rustc the dependencies, so the one dev build serves both the lints and the tests. `cargo
# clippy` would check every dependency again (118 s of a cold run on 2 cores). The driver turns
# MIR optimisations off for what it compiles; that is harmless for the tests, but the page is
# built without it (scripts/build-web.sh), so clippy_wasm stays a check.
#   with_lints COMMAND...
with_lints() {
    local driver
    driver="$(rustc --print sysroot)/bin/clippy-driver"
    [[ -x "$driver" ]] || die "no clippy-driver in the toolchain: run scripts/setup.sh"
    RUSTC_WORKSPACE_WRAPPER="$driver" CLIPPY_ARGS="-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__" "$@"
}

# Every target clippy --all-targets would lint (benches and examples too), built for the tests.
# The xtask apart, as in native_tests: the same package selections give the same features.
build_native() {
    with_lints cargo build --workspace --exclude xtask --all-targets
    with_lints cargo build -p xtask --all-targets
}

clippy_wasm() {
    cargo clippy --target "$WASM_TARGET" "${WASM_CRATES[@]}" --no-default-features -- -D warnings
}

# Fails when the normal or build dependencies (any target) of what `cargo tree ARGS...` selects
# include a crate matching PATTERN; WHO names the selection in messages.
#   forbid_deps WHO PATTERN ARGS...
forbid_deps() {
    local who="$1" pattern="$2" tree found
    shift 2
    tree="$(cargo tree "$@" -e normal,build --target all --prefix none)"
    found="$(awk '{ print $1 }' <<<"$tree" | grep -E "^($pattern)\$" | sort -u || true)"
    if [[ -n "$found" ]]; then
        printf '%s must not depend on: %s\n' "$who" "$(tr '\n' ' ' <<<"$found")" >&2
        cargo tree "$@" -e normal,build --target all -i "$(head -n1 <<<"$found")" >&2 || true
        return 1
    fi
    printf '%s: no %s\n' "$who" "$pattern"
}

dependency_direction() {
    # The core is the course's mathematics: no UI, no GPU, no browser.
    forbid_deps wvp-core 'egui.*|eframe|wgpu.*|naga|wasm-bindgen.*|web-sys|js-sys' -p wvp-core
    # The renderer knows wgpu, not the UI toolkit.
    forbid_deps wvp-render 'egui.*|eframe' -p wvp-render
    # The bindgen tool is for the host: nothing the explorer builds, for the browser or natively,
    # pulls it (or wasm-bindgen's toolchain) in.
    forbid_deps "every crate but xtask" 'xtask|wasm-bindgen-cli-support|walrus' --workspace --exclude xtask
    # It needs nothing of the explorer either, so building it never waits for the explorer.
    forbid_deps xtask 'wvp-.*' -p xtask
    # The screen reader layer serves any egui web app: it knows nothing of the explorer.
    forbid_deps egui-a11y-dom 'wvp-.*' -p egui-a11y-dom
}

native_tests() {
    # Mesa writes shader caches and complains without a runtime directory.
    if [[ -z "${XDG_RUNTIME_DIR:-}" || ! -d "$XDG_RUNTIME_DIR" ]]; then
        export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/wvp-runtime-$EUID"
        mkdir -p "$XDG_RUNTIME_DIR"
        chmod 700 "$XDG_RUNTIME_DIR"
    fi
    # Image snapshots differ between adapters (GL vs Vulkan, one GPU vs another), so every run
    # renders on the same one: Vulkan (WGPU_BACKEND, read by egui-wgpu and by wgpu's from_env
    # helpers), on Mesa's lavapipe only (the loader sees no other driver), which needs no GPU.
    local icds=(/usr/share/vulkan/icd.d/lvp_icd.*.json) icd
    icd="${icds[0]}"
    [[ -f "$icd" ]] || die "no lavapipe Vulkan driver (lvp_icd.*.json): run scripts/setup.sh"
    export WGPU_BACKEND=vulkan VK_DRIVER_FILES="$icd" VK_ICD_FILENAMES="$icd"
    printf 'wgpu backend %s, Vulkan driver %s\n' "$WGPU_BACKEND" "$icd"
    # The same wrapper and flags as build_native, so nothing is compiled again.
    with_lints cargo test --workspace --exclude xtask
    # Alone, so that its dependencies get the features `cargo build -p xtask` gives them and
    # scripts/build-web.sh reuses them (with the workspace, log, syn, bitflags, ... get more).
    with_lints cargo test -p xtask
}

browser_test() {
    # scorm.test.mjs answers the real page with keys from the wvp binary that cargo test built.
    (cd tests/browser && node --test --test-reporter=tap explorer.test.mjs scorm.test.mjs layer.test.mjs pointer.test.mjs a11y.test.mjs)
}

# --- Runner --------------------------------------------------------------------------------------

summary=()
started_all=$SECONDS
current_step=""

# On exit, also after a failure (set -e): each step's time, and which step failed.
print_summary() {
    local status=$?
    if [[ -n "$current_step" ]]; then
        summary+=("$(printf '%-22s %8d  FAILED' "$current_step" "$((SECONDS - current_start))")")
    fi
    if ((${#summary[@]} > 0)); then
        printf '\n%-22s %8s\n' "step" "seconds" >&2
        printf '%s\n' "${summary[@]}" >&2
        printf '%-22s %8d\n' "total" "$((SECONDS - started_all))" >&2
    fi
    if ((status == 0)); then
        log "All checks passed"
    else
        log "FAILED (exit $status)"
    fi
}
trap print_summary EXIT

# Runs a step as a plain command, so that set -e applies inside the functions it calls.
step() {
    current_step="$1"
    current_start=$SECONDS
    shift
    log "$current_step"
    "$@"
    summary+=("$(printf '%-22s %8d' "$current_step" "$((SECONDS - current_start))")")
    current_step=""
}

step "setup" bash scripts/setup.sh
step "fmt" cargo fmt --all -- --check
step "build native, lints" build_native
step "clippy wasm" clippy_wasm
step "dependency direction" dependency_direction
step "cargo test" native_tests
step "build web" bash scripts/build-web.sh --scorm
step "browser test" browser_test

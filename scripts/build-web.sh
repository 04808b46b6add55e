#!/usr/bin/env bash
# Builds the web page into dist/: dist/index.html, dist/web/, dist/pkg/wvp_web{.js,_bg.wasm}.
# Needs what `scripts/setup.sh --web` installs; wasm-bindgen runs as a library (crates/xtask).
# With --single-file it also writes dist/wvp-explorer.html (scripts/single-file.sh); with --scorm
# that page and dist/wvp-explorer-scorm12.zip, a SCORM 1.2 package of it with the default
# assignment (scripts/scorm-package.sh, which packages other assignments without a build); with
# --keep-names the wasm keeps its function names (for a CPU profile; about 220 kB more gzip).
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$REPO_ROOT"

single_file=false
scorm=false
bindgen_flags=()
for arg in "$@"; do
    case "$arg" in
        --single-file) single_file=true ;;
        --scorm) single_file=true scorm=true ;;
        --keep-names) bindgen_flags+=(--keep-names) ;;
        *) die "unknown argument '$arg' (usage: scripts/build-web.sh [--single-file] [--scorm] [--keep-names])" ;;
    esac
done

# The bindgen tool (crates/xtask) is a host build in the dev profile, so it locks target/debug
# while the wasm build locks target/release and target/wasm32-*/release: the two cargo runs go
# side by side. Niced, the xtask takes mostly the CPU that the wasm build leaves idle (its
# single-threaded LTO at the end), so it does not delay the page. In scripts/test.sh,
# `cargo test -p xtask` has built its dependencies already.
log "Building the bindgen tool (crates/xtask, host) beside the wasm build"
nice -n 10 cargo build -p xtask &
xtask_build=$!
log "Building wvp-web (the web profile: release, the page's code for size; $WASM_TARGET)"
if ! cargo build --profile web -p wvp-web --target "$WASM_TARGET"; then
    wait "$xtask_build" || true
    die "the wasm build failed"
fi
wait "$xtask_build" || die "building crates/xtask failed"
version="$(check_bindgen_version)"

log "Generating the JavaScript bindings (wasm-bindgen $version, as a library)"
rm -rf "$DIST_DIR/pkg" "$DIST_DIR/web" "$DIST_DIR/index.html" "$DIST_DIR/wvp-explorer.html" \
    "$DIST_DIR/wvp-explorer-scorm12.zip"
mkdir -p "$DIST_DIR"
"$CARGO_TARGET_DIR/debug/xtask" bindgen "${bindgen_flags[@]}" "$CARGO_TARGET_DIR/$WASM_TARGET/web/wvp_web.wasm" \
    "$DIST_DIR/pkg"
# No wasm-opt: Debian's binaryen (108) produces a module that Chromium rejects, and npm's takes
# minutes for about 10 % after compression (see shared/TOOLCHAIN.md).

cp index.html "$DIST_DIR/"
cp -r web "$DIST_DIR/web"

wasm="$DIST_DIR/pkg/wvp_web_bg.wasm"
js="$DIST_DIR/pkg/wvp_web.js"
read -r wasm_raw wasm_gz < <(sizes_of "$wasm")
read -r js_raw js_gz < <(sizes_of "$js")
printf '%-22s %12s %12s\n' "" "raw bytes" "gzip bytes" \
    "pkg/wvp_web_bg.wasm" "$wasm_raw" "$wasm_gz" \
    "pkg/wvp_web.js" "$js_raw" "$js_gz" \
    "total" "$((wasm_raw + js_raw))" "$((wasm_gz + js_gz))"
log "Built $DIST_DIR ($(mb $((wasm_gz + js_gz))) gzip)"
if [[ "$single_file" == true ]]; then
    bash "$REPO_ROOT/scripts/single-file.sh"
fi
if [[ "$scorm" == true ]]; then
    bash "$REPO_ROOT/scripts/scorm-package.sh"
fi

#!/usr/bin/env bash
# Builds the web page into dist/: dist/index.html, dist/web/, dist/pkg/wvp_web{.js,_bg.wasm}.
# Needs what `scripts/setup.sh --web` installs.
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$REPO_ROOT"

want="$(wasm_bindgen_lock_version)"
have="$(wasm_bindgen_installed_version)"
[[ "$have" == "$want" ]] ||
    die "wasm-bindgen ${have:-is not installed}, Cargo.lock wants $want: run scripts/setup.sh --web"

log "Building wvp-web (release, $WASM_TARGET)"
cargo build --release -p wvp-web --target "$WASM_TARGET"

log "Generating the JavaScript bindings"
rm -rf "$DIST_DIR/pkg" "$DIST_DIR/web" "$DIST_DIR/index.html"
mkdir -p "$DIST_DIR"
wasm-bindgen "$CARGO_TARGET_DIR/$WASM_TARGET/release/wvp_web.wasm" \
    --out-dir "$DIST_DIR/pkg" --target web --no-typescript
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

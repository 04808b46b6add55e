# Shared by the scripts in this folder; source it, do not run it.
# shellcheck shell=bash

# The repository root, whatever the caller's working directory.
REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export REPO_ROOT

# Build outputs live outside the clone: several clones (and CI on this machine) share one warm
# cache, and a 2.6 GB target/ inside the clone would slow down every copy of the working tree.
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/wvp-explorer/target}"

# `cargo install` puts wasm-bindgen here; CI shells do not always have it on PATH.
if [[ -d "$HOME/.cargo/bin" && ":$PATH:" != *":$HOME/.cargo/bin:"* ]]; then
    export PATH="$HOME/.cargo/bin:$PATH"
fi

# Used by the scripts that source this file.
# shellcheck disable=SC2034
WASM_TARGET=wasm32-unknown-unknown
# shellcheck disable=SC2034
DIST_DIR="$REPO_ROOT/dist"

log() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }
die() { printf 'error: %s\n' "$*" >&2; exit 1; }

# The wasm-bindgen version in Cargo.lock: the CLI must match the library exactly.
wasm_bindgen_lock_version() {
    local version
    version="$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' \
        "$REPO_ROOT/Cargo.lock")"
    [[ -n "$version" ]] || die "no wasm-bindgen in $REPO_ROOT/Cargo.lock"
    printf '%s\n' "$version"
}

# `wasm-bindgen --version` prints "wasm-bindgen 0.2.130"; empty when it is not installed.
wasm_bindgen_installed_version() {
    if command -v wasm-bindgen >/dev/null 2>&1; then
        wasm-bindgen --version 2>/dev/null | awk '{ print $2 }'
    fi
}

# Bytes of a file, raw and gzip -9, as "raw gzip".
sizes_of() {
    printf '%s %s\n' "$(wc -c <"$1")" "$(gzip -9 -c "$1" | wc -c)"
}

# Bytes as megabytes with two decimals (1 MB = 10^6 bytes).
mb() {
    awk -v b="$1" 'BEGIN { printf "%.2f MB", b / 1e6 }'
}

# Shared by the scripts in this folder; source it, do not run it.
# shellcheck shell=bash

# The repository root, whatever the caller's working directory.
REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export REPO_ROOT

# Build outputs live outside the clone: several clones (and CI on this machine) share one warm
# cache, and a 2.6 GB target/ inside the clone would slow down every copy of the working tree.
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/wvp-explorer/target}"

# rustup puts cargo here; CI shells do not always have it on PATH.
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

# The version of package $1 in Cargo.lock; fails unless there is exactly one.
locked_version() {
    local versions
    versions="$(awk -v name="$1" '
        $0 == "name = \"" name "\"" { getline; gsub(/version = |"/, ""); print }' \
        "$REPO_ROOT/Cargo.lock")"
    [[ -n "$versions" ]] || die "no $1 in $REPO_ROOT/Cargo.lock"
    [[ "$versions" != *$'\n'* ]] || die "several $1 in Cargo.lock: $(tr '\n' ' ' <<<"$versions")"
    printf '%s\n' "$versions"
}

# The bindgen step (crates/xtask, wasm-bindgen-cli-support) must be the exact wasm-bindgen that
# wvp-web links; prints that version. The xtask's tests check the same in `cargo test`.
check_bindgen_version() {
    local linked bindgen
    linked="$(locked_version wasm-bindgen)"
    bindgen="$(locked_version wasm-bindgen-cli-support)"
    [[ "$linked" == "$bindgen" ]] ||
        die "Cargo.lock pins wasm-bindgen $linked but wasm-bindgen-cli-support $bindgen" \
            "(crates/xtask): give both the same =version in the workspace Cargo.toml"
    printf '%s\n' "$linked"
}

# Bytes of a file, raw and gzip -9, as "raw gzip".
sizes_of() {
    printf '%s %s\n' "$(wc -c <"$1")" "$(gzip -9 -c "$1" | wc -c)"
}

# Bytes as megabytes with two decimals (1 MB = 10^6 bytes).
mb() {
    awk -v b="$1" 'BEGIN { printf "%.2f MB", b / 1e6 }'
}

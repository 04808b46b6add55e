#!/usr/bin/env bash
# Installs what building and testing the explorer needs, on a fresh Debian 12 machine.
# Idempotent: installs only what is missing, and runs `apt-get update` at most once.
#
#   scripts/setup.sh          everything: the web build, native tests, the browser test
#   scripts/setup.sh --web    only the web build and the static server (what serve.sh needs)
#
# System packages need root (or sudo). Rust itself is not installed here: get rustup from
# https://rustup.rs first; rust-toolchain.toml then selects the pinned toolchain.
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

web_only=false
case "${1:-}" in
    "") ;;
    --web) web_only=true ;;
    *) die "usage: $0 [--web]" ;;
esac

if ! command -v rustup >/dev/null 2>&1 || ! command -v cargo >/dev/null 2>&1; then
    die "cargo and rustup are missing: install Rust from https://rustup.rs, then run $0 again"
fi

# --- Debian packages -----------------------------------------------------------------------------

# A C compiler links the build scripts; python3 serves dist/ and writes the SCORM zip; xmllint
# (libxml2-utils) checks its imsmanifest.xml.
packages=(g++ python3 libxml2-utils)
if ! $web_only; then
    # chromium runs the browser test. Mesa gives native wgpu tests a software GPU: lavapipe
    # (Vulkan, the pinned backend) and llvmpipe (GL through EGL). glm is for the C++ reference.
    packages+=(chromium mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri libglm-dev)
    # Any node >= 18 will do (Debian 12 ships 18); keep one that is already there.
    command -v node >/dev/null 2>&1 || packages+=(nodejs)
    command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} > 0)); then
    log "Installing Debian packages: ${missing[*]}"
    sudo=()
    if ((EUID != 0)); then
        command -v sudo >/dev/null 2>&1 || die "need root (or sudo) to install: ${missing[*]}"
        sudo=(sudo)
    fi
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
fi

# --- Rust ----------------------------------------------------------------------------------------

# rustup reads rust-toolchain.toml from the working directory. Recent rustups install the pinned
# toolchain on first use; older ones (and RUSTUP_AUTO_INSTALL=0) need it spelt out.
cd "$REPO_ROOT"
channel="$(awk -F'"' '/^channel *=/ { print $2; exit }' rust-toolchain.toml)"
[[ -n "$channel" ]] || die "no channel in $REPO_ROOT/rust-toolchain.toml"
if ! rustup run "$channel" rustc --version >/dev/null 2>&1; then
    log "Installing the Rust $channel toolchain (rust-toolchain.toml)"
    rustup toolchain install "$channel" --profile minimal
fi
if ! rustup target list --installed | grep -qx "$WASM_TARGET"; then
    log "Adding the $WASM_TARGET target"
    rustup target add "$WASM_TARGET"
fi
if ! $web_only; then
    for c in rustfmt clippy; do
        if ! rustup component list --installed | grep -q "^$c"; then
            log "Adding the $c component"
            rustup component add "$c"
        fi
    done
fi

# Nothing is `cargo install`ed: wasm-bindgen runs as a library in crates/xtask, at the version
# Cargo.lock pins, and scripts/build-web.sh builds it beside the wasm.

# --- Browser test --------------------------------------------------------------------------------

if ! $web_only; then
    browser_dir="$REPO_ROOT/tests/browser"
    stamp="$browser_dir/node_modules/.wvp-lock.sha256"
    lock_sum="$(sha256sum "$browser_dir/package-lock.json" | awk '{ print $1 }')"
    if [[ ! -f "$stamp" || "$(cat "$stamp")" != "$lock_sum" ]]; then
        log "Installing the browser test's node modules"
        # playwright-core downloads no browser; the test uses Debian's /usr/bin/chromium.
        (cd "$browser_dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
        printf '%s\n' "$lock_sum" >"$stamp"
    fi
fi

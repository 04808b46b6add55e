#!/usr/bin/env bash
# Builds the explorer for the web and serves it on http://127.0.0.1:8080 (PORT=... to change).
# Installs what the web build needs first (see setup.sh --web). Stop it with Ctrl-C.
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

port="${PORT:-8080}"

bash "$REPO_ROOT/scripts/setup.sh" --web
bash "$REPO_ROOT/scripts/build-web.sh"

log "Serving $DIST_DIR"
printf '\n    Open http://127.0.0.1:%s/ in a browser (Ctrl-C stops the server)\n\n' "$port"
cd "$DIST_DIR"
# Loopback only: this is a preview, not a deployment. http.server sends .wasm as application/wasm.
exec python3 -m http.server "$port" --bind 127.0.0.1

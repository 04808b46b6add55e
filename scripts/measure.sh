#!/usr/bin/env bash
# A measurement, not a test: prints the download size, the time to the first frame in headless
# Chromium, and how long the test command (scripts/test.sh) takes. Budgets are printed beside the
# figures; a figure over budget is reported, not failed.
#
#   scripts/measure.sh          sizes, first frame, test command twice on the current cache
#   scripts/measure.sh --cold   also a cold test run: empty fresh CARGO_TARGET_DIR in /tmp (long)
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$REPO_ROOT"

cold=false
case "${1:-}" in
    "") ;;
    --cold) cold=true ;;
    *) die "usage: $0 [--cold]" ;;
esac

SIZE_BUDGET=2600000 # bytes, gzip, wasm + JS
FIRST_FRAME_BUDGET_MS=1000
LOADS=5

results=()
record() { results+=("$(printf '%-34s %s' "$1" "$2")"); }

# Runs the test command, quietly; prints its wall time in seconds (fails if the test fails).
time_test_command() {
    local log_file="$1" start=$SECONDS
    if ! bash scripts/test.sh >"$log_file" 2>&1; then
        tail -n 40 "$log_file" >&2
        die "scripts/test.sh failed; full log in $log_file"
    fi
    printf '%s\n' "$((SECONDS - start))"
}

logs="$(mktemp -d /tmp/wvp-measure.XXXXXX)"

# --- Test command --------------------------------------------------------------------------------

if $cold; then
    cold_target="$(mktemp -d /tmp/wvp-cold-target.XXXXXX)"
    log "Test command, cold (CARGO_TARGET_DIR=$cold_target; takes long)"
    cold_s="$(CARGO_TARGET_DIR="$cold_target" time_test_command "$logs/test-cold.log")"
    log "Test command, warm (re-run on the same target dir)"
    warm_s="$(CARGO_TARGET_DIR="$cold_target" time_test_command "$logs/test-warm.log")"
    rm -rf "$cold_target"
    record "test command, cold" "${cold_s} s"
    record "test command, warm (re-run)" "${warm_s} s"
else
    log "Test command, on the cache as it is (CARGO_TARGET_DIR=$CARGO_TARGET_DIR)"
    first_s="$(time_test_command "$logs/test-first.log")"
    log "Test command, warm (re-run)"
    warm_s="$(time_test_command "$logs/test-warm.log")"
    record "test command, first run" "${first_s} s (cache as found; --cold for an empty one)"
    record "test command, warm (re-run)" "${warm_s} s"
fi
# Each step's time, from the summary that test.sh prints at the end.
steps_of() { sed -n '/^step  *seconds$/,/^total/p' "$1"; }
step_tables=()
for run in "$logs"/test-*.log; do
    name="$(basename "$run" .log)"
    step_tables+=("${name#test-} run:" "$(steps_of "$run")" "")
done

# --- Sizes (of what the test command just built) -------------------------------------------------

read -r wasm_raw wasm_gz < <(sizes_of "$DIST_DIR/pkg/wvp_web_bg.wasm")
read -r js_raw js_gz < <(sizes_of "$DIST_DIR/pkg/wvp_web.js")
total_gz=$((wasm_gz + js_gz))
record "wasm, raw / gzip" "$wasm_raw / $wasm_gz bytes"
record "JS glue, raw / gzip" "$js_raw / $js_gz bytes"
verdict=$( ((total_gz <= SIZE_BUDGET)) && echo "within" || echo "OVER")
record "download, gzip total" "$(mb "$total_gz") ($verdict the $(mb $SIZE_BUDGET) budget)"

# --- First frame ---------------------------------------------------------------------------------

log "First frame, $LOADS loads in headless Chromium (WebGL2 on SwiftShader)"
ff_out="$(cd tests/browser && node first-frame.mjs "$LOADS")"
printf '%s\n' "$ff_out" >&2
ff_json="$(tail -n1 <<<"$ff_out")"
median_ms="$(node -e 'console.log(Math.round(JSON.parse(process.argv[1]).medianMs))' "$ff_json")"
all_ms="$(node -e 'console.log(JSON.parse(process.argv[1]).firstFrameMs.map(Math.round).join(", "))' "$ff_json")"
verdict=$( ((median_ms <= FIRST_FRAME_BUDGET_MS)) && echo "within" || echo "OVER")
record "first frame, median of $LOADS" "$median_ms ms ($verdict the $FIRST_FRAME_BUDGET_MS ms budget; all: $all_ms)"

# --- Report --------------------------------------------------------------------------------------

rm -rf "$logs"
printf '\nwvp-explorer measurements (%s, %s cores)\n\n' "$(date -u +%Y-%m-%dT%H:%MZ)" "$(nproc)"
printf '  %s\n' "${results[@]}"
printf '\nseconds per step of scripts/test.sh, by run:\n\n'
printf '%s\n' "${step_tables[@]}"

#!/usr/bin/env bash
# A measurement, not a test: the explorer against the bare eframe + wgpu app it stands on
# (shared/bench/bare-eframe, built with the same release flags), side by side in one run, and how
# long the test command (scripts/test.sh) takes. Budgets are printed beside the figures; a figure
# over budget is reported, not failed.
#
#   scripts/measure.sh          test command twice on the current cache, then sizes, first frame,
#                               input to frame, idle frames (headless Chromium) and native CPU per
#                               frame, each with its ratio to the bare app
#   scripts/measure.sh --quick  the same without the test command: the page as dist/ holds it
#                               (build it first with scripts/build-web.sh)
#   scripts/measure.sh --cold   the same, but the README's two commands from empty target
#                               directories (a fresh CARGO_TARGET_DIR in /tmp each, deleted
#                               afterwards): time to a served page, the whole test command, then
#                               a warm re-run (long)
#
# The bare app is found at $BARE_EFRAME_DIR (default: shared/bench/bare-eframe beside the
# repository) and built into a temporary folder with its own build.sh.
#
# Every timing is printed with the mean and peak 1-minute load average during it: on a shared
# machine other builds inflate wall times, so compare figures taken at a similar load. A build of
# ours alone keeps the load at about 2 on 2 cores.
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$REPO_ROOT"

cold=false
quick=false
case "${1:-}" in
    "") ;;
    --cold) cold=true ;;
    --quick) quick=true ;;
    *) die "usage: $0 [--cold | --quick]" ;;
esac

SIZE_BUDGET=2600000 # bytes, gzip, wasm + JS
SIZE_RATIO_BUDGET=1.10
FIRST_FRAME_RATIO_BUDGET=1.20
LATENCY_RATIO_BUDGET=1.25
COLD_SERVE_BUDGET_S=210
COLD_TEST_BUDGET_S=600
# At least 7 (the issue); with 7 the first-frame ratio moved by a tenth between runs here, with
# 11 by about ±0.05.
LOADS=15
STEPS=30
BARE_DIR="${BARE_EFRAME_DIR:-$REPO_ROOT/../shared/bench/bare-eframe}"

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

# The 1-minute load average, sampled every 10 s from load_watch_start until load_watch_stop,
# which prints "load mean M, peak P".
load_watch_start() {
    : >"$logs/load.txt"
    (while true; do
        cut -d' ' -f1 /proc/loadavg >>"$logs/load.txt"
        sleep 10
    done) &
    load_watch=$!
}
load_watch_stop() {
    kill "$load_watch" 2>/dev/null || true
    wait "$load_watch" 2>/dev/null || true
    cut -d' ' -f1 /proc/loadavg >>"$logs/load.txt"
    awk '{ s += $1; if ($1 > m) m = $1 } END { printf "load mean %.1f, peak %.1f", s / NR, m }' \
        "$logs/load.txt"
}

# "S s (within|OVER the B s budget)"
against() {
    local verdict
    verdict=$( (($1 <= $2)) && echo "within" || echo "OVER")
    printf '%s s (%s the %s s budget)' "$1" "$verdict" "$2"
}

# A free TCP port on 127.0.0.1.
free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# Runs scripts/serve.sh on an empty target directory; prints the seconds from its start until the
# server answers HTTP for index.html, then stops the server.
time_cold_serve() {
    local log_file="$1" target port url pid start
    target="$(mktemp -d /tmp/wvp-cold-serve.XXXXXX)"
    port="$(free_port)"
    url="http://127.0.0.1:$port/index.html"
    start=$SECONDS
    CARGO_TARGET_DIR="$target" PORT="$port" bash scripts/serve.sh >"$log_file" 2>&1 </dev/null &
    pid=$!
    until python3 -c 'import sys, urllib.request; urllib.request.urlopen(sys.argv[1], timeout=5)' \
        "$url" 2>/dev/null; do
        if ! kill -0 "$pid" 2>/dev/null; then
            tail -n 40 "$log_file" >&2
            rm -rf "$target"
            die "scripts/serve.sh stopped before serving; full log in $log_file"
        fi
        sleep 1
    done
    printf '%s\n' "$((SECONDS - start))"
    # serve.sh has exec'd into the server, so this is the server.
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    rm -rf "$target"
}

logs="$(mktemp -d /tmp/wvp-measure.XXXXXX)"

# --- Test command --------------------------------------------------------------------------------

if $quick; then
    [[ -f "$DIST_DIR/pkg/wvp_web_bg.wasm" ]] || die "no page in $DIST_DIR: run scripts/build-web.sh"
elif $cold; then
    log "Serve command, cold (empty CARGO_TARGET_DIR in /tmp)"
    load_watch_start
    serve_s="$(time_cold_serve "$logs/serve-cold.log")"
    record "serve command, cold, to a served page" \
        "$(against "$serve_s" "$COLD_SERVE_BUDGET_S"); $(load_watch_stop)"

    cold_target="$(mktemp -d /tmp/wvp-cold-target.XXXXXX)"
    log "Test command, cold (CARGO_TARGET_DIR=$cold_target; takes long)"
    load_watch_start
    cold_s="$(CARGO_TARGET_DIR="$cold_target" time_test_command "$logs/test-cold.log")"
    record "test command, cold" "$(against "$cold_s" "$COLD_TEST_BUDGET_S"); $(load_watch_stop)"
    log "Test command, warm (re-run on the same target dir)"
    load_watch_start
    warm_s="$(CARGO_TARGET_DIR="$cold_target" time_test_command "$logs/test-warm.log")"
    rm -rf "$cold_target"
    record "test command, warm (re-run)" "${warm_s} s; $(load_watch_stop)"
else
    log "Test command, on the cache as it is (CARGO_TARGET_DIR=$CARGO_TARGET_DIR)"
    load_watch_start
    first_s="$(time_test_command "$logs/test-first.log")"
    record "test command, first run" \
        "${first_s} s (cache as found; --cold for an empty one); $(load_watch_stop)"
    log "Test command, warm (re-run)"
    load_watch_start
    warm_s="$(time_test_command "$logs/test-warm.log")"
    record "test command, warm (re-run)" "${warm_s} s; $(load_watch_stop)"
fi
# Each step's time, from the summary that test.sh prints at the end.
steps_of() { sed -n '/^step  *seconds$/,/^total/p' "$1"; }
step_tables=()
for run in "$logs"/test-*.log; do
    [[ -f "$run" ]] || continue
    name="$(basename "$run" .log)"
    step_tables+=("${name#test-} run:" "$(steps_of "$run")" "")
done

# --- The bare app --------------------------------------------------------------------------------

[[ -f "$BARE_DIR/build.sh" ]] || die "no bare eframe app at $BARE_DIR (set BARE_EFRAME_DIR)"
bare_dist="$logs/bare-dist"
log "Building the bare eframe + wgpu app ($BARE_DIR)"
# With the explorer's target features (.cargo/config.toml: WebAssembly SIMD), in a target
# directory of their own so that the bare app's default cache stays as its README leaves it.
bare_rustflags="-C target-feature=+simd128"
grep -qF '"target-feature=+simd128"' "$REPO_ROOT/.cargo/config.toml" ||
    die ".cargo/config.toml no longer sets +simd128: update bare_rustflags in $0"
if ! BARE_TARGET_DIR="${BARE_TARGET_DIR:-$HOME/.cache/bare-eframe/target-simd128}" \
    CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="$bare_rustflags" \
    bash "$BARE_DIR/build.sh" "$bare_dist" >"$logs/bare-build.log" 2>&1; then
    tail -n 40 "$logs/bare-build.log" >&2
    die "building the bare app failed; full log in $logs/bare-build.log"
fi

# "R× (within|OVER the B× budget)" for A / B.
ratio() {
    awk -v a="$1" -v b="$2" -v budget="$3" 'BEGIN {
        r = a / b
        printf "%.2f× (%s the %.2f× budget)", r, (r <= budget + 1e-9 ? "within" : "OVER"), budget
    }'
}

# --- Sizes (of what the test command just built) -------------------------------------------------

read -r wasm_raw wasm_gz < <(sizes_of "$DIST_DIR/pkg/wvp_web_bg.wasm")
read -r js_raw js_gz < <(sizes_of "$DIST_DIR/pkg/wvp_web.js")
read -r _ bare_wasm_gz < <(sizes_of "$bare_dist/spike_app_bg.wasm")
read -r _ bare_js_gz < <(sizes_of "$bare_dist/spike_app.js")
total_gz=$((wasm_gz + js_gz))
bare_gz=$((bare_wasm_gz + bare_js_gz))
record "wasm, raw / gzip" "$wasm_raw / $wasm_gz bytes"
record "JS glue, raw / gzip" "$js_raw / $js_gz bytes"
verdict=$( ((total_gz <= SIZE_BUDGET)) && echo "within" || echo "OVER")
record "download, gzip total" "$(mb "$total_gz") ($verdict the $(mb $SIZE_BUDGET) budget)"
record "bare app's download, gzip" "$(mb "$bare_gz")"
record "download, ratio to the bare app" "$(ratio "$total_gz" "$bare_gz" "$SIZE_RATIO_BUDGET")"

# --- In the browser: first frame, input to frame, idle -------------------------------------------

# The builds before leave the machine busy for a while (the load average decays over a minute):
# the page timings wait for it to calm down, up to two minutes.
quiet_start=$SECONDS
while (($(awk '{ print ($1 < 1.0) ? 0 : 1 }' /proc/loadavg))) && ((SECONDS - quiet_start < 120)); do
    sleep 5
done
log "First frame ($LOADS alternating loads each), input to frame ($STEPS moves), idle: headless Chromium (load $(cut -d' ' -f1 /proc/loadavg))"
bench_out="$(cd tests/browser && node bench.mjs --bare "$bare_dist" --loads "$LOADS" --steps "$STEPS")"
printf '%s\n' "$bench_out" >&2
bench_json="$(tail -n1 <<<"$bench_out")"
# Reads the bench's JSON summary line: q EXPRESSION (of s, the summary).
q() { node -e 'const s = JSON.parse(process.argv[1]); console.log(eval(process.argv[2]))' "$bench_json" "$1"; }
range_of() { q "((a) => Math.round(Math.min(...a)) + '–' + Math.round(Math.max(...a)))($1)"; }
record "first frame, explorer" \
    "$(q 'Math.round(s.firstFrameMedianMs.explorer)') ms median ($(range_of s.firstFrameMs.explorer)) of $LOADS loads"
record "first frame, bare app" \
    "$(q 'Math.round(s.firstFrameMedianMs.bare)') ms median ($(range_of s.firstFrameMs.bare))"
record "first frame, ratio" \
    "$(ratio "$(q s.firstFrameMedianMs.explorer)" "$(q s.firstFrameMedianMs.bare)" "$FIRST_FRAME_RATIO_BUDGET")"
record "first frame, ratio's spread" \
    "$(q "s.firstFrameRatioInterval.map((r) => r.toFixed(2)).join('–')")× (90 % bootstrap interval over the loads)"
record "first frame with the 3D views" \
    "$(q 'Math.round(s.firstViewsMedianMs)') ms median ($(range_of s.firstViewsMs))"
record "input to presented frame, explorer" \
    "$(q 'Math.round(s.inputToFrameMedianMs.explorer)') ms median ($(range_of s.inputToFrameMs.explorer)) of $STEPS moves"
record "input to presented frame, bare" \
    "$(q 'Math.round(s.inputToFrameMedianMs.bare)') ms median ($(range_of s.inputToFrameMs.bare))"
record "input to presented frame, ratio" \
    "$(ratio "$(q s.inputToFrameMedianMs.explorer)" "$(q s.inputToFrameMedianMs.bare)" "$LATENCY_RATIO_BUDGET")"
record "input to the frame's script end" \
    "explorer $(q 'Math.round(s.inputToScriptEndMedianMs.explorer)') ms, bare $(q 'Math.round(s.inputToScriptEndMedianMs.bare)') ms: $(q 's.inputToScriptEndRatio.toFixed(2)')×"
record "frames per move, explorer / bare" \
    "$(range_of s.framesPerMove.explorer) / $(range_of s.framesPerMove.bare); traces per move $(range_of s.tracesShownPerMove) (1: its first frame shows the final trace)"
record "idle frames in 3 s, explorer / bare" "$(q s.idleFrames.explorer) / $(q s.idleFrames.bare) (budget 0)"

# --- Native CPU per frame ------------------------------------------------------------------------

log "Native CPU time per frame (cargo bench -p wvp-app --bench frame)"
if ! frame_out="$(cargo bench -q -p wvp-app --bench frame 2>"$logs/frame-bench.log")"; then
    tail -n 40 "$logs/frame-bench.log" >&2
    die "the frame bench failed; full log in $logs/frame-bench.log"
fi
frame_lines=()
while IFS= read -r line; do frame_lines+=("  $line"); done <<<"$frame_out"

# --- Report --------------------------------------------------------------------------------------

rm -rf "$logs"
printf '\nwvp-explorer measurements (%s, %s cores)\n\n' "$(date -u +%Y-%m-%dT%H:%MZ)" "$(nproc)"
printf '  %s\n' "${results[@]}"
printf '\nnative CPU per frame (egui pass + tessellation, no GPU):\n\n'
printf '%s\n' "${frame_lines[@]}"
if ((${#step_tables[@]})); then
    printf '\nseconds per step of scripts/test.sh, by run:\n\n'
    printf '%s\n' "${step_tables[@]}"
fi

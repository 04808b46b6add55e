#!/usr/bin/env bash
# Writes dist/wvp-explorer.html from what scripts/build-web.sh put in dist/: one HTML file with the
# style, the scripts, the JavaScript glue and the wasm (gzip, base64) inlined, which works when
# opened from file:// (for course platforms that accept only uploads). Run by
# `scripts/build-web.sh --single-file`; runs on its own after a build.
#
# The page unpacks the wasm with the browser's DecompressionStream (web/single-file.js) and
# imports the glue from a Blob URL, so it makes no request at all.
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

html="$DIST_DIR/index.html"
glue="$DIST_DIR/pkg/wvp_web.js"
wasm="$DIST_DIR/pkg/wvp_web_bg.wasm"
out="$DIST_DIR/wvp-explorer.html"
for f in "$html" "$glue" "$wasm" "$DIST_DIR/web/style.css" "$DIST_DIR/web/boot.js" \
    "$DIST_DIR/web/single-file.js" "$DIST_DIR/web/icon.svg"; do
    [[ -f "$f" ]] || die "$f is missing: run scripts/build-web.sh first"
done

# Inside <script> and <style> the HTML parser stops at the first closing tag, and "<!--" can
# change how it reads on: text that holds either would cut the page short.
for f in "$glue" "$DIST_DIR/web/boot.js" "$DIST_DIR/web/single-file.js" "$DIST_DIR/web/style.css"; do
    if grep -qiE '</(script|style)|<!--' "$f"; then
        die "$f contains </script, </style or <!--, which cannot be inlined as is"
    fi
done

# Prints $1 between <tag> lines, as it is.
inline() {
    printf '%s\n' "$2"
    cat "$1"
    printf '%s\n' "$3"
}

tmp="$(mktemp "$out.XXXXXX")"
trap 'rm -f "$tmp"' EXIT
seen=""
while IFS= read -r line || [[ -n "$line" ]]; do
    case "$line" in
        *'rel="icon"'*)
            printf '    <link rel="icon" href="data:image/svg+xml;base64,%s">\n' \
                "$(base64 -w0 "$DIST_DIR/web/icon.svg")"
            seen+=i ;;
        *'rel="stylesheet" href="./web/style.css"'*)
            inline "$DIST_DIR/web/style.css" '<style>' '</style>'
            seen+=s ;;
        # What fetches files beside the page, and comments about them.
        *'rel="modulepreload"'* | *'rel="preload"'* | *'<!-- Start fetching'* | *'<!-- No inline script'*) ;;
        *'<script src="./web/boot.js"'*) seen+=b ;;
        *'</body>'*)
            # At the end of the body: inline scripts run at once, and boot.js needs the canvas.
            printf '<script id="wvp-wasm" type="application/octet-stream">\n'
            gzip -9 -c "$wasm" | base64
            printf '</script>\n'
            inline "$glue" '<script id="wvp-glue" type="text/plain">' '</script>'
            inline "$DIST_DIR/web/single-file.js" '<script>' '</script>'
            inline "$DIST_DIR/web/boot.js" '<script>' '</script>'
            printf '%s\n' "$line"
            seen+=e ;;
        *) printf '%s\n' "$line" ;;
    esac
done <"$html" >"$tmp"
# Each line above must have been found once: a changed index.html must not give a broken file.
[[ "$(tr -d '\n' <<<"$seen" | fold -w1 | sort | tr -d '\n')" == "beis" ]] ||
    die "index.html no longer has the lines this script replaces (found: '$seen'): update scripts/single-file.sh"
chmod 644 "$tmp"
mv "$tmp" "$out"
trap - EXIT

read -r raw gz < <(sizes_of "$out")
log "Wrote $out ($(mb "$raw"), $(mb "$gz") gzip): open it from disk or upload it"

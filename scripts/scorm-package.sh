#!/usr/bin/env bash
# Writes dist/wvp-explorer-scorm12.zip, a SCORM 1.2 package of one SCO: imsmanifest.xml, the
# single-file page (dist/wvp-explorer.html) as wvp-explorer.html with web/scorm12.js loaded in its
# head, and scorm12.js. Run by `scripts/build-web.sh --scorm`; runs on its own after that build,
# so a teacher can package another assignment without building again:
#
#   scripts/scorm-package.sh [--exercises LIST] [--mastery N] [--title TEXT] [--out FILE]
#
#   --exercises  topic ids with optional seeds, in order: world_matrix:3,view_matrix:7,projection
#                (a topic without a seed gets a seed from the student's id); at most 100;
#                default: every topic once, seeded per student
#   --mastery    the pass mark, 0 to 100 (adlcp:masteryscore); default 80
#   --title      the title the LMS shows; default "WVP explorer exercises"
#   --out        default dist/wvp-explorer-scorm12.zip
#
# The assignment goes into the SCO's launch address (the manifest's resource href), which LMSs
# pass on as it is: README, "One file for an LMS". The manifest is checked with xmllint
# (libxml2-utils, scripts/setup.sh) where it is installed, else with python3's XML parser.
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

exercises=""
mastery=80
title="WVP explorer exercises"
out="$DIST_DIR/wvp-explorer-scorm12.zip"
usage="usage: scripts/scorm-package.sh [--exercises LIST] [--mastery N] [--title TEXT] [--out FILE]"
while (($# > 0)); do
    case "$1" in
        --exercises=*) exercises="${1#*=}" ;;
        --mastery=*) mastery="${1#*=}" ;;
        --title=*) title="${1#*=}" ;;
        --out=*) out="${1#*=}" ;;
        --exercises | --mastery | --title | --out)
            (($# >= 2)) || die "$1 needs a value ($usage)"
            case "$1" in
                --exercises) exercises="$2" ;;
                --mastery) mastery="$2" ;;
                --title) title="$2" ;;
                --out) out="$2" ;;
            esac
            shift ;;
        *) die "unknown argument '$1' ($usage)" ;;
    esac
    shift
done

entry='[a-z][a-z0-9_]{0,23}(:[0-9]{1,9})?'
if [[ -n "$exercises" ]]; then
    [[ "$exercises" =~ ^$entry(,$entry)*$ ]] ||
        die "--exercises '$exercises': expected topic ids with optional seeds, e.g. world_matrix:3,view_matrix:7 (see wvp exercise list)"
    count="$(tr ',' '\n' <<<"$exercises" | wc -l)"
    ((count <= 100)) || die "--exercises has $count exercises; an assignment holds at most 100"
fi
[[ "$mastery" =~ ^[0-9]{1,3}$ ]] && ((mastery <= 100)) ||
    die "--mastery '$mastery': expected a whole number from 0 to 100"

page="$DIST_DIR/wvp-explorer.html"
shim="$REPO_ROOT/web/scorm12.js"
[[ -f "$page" ]] || die "$page is missing: run scripts/build-web.sh --scorm (or --single-file) first"
[[ -f "$shim" ]] || die "$shim is missing"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The shim goes first in <head>: it takes its parameters off the address before the explorer
# reads it.
awk 'BEGIN { done = 0 }
     { print }
     !done && /<meta charset="utf-8">/ { print "    <script src=\"scorm12.js\"></script>"; done = 1 }
     END { if (!done) exit 1 }' "$page" >"$work/wvp-explorer.html" ||
    die "$page has no <meta charset=\"utf-8\"> line to put the SCORM script after: update scripts/scorm-package.sh"
cp "$shim" "$work/scorm12.js"

WVP_EXERCISES="$exercises" WVP_MASTERY="$mastery" WVP_TITLE="$title" python3 - "$work" <<'EOF'
import os, sys
from xml.sax.saxutils import escape, quoteattr

work = sys.argv[1]
exercises = os.environ["WVP_EXERCISES"]
mastery = os.environ["WVP_MASTERY"]
# The LMS hands the SCO the manifest's mastery score; the address carries it too (when not the
# default) for the page opened without an LMS.
params = ([f"exercises={exercises}"] if exercises else []) + ([f"mastery={mastery}"] if mastery != "80" else [])
launch = "wvp-explorer.html" + ("?" + "&".join(params) if params else "")
title = escape(os.environ["WVP_TITLE"])
manifest = f"""<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="wvp-explorer-scorm12" version="1.0"
          xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
          xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="wvp-organization">
    <organization identifier="wvp-organization">
      <title>{title}</title>
      <item identifier="wvp-item" identifierref="wvp-sco" isvisible="true">
        <title>{title}</title>
        <adlcp:masteryscore>{mastery}</adlcp:masteryscore>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="wvp-sco" type="webcontent" adlcp:scormtype="sco" href={quoteattr(launch)}>
      <file href="wvp-explorer.html"/>
      <file href="scorm12.js"/>
    </resource>
  </resources>
</manifest>
"""
with open(os.path.join(work, "imsmanifest.xml"), "w", encoding="utf-8") as f:
    f.write(manifest)
EOF

if command -v xmllint >/dev/null 2>&1; then
    xmllint --noout "$work/imsmanifest.xml" || die "imsmanifest.xml is not well-formed XML"
else
    log "xmllint is missing (scripts/setup.sh installs libxml2-utils): checking the manifest with python3"
    python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' "$work/imsmanifest.xml" ||
        die "imsmanifest.xml is not well-formed XML"
fi

# imsmanifest.xml at the root of the zip, as SCORM requires; fixed times make the zip the same
# for the same inputs.
mkdir -p "$(dirname "$out")"
python3 - "$work" "$out" <<'EOF'
import sys, zipfile

work, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(out + ".tmp", "w", zipfile.ZIP_DEFLATED, compresslevel=9) as z:
    for name in ["imsmanifest.xml", "wvp-explorer.html", "scorm12.js"]:
        info = zipfile.ZipInfo(name, date_time=(2024, 1, 1, 0, 0, 0))
        info.compress_type = zipfile.ZIP_DEFLATED
        info.external_attr = 0o644 << 16
        with open(f"{work}/{name}", "rb") as f:
            z.writestr(info, f.read())
EOF
mv "$out.tmp" "$out"
log "Wrote $out ($(mb "$(wc -c <"$out")")): upload it to the LMS as a SCORM 1.2 package"

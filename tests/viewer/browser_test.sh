#!/usr/bin/env bash
# browser_test.sh STANCE FIXTURE_PLAN_TOOL SOURCE_DIR WORK_DIR
# Plans scenarios/default.yaml, writes its viewer page and the glass fixture's, and
# plays both in headless Chromium (viewer/web/test/play_plan.mjs). Exit 77 (CTest:
# skipped) only when Chromium is not installed.
set -euo pipefail
stance=$1 fixture=$2 source=$3 work=$4
chromium=${STANCE_CHROMIUM:-/usr/bin/chromium}
if [[ ! -x $chromium ]]; then
  echo "SKIPPED: $chromium not found (Debian package chromium; scripts/install-deps.sh installs it)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$stance" plan "$source/scenarios/default.yaml" -o "$work/default.json" --quiet --record-exploration
"$stance" view "$work/default.json" -o "$work/default.html"
"$fixture" "$work/glass.json"
"$stance" view "$work/glass.json" -o "$work/glass.html"
node "$source/viewer/web/test/play_plan.mjs" "$work/default.html" "$work/default-shots"
node "$source/viewer/web/test/play_plan.mjs" "$work/glass.html" "$work/glass-shots" --expect-tools 1
# stance figures: the filmstrip through the chromium command line, the scatter through matplotlib.
"$stance" figures "$work/default.json" -o "$work/figures" --every 5
for f in default-filmstrip.png default-exploration.svg; do
  [[ -s $work/figures/$f ]] || { echo "FAILED: stance figures wrote no $f"; exit 1; }
done
head -c 8 "$work/figures/default-filmstrip.png" | od -An -c | grep -q 'P   N   G' ||
  { echo "FAILED: default-filmstrip.png is not a PNG"; exit 1; }
echo "figures: $(ls "$work/figures" | tr '\n' ' ')"

#!/usr/bin/env bash
# stance simulate from the command line: --help answers, a plan written without its
# motion is refused with the file and field named and exit status 1, a real plan
# passes (exit 0), its MuJoCo model and its JSON report are saved on request.
set -euo pipefail
stance=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$stance" simulate --help > "$work/help.txt" 2>&1
grep -q "Usage: stance simulate \[OPTIONS\] plan" "$work/help.txt"
grep -q -- "--push" "$work/help.txt"

"$stance" plan "$source_dir/scenarios/default.yaml" -o "$work/still.json" --quiet --no-motion 2> /dev/null
set +e
"$stance" simulate "$work/still.json" > "$work/out.txt" 2> "$work/err.txt"
status=$?
set -e
[[ $status == 1 ]] || { echo "expected exit 1 for a plan without motion, got $status"; exit 1; }
grep -q "$work/still.json: motion: missing" "$work/err.txt" || { cat "$work/err.txt"; exit 1; }

set +e
"$stance" simulate "$work/still.json" --threads 2.5 2> "$work/err.txt"
status=$?
set -e
[[ $status == 2 ]] || { echo "expected exit 2 for --threads 2.5, got $status"; exit 1; }

"$stance" plan "$source_dir/scenarios/default.yaml" -o "$work/plan.json" --quiet 2> /dev/null
"$stance" simulate "$work/plan.json" --no-nodes --save-model "$work/model.xml" -o "$work/report.json" \
  > "$work/out.txt" 2> /dev/null
grep -q "PASSED: motion followed" "$work/out.txt" || { cat "$work/out.txt"; exit 1; }
grep -q '"format": "stance-simulation"' "$work/report.json"
grep -q '"passed": true' "$work/report.json" || { cat "$work/report.json"; exit 1; }
grep -q "<mujoco model=\"stance\">" "$work/model.xml"
echo "stance simulate CLI: ok"

#!/usr/bin/env bash
# stance plan interrupted from outside (Ctrl-C, a supervisor's SIGTERM) while it
# searches: it stops within a moment, says so, exits with 128 + the signal, and writes
# nothing: no plan, no temporary file, and a plan file already there is kept as it was.
# With --partial it writes the path to the best node found, marked partial.
set -euo pipefail
stance=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

interrupt() {  # signal name, expected status, more options
  local signal=$1 expected=$2
  shift 2
  echo "an earlier plan" > "$work/plan.json"
  "$stance" plan "$source_dir/scenarios/under_table.yaml" -o "$work/plan.json" --max-seconds 600 "$@" \
    > /dev/null 2> "$work/err.txt" &
  local pid=$!
  # Once the search reports progress (the scenario is loaded, workers run).
  for _ in $(seq 1 600); do
    grep -q "nodes" "$work/err.txt" 2> /dev/null && break
    sleep 0.1
  done
  grep -q "nodes" "$work/err.txt" || { echo "no progress reported"; cat "$work/err.txt"; kill -9 $pid; exit 1; }
  kill -s "$signal" $pid
  local status=0
  wait $pid || status=$?
  [[ $status == "$expected" ]] || { echo "SIG$signal: expected exit $expected, got $status"; cat "$work/err.txt"; exit 1; }
  if [[ $# == 0 ]]; then
    grep -q "interrupted by SIG$signal; nothing written to $work/plan.json" "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
    [[ $(cat "$work/plan.json") == "an earlier plan" ]] || { echo "SIG$signal: the earlier plan file changed"; exit 1; }
  else
    grep -q "interrupted by SIG$signal; partial plan of [0-9]* nodes written to $work/plan.json" "$work/err.txt" ||
      { cat "$work/err.txt"; exit 1; }
    grep -Eq '"partial": ?true' "$work/plan.json" || { echo "SIG$signal: no partial plan written"; exit 1; }
  fi
  [[ $(ls -A "$work" | grep -cv '^err.txt$\|^plan.json$') == 0 ]] || { echo "SIG$signal: files left:"; ls -A "$work"; exit 1; }
}

interrupt INT 130
interrupt TERM 143
interrupt INT 130 --partial
echo "plan interrupted cleanly by SIGINT and SIGTERM, with and without --partial"

#!/usr/bin/env bash
# Installs what is missing, builds stance and runs its main job on the default
# scenario. Until the planner lands, the main job is the kinematics benchmark on
# the HRP-2-class model.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"${STANCE_JOBS:-2}"
if [[ -x build/stance ]]; then
  build/stance plan scenarios/default.yaml -o plan.json
else
  build/bench/bench_kinematics --benchmark_min_time=0.2
fi

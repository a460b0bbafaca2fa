#!/usr/bin/env bash
# Installs what is missing, builds stance and runs its main job: the contact
# planner on the default scenario, writing plan.json.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"${STANCE_JOBS:-2}"
build/stance plan scenarios/default.yaml -o plan.json

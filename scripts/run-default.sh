#!/usr/bin/env bash
# Installs what planning needs, builds the stance command alone and runs its main job:
# the contact planner on the default scenario, writing plan.json. (scripts/test.sh
# installs and builds everything.)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh --planning
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSTANCE_BUILD_TESTS=OFF
cmake --build build -j"${STANCE_JOBS:-2}" --target stance
build/stance plan scenarios/default.yaml -o plan.json

#!/usr/bin/env bash
# Installs what is missing, builds stance (Release, then ASan + UBSan) and runs the
# whole test suite on both builds, then the multi-threaded tests under TSan, then
# fuzzes the readers for a bounded time, then cross-builds for arm64 and runs the
# suites under emulation (scripts/cross-arm64.sh). Used by the README's quick start
# and by CI.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

jobs=${STANCE_JOBS:-2}
# Every part: the viewer, the physics check, the benchmarks and their peers.
all_parts=(-DSTANCE_BUILD_TESTS=ON -DSTANCE_BUILD_VIEWER=ON -DSTANCE_BUILD_PHYSICS=ON)
# (The Python module in the Release build only: the interpreter is not built with the sanitizers.)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${all_parts[@]}" -DSTANCE_BUILD_BENCHMARKS=ON -DSTANCE_BUILD_PYTHON=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

if [[ "${STANCE_SKIP_SANITIZERS:-0}" != 1 ]]; then
  # Benchmarks and peers are not rebuilt under the sanitizers: the tests cover the code.
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTANCE_SANITIZE=ON \
        "${all_parts[@]}" -DSTANCE_BUILD_BENCHMARKS=OFF
  cmake --build build-sanitize -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
  # ThreadSanitizer on what runs on several threads: the planner's job queue and thread
  # pool, independent generations in bulk, searches planned on one and on two
  # threads (speculation included), a plan's motion on one and on two threads, and a
  # plan simulated in MuJoCo on two threads.
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTANCE_SANITIZE_THREAD=ON \
        "${all_parts[@]}" -DSTANCE_BUILD_BENCHMARKS=OFF
  cmake --build build-tsan -j"$jobs" --target planner_tests physics_tests
  TSAN_OPTIONS=halt_on_error=1 build-tsan/tests/planner/planner_tests \
    --gtest_filter='JobQueue.*:CachedThreadPool.*:ThreadPool.*:GeneratePostures.*:*ThreadCount*:ContactPlanner.ASeed*:ContactPlanner.AStop*:Motion.IsTheSame*:Motion.AStop*'
  TSAN_OPTIONS=halt_on_error=1 build-tsan/tests/physics/physics_tests \
    --gtest_filter='PlanSimulation.TheDefault*:PlanSimulation.AHard*'
  # The readers fuzzed for a bounded time (clang, libFuzzer, ASan + UBSan).
  bash scripts/fuzz.sh
fi
# arm64, cross-built and run under qemu-user-static (STANCE_SKIP_ARM64=1 leaves it out).
if [[ "${STANCE_SKIP_ARM64:-0}" != 1 ]]; then
  bash scripts/cross-arm64.sh
fi

#!/usr/bin/env bash
# Installs what is missing, builds stance (Release, then ASan + UBSan) and runs the
# whole test suite on both builds. Used by the README's quick start and by CI.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

jobs=${STANCE_JOBS:-2}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

if [[ "${STANCE_SKIP_SANITIZERS:-0}" != 1 ]]; then
  # Benchmarks and peers are not rebuilt under the sanitizers: the tests cover the code.
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTANCE_SANITIZE=ON \
        -DSTANCE_BUILD_BENCHMARKS=OFF
  cmake --build build-sanitize -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
fi

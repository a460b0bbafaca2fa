#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then builds and runs a consumer
# project that finds stance with find_package(stance).
set -euo pipefail
build_dir=$1 source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build_dir" --prefix "$scratch/prefix" > /dev/null
cmake -S "$source_dir/tests/package/consumer" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$scratch/build" -j2 > /dev/null
"$scratch/build/consumer" "$source_dir/robots/hrp2c/hrp2c.urdf"

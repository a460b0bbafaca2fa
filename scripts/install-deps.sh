#!/usr/bin/env bash
# Installs every Debian package stance needs to build, test and benchmark.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev            # fixed-size spatial algebra, dense linear algebra
  libsuitesparse-dev       # LDL / AMD / CHOLMOD for the KKT systems (sqp/)
  libccd-dev               # GJK / MPR / EPA support-function queries (collision/)
  liburdfdom-dev           # URDF parsing (kinematics/)
  libyaml-cpp-dev          # scenario files (planner/)
  libgtest-dev libgmock-dev
  libbenchmark-dev
  # Peers measured side by side in bench/
  libmujoco-dev liborocos-kdl-dev libkdl-parser-dev
  libfcl-dev coinor-libipopt-dev libnlopt-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

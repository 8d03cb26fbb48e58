#!/usr/bin/env bash
# Installs the Debian packages wmbp needs (only those missing) and builds the suite in build/.
# Usage: scripts/setup.sh [extra cmake arguments]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libsuitesparse-dev libsundials-dev libcgal-dev libgmsh-dev gmsh
  libyaml-cpp-dev libcli11-dev libfmt-dev libspdlog-dev nlohmann-json3-dev libgtest-dev
  gnuplot-nox freefem++
  # UMFPACK's frontal matrices run on BLAS: OpenBLAS factorises about twice as fast as the
  # reference BLAS that SuiteSparse pulls in otherwise
  libopenblas0-pthread
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j"$(nproc)"

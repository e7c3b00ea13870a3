#!/usr/bin/env bash
# The set-up step shared by the main job and the tests: installs the Debian packages the
# project needs (only those missing), fetches and verifies the LAMMPS source (cached
# outside the clone), and configures and builds LAMMPS with the EDEM package into build/.
# Idempotent; prints little when there is nothing to do.
#
#   scripts/setup.sh [extra cmake -D options...]
#
# BUILD_DIR (default: build) and JOBS (default: nproc) may be set in the environment.
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian packages (no PyPI: Python modules come from Debian's python3-* packages).
#   compiler, cmake, ccache          build
#   libopenmpi-dev, openmpi-bin      MPI build and mpirun for the 1/2/4-rank tests
#   libeigen3-dev                    Eigen 3 (headers): the eigen-solver of compute edem/stability
#   googletest, libgtest-dev,
#   libgmock-dev                     GoogleTest programs and LAMMPS's force-style harness
#   libyaml-dev                      LAMMPS's force-style harness reads YAML with libyaml
#   python3-numpy, -pytest,
#   -matplotlib, -scipy              tools/, post-processing and their tests
#   libpng-dev, libjpeg-dev          dump image snapshots of the scenes
#   xz-utils, ca-certificates        unpacking and fetching the LAMMPS source
#   clang-format, python3-flake8     the C++ formatted as LAMMPS formats its sources, the
#                                    Python linted (tests)
readonly PACKAGES=(build-essential cmake ccache libopenmpi-dev openmpi-bin libeigen3-dev
                   googletest libgtest-dev libgmock-dev libyaml-dev
                   python3 python3-numpy python3-pytest python3-matplotlib python3-scipy
                   libpng-dev libjpeg-dev xz-utils ca-certificates clang-format
                   python3-flake8)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi

build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
if [ ! -f "$build_dir/CMakeCache.txt" ] || [ $# -gt 0 ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" > "$build_dir.configure.log" 2>&1 || {
    cat "$build_dir.configure.log"; echo "setup: cmake configure failed"; exit 1; }
  mv "$build_dir.configure.log" "$build_dir/configure.log"
fi
cmake --build "$build_dir" --parallel "$jobs" > "$build_dir/build.log" 2>&1 || {
  tail -n 60 "$build_dir/build.log"; echo "setup: build failed (full log: $build_dir/build.log)"; exit 1; }

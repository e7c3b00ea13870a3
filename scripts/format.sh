#!/usr/bin/env bash
# Formats the package's C++ (src/EDEM, src/OPENMP, plugin) with the .clang-format of the LAMMPS tree the
# build uses, as LAMMPS formats its own sources.
set -euo pipefail
cd "$(dirname "$0")/.."
tree=$(sed -n 's/^LAMMPS_SOURCE_DIR:PATH=//p' "${BUILD_DIR:-build}/CMakeCache.txt")
clang-format --style="file:$tree/src/.clang-format" -i src/EDEM/*.cpp src/EDEM/*.h src/OPENMP/*.cpp src/OPENMP/*.h \
  plugin/*.cpp

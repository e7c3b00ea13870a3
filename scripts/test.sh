#!/usr/bin/env bash
# Every test: set-up and build (whatever is missing), then ctest runs the GoogleTest
# programs, LAMMPS's force-style harness on the EDEM YAML files, and the pytest files
# (Python module, tools, 1/2/4-rank and restart comparisons). Ends with ctest's summary line.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd "${BUILD_DIR:-build}"
ctest --output-on-failure --parallel "${JOBS:-$(nproc)}" "$@"

#!/usr/bin/env bash
# Every test: set-up and build (whatever is missing), a LAMMPS without EDEM for the plugin
# test, then ctest runs the GoogleTest programs, LAMMPS's force-style harness on the EDEM YAML
# files, and the pytest files (Python module, plugin, tools, 1/2/4-rank and restart
# comparisons). Ends with ctest's summary line.
#
#   scripts/test.sh [ctest options...]
#   scripts/test.sh --sanitize [ctest options...]
#
# --sanitize: a second build folder (build-sanitize) with EDEM's sources under AddressSanitizer
# and UBSan (cmake -DEDEM_SANITIZE=ON; LAMMPS's objects come from ccache), then the tests that
# run EDEM's code in programs of that build: the GoogleTest programs, LAMMPS's force-style
# harness, the 1/2/4-rank and restart comparisons, the OpenMP styles against the serial ones
# and the bad-input corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  shift
  export BUILD_DIR=${SANITIZE_BUILD_DIR:-build-sanitize}
  scripts/setup.sh -DEDEM_SANITIZE=ON
  cd "$BUILD_DIR"
  exec ctest --output-on-failure --parallel "${JOBS:-$(nproc)}" \
    -R '^(Commands:|FixTimestep:|BondStyle:|PairStyle:|Python:test_(bond_edem_mpi|pair_edem_mpi|excite_mpi|openmp|bad_inputs)$)' "$@"
fi
scripts/setup.sh
build_dir=${BUILD_DIR:-build}
# two more LAMMPS builds from the same source: one without EDEM, for the plugin test, and one
# with EDEM installed into a copy of the tree (the first time about 5 minutes each, then cached)
for target in plain-lammps intree-lammps; do
  cmake --build "$build_dir" --target "$target" --parallel "${JOBS:-$(nproc)}" > "$build_dir/$target.log" 2>&1 || {
    tail -n 40 "$build_dir/$target.log"; echo "test: building $target failed (log: $build_dir/$target.log)"; exit 1; }
done
cd "$build_dir"
ctest --output-on-failure --parallel "${JOBS:-$(nproc)}" "$@"

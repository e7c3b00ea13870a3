#!/usr/bin/env bash
# Every test: set-up and build (whatever is missing), a LAMMPS without EDEM for the plugin
# test, then ctest runs the GoogleTest programs, LAMMPS's force-style harness on the EDEM YAML
# files, and the pytest files (Python module, plugin, tools, 1/2/4-rank and restart
# comparisons). Ends with ctest's summary line.
set -euo pipefail
cd "$(dirname "$0")/.."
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

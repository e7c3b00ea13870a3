#!/usr/bin/env bash
# The main job: set-up and build, then the SR-14 / I-5 bridge collapse of "Three dimensional
# extended distinct element method applied to bridge collapse analysis" at its
# default resolution (5566 spheres of r = 0.5 m) on 2 MPI ranks: damped settling under
# gravity, then 8 s of the 3 Hz sine in x, y and z and 4 s under gravity alone. Prints LAMMPS's
# progress and ends with the failure-sequence summary (with the forces at failure against the
# strengths and pier 3's state); everything is written under one output folder.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT_DIR:-out/bridge}
build=${BUILD_DIR:-build}
# relative paths are taken from the clone's top, absolute ones as they are
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac
case "$build" in /*) ;; *) build="$PWD/$build" ;; esac
# before the set-up: an output folder that exists stops the job at once, not after a build
if [ -e "$out" ]; then
  echo "main-job: $out exists; remove it or set OUT_DIR" >&2
  exit 2
fi
scripts/setup.sh
echo "main-job: output folder $out"
cd tools
EDEM_LMP="$build/lmp" /usr/bin/python3 -m edemgen bridge --run --np 2 --out "$out"

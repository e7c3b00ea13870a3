#!/usr/bin/env bash
# The main job. It will run the SR-14 / I-5 bridge collapse (seed 000) at its default
# resolution on 2 MPI ranks once the bridge scene lands (the structure-scenes issue).
# Until then it sets up and builds, then runs the shaking example examples/edem/excite
# (a granular heap on a base moved by the project's synthetic accelerogram) on 2 ranks.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=${OUT_DIR:-out/main-job}
mkdir -p "$out"
cp examples/edem/excite/in.excite examples/edem/excite/synthetic.AT2 "$out/"
echo "main-job: the bridge scene is not in the project yet; running examples/edem/excite instead"
echo "main-job: output folder $out"
cd "$out"
mpirun --allow-run-as-root --oversubscribe -np 2 "$OLDPWD/${BUILD_DIR:-build}/lmp" \
  -in in.excite -log log.lammps -nocite

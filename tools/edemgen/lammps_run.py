"""Running build/lmp from the generator (calibration runs, scene runs) and reading its output."""
import os
import pathlib
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]


def lmp_path():
    return pathlib.Path(os.environ.get("EDEM_LMP", ROOT / "build" / "lmp"))


def run(input_name, folder, nprocs=1, log="log.lammps"):
    """Run an input of `folder` with build/lmp on nprocs ranks; returns its screen output."""
    lmp = lmp_path()
    if not lmp.exists():
        raise FileNotFoundError(f"{lmp} is missing: build the project first (scripts/setup.sh)")
    mpirun = os.environ.get("MPIEXEC") or shutil.which("mpirun") or "mpirun"
    command = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs), str(lmp),
               "-in", input_name, "-log", log, "-nocite"]
    done = subprocess.run(command, cwd=folder, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"lmp failed on {input_name} in {folder}:\n{done.stdout[-4000:]}\n{done.stderr[-2000:]}")
    return done.stdout


def read_local_dump(path):
    """The rows of every snapshot of a 'dump local' file, as lists of floats."""
    rows, reading = [], False
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith("ITEM:"):
            reading = line.startswith("ITEM: ENTRIES")
            continue
        if reading and line.strip():
            rows.append([float(w) for w in line.split()])
    return rows

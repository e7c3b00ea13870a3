"""Running LAMMPS from the generator and reading its output: the packing and stressing runs
of scene generation drive this build's library through the LAMMPS Python module (one rank);
scene runs use build/lmp under mpirun."""
import os
import pathlib
import re
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]

# A child Python process runs the library, so that this process never initialises MPI (an
# MPI-initialised parent cannot start mpirun for the scene runs).
LIBRARY_RUNNER = """
import sys
from lammps import lammps
lmp = lammps(cmdargs=["-nocite", "-log", sys.argv[2], "-screen", "none"])
try:
    lmp.file(sys.argv[1])
finally:
    lmp.close()
"""


def run_in_library(input_name, folder, log="log.lammps"):
    """Run an input of `folder` through the LAMMPS Python module of this build."""
    build_python = ROOT / "build" / "python"
    path = os.pathsep.join(p for p in (str(build_python), os.environ.get("PYTHONPATH", "")) if p)
    done = subprocess.run([sys.executable, "-c", LIBRARY_RUNNER, input_name, log], cwd=folder,
                          capture_output=True, text=True, env={**os.environ, "PYTHONPATH": path})
    if done.returncode != 0:
        raise RuntimeError(f"LAMMPS (Python module) failed on {input_name} in {folder}:\n"
                           f"{done.stderr[-3000:]}")


def lmp_path():
    return pathlib.Path(os.environ.get("EDEM_LMP", ROOT / "build" / "lmp"))


def mpirun_command(input_name, nprocs, log="log.lammps"):
    """The command line that runs an input with build/lmp on nprocs MPI ranks (as root,
    oversubscribing where there are fewer cores)."""
    lmp = lmp_path()
    if not lmp.exists():
        raise FileNotFoundError(f"{lmp} is missing: build the project first (scripts/setup.sh)")
    mpirun = os.environ.get("MPIEXEC") or shutil.which("mpirun") or "mpirun"
    return [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs), str(lmp),
            "-in", input_name, "-log", log, "-nocite"]


def run(input_name, folder, nprocs=1, log="log.lammps", timeout=None):
    """Run an input of `folder` with build/lmp on nprocs ranks; returns its screen output."""
    done = subprocess.run(mpirun_command(input_name, nprocs, log), cwd=folder, capture_output=True,
                          text=True, stdin=subprocess.DEVNULL, timeout=timeout)
    if done.returncode != 0:
        raise RuntimeError(f"lmp failed on {input_name} in {folder} ({nprocs} ranks):\n"
                           f"{done.stdout[-4000:]}\n{done.stderr[-2000:]}")
    return done.stdout


def run_streaming(input_name, folder, nprocs=2, log="log.lammps"):
    """Like run(), with LAMMPS's screen output going to this process's standard output as it
    comes (progress of long scene runs)."""
    done = subprocess.run(mpirun_command(input_name, nprocs, log), cwd=folder, stdin=subprocess.DEVNULL)
    if done.returncode != 0:
        raise RuntimeError(f"lmp failed on {input_name} in {folder} (see {folder}/{log})")


def read_local_dump_snapshots(path):
    """The snapshots of a 'dump local' file: a list of (timestep, rows as lists of floats)."""
    snapshots, item = [], None
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith("ITEM:"):
            item = line.split()[1]
            continue
        if item == "TIMESTEP":
            snapshots.append((int(line), []))
        elif item == "ENTRIES" and line.strip():
            snapshots[-1][1].append([float(w) for w in line.split()])
    return snapshots


def read_local_dump(path):
    """The rows of every snapshot of a 'dump local' file, as lists of floats."""
    return [row for _, rows in read_local_dump_snapshots(path) for row in rows]


def runs(text):
    """Each run of a LAMMPS screen output: {"loop_s", "procs", "steps", "atoms", "sections"}, the
    sections being the timing breakdown's average seconds (Pair, Bond, Neigh, Comm, Output,
    Modify, Other; absent for runs with "post no")."""
    found = []
    for block in re.split(r"(?=Loop time of )", text)[1:]:
        loop, procs, steps, atoms = re.match(
            r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", block).groups()
        sections = {}
        for name, fields in re.findall(r"^(Pair|Bond|Kspace|Neigh|Comm|Output|Modify|Other)\s*\|(.*)$", block, re.M):
            average = fields.split("|")[1].strip()
            if average:
                sections[name] = float(average)
        found.append({"loop_s": float(loop), "procs": int(procs), "steps": int(steps), "atoms": int(atoms),
                      "sections": sections})
    return found


def loop_times(text):
    """The loop time (s) of every run in a LAMMPS screen output."""
    return [run["loop_s"] for run in runs(text)]


def thermo_rows(text, ncolumns):
    """The rows of thermo output with ncolumns numeric values, as lists of floats."""
    rows = []
    for line in text.splitlines():
        words = line.split()
        if len(words) == ncolumns and all(map(_is_number, words)):
            rows.append([float(w) for w in words])
    return rows


def _is_number(word):
    try:
        float(word)
        return True
    except ValueError:
        return False

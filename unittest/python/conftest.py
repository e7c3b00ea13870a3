"""Shared helpers for the EDEM pytest files: where the build is, and running lmp under mpirun."""
import os
import pathlib
import shutil
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("EDEM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD_DIR = pathlib.Path(os.environ.get("EDEM_BUILD_DIR", SOURCE_DIR / "build"))
LMP = pathlib.Path(os.environ.get("EDEM_LMP", BUILD_DIR / "lmp"))
MPIEXEC = os.environ.get("MPIEXEC") or shutil.which("mpirun") or "mpirun"


def run_lmp(input_text, workdir, nprocs=1, variables=None, name="in.test"):
    """Run build/lmp on nprocs MPI ranks with the given input; return its screen output."""
    workdir = pathlib.Path(workdir)
    (workdir / name).write_text(input_text)
    command = [MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs),
               str(LMP), "-in", name, "-log", "log.lammps", "-nocite"]
    for key, value in (variables or {}).items():
        command += ["-var", key, str(value)]
    done = subprocess.run(command, cwd=workdir, capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        raise AssertionError(f"lmp failed ({done.returncode}) on {nprocs} ranks:\n"
                             f"{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return done.stdout


def read_sorted_dump(path):
    """Per-atom rows of a 'dump custom ... id ...' file (last snapshot), sorted by atom ID."""
    lines = pathlib.Path(path).read_text().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    rows = [list(map(float, line.split())) for line in lines[start + 1:] if line.strip()]
    return sorted(rows, key=lambda row: row[0])


@pytest.fixture
def lmp_exe():
    if not LMP.exists():
        pytest.fail(f"{LMP} is missing: build the project first (scripts/setup.sh)")
    return LMP

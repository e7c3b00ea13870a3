"""Shared helpers for the EDEM pytest files: where the build is, and running lmp under mpirun."""
import os
import pathlib

import pytest

from edemgen import lammps_run

SOURCE_DIR = pathlib.Path(os.environ.get("EDEM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD_DIR = pathlib.Path(os.environ.get("EDEM_BUILD_DIR", SOURCE_DIR / "build"))
LMP = pathlib.Path(os.environ.get("EDEM_LMP", BUILD_DIR / "lmp"))


def cmake_option(name):
    """Whether the build's CMake cache has the option `name` on (CMake's true words)."""
    for line in (BUILD_DIR / "CMakeCache.txt").read_text().splitlines():
        key, _, value = line.partition("=")
        if key.split(":")[0] == name:
            return value.strip().upper() in ("ON", "TRUE", "YES", "Y", "1")
    return False


def run_lmp(input_text, workdir, nprocs=1, name="in.test", threads=1):
    """Run build/lmp on nprocs MPI ranks (of `threads` OpenMP threads: the edem/omp styles) with
    the given input; return its screen output."""
    workdir = pathlib.Path(workdir)
    (workdir / name).write_text(input_text)
    return lammps_run.run(name, workdir, nprocs, timeout=600, threads=threads)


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

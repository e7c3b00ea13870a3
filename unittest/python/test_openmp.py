"""bond_style edem/omp and pair_style edem/omp (LAMMPS's OPENMP package, `package omp` and
`suffix omp`) on test_bond_edem_mpi.py's block pulled apart: the same failures as the serial
styles and positions equal to round-off, with 2 threads on 1 MPI rank and on 2 ranks, for the
removal and the two-stage model, without and with the element springs, the reinforcement and
slip weakening; the failure log holds the same failures (the threads write it in another order).
"""
import re
import subprocess

import numpy as np
import pytest

from conftest import LMP, read_sorted_dump
from edemgen import lammps_run
from test_bond_edem_mpi import DUMP, MODELS, PAIR_EDEM, RUN, block_setup, run_block_script, spring_counts

THREADS = 2
MODELS_TESTED = sorted(m for m in MODELS if not m.endswith("-by-pair")) + ["two-stage-contacts-by-pair"]
# the failure log (bond_style's store/local fix "failures"): atom IDs, step and cause of each
FAILURE_LOG = "dump failures all local 2000 failures.dump f_failures[1] f_failures[2] f_failures[3] f_failures[7]\n"


def openmp_installed():
    if not LMP.exists():
        return False
    help_text = subprocess.run([str(LMP), "-h"], capture_output=True, text=True, stdin=subprocess.DEVNULL).stdout
    packages = help_text.partition("Installed packages:")[2].partition("List of individual style options")[0]
    return "OPENMP" in packages.split()


pytestmark = pytest.mark.skipif(not openmp_installed(),
                                reason="this LAMMPS is built without the OPENMP package (-D PKG_OPENMP=off)")


def threaded(script, threads):
    """The script with the OpenMP styles on `threads` threads (0: as it is, serial)."""
    return f"package omp {threads}\nsuffix omp\n" + script + "info system\n" if threads else script


def failure_rows(path):
    """The failure log's rows (id1, id2, step, cause), sorted."""
    log = lammps_run.read_local_dump(path)
    columns = [np.asarray(log[f"f_failures[{k}]"]).astype(int) for k in (1, 2, 3, 7)]
    return sorted(zip(*(c.tolist() for c in columns)))


def pulled_block(tmp_path, model, nprocs, threads):
    name = f"{model}-np{nprocs}-threads{threads}"
    script = threaded(block_setup(model) + RUN + FAILURE_LOG + "run 2000\n" + DUMP, threads)
    workdir, screen = run_block_script(tmp_path, name, script, nprocs)
    return (np.array(read_sorted_dump(workdir / "final.dump")), spring_counts(screen),
            failure_rows(workdir / "failures.dump"), screen)


@pytest.fixture(scope="module", params=MODELS_TESTED)
def serial(request, tmp_path_factory):
    model = request.param
    return model, pulled_block(tmp_path_factory.mktemp(model), model, 1, 0)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_threads_give_the_serial_styles_failures_and_positions(serial, tmp_path, nprocs):
    model, (positions, counts, failures, _) = serial
    other_positions, other_counts, other_failures, screen = pulled_block(tmp_path, model, nprocs, THREADS)
    assert f"set {THREADS} OpenMP thread(s) per MPI task" in screen
    assert re.search(r"^Bonds .* style = edem/omp$", screen, re.M)         # info system
    if MODELS[model][1] == PAIR_EDEM:
        assert re.search(r"^Atoms .* style = edem/omp$", screen, re.M)
    assert other_counts == counts and counts[-1][3] + counts[-1][4] > 0
    assert other_failures == failures and len(failures) >= counts[-1][3] + counts[-1][4]
    assert np.abs(other_positions - positions).max() < 1e-10

"""bond_style edem/omp and pair_style edem/omp (LAMMPS's OPENMP package, -sf omp -pk omp) on
test_bond_edem_mpi.py's block pulled apart: the same failures as the serial styles and
positions equal to round-off, with 2 threads on 1 MPI rank and on 2 ranks, for the removal and
the two-stage model, without and with the element springs, the reinforcement and slip
weakening; the failure log holds the same failures (the threads write it in another order),
and the energies and virials are the serial ones.
"""
import re

import numpy as np
import pytest

from conftest import LMP, cmake_option, read_sorted_dump
from edemgen import lammps_run
from test_bond_edem_mpi import DUMP, MODELS, PAIR_EDEM, RUN, block_setup, run_block_script, spring_counts

THREADS = 2
MODELS_TESTED = sorted(m for m in MODELS if not m.endswith("-by-pair")) + ["two-stage-contacts-by-pair"]
# the failure log (bond_style's store/local fix "failures"): atom IDs, step and cause of each
FAILURE_LOG = "dump failures all local 2000 failures.dump f_failures[1] f_failures[2] f_failures[3] f_failures[7]\n"
# after the run, the tallies of its last state, global and summed per atom (threads tally into
# slices of the per-atom arrays that LAMMPS sums)
TALLIES = """compute pe_atoms all pe/atom pair bond
compute pe_sum all reduce sum c_pe_atoms
compute stress_atoms all stress/atom NULL pair bond
compute stress_sum all reduce sum c_stress_atoms[1] c_stress_atoms[2] c_stress_atoms[3] c_stress_atoms[4]
thermo_style custom step ebond evdwl press pxy c_pe_sum c_stress_sum[1] c_stress_sum[2] c_stress_sum[3] c_stress_sum[4]
thermo_modify format float %.15g
run 0
"""


def openmp_installed():
    """Whether this build has the OPENMP package: a build configured with it must have it in
    lmp (-D PKG_OPENMP=off, or a compiler without OpenMP, leaves it out)."""
    configured = cmake_option("PKG_OPENMP")
    assert ("OPENMP" in lammps_run.installed_packages(LMP)) == configured, "lmp -h and the build's PKG_OPENMP disagree"
    return configured


pytestmark = pytest.mark.skipif(not openmp_installed(), reason="this build is configured without the OPENMP package")


def failure_rows(path):
    """The failure log's rows (id1, id2, step, cause), sorted."""
    log = lammps_run.read_local_dump(path)
    columns = [np.asarray(log[f"f_failures[{k}]"]).astype(int) for k in (1, 2, 3, 7)]
    return sorted(zip(*(c.tolist() for c in columns)))


def pulled_block(tmp_path, model, nprocs, threads):
    """The block pulled apart on nprocs ranks of `threads` threads (1: the serial styles);
    info system names the styles the run used."""
    name = f"{model}-np{nprocs}-threads{threads}"
    script = block_setup(model) + RUN + FAILURE_LOG + "run 2000\n" + DUMP + TALLIES + "info system\n"
    workdir, screen = run_block_script(tmp_path, name, script, nprocs, threads)
    tallies = [list(map(float, line.split())) for line in screen.splitlines()
               if len(line.split()) == 10 and line.split()[0] == "2000"][-1]
    return (np.array(read_sorted_dump(workdir / "final.dump")), spring_counts(screen),
            failure_rows(workdir / "failures.dump"), screen, np.array(tallies[1:]))


@pytest.fixture(scope="module", params=MODELS_TESTED)
def serial(request, tmp_path_factory):
    model = request.param
    return model, pulled_block(tmp_path_factory.mktemp(model), model, 1, 1)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_threads_give_the_serial_styles_failures_and_positions(serial, tmp_path, nprocs):
    model, (positions, counts, failures, _, tallies) = serial
    other_positions, other_counts, other_failures, screen, other_tallies = pulled_block(tmp_path, model, nprocs, THREADS)
    assert f"set {THREADS} OpenMP thread(s) per MPI task" in screen
    assert re.search(r"^Bonds .* style = edem/omp$", screen, re.M)         # info system
    if MODELS[model][1] == PAIR_EDEM:
        assert re.search(r"^Atoms .* style = edem/omp$", screen, re.M)
    assert other_counts == counts and counts[-1][3] + counts[-1][4] > 0
    assert other_failures == failures and len(failures) >= counts[-1][3] + counts[-1][4]
    assert np.abs(other_positions - positions).max() < 1e-10
    # energies and virials: the serial ones, and the per-atom energies sum to the global ones
    ebond, evdwl, _, _, pe_sum = other_tallies[:5]
    assert ebond > 0 and pe_sum == pytest.approx(ebond + evdwl, rel=1e-9)
    np.testing.assert_allclose(other_tallies, tallies, rtol=1e-8, atol=1e-9 * np.abs(tallies).max())


def test_edem_omp_named_in_bond_style_hybrid_gives_the_same_run(tmp_path):
    """bond_style hybrid edem/omp: the EDEM commands find the sub-style by its class (compute
    edem/springs counts its springs, the history follows the atoms), and the run is the serial
    one. (Per-atom tallies of OpenMP bond styles inside hybrid are not summed over the threads
    by LAMMPS's OPENMP package: not compared here, said in doc/src/bond_edem.rst.)"""
    model = "two-stage-contacts"
    positions, counts, failures, _, _ = pulled_block(tmp_path, model, 1, 1)
    hybrid = (block_setup(model).replace("bond_style edem two-stage yes", "bond_style hybrid edem/omp two-stage yes")
              .replace("bond_coeff 1 ", "bond_coeff 1 edem/omp "))
    script = hybrid + RUN + FAILURE_LOG + "run 2000\n" + DUMP + "info system\n"
    workdir, screen = run_block_script(tmp_path, "hybrid", script, 1, THREADS)
    assert re.search(r"^Bonds .* style = hybrid$", screen, re.M)
    assert spring_counts(screen) == counts
    assert failure_rows(workdir / "failures.dump") == failures
    assert np.abs(np.array(read_sorted_dump(workdir / "final.dump")) - positions).max() < 1e-10

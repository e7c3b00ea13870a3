"""pair_style edem against LAMMPS's pair granular, across MPI ranks and across a restart.

A loose column of polydisperse spheres falls under gravity onto a floor of fixed spheres
(periodic in x and y). pair_style edem with (kn ks mu gamma_n gamma_s) is pair granular with
  hooke kn gamma_n tangential linear_history ks gamma_s/gamma_n mu damping velocity limit_damping
and must give the same trajectories, with and without rolling resistance (edem's
rolling k_r gamma_r mu_r is granular's rolling sds k_r gamma_r mu_r); the shear and rolling
histories must survive migration and restarts.
"""
import numpy as np
import pytest

from conftest import read_sorted_dump, run_lmp
from edemgen.lammps_data import write_data
from edemgen.packings import COLUMN_DYNAMICS, granular_column

KN, KS, MU, GAMMA_N, GAMMA_S = 2e6, 1e6, 0.5, 300.0, 150.0
K_ROLL, GAMMA_ROLL, MU_ROLL = 5e5, 50.0, 0.3
PAIRS = {
    "edem": f"pair_style edem\npair_coeff * * {KN} {KS} {MU} {{gn}} {{gs}}{{edem_rolling}}\n",
    "granular": ("pair_style granular\npair_coeff * * hooke {KN} {{gn}} tangential linear_history "
                 "{KS} {{xt}} {MU} damping velocity limit_damping{{granular_rolling}}\n").format(KN=KN, KS=KS, MU=MU),
}


def rolling_keywords(gamma_roll):
    return {"edem_rolling": f" rolling {K_ROLL} {gamma_roll} {MU_ROLL}",
            "granular_rolling": f" rolling sds {K_ROLL} {gamma_roll} {MU_ROLL}"}


NO_ROLLING = {"edem_rolling": "", "granular_rolling": ""}


def write_column(path):
    atoms, velocities, box = granular_column(n_floor=6, nx=5, layers=10, radii=(0.35, 0.5),
                                             spacing=1.1, jitter=0.05, seed=11, speed=0.3, spin=1.0)
    write_data(path, "granular column", box, "sphere", 2, atoms, velocities)


SETUP = """
units si
atom_style sphere
atom_modify map array
boundary p p f
newton {newton}
comm_modify vel yes
read_data column.data
"""
RUN = COLUMN_DYNAMICS + "thermo 500\n"
DUMP = ("write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz "
        "modify sort id format float %.17g\n")


def pair_commands(model, gamma_n=GAMMA_N, gamma_s=GAMMA_S, rolling=False, gamma_roll=GAMMA_ROLL):
    # granular's tangential damping is a multiple xt of the normal one
    xt = gamma_s / gamma_n if gamma_n > 0 else 0.0
    return PAIRS[model].format(gn=gamma_n, gs=gamma_s, xt=xt,
                               **(rolling_keywords(gamma_roll) if rolling else NO_ROLLING))


def column(tmp_path, name, script, nprocs=1):
    workdir = tmp_path / name
    workdir.mkdir()
    write_column(workdir / "column.data")
    run_lmp(script, workdir, nprocs)
    return workdir


def final_state(workdir):
    return np.array(read_sorted_dump(workdir / "final.dump"))


def run_column(tmp_path, model, nprocs=1, newton="on", steps=4000, rolling=False):
    script = SETUP.format(newton=newton) + pair_commands(model, rolling=rolling) + RUN + f"run {steps}\n" + DUMP
    return final_state(column(tmp_path, f"{model}-{nprocs}-{newton}-{rolling}", script, nprocs))


@pytest.mark.parametrize("rolling", [False, True])
@pytest.mark.parametrize("newton", ["on", "off"])
def test_same_trajectories_as_pair_granular(tmp_path, newton, rolling):
    edem = run_column(tmp_path, "edem", newton=newton, rolling=rolling)
    granular = run_column(tmp_path, "granular", newton=newton, rolling=rolling)
    assert np.abs(edem - granular).max() < 1e-10
    fallen = edem[36:, 3]
    assert fallen.min() < 1.6    # the grains have reached the floor: contacts were in play


def test_rolling_resistance_changes_the_spins(tmp_path):
    """The rolling couple is in play in the comparison above: the spins differ without it."""
    free = run_column(tmp_path, "edem", rolling=False)
    resisted = run_column(tmp_path, "edem", rolling=True)
    assert np.abs(free[:, 7:] - resisted[:, 7:]).max() > 0.1 * np.abs(free[:, 7:]).max()


@pytest.mark.parametrize("rolling", [False, True])
@pytest.mark.parametrize("nprocs", [2, 4])
def test_same_trajectories_on_more_ranks(tmp_path, nprocs, rolling):
    reference = run_column(tmp_path, "edem", 1, steps=2000, rolling=rolling)
    assert np.abs(run_column(tmp_path, "edem", nprocs, steps=2000, rolling=rolling) - reference).max() < 1e-9


@pytest.mark.parametrize("rolling", [False, True])
def test_restart_keeps_the_shear_history(tmp_path, rolling):
    """Without dashpots the restarted run equals the uninterrupted one to round-off; a lost
    shear (or rolling) history would show at once. (With dashpots a restart differs slightly,
    as for any velocity-dependent force: setup recomputes forces from full-step velocities.)"""
    pair = pair_commands("edem", 0.0, 0.0, rolling, gamma_roll=0.0)
    reference = final_state(column(tmp_path, "whole", SETUP.format(newton="on") + pair + RUN + "run 4000\n" + DUMP))
    workdir = column(tmp_path, "halves", SETUP.format(newton="on") + pair + RUN +
                     "run 2000\nwrite_restart half.restart\n", nprocs=2)
    run_lmp("read_restart half.restart\n" + RUN + "run 2000\n" + DUMP, workdir, 2, name="in.second")
    assert np.abs(final_state(workdir) - reference).max() < 1e-9

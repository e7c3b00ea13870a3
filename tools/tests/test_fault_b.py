"""Fault Model B ("Study of fracture process of an earthquake fault", the fault paper): element
counts, the rupture-velocity fit, the generated scene running in build/lmp, the barrier
results, and bad parameters."""
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from edemgen import lammps_run, lattices, materials
from edemgen.analysis import rupture
from edemgen.edem_outputs import cause_code, spring_count
from edemgen.errors import ParameterError
from edemgen.scenes import fault_b

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_element_and_boundary_counts_are_the_papers():
    points, types = fault_b.elements(fault_b.FaultB())
    assert len(points) == 1500
    assert (types == fault_b.INNER).sum() == 894
    assert (types != fault_b.INNER).sum() == 606
    assert np.ptp(points[:, 0]) + 2 * fault_b.FaultB().radius == pytest.approx(1502.5)    # 1500 m + the row offset


def test_every_neighbour_pair_gets_a_pore_spring():
    points, element_types = fault_b.elements(fault_b.FaultB())
    pairs, types, incited_type = fault_b.springs_and_types(points, fault_b.FaultB(), element_types)
    assert len(pairs) == lattices.nearest_neighbour_bond_count("hex", (300, 5))
    assert (types == incited_type).sum() == 1


def test_random_barrier_levels_only_in_the_right_half():
    points, element_types = fault_b.elements(fault_b.FaultB())
    scene = fault_b.FaultB(barrier="random")
    pairs, types, incited_type = fault_b.springs_and_types(points, scene, element_types)
    level = (types - 1) % len(scene.levels())
    x = 0.5 * (points[pairs[:, 0], 0] + points[pairs[:, 1], 0])
    fault = types < incited_type    # not incited, not between boundary elements
    assert set(level[(x < 750) & fault]) == {0}
    assert len(set(level[(x > 750) & fault])) == len(fault_b.RANDOM_LEVELS)


def test_velocity_fit_recovers_a_known_speed():
    rng = np.random.default_rng(5)
    x = rng.uniform(0, 1500, 4000)
    t = x / 2670.0 + rng.uniform(0, 0.004, x.size)    # failures at and behind the front
    velocity, _ = rupture.rupture_velocity(t, x)
    assert velocity == pytest.approx(2670.0, rel=0.01)
    with pytest.raises(ParameterError):
        rupture.rupture_velocity(t[:2], x[:2])


def test_generated_scene_runs_and_keeps_every_spring_accounted_for(tmp_path):
    summary = fault_b.generate(fault_b.FaultB(rupture_time=0.05), tmp_path / "b")
    assert summary["inner"] == 894 and summary["boundary"] == 606
    script = (tmp_path / "b" / "in.rupture").read_text()
    assert script.count("bond_coeff") == summary["spring_classes"] + 2    # + incited, boundary
    assert " gravity " not in script and "edem/excite" not in script    # only what it needs
    times, x, _, causes = fault_b.run_rupture(tmp_path / "b", nprocs=2)
    log = (tmp_path / "b" / "log.rupture").read_text()
    loop = [line for line in log.splitlines() if line.startswith("Loop time")][-1]
    assert loop.endswith("with 1500 atoms")    # none lost
    thermo = lammps_run.thermo_table(log, fault_b.THERMO)
    assert len(thermo["step"]) >= 3
    counts = [thermo[spring_count(name)] for name in ("intact", "tension", "shear")]
    assert (sum(counts) == summary["pore_springs"]).all()
    assert len(times) > 1 and x.max() > 100.0    # the rupture has started from the incitement
    assert set(causes) <= {cause_code("tension"), cause_code("shear")}


@pytest.fixture(scope="module")
def barrier_runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("barriers")
    runs = {}
    for barrier in ("0", "10", "20", "30"):
        folder = base / barrier
        fault_b.generate(fault_b.FaultB(barrier=barrier), folder)
        runs[barrier] = fault_b.run_rupture(folder, nprocs=2)
    return runs


def barrier_speed(run):
    """The front's speed over the barrier half if it got through (1400 m of 1500), else None."""
    times, x, _, _ = run
    return fault_b.front_speeds(times, x)["in_barrier"] if x.max() > 1400 else None


def test_barriers_slow_and_stop_the_rupture(barrier_runs):
    """The fault paper's Fig. 9: the rupture runs through the standard strip at about 0.9 Vp,
    slows in a 10 % stronger right half, more in a 20 % stronger one, passes both, and cannot
    penetrate a 30 % stronger one."""
    scene = fault_b.FaultB()
    vp = materials.Material(scene.E, scene.nu, scene.rho).vp
    speed = {barrier: barrier_speed(run) for barrier, run in barrier_runs.items()}
    assert None not in (speed["0"], speed["10"], speed["20"])    # through the strip
    assert speed["0"] == pytest.approx(0.9 * vp, rel=0.1)
    assert speed["0"] > 1.05 * speed["10"] and speed["10"] > 1.05 * speed["20"]
    assert barrier_runs["30"][1].max() < 1000    # stopped in the barrier


def test_the_springs_give_the_lattice_p_waves_at_vp_or_the_chain_formulas():
    """By default the chain formula's springs are scaled until the hexagonal lattice carries P
    waves at Vp (0.8: its factor sqrt(3/8 (3 + K_S / K_N)) = 1.118 squared), K_S / K_N and the
    time step's share of the stability limit kept; springs_from chain keeps the formula."""
    calibrated, chain = fault_b.fault_springs(fault_b.FaultB()), fault_b.fault_springs(fault_b.FaultB(springs_from="chain"))
    assert lattices.lattice_speed("hex", calibrated) == pytest.approx(calibrated.vp, rel=1e-12)
    assert lattices.lattice_speed("hex", chain) == pytest.approx(1.118034 * chain.vp, rel=1e-6)
    assert calibrated.KN / chain.KN == pytest.approx(0.8) and calibrated.ks_pore / chain.ks_pore == pytest.approx(0.8)
    assert calibrated.KS / calibrated.KN == pytest.approx(chain.KS / chain.KN)
    assert calibrated.dt * math.sqrt(calibrated.KN) == pytest.approx(chain.dt * math.sqrt(chain.KN))


def test_the_rupture_runs_at_a_share_of_the_lattices_p_speed_whatever_vp_names_the_springs(barrier_runs, tmp_path):
    """Stiffer springs (the chain formula's, 1.25 times the default's) make a faster lattice and a
    rupture faster in the same proportion: the loads and strengths scale with the stiffness, the
    times with its square root."""
    scene = fault_b.FaultB(springs_from="chain", rupture_time=0.35)
    fault_b.generate(scene, tmp_path / "chain")
    times, x, _, _ = fault_b.run_rupture(tmp_path / "chain", nprocs=2)

    def p_speed(scene):
        return lattices.lattice_speed("hex", fault_b.fault_springs(scene))

    chain = fault_b.front_speeds(times, x)["before_barrier"] / p_speed(scene)
    default = fault_b.front_speeds(*barrier_runs["0"][:2])["before_barrier"] / p_speed(fault_b.FaultB())
    assert chain == pytest.approx(default, rel=0.01)


def test_rupture_speed_survives_finer_elements(barrier_runs, tmp_path):
    """Four times as many elements (r = 1.25 m, the nucleation patch as long): the standard
    case's speed over the left half within 10 % of the paper's resolution."""
    fault_b.generate(fault_b.FaultB(radius=1.25, rupture_time=0.35), tmp_path / "fine")
    times, x, _, _ = fault_b.run_rupture(tmp_path / "fine", nprocs=2)
    coarse = fault_b.front_speeds(*barrier_runs["0"][:2])["before_barrier"]
    fine = fault_b.front_speeds(times, x)["before_barrier"]
    assert fine == pytest.approx(coarse, rel=0.1)


def test_slip_weakening_slows_the_rupture_and_only_the_fault_springs_weaken(barrier_runs, tmp_path):
    """Springs that slide 2 cm before they fail (slip_weakening; C / k_s, their elastic slip at the
    cohesion, is 1.9 cm at r = 2.5 m) take the cohesion's work C D_c / 2 from the front: it runs
    slower than with the paper's brittle springs, and still through the strip. With 1 cm the
    cohesion would fall faster than the springs unload: they fail as brittle ones, and the
    front runs as the brittle one (only the classes without cohesion still slide 1 cm at mu Fn
    before they fail). The incited and the boundary springs do not weaken."""
    fronts = {}
    for dc in (0.02, 0.01):
        summary = fault_b.generate(fault_b.FaultB(slip_weakening=dc), tmp_path / f"b{dc}")
        coefficients = [line for line in (tmp_path / f"b{dc}" / "in.rupture").read_text().splitlines()
                        if line.startswith("bond_coeff")]
        assert sum(f"slip_weakening {dc}" in line for line in coefficients) == summary["spring_classes"]
        fronts[dc] = fault_b.run_rupture(tmp_path / f"b{dc}", nprocs=2)
    brittle = fault_b.front_speeds(*barrier_runs["0"][:2])["before_barrier"]
    times, x, _, _ = fronts[0.02]
    assert x.max() > 1400
    assert fault_b.front_speeds(times, x)["before_barrier"] < 0.9 * brittle
    times, x, _, _ = fronts[0.01]
    assert fault_b.front_speeds(times, x)["before_barrier"] == pytest.approx(brittle, rel=0.01)


def test_nucleation_patch_has_a_physical_length():
    """The incited springs join the bottom row to the row above within the patch: one at the
    paper's r = 2.5 m, four at r = 0.625 m for the same 2.5 m, eight for 5 m."""
    for radius, length, count in ((2.5, 2.5, 1), (0.625, 2.5, 4), (0.625, 5.0, 8)):
        scene = fault_b.FaultB(radius=radius, nucleation=length)
        points, element_types = fault_b.elements(scene)
        pairs, types, incited_type = fault_b.springs_and_types(points, scene, element_types)
        incited = pairs[types == incited_type]
        assert len(incited) == count
        assert (element_types[incited].min(axis=1) == fault_b.INNER).all()
        assert (points[incited, 1].min(axis=1) == 0.0).all()


def test_boundary_springs_have_their_own_unbreakable_type(tmp_path):
    """Springs between two boundary elements: their own type, never failing, also when the
    absorbing ends move."""
    scene = fault_b.FaultB(ends="absorbing", rupture_time=0.3)
    points, element_types = fault_b.elements(scene)
    pairs, types, incited_type = fault_b.springs_and_types(points, scene, element_types)
    boundary = (element_types[pairs] != fault_b.INNER).all(axis=1)
    assert (types[boundary] == fault_b.boundary_type(incited_type)).all()
    assert (types[~boundary] != fault_b.boundary_type(incited_type)).all()
    fault_b.generate(scene, tmp_path / "b")
    script = (tmp_path / "b" / "in.rupture").read_text()
    assert f"bond_coeff      {fault_b.boundary_type(incited_type)} " in script
    assert "ends_boundary ends addforce" in script and "hold_ends" not in script.split("read_restart")[1]
    times, _, _, _ = fault_b.run_rupture(tmp_path / "b", nprocs=2)
    assert len(times) > 100    # the rupture runs
    failed = lammps_run.read_local_dump(tmp_path / "b" / "failures.dump")
    ends = np.c_[failed["id1"], failed["id2"]].astype(int) - 1
    assert (element_types[ends] == fault_b.INNER).any(axis=1).all()    # no boundary spring failed
    log = (tmp_path / "b" / "log.rupture").read_text()
    assert [line for line in log.splitlines() if line.startswith("Loop time")][-1].endswith("with 1500 atoms")


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "edemgen", *args], capture_output=True, text=True,
                          cwd=ROOT / "tools", env={**os.environ, "PYTHONPATH": str(ROOT / "tools")})


def test_bad_choices_are_rejected_by_the_scene_itself():
    for bad in ({"springs_from": "cube"}, {"ends": "open"}, {"barrier": "40"}):
        with pytest.raises(ParameterError, match=next(iter(bad))):
            fault_b.FaultB(**bad).validate()


@pytest.mark.parametrize("args, message", [(["--barrier", "40"], "barrier"),
                                           (["--strength-ratio", "1.5"], "strength_ratio"),
                                           (["--shear", "-1"], "shear"),
                                           (["--nucleation", "1"], "nucleation"),
                                           (["--ends", "open"], "ends"),
                                           (["--springs-from", "cube"], "springs"),
                                           (["--slip-weakening", "-0.01"], "slip_weakening")])
def test_bad_parameters_exit_2_and_write_nothing(tmp_path, args, message):
    done = run_cli("fault-b", *args, "--out", str(tmp_path / "b"))
    assert done.returncode == 2
    assert message in done.stderr
    assert list(tmp_path.iterdir()) == []

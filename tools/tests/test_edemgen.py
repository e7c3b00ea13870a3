"""edemgen: material formulas against hand-computed values, lattice pore-spring counts against
closed forms, generated scenes that run in build/lmp, and bad parameters."""
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from edemgen import lammps_input, lammps_run, lattices, materials
from edemgen.edem_outputs import spring_count
from edemgen.errors import ParameterError
from edemgen.materials import Material
from edemgen.scenes import block

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONCRETE = Material(E=30e9, nu=0.2, rho=2400.0)


def test_wave_speeds_by_hand():
    # Vp = sqrt(30e9 * 0.8 / (2400 * 1.2 * 0.6)) = sqrt(1.3888e7); Vs = sqrt(30e9 / 5760)
    assert CONCRETE.vp == pytest.approx(3726.779962, rel=1e-9)
    assert CONCRETE.vs == pytest.approx(2282.177323, rel=1e-9)


def test_composite_stiffness_2d_is_the_bridge_papers_formula_and_3d_its_sphere_counterpart():
    """2D: eq. 8a and 8b of "Three dimensional extended distinct element method applied to bridge
    collapse analysis"; 3D: the sphere counterpart of edemgen.materials."""
    KN2, KS2 = materials.composite_stiffness(CONCRETE, 0.5, 2)
    assert KN2 == pytest.approx(math.pi / 4 * 2400 * 3726.779962 ** 2, rel=1e-9)    # eq. 8a
    assert KS2 == pytest.approx(math.pi / 4 * 2400 * 2282.177323 ** 2, rel=1e-9)    # eq. 8b
    KN3, _ = materials.composite_stiffness(CONCRETE, 0.5, 3)
    assert KN3 == pytest.approx(math.pi / 3 * 2400 * 0.5 * 3726.779962 ** 2, rel=1e-9)
    # the chain of these elements carries waves at Vp: V = 2 r sqrt(K / m)
    m = materials.element_mass(2400, 0.5, 3)
    assert 1.0 * math.sqrt(KN3 / m) == pytest.approx(CONCRETE.vp, rel=1e-12)


def test_split_dashpots_and_time_step():
    s = materials.springs_for(CONCRETE, 0.5, 3, s_n=0.25, s_s=0.5, damping=0.05, safety=0.2)
    assert s.kn_element + s.kn_pore == pytest.approx(s.KN)          # eq. 9a
    assert s.kn_pore == pytest.approx(0.25 * s.kn_element)           # eq. 10a
    assert s.ks_pore == pytest.approx(0.5 * s.ks_element)            # eq. 10b
    assert s.gamma_n_element == pytest.approx(2 * 0.05 * math.sqrt(s.kn_element * s.mass / 2))
    assert s.dt == pytest.approx(0.2 * 1.0 / CONCRETE.vp)            # eq. 11


@pytest.mark.parametrize("kwargs, message", [
    (dict(E=30e9, nu=0.5, rho=2400), "Poisson"), (dict(E=30e9, nu=0.7, rho=2400), "Poisson"),
    (dict(E=-1, nu=0.2, rho=2400), "Young"), (dict(E=30e9, nu=0.2, rho=0), "density")])
def test_bad_material(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        Material(**kwargs)


def test_negative_radius():
    with pytest.raises(ParameterError, match="radius"):
        materials.springs_for(CONCRETE, -0.5, 3)


@pytest.mark.parametrize("kind, counts", [("square", (7, 4)), ("hex", (9, 5)), ("hex", (8, 6)),
                                          ("sc", (5, 4, 3))])
def test_pore_springs_of_a_lattice_match_the_closed_form(kind, counts):
    points = lattices.lattice_points(kind, counts, 1.0)
    pairs = lattices.pore_spring_pairs(points, 0.5, 1.05)
    assert len(pairs) == lattices.nearest_neighbour_bond_count(kind, counts)


def test_fcc_interior_sites_have_twelve_neighbours():
    points = lattices.lattice_points("fcc", (4, 4, 4), 1.0)
    pairs = lattices.pore_spring_pairs(points, 0.5, 1.05)
    count = np.bincount(pairs.ravel(), minlength=len(points))
    interior = np.all((points > 1.5) & (points < points.max(axis=0) - 1.5), axis=1)
    assert interior.sum() > 0
    assert set(count[interior]) == {12}


def spring_counts_of_run(folder):
    screen = lammps_run.run("in.block", folder, nprocs=2, log="none", timeout=300)
    thermo = lammps_run.thermo_table(screen, block.THERMO)
    loop = [line for line in screen.splitlines() if line.startswith("Loop time")][-1]
    return thermo, int(loop.split("with")[1].split()[0])


@pytest.mark.parametrize("kind, counts, extra", [
    ("sc", (6, 3, 3), dict(base=True, gravity=True, excite=(3.0, 2.94, 2.94, 2.94))),
    ("hex", (12, 5), dict(base=True, gravity=True)),
    ("square", (10, 4), dict())])
def test_generated_block_runs_without_losing_atoms(tmp_path, kind, counts, extra):
    scene = block.Block(lattice=kind, counts=counts, steps=300, **extra)
    summary = block.write_block(scene, tmp_path / "scene")
    thermo, atoms_at_end = spring_counts_of_run(tmp_path / "scene")
    assert atoms_at_end == summary["elements"]
    assert int(thermo[spring_count("intact")][0]) == lattices.nearest_neighbour_bond_count(kind, counts)
    script = (tmp_path / "scene" / "in.block").read_text()
    commands = "\n".join(line for line in script.splitlines() if not line.startswith("#"))
    # only what the scene needs
    assert (" gravity " in commands) == bool(extra.get("gravity"))
    assert ("edem/excite" in commands) == bool(extra.get("excite"))
    assert ("enforce2d" in commands) == (scene.dim == 2)
    assert f"timestep        {summary['dt']:.10g}" in script


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "edemgen", *args], capture_output=True, text=True,
                          cwd=ROOT / "tools", env={**os.environ, "PYTHONPATH": str(ROOT / "tools")})


def test_cli_help_on_every_subcommand():
    for sub in ("materials", "block"):
        done = run_cli(sub, "--help")
        assert done.returncode == 0 and "usage" in done.stdout


@pytest.mark.parametrize("args, message", [
    (["block", "--radius", "-1"], "radius"), (["block", "--nu", "0.5"], "Poisson"),
    (["block", "--beta", "1.0"], "beta"), (["block", "--gravity"], "base"),
    (["block", "--run", "--threads", "0"], "threads = 0 must be a whole number")])
def test_cli_bad_parameters_exit_2_and_write_nothing(tmp_path, args, message):
    out = tmp_path / "scene"
    done = run_cli(*args, "--out", str(out))
    assert done.returncode == 2
    assert message in done.stderr
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_cli_threads_need_the_openmp_package(tmp_path):
    """--threads 2 on a LAMMPS without OPENMP: refused before anything is written."""
    fake = tmp_path / "lmp"
    fake.write_text("#!/bin/sh\nprintf 'Installed packages:\\n\\nBPM EDEM GRANULAR\\n\\nList of individual style "
                    "options'\n")
    fake.chmod(0o755)
    out = tmp_path / "scene"
    done = subprocess.run([sys.executable, "-m", "edemgen", "block", "--run", "--threads", "2", "--out", str(out)],
                          capture_output=True, text=True, cwd=ROOT / "tools",
                          env={**os.environ, "PYTHONPATH": str(ROOT / "tools"), "EDEM_LMP": str(fake)})
    assert done.returncode == 2 and "2 threads per rank need the edem/omp styles" in done.stderr
    assert not out.exists()


@pytest.mark.skipif("OPENMP" not in lammps_run.installed_packages(), reason="this LAMMPS is built without OPENMP")
def test_cli_runs_a_scene_on_threads(tmp_path):
    out = tmp_path / "cypress"
    done = run_cli("frame", "--kind", "cypress", "--duration", "0.02", "--run", "--np", "1", "--threads", "2",
                   "--out", str(out))
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert "-sf omp -pk omp 2" in done.stdout and "collapse mode of the collapse paper" in done.stdout
    log = (out / "log.frame").read_text()
    assert "Last active /omp style is bond_style edem/omp" in log and "pair edem/omp" in log


def test_cli_unknown_scene_exits_2():
    done = run_cli("bridge-of-nowhere")
    assert done.returncode == 2


def test_clipping_a_block_to_a_shape():
    """An L-shaped column-and-beam cut from a square lattice keeps exactly the sites inside."""
    points = lattices.lattice_points("square", (10, 10), 1.0)
    shape = lambda x, y, z: x < 2.5 or y > 6.5    # noqa: E731
    kept = lattices.clip(points, shape)
    assert len(kept) == 3 * 10 + 7 * 3
    assert all(shape(*p) for p in kept)


def test_runs_are_read_from_the_screen_output():
    """A "post no" run (no breakdown) and a full one with the breakdown's average column."""
    from edemgen import lammps_run

    screen = """Loop time of 0.5 on 2 procs for 0 steps with 10 atoms

Loop time of 12.25 on 2 procs for 300 steps with 1500 atoms

Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 1.0        | 1.5        | 2.0        |   1.0 | 12.24
Bond    | 3.0        | 3.25       | 3.5        |   1.0 | 26.53
Output  | 0.1        | 0.2        | 0.3        |   1.0 |  1.63
Other   |            | 0.75       |            |       |  6.12
"""
    first, second = lammps_run.runs(screen)
    assert (first["steps"], first["atoms"], first["sections"]) == (0, 10, {})
    assert (second["loop_s"], second["procs"], second["steps"], second["atoms"]) == (12.25, 2, 300, 1500)
    assert second["sections"] == {"Pair": 1.5, "Bond": 3.25, "Output": 0.2, "Other": 0.75}
    assert lammps_run.loop_times(screen) == [0.5, 12.25]


def test_shaken_run_ends_the_excitation_after_its_seconds():
    w = lammps_input
    assert w.shaken_run(100, 0.01, None) == [w.run(100)]
    assert w.shaken_run(100, 0.01, 0.3) == [w.run(30), w.command("unfix", "shake"), w.run(70)]
    assert w.shaken_run(100, 0.01, 5.0) == [w.run(100)]            # longer than the run: all of it

"""The examples of examples/edem do not rot.

Every example folder's input runs for a few steps (its run lines shortened, in a scratch copy
of the folder) without an error, and each short run shows one fact of the example's physics
that a broken package would not reproduce. Every folder has its input, logs at 1 and 4 ranks
that belong to the input as it is now, and a line in examples/edem/README.md.
"""
import re
import shutil

import numpy as np
import pytest

from conftest import LMP, SOURCE_DIR, run_lmp
from edemgen.lammps_run import read_local_dump, thermo_table

EXAMPLES = SOURCE_DIR / "examples" / "edem"
FOLDERS = sorted(p.name for p in EXAMPLES.iterdir() if p.is_dir())
RUN_LINE = re.compile(r"^run\s+\S+.*$", re.M)
SPRINGS = ["c_springs[1]", "c_springs[2]", "c_springs[3]", "c_springs[4]", "c_springs[5]"]


def run_short(example, steps, tmp_path):
    """Run examples/edem/<example>/in.<example> on 1 rank with its run lines, in order,
    replaced by `run steps[k]`; returns its screen output and the scratch folder."""
    assert LMP.exists(), f"{LMP} is missing"
    folder = EXAMPLES / example
    text = (folder / f"in.{example}").read_text()
    found = RUN_LINE.findall(text)
    assert len(found) == len(steps), f"in.{example} has {len(found)} run lines: {found}"
    lines = iter(steps)
    text = RUN_LINE.sub(lambda _: f"run             {next(lines)}", text)
    workdir = tmp_path / example
    workdir.mkdir()
    for path in folder.iterdir():    # the files the input reads (records), not its logs
        if path.is_file() and not path.name.startswith(("log.", "in.")):
            shutil.copy(path, workdir)
    screen = run_lmp(text, workdir, 1, name=f"in.{example}")
    assert "ERROR" not in screen
    assert "Total wall time" in screen
    return screen, workdir


def last(table, name):
    return table[name][-1]


def check_pore_springs(tmp_path):
    """The bar is torn: springs fail by tension and by shear, and every spring there was is
    either intact or counted once as failed (two-stage no removes failed springs)."""
    screen, _ = run_short("pore-springs", [400], tmp_path)
    t = thermo_table(screen, ["step", "c_springs[1]", "c_springs[3]", "c_springs[4]"])
    assert last(t, "c_springs[3]") > 0 and last(t, "c_springs[4]") > 0
    assert last(t, "c_springs[1]") + last(t, "c_springs[3]") + last(t, "c_springs[4]") == t["c_springs[1]"][0]


def check_lattice_crack(tmp_path):
    """Springs break by tension, and the first one to break is at the notch tip (x = 10
    cells of 2r = 0.2 m, at mid-height y = 6 cells of 2 sqrt(3) r): the crack starts there."""
    screen, workdir = run_short("lattice-crack", [2000], tmp_path)
    t = thermo_table(screen, ["step", "c_springs[3]"])
    assert last(t, "c_springs[3]") > 0
    failures = read_local_dump(workdir / "failures.dump")
    assert len(failures["step"]) > 0 and set(failures["cause"]) == {1.0}
    first = np.argmin(failures["step"])
    tip_x, tip_y = 10 * 0.02, 6 * 0.02 * np.sqrt(3)
    assert abs(failures["x"][first] - tip_x) < 0.04 and abs(failures["y"][first] - tip_y) < 0.03


def check_two_stage(tmp_path):
    """Compressed, then sheared: springs crack, none is removed (intact + cracked stays the
    number of springs), and the cracked block still carries compression."""
    screen, _ = run_short("two-stage", [2000, 1500], tmp_path)
    t = thermo_table(screen, ["step", "c_springs[1]", "c_springs[2]", "v_Fn"], last=True)
    total = thermo_table(screen, ["step", "c_springs[1]"])["c_springs[1]"][0]
    assert last(t, "c_springs[2]") > 0
    assert last(t, "c_springs[1]") + last(t, "c_springs[2]") == total
    assert last(t, "v_Fn") > 0


def check_pour(tmp_path):
    """The spheres gain kinetic energy as they fall, and lose nearly all of it on the floor."""
    screen, _ = run_short("pour", [10000], tmp_path)
    ke = thermo_table(screen, ["step", "c_ke"])["c_ke"]
    assert ke.max() > 2 * ke[0]
    assert ke[-1] < 0.05 * ke.max()


def check_fault_strip(tmp_path):
    """Nothing fails while the strip is loaded; once the patch is weakened, the rupture runs
    along the fault: many springs fail, all on the fault, over most of the strip's length."""
    screen, workdir = run_short("fault-strip", [2000, 10000, 1000, 1000], tmp_path)
    t = thermo_table(screen, ["step", "c_springs[1]"])
    total = t["c_springs[1]"][0]
    assert np.all(t["c_springs[1]"][t["step"] <= 13000] == total)
    assert last(t, "c_springs[1]") < total - 30
    failures = read_local_dump(workdir / "failures.dump")
    fault_y = 1.75 * 0.02 * np.sqrt(3)    # between the rows at 1.5 and 2 cells of 2 sqrt(3) r
    assert np.all(np.abs(failures["y"] - fault_y) < 0.005)
    assert np.ptp(failures["x"]) > 0.6    # of the 1.2 m strip


def example_variables(example, names):
    """The values of the input's `variable NAME equal NUMBER-EXPRESSION` lines (numbers, * and /)."""
    text = (EXAMPLES / example / f"in.{example}").read_text()
    found = dict(re.findall(r"^variable\s+(\w+)\s+equal\s+([0-9.eE+*/-]+)\s", text, re.M))
    return [float(eval(found[name], {"__builtins__": {}})) for name in names]


def ramped_sine(t, f, amplitude, ramp):
    """fix edem/excite sine with ramp: a_g = d2/dt2 (e u_s), e the quintic smoothstep."""
    w, tau = 2 * np.pi * f, min(t / ramp, 1.0)
    e = tau ** 3 * (10 - 15 * tau + 6 * tau ** 2)
    de = 30 * tau ** 2 * (1 - tau) ** 2 / ramp if tau < 1 else 0.0
    d2e = 60 * tau * (1 - tau) * (1 - 2 * tau) / ramp ** 2 if tau < 1 else 0.0
    u, v, a = -amplitude / w ** 2 * np.sin(w * t), -amplitude / w * np.cos(w * t), amplitude * np.sin(w * t)
    return d2e * u + 2 * de * v + e * a


def check_frame(tmp_path):
    """The frame is shaken: the ground acceleration is non-zero and the ramped sine of the
    input's frequency and amplitude, and the beam sways."""
    screen, _ = run_short("frame", [2000], tmp_path)
    t = thermo_table(screen, ["step", "time", "f_shake[1]", "v_drift"])
    f, amplitude, ramp = example_variables("frame", ["freq", "amax", "ramp"])
    assert abs(last(t, "f_shake[1]")) > 0
    for time, accel in zip(t["time"], t["f_shake[1]"]):
        assert accel == pytest.approx(ramped_sine(time, f, amplitude, ramp), rel=1e-5, abs=1e-9)
    assert abs(last(t, "v_drift")) > 0


def check_excite(tmp_path):
    """The record drives the ground: its acceleration varies and it has moved the foundation."""
    screen, _ = run_short("excite", [1000], tmp_path)
    t = thermo_table(screen, ["step", "f_quake[1]", "f_quake[7]", "c_ke"])
    assert len(set(t["f_quake[1]"])) > 1 and np.all(t["f_quake[1]"] != 0)
    assert last(t, "f_quake[7]") != 0
    assert last(t, "c_ke") > 0


CHECKS = {"pore-springs": check_pore_springs, "lattice-crack": check_lattice_crack,
          "two-stage": check_two_stage, "pour": check_pour, "fault-strip": check_fault_strip,
          "frame": check_frame, "excite": check_excite}


@pytest.mark.parametrize("example", FOLDERS)
def test_example_runs_and_shows_its_physics(example, tmp_path, lmp_exe):
    assert example in CHECKS, (f"examples/edem/{example} has no short run in {__file__}: add one "
                               "with a physical check")
    CHECKS[example](tmp_path)


def test_every_check_has_its_example():
    assert sorted(CHECKS) == FOLDERS


def logs_of(example):
    return {n: EXAMPLES / example / f"log.4Feb2025.{example}.g++.{n}" for n in (1, 4)}


@pytest.mark.parametrize("example", FOLDERS)
def test_example_has_input_logs_and_readme_line(example):
    folder = EXAMPLES / example
    source = folder / f"in.{example}"
    assert source.is_file(), f"{folder} has no in.{example}"
    readme = (EXAMPLES / "README.md").read_text()
    assert re.search(rf"^- `{re.escape(example)}/`: .*`mpirun -np 4 lmp -in in\.{re.escape(example)}`$",
                     readme, re.M), f"examples/edem/README.md has no line for {example}"
    input_lines = [line for line in source.read_text().splitlines() if line.strip()]
    for nprocs, log in logs_of(example).items():
        assert log.is_file(), f"{log} is missing"
        text = log.read_text()
        assert "ERROR" not in text and "Total wall time" in text, f"{log} is not a complete run"
        assert re.search(rf"^Loop time of .* on {nprocs} procs ", text, re.M), f"{log} is not a {nprocs}-rank run"
        # LAMMPS echoes every input line: a log made before the input last changed lacks some
        stale = [line for line in input_lines if line not in text.splitlines()]
        assert not stale, f"{log} was not made with the current in.{example} (lacks: {stale[:3]})"


@pytest.mark.parametrize("example", [f for f in FOLDERS if "c_springs[1]" in (EXAMPLES / f / f"in.{f}").read_text()])
def test_logs_at_1_and_4_ranks_agree_on_the_spring_counts(example):
    counts = {}
    for nprocs, log in logs_of(example).items():
        text = log.read_text()
        present = [name for name in SPRINGS if re.search(rf"^\s*Step .*{re.escape(name)}", text, re.M)]
        counts[nprocs] = {name: last(thermo_table(text, ["step", name], last=True), name) for name in present}
    assert counts[1] == counts[4]

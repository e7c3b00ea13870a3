"""Checkpoints and `edemgen resume` (checkpoints.py): the resumed input, the dumps and the log cut
back to a checkpoint, and a frame run killed with SIGKILL and resumed on 2 ranks that ends
exactly as the uninterrupted run."""
import math
import os
import pathlib
import re
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from edemgen import __main__ as cli
from edemgen import checkpoints, lammps_run
from edemgen import lammps_input as w
from edemgen.errors import ParameterError
from edemgen.scenes import frames

SCENE = f"""# a scene
units           si
atom_style      bpm/sphere
atom_modify     map array
read_data       scene.data extra/special/per/atom 30
set             type 1 density/disc 2400.0
pair_style      edem
pair_coeff      * * 1 2 0.6 3 4
bond_style      edem store/local failures 500 id1 id2 time x y z cause
bond_coeff      1 1 2 1.01 3 0.5 4 5
group           free type 1
fix             integrate free nve/sphere disc
fix             settle free viscous 3.0
dump            settling all custom 100 settling.dump id x y
dump_modify     settling sort id
thermo          100
run             1000
unfix           settle
undump          settling
velocity        free set 0 0 0
reset_timestep  0
fix             shake free edem/excite sine 1 2 0 NULL ramp 1
fix             modal_damping free viscous 2.5 scale 2 3.0
run             0 post no
{w.PRODUCTION}
restart         500 restart.a restart.b
dump            failures all local 500 failures.dump f_failures[*]
dump            snapshots all image 1000 snapshot.*.png type diameter
fix             speed all ave/time 100 1 100 c_thermo_temp file speed.txt
run             1500
unfix           shake
run             1000
"""


def test_the_resumed_input_keeps_what_the_restart_file_does_not_hold():
    lines = checkpoints.resume_input(SCENE, "restart.b", 1000).splitlines()
    assert lines[:2] == ["atom_modify     map array", "read_restart    restart.b"]
    for gone in ("set ", "pair_style", "bond_style", "group", "velocity", "reset_timestep", "settle", "units"):
        assert not any(line.startswith(gone) or gone in line for line in lines), gone
    assert "fix             shake free edem/excite sine 1 2 0 NULL ramp 1" in lines
    assert "fix             modal_damping free viscous 2.5 scale 2 3.0" in lines
    production = lines[lines.index(w.PRODUCTION):]
    assert lines[lines.index(w.PRODUCTION) - 1] == "run             0 post no"
    assert production[1:] == ["restart         500 restart.a restart.b",
                              "dump            failures all local 500 failures.dump f_failures[*]",
                              "dump_modify     failures append yes",
                              "dump            snapshots all image 1000 snapshot.*.png type diameter",
                              "fix             speed all ave/time 100 1 100 c_thermo_temp append speed.txt",
                              "run             1500 upto", "unfix           shake", "run             2500 upto"]


def test_runs_done_before_the_checkpoint_are_skipped_and_what_follows_them_kept():
    production = checkpoints.resume_input(SCENE, "restart.a", 2000).split(w.PRODUCTION)[1].splitlines()
    assert "run             1500 upto" not in production
    assert production[-2:] == ["unfix           shake", "run             2500 upto"]


def test_an_input_without_production_or_known_start_is_refused():
    with pytest.raises(ParameterError, match="no production marker"):
        checkpoints.resume_input(SCENE.replace(w.PRODUCTION, "# none"), "restart.a", 500)
    unknown = SCENE.replace("read_data       scene.data", "read_restart    earlier.restart").replace(
        "reset_timestep  0\n", "")
    with pytest.raises(ParameterError, match="cannot tell the step"):
        checkpoints.resume_input(unknown, "restart.a", 500)


def test_resume_says_what_a_folder_lacks(tmp_path):
    with pytest.raises(ParameterError, match="has no edemgen.json"):
        checkpoints.resume(tmp_path, 2)
    (tmp_path / checkpoints.RUN_RECORD).write_text('{"input": "in.x", "log": "log.x"}')
    with pytest.raises(ParameterError, match="no whole checkpoint"):
        checkpoints.resume(tmp_path, 2)


def test_the_production_divides_into_whole_checkpoints():
    plain = checkpoints.Production.of(10007, 1e-3, None)
    assert (plain.steps, plain.log_every, plain.checkpoint_every) == (10007, 10007, None)
    assert plain.lines() == [w.PRODUCTION]
    checked = checkpoints.Production.of(10007, 1e-3, 2.5)      # 5 of 2002 steps, none over 2.5 s apart
    assert (checked.steps, checked.log_every, checked.checkpoint_every) == (10010, 2002, 2002)
    assert "restart         2002 restart.a restart.b" in checked.lines()
    with pytest.raises(ParameterError, match="restart_every"):
        checkpoints.check_every(0.0)


def dump_text(steps):
    return "".join(f"ITEM: TIMESTEP\n{s}\nITEM: NUMBER OF ENTRIES\n1\nITEM: ENTRIES a\n{s}\n" for s in steps)


def test_dumps_are_cut_back_to_the_checkpoint_and_keep_its_first_snapshot(tmp_path):
    """Up to the checkpoint the killed run's snapshots stay (a failure log's at the checkpoint
    holds its failures); the resumed run's setup writes that step again, which goes."""
    dump = tmp_path / "failures.dump"
    dump.write_text(dump_text([0, 500, 1000, 1500]))
    checkpoints.cut_dump(dump, 1000)
    assert dump.read_text() == dump_text([0, 500, 1000])
    dump.write_text(dump.read_text() + dump_text([1000]).replace("\n1\n", "\n0\n") + dump_text([1500]))
    checkpoints.drop_repeated_snapshots(dump)
    assert dump.read_text() == dump_text([0, 500, 1000, 1500])
    dump.write_text(dump_text([0, 500]) + "ITEM: TIMESTEP\n")         # killed as it wrote a step
    checkpoints.cut_dump(dump, 1000)
    assert dump.read_text() == dump_text([0, 500])


def test_time_averages_are_cut_back_to_the_checkpoint_and_keep_each_steps_first_row(tmp_path):
    """A fix ave/time file as a dump: its rows up to the checkpoint stay, a row the kill cut
    short goes, and the resumed run's repeat of the checkpoint's row (and its header) go too."""
    header = "# Time-averaged data for fix speed\n# TimeStep c_thermo_temp\n"
    averages = tmp_path / "speed.txt"
    averages.write_text(header + "500 1.5\n1000 2.5\n1500 3.5\n20")
    assert checkpoints._averages_files(SCENE) == ["speed.txt"]
    checkpoints.cut_rows(averages, 1000)
    assert averages.read_text() == header + "500 1.5\n1000 2.5\n"
    averages.write_text(averages.read_text() + header + "1000 2.5\n1500 3.5\n")
    checkpoints.cut_rows(averages, math.inf)
    assert averages.read_text() == header + "500 1.5\n1000 2.5\n1500 3.5\n"


@pytest.mark.parametrize("options", ["100 2 200 c_thermo_temp", "100 1 100 c_thermo_temp mode vector",
                                     "100 1 100 c_thermo_temp ave running"])
def test_a_time_average_that_cannot_be_continued_row_by_row_is_refused(options):
    scene = SCENE.replace("ave/time 100 1 100 c_thermo_temp", f"ave/time {options}")
    with pytest.raises(ParameterError, match="one row a step only"):
        checkpoints.resume_input(scene, "restart.a", 1000)


def test_the_spliced_log_reads_as_one_run():
    """Killed in the run after the checkpoint at 1000: the killed log to that checkpoint's row,
    then the resumed run's production tables, as the uninterrupted run writes them."""
    killed = ["header\n", w.PRODUCTION + "\n", "run 1000\n", "   Step Time\n", "0 0\n", "500 0.5\n",
              "1000 1.0\n", "Loop time\n", "run 1000\n", "   Step Time\n", "1000 1.0\n", "1500 1.5\n"]
    resumed = ["read_restart restart.a\n", "   Step Time\n", "1000 1.0\n", "Loop time\n", w.PRODUCTION + "\n",
               "run 2000 upto\n", "   Step Time\n", "1000 1.0\n", "1500 1.5\n", "2000 2.0\n", "Loop time\n"]
    spliced = checkpoints.spliced_log(killed, resumed, 1000)
    assert spliced == killed[:7] + resumed[6:]
    table = checkpoints.production_thermo("".join(spliced), ("step", "time"))
    assert list(table["step"]) == [0, 500, 1000, 1500, 2000]


def test_checkpoints_end_the_production_runs():
    """Every checkpoint ends a run and the next starts after a run 0 (the setups of a resumed
    run); the commands between the scene's own runs stay where they were, and a run resumed
    from a checkpoint skips the runs done."""
    production = checkpoints.Production.of(10007, 1e-3, 2.5)      # checkpoints every 2002 steps
    lines = production.chunked([w.run(5000), "unfix           shake", w.run(5010)])
    again = w.run(0, "post no")
    assert lines == [w.run(2002), again, w.run(2002), again, w.run(996), "unfix           shake", w.run(1006),
                     again, w.run(2002), again, w.run(2002)]
    assert checkpoints._production(lines, 0, 4004) == [w.run(5000, "upto"), "unfix           shake",
                                                        w.run(6006, "upto"), w.run(6006, "upto"), w.run(8008, "upto"),
                                                        w.run(8008, "upto"), w.run(10010, "upto")]
    assert checkpoints.Production.of(100, 1e-3, None).chunked([w.run(100)]) == [w.run(100)]


# -- a frame killed mid-run and resumed ----------------------------------------------------

FRAME = ["frame", "--kind", "pancake", "--amplitude", "1.5", "--duration", "0.6", "--restart-every", "0.1"]


def production_step(folder):
    """The step of the last thermo row of the production in the scene's log (flushed at every
    row with checkpoints), or -1."""
    text = (folder / "log.frame").read_text() if (folder / "log.frame").exists() else ""
    rows = [line.split() for line in text.split(w.PRODUCTION)[-1].splitlines()] if w.PRODUCTION in text else []
    steps = [int(words[0]) for words in rows if words and lammps_run.is_thermo_row(words, words)]
    return steps[-1] if steps else -1


def run_and_kill(folder, after_step):
    """Run the scene's input on 2 ranks; kill -9 every process of it once its log shows the
    production past `after_step`."""
    command = lammps_run.mpirun_command("in.frame", 2, log="log.frame")
    process = subprocess.Popen(command, cwd=folder, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               stdin=subprocess.DEVNULL, start_new_session=True)
    while process.poll() is None and production_step(folder) < after_step:
        time.sleep(0.01)
    assert process.poll() is None, "the run ended before it could be killed"
    session = session_processes(process.pid)
    assert len(session) >= 3          # mpirun and its two ranks (each in a process group of its own)
    for pid in session:
        os.kill(pid, signal.SIGKILL)
    process.wait()
    while session_processes(process.pid):
        time.sleep(0.01)


def session_processes(session):
    """Process IDs of the session `session` (the mpirun started in a session of its own)."""
    pids = []
    for stat in pathlib.Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == session and fields[0] != "Z":
            pids.append(int(stat.parent.name))
    return pids


def snapshots(dump):
    """[(step, its entries in sorted order)] of a text dump. The order is the ranks' atom order
    and the box bounds' last digits are LAMMPS's shrink-wrap margin, which it sets from the box
    a run starts from (see checkpoints.py): neither is the state."""
    result = []
    for line in dump.read_text().splitlines():
        if line.startswith("ITEM: TIMESTEP"):
            result.append([None, []])
        elif result[-1][0] is None:
            result[-1][0] = int(line)
        elif not line.startswith("ITEM:") and len(line.split()) > 3:
            result[-1][1].append(line)
    return [(step, sorted(lines)) for step, lines in result]


def test_a_killed_frame_run_resumes_to_the_uninterrupted_end(tmp_path, capsys):
    """The pancake frame shaken hard (springs fail within the first 0.6 s), checkpointed every
    0.1 s: killed with SIGKILL after its fourth checkpoint and resumed, it writes the same
    failures (springs and times), positions, dumps (their entries: see snapshots) and thermo
    rows as the same input run without a break, bit for bit."""
    killed = tmp_path / "killed"
    cli.main(FRAME + ["--out", str(killed)])
    whole = tmp_path / "whole"
    shutil.copytree(killed, whole)
    lammps_run.run("in.frame", whole, 2, log="log.frame")
    every = int(re.search(r"^restart\s+(\d+)", (whole / "in.frame").read_text(), re.M).group(1))
    run_and_kill(killed, int(4.25 * every))
    capsys.readouterr()
    cli.main(["resume", str(killed)])
    resumed_at = int(re.search(r"from its checkpoint at step (\d+)", capsys.readouterr().out).group(1))
    assert resumed_at == 4 * every
    failures = [lammps_run.read_local_dump(folder / "failures.dump") for folder in (whole, killed)]
    times = failures[0]["time"]
    assert (times <= resumed_at).sum() > 10 and (times > resumed_at).sum() > 10    # before and after it
    for name in ("id1", "id2", "time", "x", "y"):
        assert np.array_equal(failures[0][name], failures[1][name]), name
    for dump in ("failures.dump", "frames.dump", "view.dump", "view-springs.dump"):     # every snapshot
        assert snapshots(whole / dump) == snapshots(killed / dump), dump
    (step, expected), (resumed_step, positions) = (frames.positions_by_step(folder)[-1] for folder in (whole, killed))
    assert resumed_step == step and np.array_equal(positions, expected)
    kept = [keyword for keyword in frames.THERMO if keyword != "cpuremain"]
    tables = [checkpoints.production_thermo((folder / "log.frame").read_text(), kept) for folder in (whole, killed)]
    for name in kept:
        assert np.array_equal(tables[0][name], tables[1][name]), name


def test_a_resume_that_was_killed_joins_the_log_before_the_next(tmp_path):
    """The log of a resumed run killed in its turn is spliced in first: the next resume finds
    the rows up to its own checkpoint, and the log reads as one run."""
    log, resumed = tmp_path / "log.x", tmp_path / "log.x.resumed"
    log.write_text("".join([w.PRODUCTION + "\n", "   Step Time\n", "0 0\n", "500 0.5\n", "1000 1.0\n", "1200 1.2\n"]))
    resumed.write_text("".join(["   Step Time\n", "1000 1.0\n", "Loop time\n", w.PRODUCTION + "\n", "run 3000 upto\n",
                                "   Step Time\n", "1000 1.0\n", "1500 1.5\n", "2000 2.0\n", "2100 2.1\n"]))
    checkpoints._splice_into(log, resumed)
    assert not resumed.exists()
    assert checkpoints._production_steps(log.read_text().splitlines()) == [0, 500, 1000, 1000, 1500, 2000, 2100]


def test_a_block_resumed_from_its_last_but_one_checkpoint_ends_as_it(tmp_path, capsys):
    """A shaken block, run to the end, then resumed from the checkpoint before the last as if
    killed there: the same failures (in its first checkpoint: the cut dump keeps them), the
    same elements in every snapshot, and the report of edemgen resume (a block writes no
    scene.json: the summary comes from edemgen.json)."""
    whole, cut = tmp_path / "whole", tmp_path / "cut"
    cli.main(["block", "--n", "8", "4", "--lattice", "square", "--base", "--excite", "200", "40", "0", "0",
              "--cohesion", "2e4", "--steps", "2000", "--restart-every", "0.02", "--out", str(whole)])
    shutil.copytree(whole, cut)
    for folder in (whole, cut):
        lammps_run.run("in.block", folder, 2, log="log.block")
    newest, step = checkpoints.newest_checkpoint(cut)
    (cut / newest).unlink()
    capsys.readouterr()
    cli.main(["resume", str(cut)])
    assert re.search(r"resumed .* from its checkpoint at step (\d+)", capsys.readouterr().out)
    failures = [lammps_run.read_local_dump(folder / "failures.dump") for folder in (whole, cut)]
    assert len(failures[0]["time"]) > 0 and (failures[0]["time"] > 0).all()
    for name in ("id1", "id2", "time"):
        assert np.array_equal(failures[0][name], failures[1][name]), name
    assert snapshots(whole / "view.dump") == snapshots(cut / "view.dump")

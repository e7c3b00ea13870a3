"""A scene run shows, after each thermo row, one line a person reads: the share of the run done,
the simulated time, elapsed and left, the springs failed so far."""
import io

from edemgen import lammps_run
from edemgen.scenes import block


def test_progress_lines_from_thermo_rows():
    clock = iter([100.0, 100.5, 130.0, 190.0]).__next__
    progress = lammps_run.Progress(clock)
    assert progress.read("   Step          Time       c_springs[1]   c_springs[3]   c_springs[4]   CPULeft\n") is None
    # the setup row: LAMMPS has no estimate yet (CPULeft 0)
    assert progress.read("         0   0   510   0   0   0\n") == \
        "progress: a run starts, t = 0 s simulated, 0 springs failed so far"
    first = progress.read("      1000   0.1   500   7   3   90\n")
    assert first == "progress:  25 % of this run, t = 0.1 s simulated, 30 s elapsed, about 1 min 30 s left, " \
                    "10 springs failed so far"
    last = progress.read("      3000   0.3   480   20   12   0\n")
    assert last.startswith("progress: 100 % of this run") and "32 springs failed so far" in last
    assert "1 min 30 s elapsed, about 0 s left" in last
    assert progress.read("Loop time of 90 on 2 procs for 3000 steps with 100 atoms\n") is None
    assert progress.read("      4000   0.4   480   20   12   0\n") is None    # no run open
    assert lammps_run.duration(3725) == "1 h 02 min"


def test_a_scene_run_streams_its_progress(tmp_path):
    block.write_block(block.Block(counts=(4, 3, 3), steps=200), tmp_path / "b")
    out = io.StringIO()
    lammps_run.run_streaming("in.block", tmp_path / "b", nprocs=1, log="log.block", out=out)
    lines = [line for line in out.getvalue().splitlines() if line.startswith("progress:")]
    assert len(lines) >= 10 and lines[-1].startswith("progress: 100 % of this run")
    assert all("springs failed so far" in line for line in lines)

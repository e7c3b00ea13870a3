"""Per-member failure bookkeeping of structure scenes (edemgen.members) on a synthetic record."""
import numpy as np
import pytest

from edemgen.analysis import members
from edemgen.edem_outputs import FAILURE_VALUES

DUMP = """ITEM: TIMESTEP
{step}
ITEM: NUMBER OF ENTRIES
{n}
ITEM: ENTRIES """ + " ".join(FAILURE_VALUES) + """
{rows}
"""


def write_case(folder):
    # four springs: two of "beam", two of "column"; spring 1-2 cracks at step 100 and is removed
    # at step 300 (one failure, at 100), spring 4-3 (IDs reversed in the log) fails at step 200
    members.save(folder / "members.npz", [[1, 2], [2, 3], [3, 4], [4, 5]], [0, 0, 1, 1], ["beam", "column"])
    rows = ["1 2 100 0 0 0 1", "4 3 200 0 0 0 2", "2 1 300 0 0 0 3"]
    (folder / "failures.dump").write_text(DUMP.format(step=300, n=len(rows), rows="\n".join(rows)))


def test_each_spring_fails_once_at_its_first_record(tmp_path):
    write_case(tmp_path)
    report = members.failure_sequence(tmp_path, dt=0.01)
    assert report["beam"] == {"springs": 2, "failed": 1, "first_failure_s": 1.0, "lost_10pc_s": 1.0,
                              "lost_50pc_s": 1.0}
    assert report["column"]["failed"] == 1 and report["column"]["first_failure_s"] == pytest.approx(2.0)
    text = members.summary_text(report)
    assert text.splitlines()[-1] == "failure sequence (10 % of springs lost): beam -> column"


def test_intact_fraction_steps_down_at_the_failures(tmp_path):
    write_case(tmp_path)
    history = members.intact_fraction(tmp_path, 0.01, np.array([0.5, 1.0, 1.5, 2.5, 4.0]))
    assert history["beam"].tolist() == [1.0, 0.5, 0.5, 0.5, 0.5]
    assert history["column"].tolist() == [1.0, 1.0, 1.0, 0.5, 0.5]
    members.plot_intact(tmp_path / "intact.png", np.linspace(0, 4, 5), history, "test")
    assert (tmp_path / "intact.png").stat().st_size > 1000


def test_compare_sequences_of_two_resolutions():
    def sequence(**times):
        return {name: {"lost_10pc_s": t} for name, t in times.items()}

    default = sequence(beam=1.0, column=2.0, footing=None, roof=None)
    # the same order, the column 15 % later, the beam 10 % earlier: the same answer
    same = members.compare_sequences(default, sequence(beam=0.9, column=2.3, footing=None, roof=None), 0.2)
    assert same["sequences"] == (["beam", "column"], ["beam", "column"]) and same["same_sequence"]
    assert same["times_s"] == {"beam": (1.0, 0.9), "column": (2.0, 2.3)} and same["all_within"]
    # the column first and 30 % late, and the roof failing only in the finer run
    other = members.compare_sequences(default, sequence(beam=1.1, column=0.7, footing=None, roof=3.0), 0.2)
    assert other["sequences"] == (["beam", "column"], ["column", "beam", "roof"]) and not other["same_sequence"]
    assert other["within"] == {"beam": True, "column": False, "roof": False} and not other["all_within"]
    # a member only one run has (named in either, as failing in the other)
    extra = members.compare_sequences(default, sequence(beam=1.0, column=2.0, brace=0.5), 0.2)
    assert extra["sequences"][1] == ["brace", "beam", "column"] and extra["times_s"]["brace"] == (None, 0.5)

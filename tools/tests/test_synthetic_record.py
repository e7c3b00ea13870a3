"""The shipped synthetic accelerogram is what tools/synthetic_record.py writes."""
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "examples" / "edem" / "excite"


def test_generator_reproduces_the_shipped_records(tmp_path):
    subprocess.run([sys.executable, str(ROOT / "tools" / "synthetic_record.py"), str(tmp_path)], check=True)
    for name in ("synthetic.AT2", "synthetic-xyz.txt"):
        assert (tmp_path / name).read_text() == (SHIPPED / name).read_text(), name


def test_record_drifts_so_that_baseline_correction_matters():
    """The uncorrected record ends with a ground velocity of about OFFSET_G * 9.81 * 10 s."""
    import numpy as np

    data = np.loadtxt(SHIPPED / "synthetic-xyz.txt")
    t, ax = data[:, 0], data[:, 1] * 9.80665
    v_end = np.trapz(ax, t)
    assert abs(v_end) > 0.1          # m/s: drift that a baseline correction has to remove
    assert np.abs(ax).max() < 0.6 * 9.80665


def test_usage_error_exits_with_2():
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "synthetic_record.py")],
                          capture_output=True, text=True)
    assert done.returncode == 2

"""The project's Python (tools/, bench/, unittest/python/) passes flake8 with the project's
configuration (.flake8 at the top of the clone): no unused imports or names, no undefined
names, pycodestyle's layout at 130 columns."""
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_python_code_passes_flake8():
    done = subprocess.run([sys.executable, "-m", "flake8", "--version"], capture_output=True, text=True)
    assert done.returncode == 0, "flake8 is missing: scripts/setup.sh installs python3-flake8"
    done = subprocess.run([sys.executable, "-m", "flake8", "tools", "bench", "unittest/python"], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 0, f"flake8 found:\n{done.stdout[:4000]}{done.stderr[:2000]}"

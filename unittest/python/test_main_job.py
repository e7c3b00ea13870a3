"""scripts/main-job.sh takes an absolute OUT_DIR as it is and a relative one from the clone's
top, and stops at once (before the set-up) when the folder exists."""
import subprocess

from conftest import SOURCE_DIR


def main_job(out_dir):
    return subprocess.run(["bash", str(SOURCE_DIR / "scripts" / "main-job.sh")], capture_output=True, text=True,
                          env={"PATH": "/usr/bin:/bin", "OUT_DIR": str(out_dir)}, timeout=60)


def test_an_absolute_out_dir_is_taken_as_it_is(tmp_path):
    done = main_job(tmp_path)
    assert done.returncode == 2
    assert done.stderr.strip() == f"main-job: {tmp_path} exists; remove it or set OUT_DIR"


def test_a_relative_out_dir_is_taken_from_the_clone(tmp_path):
    done = main_job("scripts")    # a folder that exists in every clone
    assert done.returncode == 2
    assert done.stderr.strip() == f"main-job: {SOURCE_DIR.resolve()}/scripts exists; remove it or set OUT_DIR"

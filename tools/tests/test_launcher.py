"""bin/edemgen runs the generator from any folder, also through a symbolic link (as on a PATH),
and takes a relative --out from the folder it is run in and an absolute one as it is."""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
LAUNCHER = ROOT / "bin" / "edemgen"


def edemgen(cwd, *args, launcher=LAUNCHER):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}    # the launcher sets its own
    return subprocess.run([str(launcher), *args], cwd=cwd, capture_output=True, text=True, env=env)


def test_the_launcher_runs_from_another_folder_and_through_a_link(tmp_path):
    link = tmp_path / "bin" / "edemgen"
    link.parent.mkdir()
    link.symlink_to(LAUNCHER)
    for launcher in (LAUNCHER, link):
        done = edemgen(tmp_path, "materials", launcher=launcher)
        assert done.returncode == 0, done.stderr
        assert "Vp" in done.stdout


def test_relative_out_is_taken_from_the_current_folder_and_absolute_as_it_is(tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    done = edemgen(work, "block", "--n", "3", "3", "3", "--out", "relative/block")
    assert done.returncode == 0, done.stderr
    assert (work / "relative" / "block" / "in.block").exists()
    absolute = tmp_path / "elsewhere" / "block"
    done = edemgen(work, "block", "--n", "3", "3", "3", "--out", str(absolute))
    assert done.returncode == 0, done.stderr
    assert (absolute / "in.block").exists() and (absolute / "block.data").exists()


def test_a_relative_edem_lmp_is_taken_from_where_edemgen_starts_a_bare_name_from_path(tmp_path, monkeypatch):
    from edemgen import lammps_run
    tools = tmp_path / "tools"
    tools.mkdir()
    fake = tools / "my-lmp"
    fake.write_text("#!/bin/sh\n")
    fake.chmod(0o755)
    monkeypatch.chdir(tmp_path)
    for given in ("tools/my-lmp", "./tools/my-lmp"):
        monkeypatch.setenv("EDEM_LMP", given)
        assert lammps_run.lmp_path() == fake
        assert lammps_run.mpirun_command("in.x", 1)[-6] == str(fake)    # lmp before -in in.x -log ... -nocite
    monkeypatch.setenv("PATH", f"{tools}{os.pathsep}{os.environ['PATH']}")
    monkeypatch.setenv("EDEM_LMP", "my-lmp")
    assert lammps_run.lmp_path() == fake
    monkeypatch.setenv("EDEM_LMP", "no-such-lmp")
    with pytest.raises(FileNotFoundError, match="no-such-lmp is missing"):
        lammps_run.mpirun_command("in.x", 1)

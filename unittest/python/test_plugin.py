"""The EDEM plugin (build/edemplugin.so) loaded into a LAMMPS built from the same source without
EDEM (build/plain-lammps/lmp, with the PLUGIN, BPM and GRANULAR packages): every style
registers, and examples give the same run as build/lmp, which has EDEM compiled in: the
pore-spring bar (bond edem) on 1 and 2 MPI ranks, the pour (pair edem) and the frame (bond and
pair edem together, the element springs handed between them, fix edem/excite).
"""
import os
import pathlib
import subprocess

import numpy as np
import pytest

from conftest import LMP, SOURCE_DIR, read_sorted_dump
from edemgen import lammps_run

PLUGIN = pathlib.Path(os.environ.get("EDEM_PLUGIN", "build/edemplugin.so"))
PLAIN_LMP = pathlib.Path(os.environ.get("EDEM_PLAIN_LMP", "build/plain-lammps/lmp"))
EXAMPLES = SOURCE_DIR / "examples" / "edem"
STYLES = ("bond edem", "pair edem", "fix edem/excite", "fix EDEM_HISTORY_SYNC", "fix EDEM_UPDATE_SPECIAL_BONDS",
          "compute edem/springs", "compute edem/stability", "command create_pore_springs")


@pytest.fixture(scope="module")
def plain_lmp():
    for path, how in ((PLAIN_LMP, "cmake --build build --target plain-lammps"),
                      (PLUGIN, "cmake --build build --target edemplugin")):
        if not path.exists():
            pytest.fail(f"{path} is missing: {how} (scripts/test.sh builds it)")
    return PLAIN_LMP


def run(lmp, input_text, folder, nprocs=1):
    """Run input_text with this lmp on nprocs ranks in folder; its screen output."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.run").write_text(input_text)
    return lammps_run.run("in.run", folder, nprocs, timeout=600, lmp=lmp)


def example_with_final_dump(name="pore-springs"):
    return (EXAMPLES / name / f"in.{name}").read_text() + \
        "write_dump all custom final.dump id x y z vx vy vz modify sort id format float %.17g\n"


def test_the_plain_lammps_has_no_edem_until_the_plugin_is_loaded(plain_lmp, tmp_path):
    help_text = subprocess.run([str(plain_lmp), "-h"], capture_output=True, text=True).stdout
    assert "PLUGIN" in help_text and "BPM" in help_text
    assert "create_pore_springs" not in help_text
    listed = run(plain_lmp, f"plugin load {PLUGIN}\nplugin list\n", tmp_path)
    for style in STYLES:
        kind, name = style.split()
        assert f"{kind} style plugin {name}" in listed, listed


@pytest.mark.parametrize("name, nprocs", [("pore-springs", 1), ("pore-springs", 2), ("pour", 1), ("frame", 1)])
def test_the_plugin_runs_the_examples_as_the_built_in_package_does(plain_lmp, tmp_path, name, nprocs):
    built_in = run(LMP, example_with_final_dump(name), tmp_path / "built-in", nprocs)
    loaded = run(plain_lmp, f"plugin load {PLUGIN}\n" + example_with_final_dump(name), tmp_path / "plugin", nprocs)
    assert "Loading plugin: EDEM pore springs" in loaded and "Loop time" in built_in
    a = np.array(read_sorted_dump(tmp_path / "built-in" / "final.dump"))
    b = np.array(read_sorted_dump(tmp_path / "plugin" / "final.dump"))
    assert np.abs(a[:, 4:7]).max() > 0    # the elements move
    np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-12)
    for log in (tmp_path / "built-in").glob("*.dump"):
        if log.name != "final.dump":
            assert (tmp_path / "plugin" / log.name).read_text() == log.read_text(), log.name

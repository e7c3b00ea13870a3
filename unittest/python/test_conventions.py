"""The conventions of a LAMMPS package (LAMMPS's doc/src/Modify_style.rst): every C++ file of the
package, its OpenMP styles, the plugin and the tests carries the GPL header and is formatted with the LAMMPS tree's
own .clang-format (100 columns); the package has its README.
"""
import os
import pathlib
import shutil
import subprocess

import pytest

from conftest import SOURCE_DIR

LAMMPS_TREE = pathlib.Path(os.environ.get("EDEM_LAMMPS_TREE", ""))
SOURCE_FOLDERS = (SOURCE_DIR / "src" / "EDEM", SOURCE_DIR / "src" / "OPENMP")    # the package, its OpenMP styles
CXX_FILES = sorted([*(path for folder in SOURCE_FOLDERS for ext in ("*.cpp", "*.h") for path in folder.glob(ext)),
                    *(SOURCE_DIR / "plugin").glob("*.cpp")])


def test_every_cxx_file_opens_with_the_gpl_header():
    assert len(CXX_FILES) > 20
    for path in CXX_FILES + sorted((SOURCE_DIR / "unittest" / "commands").glob("*.cpp")):
        opening = path.read_text()[:800]
        assert "GNU General Public License, version 2" in opening, path
        assert "See the LICENSE file" in opening, path
    assert "GNU GENERAL PUBLIC LICENSE" in (SOURCE_DIR / "LICENSE").read_text()


def test_the_package_is_formatted_as_lammps_formats_its_sources():
    style = LAMMPS_TREE / "src" / ".clang-format"
    if not style.exists():
        pytest.fail(f"{style} is missing: EDEM_LAMMPS_TREE must name the build's LAMMPS tree")
    clang_format = shutil.which("clang-format")
    assert clang_format, "clang-format is missing: scripts/setup.sh installs it"
    done = subprocess.run([clang_format, f"--style=file:{style}", "--dry-run", "-Werror",
                           *map(str, CXX_FILES)], capture_output=True, text=True)
    assert done.returncode == 0, f"not formatted (scripts/format.sh fixes it):\n{done.stderr[:3000]}"
    for path in CXX_FILES:
        long_lines = [n for n, line in enumerate(path.read_text().splitlines(), 1) if len(line) > 100]
        assert not long_lines, f"{path}: lines over 100 columns: {long_lines}"


def test_the_package_readme_says_which_edem_this_is():
    readme = (SOURCE_DIR / "src" / "EDEM" / "README").read_text()
    assert "Extended Distinct Element Method" in readme.splitlines()[0]
    assert "unrelated" in readme[:600] and "commercial" in readme[:600]


def test_a_run_with_edem_styles_cites_the_method_in_the_log(tmp_path):
    from conftest import LMP
    (tmp_path / "in.cite").write_text("""
units si
atom_style bpm/sphere
newton on off
region box block -2 2 -2 2 -2 2
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
set group all diameter 1.0
comm_modify vel yes
special_bonds lj 0 1 1 coul 1 1 1
pair_style edem
pair_coeff * * 1e6 5e5 0.5 0 0
neighbor 0.3 bin
bond_style edem
bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0
create_pore_springs all all 1 1.05
run 0
""")
    done = subprocess.run([str(LMP), "-in", "in.cite", "-log", "log.cite.run"], cwd=tmp_path,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:]
    assert "EDEM package (Extended Distinct Element Method)" in done.stdout
    log = (tmp_path / "log.cite.run").read_text()
    assert "@Article{Meguro1989" in log and "@Article{Iwashita1990" in log


def test_the_warning_flags_reach_every_edem_source():
    from conftest import BUILD_DIR, cmake_option
    rules = (BUILD_DIR / "lammps" / "CMakeFiles" / "lammps.dir" / "build.make").read_text().splitlines()
    folders = SOURCE_FOLDERS if cmake_option("PKG_OPENMP") else SOURCE_FOLDERS[:1]    # the OpenMP styles if built
    for source in sorted(path for folder in folders for path in folder.glob("*.cpp")):
        compile_lines = [line for line in rules if f"-c {source.resolve()}" in line]
        assert compile_lines, f"no compile rule for {source.name} in the lammps target"
        assert all("-Wall -Wextra" in line for line in compile_lines), source.name
    plugin_flags = (BUILD_DIR / "CMakeFiles" / "edemplugin.dir" / "flags.make").read_text()
    assert "-Wall -Wextra" in plugin_flags

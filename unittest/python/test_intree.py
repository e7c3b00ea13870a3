"""EDEM installed into a LAMMPS tree the way LAMMPS packages are (scripts/install-into-lammps.sh):
the CMake build of a copy of the tree with -D PKG_EDEM=on (build/intree, made by
`cmake --build build --target intree-lammps`) lists EDEM among its packages and runs the
pore-spring example as build/lmp does; the legacy make build's `make yes-edem` copies the
package's files (after BPM) and `make no-edem` removes them, the OpenMP variants of its styles
with them where the OPENMP package is installed; the installer refuses a folder that
is no LAMMPS tree and changes nothing when run twice.
"""
import os
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import LMP, SOURCE_DIR, read_sorted_dump
from edemgen import lammps_run
from test_plugin import example_with_final_dump, run

INTREE_LMP = pathlib.Path(os.environ.get("EDEM_INTREE_LMP", "build/intree/build/lmp"))
LAMMPS_TREE = pathlib.Path(os.environ.get("EDEM_LAMMPS_TREE", ""))
INSTALLER = SOURCE_DIR / "scripts" / "install-into-lammps.sh"
EDEM_FILES = sorted(p.name for p in (SOURCE_DIR / "src" / "EDEM").iterdir() if p.suffix in (".cpp", ".h"))


def install(tree):
    return subprocess.run(["bash", str(INSTALLER), str(tree)], capture_output=True, text=True)


def make(src, target):
    return subprocess.run(["make", target], cwd=src, capture_output=True, text=True)


@pytest.fixture(scope="module")
def intree_lmp():
    if not INTREE_LMP.exists():
        pytest.fail(f"{INTREE_LMP} is missing: cmake --build build --target intree-lammps (scripts/test.sh builds it)")
    return INTREE_LMP


@pytest.fixture
def tree_copy(tmp_path):
    """A copy of the tree's cmake/ folder and src/ (real files: make writes into src/)."""
    if not (LAMMPS_TREE / "src" / "version.h").exists():
        pytest.fail(f"EDEM_LAMMPS_TREE={LAMMPS_TREE} is not the LAMMPS tree of the build")
    copy = tmp_path / "lammps"
    copy.mkdir()
    for part in ("cmake", "src"):
        shutil.copytree(LAMMPS_TREE / part, copy / part, symlinks=True)
    return copy


def test_the_cmake_build_of_an_installed_tree_lists_edem_and_runs_the_example(intree_lmp, tmp_path):
    assert "EDEM" in lammps_run.installed_packages(intree_lmp)
    run(LMP, example_with_final_dump(), tmp_path / "built-in", 2)
    installed = run(intree_lmp, example_with_final_dump(), tmp_path / "installed", 2)
    assert "ERROR" not in installed
    np.testing.assert_allclose(np.array(read_sorted_dump(tmp_path / "installed" / "final.dump")),
                               np.array(read_sorted_dump(tmp_path / "built-in" / "final.dump")),
                               rtol=1e-10, atol=1e-12)
    assert (tmp_path / "installed" / "failures.dump").read_text() == \
        (tmp_path / "built-in" / "failures.dump").read_text()


def test_make_yes_edem_needs_bpm_then_copies_the_package_and_no_edem_removes_it(tree_copy):
    assert install(tree_copy).returncode == 0
    src = tree_copy / "src"
    refused = make(src, "yes-edem")
    assert "Must install the BPM package before EDEM (make yes-bpm)" in refused.stdout + refused.stderr
    assert not (src / "bond_edem.cpp").exists()
    assert make(src, "yes-bpm").returncode == 0
    assert make(src, "yes-edem").returncode == 0
    for name in EDEM_FILES:
        assert (src / name).read_bytes() == (SOURCE_DIR / "src" / "EDEM" / name).read_bytes(), name
    # Eigen's include flags (pkg-config's) reach the compiler through Makefile.package
    package = (src / "Makefile.package").read_text()
    assert re.search(r"^edem_eigen = -I\S*eigen3", package, re.M), package
    assert re.search(r"^PKG_SYSINC =.*\$\(edem_eigen\)", package, re.M), package
    assert make(src, "no-edem").returncode == 0
    assert not any((src / name).exists() for name in EDEM_FILES)
    assert "edem_eigen" not in (src / "Makefile.package").read_text()


def test_make_installs_the_openmp_variants_where_both_edem_and_openmp_are(tree_copy):
    """OPENMP's Install.sh copies an OpenMP variant only when its style is in src/; EDEM's
    Install.sh brings them when OPENMP was installed first and takes them away with EDEM."""
    assert install(tree_copy).returncode == 0
    src = tree_copy / "src"
    variants = sorted(p.name for p in (SOURCE_DIR / "src" / "OPENMP").iterdir())
    assert variants and all((src / "OPENMP" / name).exists() for name in variants)
    assert make(src, "yes-bpm").returncode == 0
    assert make(src, "yes-openmp").returncode == 0
    assert not any((src / name).exists() for name in variants)      # no EDEM yet
    assert make(src, "yes-edem").returncode == 0
    for name in variants:
        assert (src / name).read_bytes() == (SOURCE_DIR / "src" / "OPENMP" / name).read_bytes(), name
    assert make(src, "no-edem").returncode == 0
    assert not any((src / name).exists() for name in variants)
    assert make(src, "yes-edem").returncode == 0 and make(src, "no-openmp").returncode == 0
    assert not any((src / name).exists() for name in variants) and (src / "bond_edem.cpp").exists()
    assert make(src, "yes-openmp").returncode == 0                    # after EDEM: OPENMP's own Install.sh
    assert all((src / name).exists() for name in variants)


def test_the_installer_is_idempotent_and_refuses_a_folder_that_is_not_a_lammps_tree(tree_copy, tmp_path):
    assert install(tree_copy).returncode == 0
    lists = (tree_copy / "cmake" / "CMakeLists.txt").read_text()
    assert lists.count("\n  EDEM\n") == 1 and "foreach(PKG_WITH_INCL EDEM CORESHELL" in lists
    assert (tree_copy / "cmake" / "Modules" / "Packages" / "EDEM.cmake").exists()
    assert install(tree_copy).returncode == 0
    assert (tree_copy / "cmake" / "CMakeLists.txt").read_text() == lists
    empty = tmp_path / "empty"
    empty.mkdir()
    refused = install(empty)
    assert refused.returncode == 2
    assert "is not a LAMMPS source tree" in refused.stderr


def test_the_installer_removes_stale_sources_and_leaves_hard_linked_trees_alone(tree_copy, tmp_path):
    assert install(tree_copy).returncode == 0
    edem = tree_copy / "src" / "EDEM"
    (edem / "bond_stale.cpp").write_text("// a source the package no longer has\n")
    (edem / "bond_edem.cpp").write_text("// an older version\n")
    linked = tmp_path / "linked"
    subprocess.run(["cp", "-al", str(tree_copy), str(linked)], check=True)
    assert install(linked).returncode == 0
    assert not (linked / "src" / "EDEM" / "bond_stale.cpp").exists()
    assert (linked / "src" / "EDEM" / "bond_edem.cpp").read_bytes() == \
        (SOURCE_DIR / "src" / "EDEM" / "bond_edem.cpp").read_bytes()
    # the tree the copy's files were hard links to is as it was
    assert (edem / "bond_edem.cpp").read_text() == "// an older version\n"
    assert (edem / "bond_stale.cpp").exists()

"""The build: lmp lists EDEM and its styles, and the Python module loads this build."""
import os
import subprocess

from conftest import BUILD_DIR
from edemgen import lammps_run


def test_lmp_help_lists_edem_package_and_styles(lmp_exe):
    out = subprocess.run([str(lmp_exe), "-h"], capture_output=True, text=True, check=True).stdout
    assert "EDEM" in lammps_run.installed_packages(lmp_exe)
    fix_styles = out.split("* Fix styles")[1].split("* Compute styles")[0]
    assert "edem/excite" in fix_styles.split()


def test_python_module_loads_this_build():
    from lammps import lammps

    lmp = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
    try:
        library = os.path.realpath(lmp.lib._name)
        assert library.startswith(os.path.realpath(BUILD_DIR)), library
        assert lmp.has_style("fix", "edem/excite")
        assert "EDEM" in lmp.installed_packages
    finally:
        lmp.close()


def test_python_module_runs_the_fix():
    """Drive a short shaken run from Python and read the fix's ground-motion vector."""
    import math
    from lammps import lammps

    lmp = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
    try:
        lmp.commands_string("""
            units si
            region box block 0 1 0 1 0 1
            create_box 1 box
            create_atoms 1 single 0.5 0.5 0.5
            mass 1 1.0
            timestep 0.001
            fix ex all edem/excite sine 3.0 2.0 NULL NULL
            run 100 post no
        """)
        accel_x = lmp.extract_fix("ex", 0, 1, 0)    # global (0) vector (1), element 0
        assert math.isclose(accel_x, 2.0 * math.sin(2 * math.pi * 3.0 * 0.1), rel_tol=1e-12)
    finally:
        lmp.close()

"""LAMMPS checks its ghost cutoff against the bonds' reach (Comm::get_comm_cutoff asks the bond
style; BondBPM estimates the longest bond once, at the first run): create_pore_springs tells
bond_style edem of the springs it adds later, so that the next run's check covers them (the
longest times the largest stretch a spring keeps, plus the skin)."""
import re

import pytest

from conftest import run_lmp

SKIN = 0.4
REMOVE = 1.5      # two-stage: a cracked spring is kept up to this times R0

HEADER = f"""
units si
atom_style bpm/sphere
atom_modify map array
boundary f f f
newton on off
comm_modify vel yes
region box block -5 10 -5 5 -5 5
create_box 1 box bond/types 2 extra/bond/per/atom 4 extra/special/per/atom 10
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
create_atoms 1 single 4 0 0
set group all diameter 1.0
set group all density 1000
neighbor {SKIN} bin
special_bonds lj 0 1 1 coul 1 1 1
"""
SPRINGS = {"edem": f"bond_style edem two-stage yes remove {REMOVE}\nbond_coeff * 1e6 5e5 1.01 100 0.5 0 0\n",
           "hybrid": f"bond_style hybrid edem two-stage yes remove {REMOVE}\n"
                     "bond_coeff * edem 1e6 5e5 1.01 100 0.5 0 0\n"}

# the springs of the first run are 1 m long; the second create_pore_springs adds one of 3 m
# (atoms 2 and 3) after it. The pair reach, 3.2 + 0.4 m, does not cover that spring's reach of
# 3 x 1.5 + 0.4 m (cracked, two-stage keeps it up to 1.5 R0)
LATER_SPRING = """
pair_style zero 3.2
pair_coeff * *
create_pore_springs all all 1 1.05
run 0
print "--- after the second create_pore_springs"
create_pore_springs all all 2 3.5
run 0
"""


def reach_warnings(screen):
    """The bond-length estimates of LAMMPS's 'Communication cutoff ... is shorter than a bond
    length based estimate of ...' warnings."""
    return [float(value) for value in re.findall(r"bond length based estimate of ([0-9][0-9.eE+-]*[0-9])", screen)]


@pytest.mark.parametrize("style, nprocs", [("edem", 1), ("edem", 2), ("hybrid", 2)])
def test_springs_added_after_the_first_run_are_checked(tmp_path, style, nprocs):
    screen = run_lmp(HEADER + SPRINGS[style] + LATER_SPRING, tmp_path, nprocs)
    before, after = screen.split("--- after the second create_pore_springs")
    assert reach_warnings(before) == []
    assert reach_warnings(after)[-1] == pytest.approx(3.0 * REMOVE + SKIN, rel=1e-6)

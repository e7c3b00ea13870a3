"""What the EDEM styles report, named once for the writer that asks for it and the readers that
read it: the values of bond_style edem's failure log (store/local), its cause codes, and the
global counts of compute edem/springs."""

# the values a failure log records per failed spring, as the bond_style line asks for them and
# the dump's colname names them ("time" is the step of the failure)
FAILURE_VALUES = ("id1", "id2", "time", "x", "y", "z", "cause")
FAILURE_VALUES_IN_PLANE = tuple(value for value in FAILURE_VALUES if value != "z")

# the failure log's cause codes
CAUSES = {1: "tension", 2: "shear", 3: "separation", 4: "crushing"}
# 3, separation: a cracked spring removed when R > remove R0; 4: crushing (compressive strength), of
# an intact spring or of a cracked one (its second record)

# compute edem/springs' global vector, in order (doc/src/compute_edem_springs.rst): springs
# intact, cracked, failed by each criterion
SPRING_COUNTS = ("intact", "cracked", "tension", "shear", "crushing")
# the failure criteria (bond_style edem's table, in its order): the counts after the first two
CRITERIA = SPRING_COUNTS[2:]
SPRINGS_COMPUTE = "springs"


def cause_code(name):
    """The failure log's code of a cause named in CAUSES."""
    return next(code for code, cause in CAUSES.items() if cause == name)


def spring_count(name):
    """The thermo keyword of one of compute edem/springs' counts (SPRING_COUNTS)."""
    return f"c_{SPRINGS_COMPUTE}[{SPRING_COUNTS.index(name) + 1}]"

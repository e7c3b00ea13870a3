"""The titles of the four papers the scenes follow (full references: doc/references.md).

The scenes' help texts, report lines and generated file headers name the paper they follow
with these, so that a reader of a generated input or a report can find it.
"""

BRIDGE = "Three dimensional extended distinct element method applied to bridge collapse analysis"
FRAME = "Simulation of concrete frame collapse due to dynamic loading"
COLLAPSE = "Simulation of collapse of structures due to earthquakes using the extended distinct element method"
FAULT = "Study of fracture process of an earthquake fault"

ALL = (BRIDGE, FRAME, COLLAPSE, FAULT)


def cited(title):
    """The title in double quotes, as the generated files and the reports cite it."""
    return f'"{title}"'

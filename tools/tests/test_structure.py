"""The generator's structure: the scene registry and the command line built from it, the one
writer of input lines, outputs read by column name, and layers without import cycles."""
import argparse
import ast
import dataclasses
import pathlib
import subprocess
import sys

import pytest

from edemgen import __main__ as cli
from edemgen import edem_outputs, lammps_input, lammps_run, scene
from edemgen.edem_outputs import FAILURE_VALUES

PACKAGE = pathlib.Path(__file__).resolve().parents[1] / "edemgen"


def subcommands():
    action = next(a for a in cli.parser()._actions if isinstance(a, argparse._SubParsersAction))
    return action.choices


def test_every_scene_module_registers_a_scene():
    scenes = scene.registry()
    modules = {path.stem for path in (PACKAGE / "scenes").glob("*.py") if path.stem != "__init__"}
    assert sorted(type(s).__module__.rsplit(".", 1)[1] for s in scenes.values()) == sorted(modules)
    assert {"bridge", "frame", "beam", "fault-a", "fault-b", "block"} <= set(scenes)
    for name, a_scene in scenes.items():
        assert a_scene.name == name and a_scene.input_name.startswith("in.")
        assert dataclasses.is_dataclass(a_scene.parameters) and scene.options(a_scene.parameters)


def test_the_command_line_has_a_subcommand_per_scene_whose_help_shows_defaults_and_units():
    commands = subcommands()
    for name, a_scene in scene.registry().items():
        text = " ".join(commands[name].format_help().split())
        for field in scene.options(a_scene.parameters):
            flag = field.metadata["flag"] or "--" + field.name.replace("_", "-")
            assert flag in text
            unit = field.metadata["unit"]
            assert (f"({unit}; default" if unit else "(default") in text, (name, field.name)


def test_options_set_the_declared_fields():
    block = scene.registry()["block"]
    args = subcommands()["block"].parse_args(["--mu", "0.3", "--n", "4", "5", "--out", "x"])
    params = cli.parameters_from(args, block.parameters)
    assert params.mu_pore == params.mu_element == 0.3
    assert params.counts == (4, 5) and params.lattice == "sc"


def test_a_bond_coeff_line_from_a_coefficient_record():
    pore = lammps_input.PoreCoefficients(2.5e9, 1.25e9, 1.002, repr(1e6), repr(0.5), 1234.5678901234, 0.0)
    assert lammps_input.bond_coeff(3, pore, "deck") == \
        "bond_coeff      3 2500000000 1250000000 1.002 1000000.0 0.5 1234.56789 0    # deck"
    # an optional keyword (crush) is a field of the record, written as "name value" when set
    assert lammps_input.bond_coeff(1, lammps_input.PoreCoefficients(1, 2, 3, 4, 5, 6, 7)).endswith("6 7")
    assert lammps_input.bond_coeff(1, lammps_input.PoreCoefficients(1, 2, 3, 4, 5, 6, 7, crush=2.5e7)).endswith(
        "6 7 crush 25000000")
    assert lammps_input.POSITIONAL_PORE_COEFFICIENTS == ("kn", "ks", "beta", "cohesion", "mu", "gamma_n", "gamma_s")


def test_the_failure_log_is_asked_for_and_named_with_the_same_values():
    style = lammps_input.bond_style(lammps_input.failure_log(100))
    dump, names = lammps_input.failure_log_dump("cracks", 100)
    assert style.endswith("store/local failures 100 " + " ".join(FAILURE_VALUES))
    assert dump.split()[-1] == "f_failures[*]"
    assert names.split()[4::3] == list(FAILURE_VALUES)
    assert edem_outputs.CAUSES[edem_outputs.cause_code("crushing")] == "crushing"


def test_a_dump_is_read_by_its_column_names_and_a_missing_one_is_named(tmp_path):
    path = tmp_path / "failures.dump"
    path.write_text("ITEM: TIMESTEP\n10\nITEM: NUMBER OF ENTRIES\n2\nITEM: ENTRIES id1 id2 time x y cause\n"
                    "1 2 7 0.5 1.5 1\n4 3 9 2.5 3.5 2\nITEM: TIMESTEP\n20\nITEM: NUMBER OF ENTRIES\n0\n"
                    "ITEM: ENTRIES id1 id2 time x y cause\n")
    columns = lammps_run.read_local_dump(path)
    assert columns["time"].tolist() == [7, 9] and columns["cause"].tolist() == [1, 2]
    assert [step for step, _ in lammps_run.read_dump_by_step(path)] == [10, 20]
    with pytest.raises(lammps_run.MissingColumn, match=r"failures.dump has no column 'z' \(it has: id1, id2, time"):
        columns["z"]


def test_thermo_is_read_by_its_header_and_a_missing_column_is_named():
    screen = """   Step          Temp          E_pair         E_mol          TotEng         Press          Volume
         0   0              0              0              0              0              12.0
Loop time of 2.9e-06 on 1 procs for 0 steps with 36 atoms
   Step          Time        c_springs[1]   c_springs[3]   c_springs[4]
         0   0              4              0              0
WARNING: something (src/x.cpp:1)
        10   0.5            3              1              0
Loop time of 0.1 on 1 procs for 10 steps with 36 atoms
"""
    keywords = ("step", "time", "c_springs[1]")
    thermo = lammps_run.thermo_table(screen, keywords)
    assert thermo["step"].tolist() == [0, 10] and thermo["c_springs[1]"].tolist() == [4, 3]
    with pytest.raises(lammps_run.MissingColumn, match=r"columns step, c_load \(headers: Step Temp"):
        lammps_run.thermo_table(screen, ("step", "c_load"))


def imports_of(path):
    """The edemgen modules a module imports (dotted names under edemgen)."""
    module = module_name(path)
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
            base = f"{base}.{node.module}" if node.module else base
            for alias in node.names:
                candidate = f"{base}.{alias.name}"
                found.add(candidate if (PACKAGE.parent / (candidate.replace(".", "/") + ".py")).exists()
                          or (PACKAGE.parent / candidate.replace(".", "/")).is_dir() else base)
        elif isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names if alias.name.startswith("edemgen"))
    return found


def module_name(path):
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


# layers, highest first: a module imports only lower layers, or its own package in its layer
LAYERS = (("edemgen.__main__",), ("edemgen.reports",), ("edemgen.checks", "edemgen.scenes"),
          ("edemgen.scene", "edemgen.checkpoints"), ("edemgen.lammps_input",), ("edemgen.analysis",))


def layer(module):
    group = next((g for g in (p for layer_ in LAYERS for p in layer_) if module == g or module.startswith(g + ".")),
                 "edemgen")
    rank = next((len(LAYERS) - k for k, layer_ in enumerate(LAYERS) if group in layer_), 0)
    return rank, group


def test_the_layers_import_downwards_without_cycles():
    graph = {module_name(path): imports_of(path) for path in PACKAGE.rglob("*.py")}
    for module, imported in graph.items():
        for other in imported - {module, "edemgen"}:
            (rank, group), (other_rank, other_group) = layer(module), layer(other)
            assert rank > other_rank or group == other_group, f"{module} imports {other}"
    done, active = set(), []

    def visit(module):
        assert module not in active, "import cycle: " + " -> ".join(active[active.index(module):] + [module])
        if module in done:
            return
        active.append(module)
        for other in graph.get(module, ()):
            visit(other)
        active.pop()
        done.add(module)

    for module in graph:
        visit(module)
    # and every module imports on its own in a fresh interpreter
    modules = sorted(m for m in graph if m != "edemgen.__main__")
    code = "import importlib, sys\nfor m in sys.argv[1:]:\n    importlib.import_module(m)\n"
    done_run = subprocess.run([sys.executable, "-c", code, *modules], capture_output=True, text=True,
                              cwd=PACKAGE.parent)
    assert done_run.returncode == 0, done_run.stderr

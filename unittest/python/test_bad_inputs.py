"""The bad-input corpus (unittest/bad-inputs/cases.txt): every malformed or extreme input stops
with a LAMMPS ERROR whose message names the problem, or runs to the end with finite thermo
values; never a crash, a hang or a non-finite number. Each case runs in a fresh lmp (on each
of its rank counts), in a copy of the corpus folder. EDEM_LMP names another lmp (e.g. a
sanitizer build)."""
import math
import pathlib
import re
import shutil
import subprocess

import pytest

from conftest import LMP
from edemgen import lammps_run

CORPUS = pathlib.Path(__file__).resolve().parents[1] / "bad-inputs"
TIMEOUT = 120    # s: a hang fails the case


def read_cases(path=CORPUS / "cases.txt"):
    """[(name, expect, ranks, input)] of the corpus: expect is a regex of the ERROR message or
    "run"."""
    cases = []
    for block in path.read_text().split("\n=== ")[1:]:
        lines = block.splitlines()
        name, body = lines[0].strip(), lines[1:]
        expect = body.pop(0).removeprefix("expect: ").strip()
        ranks = (1,)
        if body and body[0].startswith("ranks: "):
            ranks = tuple(int(n) for n in body.pop(0).removeprefix("ranks: ").split())
        cases.append((name, expect, ranks, "\n".join(body).strip() + "\n"))
    return cases


CASES = read_cases()


def test_the_corpus_is_large_and_each_name_unique():
    names = [name for name, _, _, _ in CASES]
    assert len(names) >= 60
    assert len(set(names)) == len(names)
    assert sum(expect != "run" for _, expect, _, _ in CASES) >= 50


def thermo_values(output):
    """Every number of the thermo rows of a screen output (the rows under 'Step' headers)."""
    values, in_table = [], False
    for line in output.splitlines():
        words = line.split()
        if words and words[0] == "Step":
            in_table = True
            continue
        if in_table and words and re.fullmatch(r"\d+", words[0]):
            values += [float(word) for word in words]
        else:
            in_table = False
    return values


@pytest.mark.parametrize("name, expect, ranks, script", CASES, ids=[case[0] for case in CASES])
def test_bad_input(name, expect, ranks, script, tmp_path):
    folder = tmp_path / "case"
    shutil.copytree(CORPUS, folder)
    (folder / "in.case").write_text(script)
    for nprocs in ranks:
        done = subprocess.run(lammps_run.mpirun_command("in.case", nprocs, "log.case", LMP), cwd=folder,
                              capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=TIMEOUT)
        output = done.stdout + done.stderr
        errors = [line for line in output.splitlines() if "ERROR" in line]
        if expect == "run":
            assert done.returncode == 0 and not errors, f"{name} on {nprocs} ranks:\n{output[-3000:]}"
            values = thermo_values(done.stdout)
            assert values and all(math.isfinite(v) for v in values), f"{name}: non-finite thermo:\n{done.stdout[-3000:]}"
        else:
            assert done.returncode != 0, f"{name} on {nprocs} ranks ran:\n{output[-3000:]}"
            assert errors, f"{name} on {nprocs} ranks stopped without a LAMMPS ERROR (a crash?):\n{output[-3000:]}"
            assert any(re.search(expect, line) for line in errors), \
                f"{name}: no ERROR matches {expect!r}:\n" + "\n".join(errors)

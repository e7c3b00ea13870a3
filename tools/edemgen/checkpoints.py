"""Scene runs that survive interruption: checkpoints (--restart-every) and `edemgen resume DIR`.

A scene generated with --restart-every T writes checkpoints during its production runs, the
runs after lammps_input.PRODUCTION (the shaking, the shear, the rupture):
  - LAMMPS's restart command every C steps, toggling between two files (CHECKPOINTS), so that
    one of them is whole whatever the moment of a kill. C is about T / dt, a whole fraction of
    the production's steps (Production.of), so that the last checkpoint is the run's end;
  - the production's runs cut at the checkpoints (Production.chunked), so that the state at a
    checkpoint is set up as a run resumed from it sets it up (a run's setup computes the
    forces from the full-step velocities; a step in a run from the half-step ones, which the
    dashpots feel);
  - the failure log (bond_style edem's store/local) dumped at every checkpoint, so that no
    failure is held only in memory when one is written (LAMMPS writes the dumps of a step
    before its restart file);
  - atoms sorted on the checkpoints' period and the log flushed at every thermo row.

`edemgen resume DIR` continues a killed run from the newest whole checkpoint, at step S:
  - resume_input rewrites the scene's input to start there: read_restart takes the place of
    read_data (or of the input's own read_restart); what made the state the file holds goes
    (RESTART_HOLDS: the settling runs, velocity, set, group, bond_style, ...); what sets up
    what it does not hold stays (fixes, computes, thermo, neighbor settings, coefficients), less
    the fixes and dumps already undone before the production; a run 0 defines the failure log
    from the restart file; the production's runs run `upto` their ends, the ones done are
    skipped and the commands between them still apply;
  - the dumps and the files of time averages (fix ave/time ... file) are cut back to S and
    appended to, and the log is spliced so that its thermo tables read as the uninterrupted
    run's (the reports read them).
On the ranks it was started on, a resumed run equals the uninterrupted one bit for bit in the
tests: LAMMPS rebuilds the neighbour lists on the steps it writes a restart file, atoms are
sorted on the checkpoints' period, both runs set the checkpoint's state up the same way. One
thing differs: LAMMPS sets the margin of a shrink-wrapped box from the box it was made with
(read_data, read_restart), so after a checkpoint the box bounds differ in their last digits;
where that moves an atom into another neighbour bin, the order of the force sums changes and
the two runs agree to round-off from there on.
"""
import json
import math
import pathlib
import re
from dataclasses import dataclass

import numpy as np

from . import lammps_input as w
from . import lammps_run
from .errors import ParameterError

CHECKPOINTS = ("restart.a", "restart.b")
RUN_RECORD = "edemgen.json"     # the scene, its parameters, input and log: what resume needs
RESUME_INPUT = "{input}.resume"
# commands of the input before its production whose effect the restart file holds
RESTART_HOLDS = {"run", "minimize", "velocity", "set", "group", "reset_timestep", "displace_atoms",
                 "create_atoms", "delete_atoms", "create_box", "create_pore_springs", "bond_style",
                 "pair_style", "special_bonds", "mass", "balance", "change_box", "write_restart",
                 "write_data", "write_dump", "atom_style", "dimension", "units", "boundary", "newton"}
UNDONE_BY = {"fix": "unfix", "dump": "undump", "compute": "uncompute"}


@dataclass(frozen=True)
class Production:
    """A scene's production runs: steps in all, the failure log's interval (bond_style edem's
    store/local and its dump), the checkpoints' interval (None: no checkpoints)."""
    steps: int
    log_every: int
    checkpoint_every: int = None

    @classmethod
    def of(cls, nsteps, dt, every, log_every=None):
        """A production of about nsteps with a checkpoint every `every` seconds (None: none).
        Without checkpoints the failure log is dumped every log_every steps (None: at the end);
        with them, at every checkpoint, each a whole k-th of the production (none more than
        `every` apart), which grows by fewer than k steps."""
        if every is None or nsteps == 0:
            return cls(nsteps, log_every or max(1, nsteps))
        count = min(nsteps, max(1, math.ceil(nsteps * dt / every)))
        interval = math.ceil(nsteps / count)
        return cls(count * interval, interval, interval)

    def lines(self):
        """What starts the production in the input: its marker and, with checkpoints, the
        restart files, atom sorting on their period and a log flushed at every row."""
        if self.checkpoint_every is None:
            return [w.PRODUCTION]
        return [w.PRODUCTION, w.command("restart", self.checkpoint_every, *CHECKPOINTS),
                w.command("atom_modify", "sort", self.checkpoint_every, 0.0), w.command("thermo_modify", "flush yes")]

    def chunked(self, lines):
        """The production's commands with each run cut at the checkpoints (without
        checkpoints, the lines). Every checkpoint ends a run and the next starts after a run 0,
        so that the state goes through the setups of a run resumed from it (its prologue's
        run 0, then its run): each computes the forces from the full-step velocities and
        shrink-wraps the box from the one before."""
        if self.checkpoint_every is None:
            return list(lines)
        result, step = [], 0
        for line in lines:
            words = _words(line)
            if not words or words[0] != "run" or int(words[1]) == 0:
                result.append(line)
                continue
            if len(words) > 2:
                raise ParameterError(f"a production run with options cannot be cut at checkpoints: {line!r}")
            end = step + int(words[1])
            while step < end:
                if step > 0 and step % self.checkpoint_every == 0:
                    result.append(w.run(0, "post no"))
                following = min(end, (step // self.checkpoint_every + 1) * self.checkpoint_every)
                result.append(w.run(following - step))
                step = following
        return result


def check_every(value):
    """A scene's --restart-every: none, or a time > 0."""
    if value is not None and not value > 0:
        raise ParameterError(f"restart_every = {value} must be > 0")


# -- the resumed input -------------------------------------------------------------------------

def _words(line):
    return line.split("#", 1)[0].split()


def resume_input(text, checkpoint, step):
    """The input `text` rewritten to continue its production from the restart file
    `checkpoint` written at `step` (see the module)."""
    lines = text.splitlines()
    if w.PRODUCTION not in lines:
        raise ParameterError("the input has no production marker: it was not written by edemgen with checkpoints")
    start = lines.index(w.PRODUCTION)
    production = lines[start + 1:]
    prologue, started_at = _prologue(lines[:start], checkpoint)
    return "\n".join(prologue + [w.run(0, "post no"), w.PRODUCTION] + _production(production, started_at, step)) + "\n"


def _prologue(lines, checkpoint):
    """The commands before the production that a restart file does not hold, read_restart in
    place of the first read_data or read_restart; and the step the production starts at."""
    kept, step, restarted = [], None, False
    undone = _undone_before_production(lines)
    for number, line in enumerate(lines):
        words = _words(line)
        if not words:
            continue
        name = words[0]
        if name in ("read_data", "read_restart"):
            if not restarted:
                kept.append(w.command("read_restart", checkpoint))
            restarted, step = True, 0 if name == "read_data" else None
        elif name == "run":
            step = None if step is None or "upto" in words else step + int(words[1])
        elif name == "minimize":
            step = None
        elif name == "reset_timestep":
            step = int(words[1])
        elif name in RESTART_HOLDS or name in UNDONE_BY.values() or number in undone:
            continue
        else:
            kept.append(line)
    if step is None:
        raise ParameterError("cannot tell the step the production starts at (reset_timestep it after read_restart)")
    return kept, step


def _undone_before_production(lines):
    """Line numbers of the fixes, dumps and computes that are undone (unfix ...) before the
    production starts, with their dump_modify lines."""
    defined, undone = {}, set()
    for number, line in enumerate(lines):
        words = _words(line)
        if len(words) >= 2 and words[0] in UNDONE_BY:
            defined.setdefault((words[0], words[1]), []).append(number)
        elif len(words) >= 2 and words[0] == "dump_modify":
            defined.setdefault(("dump", words[1]), []).append(number)
        elif len(words) >= 2 and words[0] in UNDONE_BY.values():
            kind = next(k for k, v in UNDONE_BY.items() if v == words[0])
            undone.update(defined.pop((kind, words[1]), []))
    return undone


def _production(lines, started_at, step):
    """The production's commands: runs to their ends from `step` (skipped where done), dumps
    of single files appended to."""
    kept, end = [], started_at
    for line in lines:
        words = _words(line)
        if words and words[0] == "run":
            end += int(words[1])
            if end > step:
                kept.append(w.run(end, "upto"))
            continue
        if _averages_file(words):
            line = w.command(*words[:words.index("file")], "append", *words[words.index("file") + 1:])
        kept.append(line)
        if _single_file_dump(words):
            kept.append(w.command("dump_modify", words[1], "append yes"))
    return kept


def _averages_file(words):
    """Whether a command's words define a fix ave/time writing to a file, which a resumed run
    appends to. Only its plain form, one row a step (the step, then the values: scalar mode,
    text, Nrepeat 1, ave one), can be cut back and continued; any other refuses."""
    if not (len(words) > 3 and words[0] == "fix" and words[3] == "ave/time" and "file" in words):
        return False
    name = words[words.index("file") + 1]
    plain = (len(words) > 5 and words[5] == "1" and not name.endswith(".yaml")
             and not {"vector", "running", "window", "title1", "title2", "title3"} & set(words))
    if not plain:
        raise ParameterError(f"fix {words[1]}: a run with checkpoints continues fix ave/time files of one row a "
                             "step only (scalar mode, Nrepeat 1, ave one, text)")
    return True


def cut_rows(path, step):
    """Keep the header and the rows up to `step` of a fix ave/time file, less a last row the
    kill cut short (then, after a resumed run, the header once and each step's first row: the
    resumed fix writes its header again, and its setup may write the checkpoint's step again)."""
    if not pathlib.Path(path).exists():
        return
    headers, steps, kept = set(), set(), []
    lines = pathlib.Path(path).read_text().splitlines(keepends=True)
    if lines and not lines[-1].endswith("\n"):
        lines.pop()
    for line in lines:
        words = line.split()
        if line.startswith("#") or not words:
            if line not in headers:
                headers.add(line)
                kept.append(line)
            continue
        at = int(words[0])
        if at <= step and at not in steps:
            steps.add(at)
            kept.append(line)
    pathlib.Path(path).write_text("".join(kept))


def _single_file_dump(words):
    """Whether a command's words define a dump to one file (text, which a resumed run appends
    to), not a file per snapshot."""
    return bool(words) and words[0] == "dump" and "*" not in words[5]


# -- the files of a killed run -----------------------------------------------------------------

def newest_checkpoint(folder):
    """(file name, step) of the newest whole checkpoint in folder: LAMMPS reads each on one rank
    (a file cut by a kill does not read)."""
    folder, found = pathlib.Path(folder), []
    probe = folder / "in.checkpoint"
    for name in CHECKPOINTS:
        if not (folder / name).exists():
            continue
        probe.write_text(f"read_restart {name}\nprint \"EDEM_CHECKPOINT_STEP $(step)\"\n")
        try:
            screen = lammps_run.run(probe.name, folder, 1, log="none")
        except RuntimeError:
            continue
        found.append((int(re.search(r"^EDEM_CHECKPOINT_STEP (\d+)", screen, re.M).group(1)), name))
    probe.unlink(missing_ok=True)
    if not found:
        raise ParameterError(f"{folder} has no whole checkpoint ({' or '.join(CHECKPOINTS)}): run the scene with "
                             "--restart-every")
    step, name = max(found)
    return name, step


def _snapshots(path):
    """[(step, lines)] of a text dump, less a last snapshot the kill cut before its step."""
    lines, snapshots = pathlib.Path(path).read_text().splitlines(keepends=True), []
    for number, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            if number + 1 == len(lines) or not lines[number + 1].strip().isdigit():
                break
            snapshots.append((int(lines[number + 1]), []))
        snapshots[-1][1].append(line)
    return snapshots


def cut_dump(path, step):
    """Keep the snapshots of a text dump up to `step`, the checkpoint's: the killed run wrote
    them, at the ends of its steps, as the uninterrupted run does."""
    if pathlib.Path(path).exists():
        pathlib.Path(path).write_text("".join("".join(lines) for at, lines in _snapshots(path) if at <= step))


def drop_repeated_snapshots(path):
    """Keep the first snapshot of each step of a text dump: the resumed run's setup writes the
    checkpoint's step again (a failure log's with no entries: they are in the first)."""
    if not pathlib.Path(path).exists():
        return
    seen, kept = set(), []
    for at, lines in _snapshots(path):
        if at not in seen:
            seen.add(at)
            kept.append("".join(lines))
    pathlib.Path(path).write_text("".join(kept))


def spliced_log(killed, resumed, step):
    """The killed run's log up to the end of the production run that ended at the checkpoint
    `step` (its last thermo row), then the resumed run's from its production's first thermo
    table on: the log the uninterrupted run writes (both logs echo the marker)."""
    start = _production_start(killed)
    end = next(index for index in range(start, len(killed)) if _row_step(killed[index]) == step) + 1
    first = _production_start(resumed)
    table = next(index for index in range(first, len(resumed)) if resumed[index].split()[:1] == ["Step"])
    return killed[:end] + resumed[table:]


def _production_start(lines):
    return max(index for index, line in enumerate(lines) if line.strip() == w.PRODUCTION)


def _row_step(line):
    """The step of a thermo row (its first column), None for any other line."""
    words = line.split()
    return int(float(words[0])) if words and lammps_run.is_thermo_row(words, words) else None


def production_thermo(text, keywords):
    """The thermo columns of a scene log's production runs (after the marker), each step once
    (a run cut at a checkpoint prints its last row again as its successor's first)."""
    lines = text.splitlines()
    table = lammps_run.thermo_table("\n".join(lines[_production_start(lines):]), keywords)
    _, first = np.unique(table[keywords[0]], return_index=True)
    return lammps_run.Columns(table.source, {name: values[np.sort(first)] for name, values in table.items()})


def run_record(folder):
    """What edemgen wrote of the scene in folder: {"scene", "parameters", "summary", "input",
    "log"}."""
    path = pathlib.Path(folder) / RUN_RECORD
    if not path.exists():
        raise ParameterError(f"{folder} has no {RUN_RECORD}: resume continues the run of a scene edemgen wrote there")
    return json.loads(path.read_text())


def resume(folder, nprocs, threads=1):
    """Continue the killed run of the scene in folder from its newest whole checkpoint (see the
    module); returns the step it resumed at."""
    folder = pathlib.Path(folder)
    run = run_record(folder)
    log, resumed_log = folder / run["log"], folder / (run["log"] + ".resumed")
    if resumed_log.exists():        # an earlier resume was killed too: its rows join the log first
        _splice_into(log, resumed_log)
    name, step = newest_checkpoint(folder)
    if step not in _production_steps(log.read_text().splitlines()):
        raise ParameterError(f"{log} has no thermo row at the checkpoint's step {step}: it is not the log of the run "
                             "that wrote the checkpoint")
    text = (folder / run["input"]).read_text()
    resumed_input = RESUME_INPUT.format(input=run["input"])
    (folder / resumed_input).write_text(resume_input(text, name, step))
    dumps, averages = _text_dumps(text), _averages_files(text)
    for dump in dumps:
        cut_dump(folder / dump, step)
    for averaged in averages:
        cut_rows(folder / averaged, step)
    lammps_run.run_streaming(resumed_input, folder, nprocs, log=resumed_log.name, threads=threads)
    for dump in dumps:
        drop_repeated_snapshots(folder / dump)
    for averaged in averages:
        cut_rows(folder / averaged, math.inf)
    _splice_into(log, resumed_log)
    return step


def _splice_into(log, resumed_log):
    """The resumed run's log spliced into the log at the step it started from (its first
    production row; none: killed before, nothing to add), the resumed log then removed."""
    resumed = resumed_log.read_text().splitlines(keepends=True)
    steps = _production_steps(resumed)
    if steps:
        killed = log.read_text().splitlines(keepends=True)
        log.write_text("".join(spliced_log(killed, resumed, steps[0])))
    resumed_log.unlink()


def _production_steps(lines):
    """The steps of a log's thermo rows after the production marker (none without it)."""
    if not any(line.strip() == w.PRODUCTION for line in lines):
        return []
    steps = (_row_step(line) for line in lines[_production_start(lines):])
    return [step for step in steps if step is not None]


def _averages_files(text):
    """The files of the production's fix ave/time."""
    lines = text.splitlines()
    return [words[words.index("file") + 1] for words in map(_words, lines[lines.index(w.PRODUCTION) + 1:])
            if _averages_file(words)]


def _text_dumps(text):
    """The files of the single-file dumps of the production."""
    lines = text.splitlines()
    return [words[5] for words in map(_words, lines[lines.index(w.PRODUCTION) + 1:]) if _single_file_dump(words)]

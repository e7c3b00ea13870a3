"""Running LAMMPS from the generator and reading its output: the packing and stressing runs
of scene generation drive this build's library through the LAMMPS Python module (one rank);
scene runs use build/lmp under mpirun."""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

import numpy as np

from .edem_outputs import CRITERIA, spring_count
from .errors import ParameterError

ROOT = pathlib.Path(__file__).resolve().parents[2]

# A child Python process runs the library, so that this process never initialises MPI (an
# MPI-initialised parent cannot start mpirun for the scene runs).
LIBRARY_RUNNER = """
import sys
from lammps import lammps
lmp = lammps(cmdargs=["-nocite", "-log", sys.argv[2], "-screen", "none"])
try:
    lmp.file(sys.argv[1])
finally:
    lmp.close()
"""


def run_in_library(input_name, folder, log="log.lammps"):
    """Run an input of `folder` through the LAMMPS Python module of this build."""
    build_python = ROOT / "build" / "python"
    path = os.pathsep.join(p for p in (str(build_python), os.environ.get("PYTHONPATH", "")) if p)
    done = subprocess.run([sys.executable, "-c", LIBRARY_RUNNER, input_name, log], cwd=folder,
                          capture_output=True, text=True, env={**os.environ, "PYTHONPATH": path})
    if done.returncode != 0:
        raise RuntimeError(f"LAMMPS (Python module) failed on {input_name} in {folder}:\n"
                           f"{done.stderr[-3000:]}")


def lmp_path():
    """The LAMMPS executable: EDEM_LMP, or the project's build/lmp. A path (with a /) relative to
    where edemgen was started is made absolute, since the runs start lmp in their own folders; a
    bare name is looked up on PATH (and stays as it is where PATH has none, which
    mpirun_command reports as missing)."""
    given = str(os.environ.get("EDEM_LMP", ROOT / "build" / "lmp"))
    if os.sep not in given:
        found = shutil.which(given)
        return pathlib.Path(found).absolute() if found else pathlib.Path(given)
    return pathlib.Path(given).absolute()


def installed_packages(lmp=None):
    """The LAMMPS packages `lmp -h` lists as installed (build/lmp or `lmp`)."""
    help_text = subprocess.run([str(lmp or lmp_path()), "-h"], capture_output=True, text=True,
                               stdin=subprocess.DEVNULL).stdout
    return help_text.partition("Installed packages:")[2].partition("List of individual style options")[0].split()


def mpirun_command(input_name, nprocs, log="log.lammps", lmp=None, threads=1):
    """The command line that runs an input with build/lmp (or another lmp) on nprocs MPI ranks
    (as root, oversubscribing where there are fewer cores). threads > 1: that many OpenMP
    threads per rank, the styles' edem/omp variants (-sf omp -pk omp, as a scene's run.sh does),
    the ranks not bound to one core each where the cores hold all the threads (Open MPI binds
    each of two ranks or fewer to a core, which would put a rank's threads on one core; with
    more threads than cores that binding stays: unbound, the threads' spin-waits take turns on
    the cores and a run is many times slower)."""
    lmp = pathlib.Path(lmp) if lmp else lmp_path()
    if not lmp.exists():
        raise FileNotFoundError(f"{lmp} is missing: build the project first (scripts/setup.sh)")
    check_threads(threads, lmp)
    mpirun = os.environ.get("MPIEXEC") or shutil.which("mpirun") or "mpirun"
    omp = ["-sf", "omp", "-pk", "omp", str(threads)] if threads > 1 else []
    binding = ["--bind-to", "none"] if threads > 1 and nprocs * threads <= (os.cpu_count() or 1) else []
    return [mpirun, "--allow-run-as-root", "--oversubscribe", *binding, "-np", str(nprocs), str(lmp), *omp,
            "-in", input_name, "-log", log, "-nocite"]


def check_threads(threads, lmp):
    """threads must be a whole number >= 1, and more than one needs lmp built with OPENMP."""
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ParameterError(f"threads = {threads!r} must be a whole number of OpenMP threads per rank, at least 1")
    if threads > 1 and "OPENMP" not in installed_packages(lmp):
        raise ParameterError(f"{threads} threads per rank need the edem/omp styles, which {lmp} lacks: build it with "
                             "the OPENMP package (scripts/setup.sh -D BUILD_OMP=on -D PKG_OPENMP=on)")


def run(input_name, folder, nprocs=1, log="log.lammps", timeout=None, lmp=None, threads=1):
    """Run an input of `folder` with build/lmp (or `lmp`) on nprocs ranks of `threads` OpenMP
    threads (see mpirun_command); returns its screen output."""
    done = subprocess.run(mpirun_command(input_name, nprocs, log, lmp, threads), cwd=folder,
                          capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=timeout)
    if done.returncode != 0:
        raise RuntimeError(f"lmp failed on {input_name} in {folder} ({nprocs} ranks):\n"
                           f"{done.stdout[-4000:]}\n{done.stderr[-2000:]}")
    return done.stdout


def run_streaming(input_name, folder, nprocs=2, log="log.lammps", out=sys.stdout, threads=1):
    """Like run(), with LAMMPS's screen output going to `out` as it comes, and after each thermo
    row of a run one line a person reads (see Progress)."""
    process = subprocess.Popen(mpirun_command(input_name, nprocs, log, threads=threads), cwd=folder, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
    progress = Progress()
    for line in process.stdout:
        out.write(line)
        note = progress.read(line)
        if note:
            out.write(note + "\n")
        out.flush()
    if process.wait() != 0:
        raise RuntimeError(f"lmp failed on {input_name} in {folder} (see {folder}/{log})")


def duration(seconds):
    """A duration as a person says it: 45 s, 3 min 20 s, 1 h 05 min."""
    seconds = max(0, round(seconds))
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{seconds // 60} min {seconds % 60:02d} s"
    return f"{seconds // 3600} h {seconds % 3600 // 60:02d} min"


class Progress:
    """Reads LAMMPS's screen output line by line; after each thermo row of a run whose thermo
    has CPULeft (thermo keyword cpuremain) it says how far the run is: the share done (the time
    it ran over that time plus LAMMPS's estimate of what is left), the simulated time, elapsed
    and left, and the pore springs failed so far (compute edem/springs' failure counts, where
    the thermo shows them). The first row of a run (its setup, where LAMMPS has no estimate yet
    and prints 0) says only that the run starts."""
    FAILED = tuple(spring_count(name) for name in CRITERIA)

    def __init__(self, clock=time.monotonic):
        self.clock = clock
        self.header = None
        self.started = None
        self.rows = 0

    def read(self, line):
        words = line.split()
        if "CPULeft" in words and "Step" in words:
            self.header, self.started, self.rows = words, self.clock(), 0
            return None
        if not is_thermo_row(words, self.header):
            if line.startswith("Loop time"):
                self.header = None
            return None
        row = dict(zip(self.header, map(float, words)))
        self.rows += 1
        elapsed, left = self.clock() - self.started, row["CPULeft"]
        if self.rows == 1:
            parts = ["progress: a run starts"]
        else:
            share = 100.0 * elapsed / (elapsed + left) if elapsed + left > 0 else 100.0
            parts = [f"progress: {share:3.0f} % of this run"]
        if "Time" in row:
            parts.append(f"t = {row['Time']:.3g} s simulated")
        if self.rows > 1:
            parts.append(f"{duration(elapsed)} elapsed, about {duration(left)} left")
        failed = [row[name] for name in self.FAILED if name in row]
        if failed:
            parts.append(f"{sum(failed):.0f} springs failed so far")
        return ", ".join(parts)


class MissingColumn(KeyError):
    """A column asked for by name that a LAMMPS output does not have."""

    def __str__(self):
        return self.args[0]


class Columns(dict):
    """{column name: values (numpy array)} of a LAMMPS output; a name it lacks is an error that
    says where from and which names there are."""

    def __init__(self, source, columns):
        super().__init__(columns)
        self.source = source

    def __missing__(self, name):
        raise MissingColumn(f"{self.source} has no column {name!r} (it has: {', '.join(self) or 'none'})")


def _columns(source, names, rows):
    values = np.array(rows, dtype=float).reshape(len(rows), len(names))
    return Columns(source, {name: values[:, k] for k, name in enumerate(names)})


def read_dump_by_step(path):
    """Every step of a dump local or dump custom file: [(step, Columns)], the columns named by
    the ITEM: ENTRIES or ITEM: ATOMS header (dump_modify colname names a local dump's)."""
    steps, item = [], None
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith("ITEM:"):
            words = line.split()
            item = words[1]
            if item in ("ENTRIES", "ATOMS"):
                steps[-1][1] = words[2:]
        elif item == "TIMESTEP":
            steps.append([int(line), [], []])
        elif item in ("ENTRIES", "ATOMS") and line.strip():
            steps[-1][2].append([float(w) for w in line.split()])
    return [(step, _columns(f"{path} (step {step})", names, rows)) for step, names, rows in steps]


def read_local_dump(path):
    """The columns of a dump local file, every step's rows in order."""
    by_step = read_dump_by_step(path)
    names = list(by_step[0][1]) if by_step else []
    return Columns(str(path), {name: np.concatenate([columns[name] for _, columns in by_step]) for name in names})


# thermo_style keywords that LAMMPS prints under another name in the thermo header
THERMO_HEADERS = {"step": "Step", "time": "Time", "atoms": "Atoms", "ke": "KinEng", "press": "Press", "pxx": "Pxx", "pyy": "Pyy",
                  "lx": "Lx", "ly": "Ly", "ebond": "E_bond", "evdwl": "E_vdwl", "cpuremain": "CPULeft"}


def thermo_table(text, keywords, last=False):
    """The columns of the thermo output (screen or log text) whose header has every one of
    `keywords` (thermo_style custom's), named by the keywords: the rows of every such table in
    order, or of the last one."""
    wanted = [THERMO_HEADERS.get(k, k) for k in keywords]
    tables, header = [], None
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"] and not any(map(_is_number, words)):
            header = words
            tables.append((header, []))
        elif is_thermo_row(words, header):
            tables[-1][1].append([float(w) for w in words])
        elif line.startswith("Loop time"):
            header = None
    chosen = [(h, rows) for h, rows in tables if set(wanted) <= set(h)]
    if not chosen:
        seen = "; ".join(" ".join(h) for h, _ in tables) or "none"
        raise MissingColumn(f"no thermo output has the columns {', '.join(keywords)} (headers: {seen})")
    if last:
        chosen = chosen[-1:]
    rows = [[row[h.index(name)] for name in wanted] for h, table in chosen for row in table]
    return _columns("thermo output", keywords, rows)


def runs(text):
    """Each run of a LAMMPS screen output: {"loop_s", "procs", "steps", "atoms", "sections"}, the
    sections being the timing breakdown's average seconds (Pair, Bond, Neigh, Comm, Output,
    Modify, Other; absent for runs with "post no")."""
    found = []
    for block in re.split(r"(?=Loop time of )", text)[1:]:
        loop, procs, steps, atoms = re.match(
            r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", block).groups()
        sections = {}
        for name, fields in re.findall(r"^(Pair|Bond|Kspace|Neigh|Comm|Output|Modify|Other)\s*\|(.*)$", block, re.M):
            average = fields.split("|")[1].strip()
            if average:
                sections[name] = float(average)
        found.append({"loop_s": float(loop), "procs": int(procs), "steps": int(steps), "atoms": int(atoms),
                      "sections": sections})
    return found


def loop_times(text):
    """The loop time (s) of every run in a LAMMPS screen output."""
    return [run["loop_s"] for run in runs(text)]


def is_thermo_row(words, header):
    """Whether a line's words are a row of the thermo table under `header` (None: no table)."""
    return header is not None and len(words) == len(header) and all(map(_is_number, words))


def _is_number(word):
    try:
        float(word)
        return True
    except ValueError:
        return False

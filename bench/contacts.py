#!/usr/bin/env python3
"""Benchmark: pair_style edem against pair_style granular on the same granular column.

The same dense settling column of polydisperse spheres (about 4,000, most in contact), the same parameters
(hooke + linear_history + velocity damping + limit_damping for granular), run alternately in
one invocation, several repetitions; reports the median loop time of each and their ratio
(granular / edem > 1 means edem is faster), as a table and as JSON.

    /usr/bin/python3 bench/contacts.py [--repeats 5] [--steps 2000] [--nprocs 1] [--json out.json]
"""
import argparse
import json
import pathlib
import statistics
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from edemgen import lammps_run    # noqa: E402
from edemgen.lammps_data import write_data    # noqa: E402
from edemgen.packings import COLUMN_DYNAMICS, granular_column    # noqa: E402


PAIRS = {
    "edem": "pair_style edem\npair_coeff * * 2e6 1e6 0.5 300 150\n",
    "granular": ("pair_style granular\npair_coeff * * hooke 2e6 300 tangential linear_history "
                 "1e6 0.5 0.5 damping velocity limit_damping\n"),
}

INPUT = """
units si
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
read_data column.data
{pair}
{dynamics}
thermo 1000
run {settle}
run {steps}
"""


def write_column(path):
    """A floor of 16 x 16 fixed unit spheres under a dense column of 16 x 16 x 16 grains,
    radii 0.48-0.52 on a 1.0 grid, so that nearly every neighbour pair is in contact."""
    atoms, _, box = granular_column(n_floor=16, nx=16, layers=16, radii=(0.48, 0.52),
                                    spacing=1.0, jitter=0.02, seed=3)
    write_data(path, "bench column", box, "sphere", 2, atoms)
    return len(atoms)


def loop_time(model, workdir, nprocs, steps, settle):
    (workdir / "in.bench").write_text(INPUT.format(pair=PAIRS[model], dynamics=COLUMN_DYNAMICS,
                                                   steps=steps, settle=settle))
    out = lammps_run.run("in.bench", workdir, nprocs, log="none")
    return lammps_run.loop_times(out)[-1]    # the timed run, after the settling run


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--settle", type=int, default=1000, help="steps before the timed run")
    parser.add_argument("--nprocs", type=int, default=1)
    parser.add_argument("--json", type=pathlib.Path)
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory() as tmp:
        workdir = pathlib.Path(tmp)
        natoms = write_column(workdir / "column.data")
        samples = {model: [] for model in PAIRS}
        for _ in range(args.repeats):    # alternate, so both see the same machine load
            for model in PAIRS:
                samples[model].append(loop_time(model, workdir, args.nprocs, args.steps, args.settle))

    medians = {model: statistics.median(times) for model, times in samples.items()}
    result = {
        "benchmark": "contacts: granular column, pair edem vs pair granular",
        "atoms": natoms, "steps": args.steps, "nprocs": args.nprocs, "repeats": args.repeats,
        "loop_time_s": samples, "median_loop_time_s": medians,
        "atom_steps_per_s": {m: natoms * args.steps / t for m, t in medians.items()},
        "speedup_edem_over_granular": medians["granular"] / medians["edem"],
    }
    print(f"{'style':10s} {'median loop (s)':>16s} {'atom-steps/s':>14s}")
    for model in PAIRS:
        print(f"{model:10s} {medians[model]:16.4f} {result['atom_steps_per_s'][model]:14.3e}")
    print(f"pair edem is {result['speedup_edem_over_granular']:.2f}x pair granular "
          f"({natoms} atoms, {args.steps} steps, {args.nprocs} rank(s), {args.repeats} repeats)")
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

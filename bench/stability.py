#!/usr/bin/env python3
"""Benchmark: the cost of the stability analysis (compute edem/stability, and the time-step check
of bond_style edem at every run's setup) against the cost of time steps, on bench/lattice.py's
block of spheres, after 100 steps of vibration under gravity.

For each Lanczos residual (1e-3: the setup check's; 1e-4: the compute's default; 1e-6) it
reports the wall time of one analysis in units of one time step of the same lattice, measured
in the same process, the Lanczos steps, and omega_max against the 1e-6 value. Without dashpots
the compute does what the check does; with them it adds one Lanczos run for omega_max (the
check needs only the limiting mode).

    PYTHONPATH=build/python /usr/bin/python3 bench/stability.py [--size small|large] [--json out.json]
"""
import argparse
import json
import pathlib
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import lattice    # noqa: E402

TOLERANCES = ("1e-3", "1e-4", "1e-6")
STEPS = 100
REPEATS = 3


def block_input(size, dashpots):
    counts, _ = lattice.SIZES[size]
    text = lattice.input_text("edem", counts, STEPS)
    if not dashpots:
        text = text.replace(f"0.5 {lattice.GAMMA} {lattice.GAMMA}", "0.5 0 0")
    return text


def timed(lmp, command):
    start = time.perf_counter()
    lmp.command(command)
    return time.perf_counter() - start


def compute_names(tol, repeats):
    return [f"tol{tol.replace('-', '_')}_{k}" for k in range(repeats)]


def analysis_cost(lmp, tol, repeats):
    """(wall seconds of one analysis (median), omega_max, Lanczos steps): the computes of
    compute_names, defined before the last run (which inits them), invoked each once after it."""
    times, vector = [], None
    for name in compute_names(tol, repeats):
        start = time.perf_counter()
        vector = [lmp.extract_compute(name, 0, 1)[j] for j in range(5)]
        times.append(time.perf_counter() - start)
    return sorted(times)[len(times) // 2], vector[0], int(vector[4])


def bench(size, dashpots):
    from lammps import lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none"])
    try:
        lmp.commands_string(block_input(size, dashpots))    # builds the block, runs 100 steps
        for tol in TOLERANCES:
            for name in compute_names(tol, REPEATS):
                lmp.command(f"compute {name} all edem/stability tol {tol}")
        setup = timed(lmp, "run 0 post no")
        step = (timed(lmp, f"run {STEPS} post no") - setup) / STEPS
        rows = {tol: analysis_cost(lmp, tol, REPEATS) for tol in TOLERANCES}
        reference = rows[TOLERANCES[-1]][1]
        return {"size": size, "dashpots": dashpots, "atoms": lmp.get_natoms(), "step_s": step,
                "setup_s": setup,
                "analysis": {tol: {"seconds": t, "in_steps": t / step, "omega_max": omega,
                                   "relative_to_finest": omega / reference - 1.0, "lanczos_steps": n}
                             for tol, (t, omega, n) in rows.items()}}
    finally:
        lmp.close()


def print_table(result):
    print(f"\n{result['size']} block, {result['atoms']} spheres, {'with' if result['dashpots'] else 'no'} dashpots: "
          f"one step {1e3 * result['step_s']:.2f} ms, a run's setup (with the check) {result['setup_s']:.2f} s")
    print(f"{'tol':>6s} {'analysis (s)':>13s} {'in steps':>9s} {'Lanczos':>8s} {'omega_max':>12s} {'vs 1e-6':>9s}")
    for tol, row in result["analysis"].items():
        print(f"{tol:>6s} {row['seconds']:13.3f} {row['in_steps']:9.1f} {row['lanczos_steps']:8d} "
              f"{row['omega_max']:12.6f} {row['relative_to_finest']:9.2e}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", choices=("small", "large"), default="large")
    parser.add_argument("--json", type=pathlib.Path)
    args = parser.parse_args(argv)
    results = []
    for dashpots in (False, True):
        results.append(bench(args.size, dashpots))
        print_table(results[-1])
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

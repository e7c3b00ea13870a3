#!/usr/bin/env python3
"""Benchmark: EDEM's pore and element springs against LAMMPS's BPM package on a bonded lattice.

The same 3D block of unit spheres on a simple cubic lattice (nearest-neighbour bonds, the end
layers clamped, gravity, small random velocities, nothing breaks), run with
  edem      bond_style edem + pair_style edem (the element springs between bonded spheres
            computed by the bond style, the default)
  edem-pair the same with overlay/pair yes: pair_style edem computes them (before 2026-12-12)
  bpm       bond_style bpm/rotational + pair_style bpm/spring (what a user would otherwise pick)
  harmonic  bond_style harmonic + pair_style edem (the cheapest bond LAMMPS has: the floor for
            the bond kernel's cost)
alternately, several repetitions, in one invocation; reports medians of the loop time,
particle-steps per second, nanoseconds per bond-step (the Bond section of LAMMPS's timing
breakdown over bonds x steps, wall time), the breakdown, the memory per element, and the
ratios edem/bpm and bond edem/bond harmonic, as a table and a JSON file.

    /usr/bin/python3 bench/lattice.py [--size small|large|both] [--nprocs 1 2] [--repeats 3]
                                      [--json out.json]
"""
import argparse
import json
import pathlib
import re
import statistics
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from edemgen import lammps_run    # noqa: E402

SIZES = {"small": ((28, 20, 10), 2000), "large": ((50, 40, 50), 200)}    # 5,600 and 100,000 spheres
KN, KS, MASS_DENSITY = 1.0e7, 4.0e6, 1000.0
# ghosts out to the longest bond a run can see (1.1 R0, edem's beta) plus the neighbor skin 0.3
# (both ends may move skin/2 before the ghosts are renewed), and a margin
COMM_CUTOFF = 1.45
GAMMA = 2.0e3

COMMON = """
units           si
atom_style      bpm/sphere
atom_modify     map array
newton          on off
comm_modify     vel yes cutoff {comm_cutoff}
lattice         sc 1.0
region          box block -2 {xb} -2 {yb} -2 {zb}
create_box      1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 30
region          body block -0.01 {xl} -0.01 {yl} -0.01 {zl}
create_atoms    1 region body
set             group all diameter 1.0
set             group all density {density}
neighbor        0.3 bin
region          ends block {xe0} {xe1} INF INF INF INF side out
group           clamped region ends
group           free subtract all clamped
{model}
print           "bench-bonds $(bonds)"
velocity        free create 1e-3 5151 dist gaussian mom yes rot yes
fix             weight free gravity 9.80665 vector 0 0 -1
timestep        {dt}
thermo          {steps}
run             {steps}
"""

EDEM = """special_bonds   {special}
pair_style      edem
pair_coeff      * * {KN} {KS} 0.5 {GAMMA} {GAMMA}
bond_style      edem{settings}
bond_coeff      1 {KN} {KS} 1.1 1e12 0.5 {GAMMA} {GAMMA}
create_pore_springs all all 1 1.05
fix             integrate free nve/sphere"""

MODELS = {
    "edem": EDEM.format(special="lj 0 1 1 coul 1 1 1", settings="", KN=KN, KS=KS, GAMMA=GAMMA),
    "edem-pair": EDEM.format(special="lj/coul 1 1 1", settings=" overlay/pair yes", KN=KN, KS=KS,
                             GAMMA=GAMMA),
    "bpm": f"""special_bonds   lj 0 1 1 coul 0 1 1
pair_style      bpm/spring
pair_coeff      * * {KN} 1.0 {GAMMA}
create_bonds    many all all 1 0.0 1.05
special_bonds   lj 0 1 1 coul 1 1 1
bond_style      bpm/rotational
bond_coeff      1 {KN} {KS} {KS} {KS} 1e12 1e12 1e12 1e12 {GAMMA} {GAMMA} {GAMMA} {GAMMA}
fix             integrate free nve/bpm/sphere""",
    "harmonic": f"""special_bonds   lj/coul 0 1 1
pair_style      edem
pair_coeff      * * {KN} {KS} 0.5 {GAMMA} {GAMMA}
create_bonds    many all all 1 0.0 1.05
special_bonds   lj/coul 1 1 1
bond_style      harmonic
bond_coeff      1 {0.5 * KN} 1.0
fix             integrate free nve/sphere""",
}


def input_text(model, counts, steps):
    nx, ny, nz = counts
    mass = MASS_DENSITY * 3.141592653589793 / 6.0
    dt = 0.1 * (mass / KN) ** 0.5
    return COMMON.format(xb=nx + 1, yb=ny + 1, zb=nz + 1, xl=nx - 1 + 0.01, yl=ny - 1 + 0.01,
                         zl=nz - 1 + 0.01, density=MASS_DENSITY, xe0=0.5, xe1=nx - 1.5,
                         model=MODELS[model], dt=dt, steps=steps, comm_cutoff=COMM_CUTOFF)


def parse(out):
    """Loop time, atoms, bonds, the timing breakdown (avg s) and memory (avg MB per rank) of
    the run's screen output."""
    run = lammps_run.runs(out)[-1]
    bonds = int(re.findall(r"^bench-bonds (\d+)", out, re.M)[-1])
    memory = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+) \|", out)[-1]
    return {"loop_s": run["loop_s"], "atoms": run["atoms"], "steps": run["steps"], "bonds": bonds,
            "breakdown_s": run["sections"], "memory_mb_per_rank": float(memory)}


def run_once(model, counts, steps, nprocs, workdir):
    (workdir / "in.lattice").write_text(input_text(model, counts, steps))
    return parse(lammps_run.run("in.lattice", workdir, nprocs, log="none"))


def bench(size, nprocs, repeats, workdir):
    counts, steps = SIZES[size]
    samples = {model: [] for model in MODELS}
    for _ in range(repeats):    # alternating, so that every model sees the same machine load
        for model in MODELS:
            samples[model].append(run_once(model, counts, steps, nprocs, workdir))
    result = {"size": size, "lattice": counts, "steps": steps, "nprocs": nprocs, "repeats": repeats, "models": {}}
    for model, runs in samples.items():
        loop = statistics.median(r["loop_s"] for r in runs)
        bond = statistics.median(r["breakdown_s"]["Bond"] for r in runs)
        atoms, bonds = runs[0]["atoms"], runs[0]["bonds"]
        result["models"][model] = {
            "atoms": atoms, "bonds": bonds, "loop_s": [r["loop_s"] for r in runs], "median_loop_s": loop,
            "particle_steps_per_s": atoms * steps / loop,
            "ns_per_bond_step": 1e9 * bond / (bonds * steps),
            "breakdown_s": {k: statistics.median(r["breakdown_s"][k] for r in runs) for k in runs[0]["breakdown_s"]},
            "bytes_per_element": 1e6 * runs[0]["memory_mb_per_rank"] * nprocs / atoms}
    models = result["models"]
    result["edem_over_bpm"] = models["bpm"]["median_loop_s"] / models["edem"]["median_loop_s"]
    result["edem_pair_over_edem"] = models["edem-pair"]["median_loop_s"] / models["edem"]["median_loop_s"]
    result["bond_edem_over_harmonic"] = models["edem"]["ns_per_bond_step"] / models["harmonic"]["ns_per_bond_step"]
    # the whole spring work (Bond + Pair sections): edem's element springs between bonded
    # spheres are in its Bond section, harmonic's in its Pair section
    springs = {m: models[m]["breakdown_s"]["Bond"] + models[m]["breakdown_s"]["Pair"] for m in models}
    result["springs_edem_over_harmonic"] = springs["edem"] / springs["harmonic"]
    return result


def print_table(result):
    print(f"\n{result['size']} lattice {result['lattice']}, {result['steps']} steps, {result['nprocs']} rank(s), "
          f"{result['repeats']} repeats (medians)")
    print(f"{'model':9s} {'atoms':>7s} {'bonds':>7s} {'loop (s)':>9s} {'atom-steps/s':>13s} {'ns/bond-step':>13s} "
          f"{'Pair':>7s} {'Bond':>7s} {'Neigh':>7s} {'Comm':>7s} {'Modify':>7s} {'B/elem':>7s}")
    for model, m in result["models"].items():
        b = m["breakdown_s"]
        print(f"{model:9s} {m['atoms']:7d} {m['bonds']:7d} {m['median_loop_s']:9.3f} {m['particle_steps_per_s']:13.3e} "
              f"{m['ns_per_bond_step']:13.1f} {b.get('Pair', 0):7.3f} {b.get('Bond', 0):7.3f} {b.get('Neigh', 0):7.3f} "
              f"{b.get('Comm', 0):7.3f} {b.get('Modify', 0):7.3f} {m['bytes_per_element']:7.0f}")
    print(f"edem is {result['edem_pair_over_edem']:.2f}x edem with overlay/pair yes (loop time); "
          f"Bond + Pair sections edem / harmonic {result['springs_edem_over_harmonic']:.2f}x")
    print(f"edem is {result['edem_over_bpm']:.2f}x bpm/rotational + bpm/spring (loop time); "
          f"bond edem costs {result['bond_edem_over_harmonic']:.2f}x bond harmonic per bond-step")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", choices=("small", "large", "both"), default="both")
    parser.add_argument("--nprocs", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", type=pathlib.Path)
    args = parser.parse_args(argv)
    sizes = ("small", "large") if args.size == "both" else (args.size,)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for size in sizes:
            for nprocs in args.nprocs:
                results.append(bench(size, nprocs, args.repeats, pathlib.Path(tmp)))
                print_table(results[-1])
    for size in sizes:
        by_ranks = {r["nprocs"]: r for r in results if r["size"] == size}
        if 1 in by_ranks and 2 in by_ranks:
            efficiency = by_ranks[1]["models"]["edem"]["median_loop_s"] / (2 * by_ranks[2]["models"]["edem"]["median_loop_s"])
            print(f"{size}: edem parallel efficiency 1 -> 2 ranks {100 * efficiency:.0f} %")
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Benchmark: EDEM's pore and element springs against LAMMPS's BPM package on a bonded lattice.

The same 3D block of unit spheres on a simple cubic lattice (nearest-neighbour bonds, the end
layers clamped, gravity, nothing breaks), at rest or vibrating (STATES), run with
  edem      bond_style edem + pair_style edem (the element springs between bonded spheres
            computed by the bond style, the default)
  edem-pair the same with overlay/pair yes: pair_style edem computes them (before 2026-12-12)
  bpm       bond_style bpm/rotational + pair_style bpm/spring (what a user would otherwise pick)
  harmonic  bond_style harmonic + pair_style edem (the cheapest bond LAMMPS has: the floor for
            the bond kernel's cost)
  edem-before  (with --before LMP) edem run by another lmp, e.g. a build of an earlier commit:
            a change's speed-up, and whether it ends in the same state to the last digit
alternately, several repetitions, in one invocation; reports medians of the loop time,
particle-steps per second, nanoseconds per bond-step (the Bond section of LAMMPS's timing
breakdown over bonds x steps, wall time), the breakdown, the memory per element, and the
ratios edem/bpm and bond edem/bond harmonic, as a table and a JSON file.

    /usr/bin/python3 bench/lattice.py [--size small|large|both] [--nprocs 1 2]
                                      [--state quiet vibrating] [--repeats 3] [--json out.json]
                                      [--before LMP]
"""
import argparse
import json
import math
import pathlib
import re
import statistics
import sys
import tempfile

import numpy as np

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
velocity        free create {temperature:.6g} 5151 dist gaussian mom yes rot yes
fix             weight free gravity 9.80665 vector 0 0 -1
timestep        {dt}
thermo          {steps}
thermo_modify   format float %.17g
{record}
run             {steps}
"""
# the lattice's states: the spheres' initial random speed (m/s, root mean square of a component).
# Quiet: at rest (velocity create at 1e-3 K, as before 2026-12-17: 5e-15 m/s), the bonded
# spheres touching or apart as gravity leaves them. Vibrating: the vibration's amplitude,
# about v / omega with omega = sqrt(KN / m) = 138 rad/s, is several times gravity's sag of a
# spring (g / omega^2 = 0.5 mm), so that bonded spheres come into and out of contact. The
# dashpots (GAMMA, the same in both states) damp a pair's relative motion at a rate of about
# 4-8 1/s: over the small lattice's 1.45 s the vibration fades (the share of contacts
# changing falls, the report gives it over the last tenth too), over the large one's 0.14 s
# it lasts; in both the touching pairs, about half of them, lie at random along the bond list
BOLTZMANN = 1.380649e-23    # J/K: velocity create takes a temperature
STATES = {"quiet": None, "vibrating": 0.3}

# the record of the bonds' lengths for the share of bonded pairs whose contact changes
RECORD_EVERY = 5
# (the bonds of a slab of the lattice, x < 10, to keep the record small)
RECORD = """region          bench_slab block INF 9.5 INF INF INF INF
group           bench_slab region bench_slab
compute         bench_ends bench_slab property/local batom1 batom2
compute         bench_length bench_slab bond/local dist
dump            bench_bonds bench_slab local {every} bonds.dump c_bench_ends[1] c_bench_ends[2] c_bench_length
dump_modify     bench_bonds format float %.9g"""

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


def temperature(state):
    """velocity create's temperature (K) for the state's speed: m v^2 = k_B T per component."""
    speed = STATES[state]
    return 1e-3 if speed is None else MASS_DENSITY * math.pi / 6.0 * speed ** 2 / BOLTZMANN


def input_text(model, counts, steps, state="quiet", record=False):
    nx, ny, nz = counts
    mass = MASS_DENSITY * math.pi / 6.0
    dt = 0.1 * (mass / KN) ** 0.5
    return COMMON.format(xb=nx + 1, yb=ny + 1, zb=nz + 1, xl=nx - 1 + 0.01, yl=ny - 1 + 0.01,
                         zl=nz - 1 + 0.01, density=MASS_DENSITY, xe0=0.5, xe1=nx - 1.5,
                         model=MODELS[model], dt=dt, steps=steps, comm_cutoff=COMM_CUTOFF, temperature=temperature(state),
                         record=RECORD.format(every=RECORD_EVERY) if record else "")


def contact_changes(counts, steps, state, workdir):
    """The share of the bonded pairs (of a slab of the lattice) whose contact (touching: closer
    than the sum of the radii, 1) changes from one record to the next, RECORD_EVERY steps apart,
    on average over the run and over its last tenth, and the share touching at the end: how
    often the element springs of bonded spheres switch on and off (edem's run, one rank, not
    timed)."""
    (workdir / "in.lattice").write_text(input_text("edem", counts, steps, state, record=True))
    lammps_run.run("in.lattice", workdir, 1, log="none")
    touching = []
    for _, columns in lammps_run.read_dump_by_step(workdir / "bonds.dump"):
        ends = np.sort(np.c_[columns["c_bench_ends[1]"], columns["c_bench_ends[2]"]].astype(np.int64), axis=1)
        order = np.lexsort((ends[:, 1], ends[:, 0]))
        touching.append(columns["c_bench_length"][order] < 1.0)
    changed = np.array([np.mean(a != b) for a, b in zip(touching, touching[1:])])
    return {"every_steps": RECORD_EVERY, "mean": float(changed.mean()),
            "last_tenth": float(changed[-max(1, len(changed) // 10):].mean()),
            "touching": float(np.mean(touching[-1]))}


def parse(out):
    """Loop time, atoms, bonds, the timing breakdown (avg s), memory (avg MB per rank) and the
    last thermo row (17 digits: the end state) of the run's screen output."""
    run = lammps_run.runs(out)[-1]
    bonds = int(re.findall(r"^bench-bonds (\d+)", out, re.M)[-1])
    memory = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+) \|", out)[-1]
    end_state = re.findall(r"^(.*)\n\s*Loop time of", out, re.M)[-1].split()
    return {"loop_s": run["loop_s"], "atoms": run["atoms"], "steps": run["steps"], "bonds": bonds,
            "breakdown_s": run["sections"], "memory_mb_per_rank": float(memory), "end_state": end_state}


def run_once(model, counts, steps, state, nprocs, workdir, lmp=None):
    (workdir / "in.lattice").write_text(input_text(model, counts, steps, state))
    return parse(lammps_run.run("in.lattice", workdir, nprocs, log="none", lmp=lmp))


# edem-before: the edem model run by the lmp of --before
BEFORE = "edem-before"


def bench(size, state, nprocs, repeats, workdir, contacts, before=None):
    counts, steps = SIZES[size]
    cases = {model: (model, None) for model in MODELS}
    if before:
        cases[BEFORE] = ("edem", before)
    samples = {name: [] for name in cases}
    for _ in range(repeats):    # alternating, so that every model sees the same machine load
        for name, (model, lmp) in cases.items():
            samples[name].append(run_once(model, counts, steps, state, nprocs, workdir, lmp))
    result = {"size": size, "state": state, "lattice": counts, "steps": steps, "nprocs": nprocs, "repeats": repeats,
              "contacts": contacts, "models": {}}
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
    if before:
        result["edem_over_before"] = models[BEFORE]["median_loop_s"] / models["edem"]["median_loop_s"]
        result["bond_edem_over_before"] = models[BEFORE]["ns_per_bond_step"] / models["edem"]["ns_per_bond_step"]
        result["same_end_state_as_before"] = all(run["end_state"] == samples["edem"][0]["end_state"]
                                                 for run in samples["edem"] + samples[BEFORE])
    return result


def print_table(result):
    contacts = result["contacts"]
    print(f"\n{result['size']} lattice {result['lattice']}, {result['state']}, {result['steps']} steps, "
          f"{result['nprocs']} rank(s), {result['repeats']} repeats (medians); edem's bonded pairs touching at the end "
          f"{100 * contacts['touching']:.0f} %, changing contact every {contacts['every_steps']} steps "
          f"{100 * contacts['mean']:.1f} % (last tenth of the run {100 * contacts['last_tenth']:.1f} %)")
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
    if "edem_over_before" in result:
        same = "the same" if result["same_end_state_as_before"] else "NOT the same"
        print(f"edem is {result['edem_over_before']:.2f}x edem-before (loop time), its Bond section "
              f"{result['bond_edem_over_before']:.2f}x; {same} end state (17 digits) in every run")


def print_state_ratios(results):
    """Per model, ns per bond-step vibrating over quiet (results of one size and rank count)."""
    by_state = {r["state"]: r for r in results}
    if "quiet" not in by_state or "vibrating" not in by_state:
        return
    quiet, vibrating = by_state["quiet"]["models"], by_state["vibrating"]["models"]
    ratios = ", ".join(f"{model} {vibrating[model]['ns_per_bond_step'] / quiet[model]['ns_per_bond_step']:.2f}x"
                       for model in MODELS)
    print(f"{results[0]['size']}, {results[0]['nprocs']} rank(s): ns per bond-step vibrating / quiet: {ratios}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", choices=("small", "large", "both"), default="both")
    parser.add_argument("--nprocs", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--state", choices=tuple(STATES), nargs="+", default=list(STATES))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", type=pathlib.Path)
    parser.add_argument("--before", type=pathlib.Path,
                        help="another lmp (a build of an earlier commit) that runs the edem model too")
    args = parser.parse_args(argv)
    before = args.before.resolve() if args.before else None    # the runs start in a folder of their own
    sizes = ("small", "large") if args.size == "both" else (args.size,)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for size in sizes:
            counts, steps = SIZES[size]
            contacts = {state: contact_changes(counts, steps, state, pathlib.Path(tmp)) for state in args.state}
            for nprocs in args.nprocs:
                for state in args.state:
                    results.append(bench(size, state, nprocs, args.repeats, pathlib.Path(tmp), contacts[state],
                                         before))
                    print_table(results[-1])
    for size in sizes:
        for state in args.state:
            by_ranks = {r["nprocs"]: r for r in results if r["size"] == size and r["state"] == state}
            if 1 in by_ranks and 2 in by_ranks:
                efficiency = (by_ranks[1]["models"]["edem"]["median_loop_s"]
                              / (2 * by_ranks[2]["models"]["edem"]["median_loop_s"]))
                print(f"{size}, {state}: edem parallel efficiency 1 -> 2 ranks {100 * efficiency:.0f} %")
        for nprocs in args.nprocs:
            print_state_ratios([r for r in results if r["size"] == size and r["nprocs"] == nprocs])
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Benchmark: OpenMP threads against MPI ranks on the same cores, bond_style edem/omp and
pair_style edem/omp (LAMMPS's OPENMP package) against the serial styles.

bench/lattice.py's block (bond_style edem + pair_style edem, quiet or vibrating), or with
--scene a structure scene at its defaults run whole (the bridge is the main job's input), as
  1x1  one MPI rank, the serial styles (the baseline)
  1x2  one MPI rank with 2 OpenMP threads (-sf omp -pk omp 2)
  2x1  two MPI ranks, the serial styles
alternately, several repetitions, in one invocation; reports the median loop times, the Bond
and Pair sections, the speed-ups over 1x1 and 1x2 against 2x1, and checks that the threaded
run ends where the serial one does (the lattice: the spheres' centre of mass height, to 1e-9
relative; a scene: how many springs failed, which a collapse's chaos lets differ). The
threaded runs are started with --bind-to none (lammps_run.mpirun_command), so that a rank's
threads get the cores.

    /usr/bin/python3 bench/threads.py [--size small large] [--state quiet vibrating]
                                      [--scene bridge|pancake|...] [--repeats 3] [--json out.json]
"""
import argparse
import functools
import json
import pathlib
import shutil
import statistics
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "bench"))
from edemgen import lammps_run    # noqa: E402
import ghosts    # noqa: E402
import lattice    # noqa: E402

LAYOUTS = {"1x1": (1, 1), "1x2": (1, 2), "2x1": (2, 1)}    # ranks, OpenMP threads (1: the serial styles)
# where the run ends: the sum of the spheres' heights (thermo, full precision)
END_STATE = "variable bench_z equal xcm(all,z)\nthermo_style custom step v_bench_z\nthermo_modify format float %.15g\n"


def input_text(size, state):
    counts, steps = lattice.SIZES[size]
    return lattice.input_text("edem", counts, steps, state).replace("\nrun ", "\n" + END_STATE + "run ", 1)


def run_lattice(size, state, layout, workdir):
    nprocs, threads = LAYOUTS[layout]
    (workdir / "in.threads").write_text(input_text(size, state))
    out = lammps_run.run("in.threads", workdir, nprocs, log="none", threads=threads)
    run = lammps_run.runs(out)[-1]
    last = [line.split() for line in out.splitlines() if line.split()[:1] == [str(run["steps"])]]
    return {"loop_s": run["loop_s"], "sections": run["sections"], "end": float(last[-1][1])}


def run_scene(scene, layout, workdir):
    """The scene (generated once into workdir/scene) run whole in a copy: the loop time and the
    Bond and Pair sections of all its runs, and how many springs failed."""
    nprocs, threads = LAYOUTS[layout]
    _, script_name, _ = ghosts.SCENES[scene]
    folder = workdir / f"run-{layout}"
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(workdir / "scene", folder)
    runs = lammps_run.runs(lammps_run.run(script_name, folder, nprocs, log="none", threads=threads))
    sections = {name: sum(run["sections"].get(name, 0.0) for run in runs) for name in ("Bond", "Pair")}
    failures = len(lammps_run.read_local_dump(folder / "failures.dump")["cause"])
    return {"loop_s": sum(run["loop_s"] for run in runs), "sections": sections, "end": failures}


def bench(case, repeats, workdir):
    """case: ("lattice", size, state) or ("scene", name)."""
    if case[0] == "scene":
        ghosts.SCENES[case[1]][0](workdir / "scene")
        once = functools.partial(run_scene, case[1], workdir=workdir)
    else:
        once = functools.partial(run_lattice, case[1], case[2], workdir=workdir)
    samples = {layout: [] for layout in LAYOUTS}
    for _ in range(repeats):    # alternating: every layout sees the same machine load
        for layout in LAYOUTS:
            samples[layout].append(once(layout))
    result = {"case": list(case), "repeats": repeats, "layouts": {}}
    for layout, runs in samples.items():
        result["layouts"][layout] = {
            "ranks": LAYOUTS[layout][0], "threads": LAYOUTS[layout][1],
            "loop_s": [r["loop_s"] for r in runs], "median_loop_s": statistics.median(r["loop_s"] for r in runs),
            "bond_s": statistics.median(r["sections"]["Bond"] for r in runs),
            "pair_s": statistics.median(r["sections"]["Pair"] for r in runs),
            "end": runs[0]["end"]}
    layouts = result["layouts"]
    base = layouts["1x1"]["median_loop_s"]
    result["speedup_1x2"] = base / layouts["1x2"]["median_loop_s"]
    result["speedup_2x1"] = base / layouts["2x1"]["median_loop_s"]
    result["threads_over_ranks"] = layouts["2x1"]["median_loop_s"] / layouts["1x2"]["median_loop_s"]
    # threads change only the order of the sums on one rank; more ranks change the neighbor
    # lists' order too, which the vibrating lattice's contacts amplify (reported, not checked)
    end = layouts["1x1"]["end"]
    result["threads_end_state_difference"] = abs(layouts["1x2"]["end"] - end) / abs(end)
    result["ranks_end_state_difference"] = abs(layouts["2x1"]["end"] - end) / abs(end)
    result["same_end_state"] = result["threads_end_state_difference"] <= 1e-9
    return result


def print_table(result):
    case = result["case"]
    what = f"{case[1]} lattice, {case[2]}" if case[0] == "lattice" else f"{case[1]} scene at its defaults"
    print(f"\n{what}, median of {result['repeats']} (one invocation)")
    print(f"{'layout':8} {'loop s':>8} {'Bond s':>8} {'Pair s':>8}")
    for layout, entry in result["layouts"].items():
        print(f"{layout:8} {entry['median_loop_s']:8.2f} {entry['bond_s']:8.2f} {entry['pair_s']:8.2f}")
    print(f"speed-up over 1x1: 1x2 {result['speedup_1x2']:.2f}, 2x1 {result['speedup_2x1']:.2f}; "
          f"1x2 against 2x1: {result['threads_over_ranks']:.2f}x")
    measure = "centre of mass height" if case[0] == "lattice" else "springs failed"
    print(f"end state ({measure}) against 1x1: 1x2 {result['threads_end_state_difference']:.1e}, "
          f"2x1 {result['ranks_end_state_difference']:.1e} (relative); threads keep it to 1e-9: "
          f"{result['same_end_state']}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", choices=tuple(lattice.SIZES), nargs="+", default=["small"])
    parser.add_argument("--state", choices=tuple(lattice.STATES), nargs="+", default=["vibrating"])
    parser.add_argument("--scene", choices=sorted(ghosts.SCENES),
                        help="a structure scene at its defaults, run whole, instead of the lattice")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", type=pathlib.Path)
    args = parser.parse_args(argv)
    cases = [("scene", args.scene)] if args.scene else [("lattice", size, state) for size in args.size
                                                         for state in args.state]
    results = []
    for case in cases:
        with tempfile.TemporaryDirectory() as tmp:
            results.append(bench(case, args.repeats, pathlib.Path(tmp)))
        print_table(results[-1])
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0 if args.scene or all(result["same_end_state"] for result in results) else 1


if __name__ == "__main__":
    sys.exit(main())

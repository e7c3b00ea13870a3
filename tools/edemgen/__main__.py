"""edemgen command line: `python3 -m edemgen SUBCOMMAND --help`."""
import argparse
import sys

import json
import pathlib

from . import (beam, bridge, calibration, fault_a, fault_b, frames, lammps_run, materials, pictures, rupture,
               scenes, validation)
from .materials import ParameterError


def add_elastic_options(parser):
    parser.add_argument("--E", type=float, default=30e9, help="Young's modulus (Pa), default concrete 30e9")
    parser.add_argument("--nu", type=float, default=0.2, help="Poisson's ratio, default 0.2")
    parser.add_argument("--rho", type=float, default=2400.0, help="density (kg/m^3), default 2400")
    parser.add_argument("--radius", type=float, default=0.5, help="element radius (m), default 0.5")


def add_material_options(parser):
    add_elastic_options(parser)
    parser.add_argument("--s-n", type=float, default=1.0, help="pore/element normal stiffness ratio s_n")
    parser.add_argument("--s-s", type=float, default=1.0, help="pore/element shear stiffness ratio s_s")
    parser.add_argument("--damping", type=float, default=0.0, help="damping ratio of the dashpots")
    parser.add_argument("--safety", type=float, default=0.1, help="time step = safety * Dmin / Vp")


def run_materials(args):
    material = materials.Material(args.E, args.nu, args.rho)
    springs = materials.springs_for(material, args.radius, args.dim, args.s_n, args.s_s,
                                    args.damping, args.safety)
    print(f"E = {args.E:g} Pa, nu = {args.nu:g}, rho = {args.rho:g} kg/m^3, r = {args.radius:g} m, {args.dim}d")
    print(materials.table(springs))


def run_block(args):
    scene = scenes.BlockScene(lattice=args.lattice, counts=tuple(args.n), radius=args.radius,
                              E=args.E, nu=args.nu, rho=args.rho, s_n=args.s_n, s_s=args.s_s,
                              damping=args.damping, safety=args.safety, beta=args.beta,
                              cohesion=args.cohesion, mu_pore=args.mu, mu_element=args.mu,
                              alpha=args.alpha, base=args.base, gravity=args.gravity,
                              excite=tuple(args.excite or ()), steps=args.steps)
    springs, natoms = scenes.write_block(scene, args.out)
    print(f"wrote {args.out}/block.data ({natoms} elements), {args.out}/in.block; dt = {springs.dt:.4g} s")
    print(f"run: cd {args.out} && mpirun -np 2 <build>/lmp -in in.block")


def run_fault_b(args):
    scene = fault_b.FaultB(barrier=args.barrier, strength_ratio=args.strength_ratio,
                           compression=args.compression, shear=args.shear,
                           rupture_time=args.rupture_time, seed=args.seed, radius=args.radius)
    summary = fault_b.generate(scene, args.out)
    print(f"wrote {args.out}: {summary['elements']} elements ({summary['inner']} inner, "
          f"{summary['boundary']} boundary), {summary['pore_springs']} pore springs, "
          f"Vp = {summary['vp']:.0f} m/s; stressed state in prestressed.restart")
    print(f"run: cd {args.out} && mpirun -np 2 <build>/lmp -in in.rupture")
    if args.run:
        times, x, _, _ = fault_b.run_rupture(args.out, args.np)
        report_rupture({args.barrier: (times, x)}, summary["vp"], pathlib.Path(args.out))


def run_fault_a(args):
    scene = fault_a.FaultA(cohesion=args.cohesion, mu=args.mu, pressure=args.pressure,
                           shear_rate=args.shear_rate, shear_strain=args.shear_strain, seed=args.seed)
    summary = fault_a.generate(scene, args.out)
    print(f"wrote {args.out}: {summary['elements']} log-normal disks (r = {summary['radius_min']:.2f} "
          f"to {summary['radius_max']:.2f} m) packed under {scene.pressure:g} Pa, in packed.restart")
    print(f"run: cd {args.out} && mpirun -np 2 <build>/lmp -in in.shear")
    if args.run:
        fault_a.run_shear(args.out, args.np)
        history = fault_a.plot_report(args.out)
        dilatancy = history["dilatancy"]
        print(f"dilatancy: least {dilatancy.min():.4f} m at shear displacement "
              f"{history['shear_displacement'][dilatancy.argmin()]:.3f} m, final {dilatancy[-1]:.4f} m; "
              f"friction force up to {history['friction_force'].max():.4g} N/m; failed springs: "
              f"{history['tension'][-1]:.0f} by tension, {history['shear'][-1]:.0f} by shear")
        print(f"wrote {args.out}/dilatancy-friction.png and {args.out}/crack-map.png")


def run_bridge(args):
    scene = bridge.Bridge(radius=args.radius, duration=args.duration, amplitude_g=args.amplitude,
                          frequency=args.frequency)
    summary = bridge.generate(scene, args.out)
    print(f"wrote {args.out}: {summary['elements']} elements of r = {scene.radius:g} m "
          f"({', '.join(f'{k} {v}' for k, v in summary['by_part'].items())}), pore springs "
          f"{', '.join(f'{k} {v}' for k, v in summary['springs'].items())}; dt = {summary['dt']:.3g} s, "
          f"{summary['steps']} steps")
    print(f"run: cd {args.out} && mpirun -np 2 <build>/lmp -in in.bridge")
    if args.run:
        lammps_run.run_streaming("in.bridge", args.out, args.np, log="log.bridge")
        print(bridge.report(args.out, scene, summary["dt"], scene.duration))
        write_pictures(args, summary["dt"], "SR-14 / I-5 south-end frame: elements by intact pore springs")
        print(f"wrote {args.out}: failure-sequence.json, intact-springs.png, pier-shear.png, "
              f"snapshots.png, log.bridge")


def run_frame(args):
    frame = frames.Frame(kind=args.kind, element=args.element, duration=args.duration,
                         amplitude_g=args.amplitude, story_height=args.story_height, bay=args.bay)
    summary = frames.generate(frame, args.out)
    print(f"wrote {args.out}: {args.kind} frame, {summary['elements']} elements of d = {frame.element:g} m, "
          f"{sum(summary['springs'].values())} pore springs; first sway mode {summary['first_sway_hz']:.3f} Hz "
          f"(the input sine's frequency); dt = {summary['dt']:.3g} s "
          f"(2 / omega_max = {summary['dt_limit_2_over_omega_max']:.3g} s), {summary['steps']} steps")
    print(f"run: cd {args.out} && mpirun -np 2 <build>/lmp -in in.frame")
    if args.run:
        frames.run(args.out, args.np)
        print(frames.report(args.out, summary["dt"], frame.duration, args.kind))
        write_pictures(args, summary["dt"], f"{args.kind} frame: elements by intact pore springs")
        print(f"wrote {args.out}: collapse.json, intact-springs.png, snapshots.png, log.frame")


def run_beam(args):
    specimen = beam.Beam(reinforced=args.reinforced, element=args.element, rate=args.rate,
                         deflection=args.deflection)
    summary = beam.generate(specimen, args.out)
    print(f"wrote {args.out}: {'reinforced' if args.reinforced else 'plain'} specimen, {summary['elements']} "
          f"elements, springs {', '.join(f'{k} {v}' for k, v in summary['springs'].items())}; "
          f"dt = {summary['dt']:.3g} s, {summary['steps']} steps")
    print(f"run: cd {args.out} && mpirun -np 2 <build>/lmp -in in.beam")
    if args.run:
        beam.run(args.out, args.np)
        print(beam.report(args.out, specimen))
        write_pictures(args, summary["dt"], "concrete specimen: elements by intact pore springs")
        print(f"wrote {args.out}: cracks.json, crack-map.png, load-deflection.png, snapshots.png, log.beam")


def run_calibrate(args):
    import tempfile
    targets = calibration.Targets(lattice=args.lattice, radius=args.radius, E=args.E, nu=args.nu, rho=args.rho,
                                  tension=args.tension, shear=args.shear, mu=args.mu)
    with tempfile.TemporaryDirectory(prefix="edem-calibration-") as work:
        result = calibration.calibrate(targets, work, args.np)
    runs = result["runs"]
    print(f"{args.lattice} lattice, r = {args.radius:g} m: {sum(runs.values())} LAMMPS runs "
          f"(wave {runs['wave']}, tension {runs['tension']}, shear {runs['shear']})")
    print(f"  stiffness scale {result['stiffness_scale']:.5f}: kn = {result['kn_pore']:.6g}, ks = {result['ks_pore']:.6g} "
          f"(pore and element springs); impulse-test wave speed {result['wave_speed']:.1f} m/s, Vp {result['vp']:.1f} m/s")
    print(f"  beta = {result['beta']:.8g}: direct tension strength {result['tensile_strength']:.4g} Pa "
          f"(target {args.tension:g})")
    print(f"  C = {result['cohesion']:.6g} N: direct shear strength {result['shear_strength']:.4g} Pa "
          f"(target {args.shear:g})")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=2) + "\n")


def run_validate(args):
    import tempfile
    with tempfile.TemporaryDirectory(prefix="edem-validation-") as work:
        report = validation.write_report(args.out, work, args.np)
    print(f"wrote {report} and its figures in {pathlib.Path(args.out) / 'validation'}")


def write_pictures(args, dt, title):
    """snapshots.png (every snapshot, with its time) and, with --movie, movie.mp4."""
    pictures.contact_sheet(args.out, dt, pathlib.Path(args.out) / "snapshots.png", title)
    if args.movie:
        pictures.movie(args.out, pathlib.Path(args.out) / "movie.mp4")
        print(f"wrote {args.out}/movie.mp4")


def add_picture_options(parser):
    parser.add_argument("--movie", action="store_true",
                        help="also write movie.mp4 of the snapshots (needs ffmpeg: apt-get install ffmpeg)")


def report_rupture(cases, vp, outdir):
    """Print and save the rupture velocity of each case, before the barrier region (x < 750 m)
    and in it, how far the front got, and plot the fronts."""
    middle = 0.5 * fault_b.LENGTH
    results = {}
    for label, (times, x) in cases.items():
        entry = {"failures": len(times), "reach_m": float(max(x, default=0.0))}
        for part, x_range in (("before_barrier", (0.0, middle)), ("in_barrier", (middle, 2 * middle))):
            try:
                velocity, _ = rupture.rupture_velocity(times, x, x_range=x_range)
                entry[part] = {"velocity_m_s": velocity, "velocity_over_vp": velocity / vp}
            except ParameterError:
                entry[part] = None
        results[label] = entry
        speeds = ", ".join(f"{part.replace('_', ' ')} {v['velocity_m_s']:.0f} m/s = "
                           f"{v['velocity_over_vp']:.2f} Vp" if v else f"{part.replace('_', ' ')}: stopped"
                           for part, v in ((p, entry[p]) for p in ("before_barrier", "in_barrier")))
        print(f"{label}: {len(times)} failures, front reaches x = {entry['reach_m']:.0f} m; {speeds}")
    (outdir / "rupture.json").write_text(json.dumps({"vp": vp, "cases": results}, indent=2) + "\n")
    rupture.plot_front(outdir / "rupture-front.png", cases, vp, "Fault Model B: crack location")
    print(f"wrote {outdir / 'rupture.json'} and {outdir / 'rupture-front.png'}")


def run_rupture_report(args):
    cases, vp = {}, None
    for folder in args.scenes:
        summary = json.loads((pathlib.Path(folder) / "scene.json").read_text())
        times, x, _, _ = fault_b.failures(folder, summary["dt"])
        cases[summary["scene"]["barrier"] + " %" if summary["scene"]["barrier"] != "random"
              else "random"] = (times, x)
        vp = summary["vp"]
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    report_rupture(cases, vp, out)


def add_run_options(parser, run_help):
    """--np, --run and --out of the scenes that can run themselves."""
    parser.add_argument("--np", type=int, default=2, help="MPI ranks for the scene run")
    parser.add_argument("--run", action="store_true", help=run_help)
    parser.add_argument("--out", required=True, help="output folder (new or empty)")


def parser():
    top = argparse.ArgumentParser(prog="edemgen", description="EDEM scene generator for LAMMPS")
    sub = top.add_subparsers(dest="command", required=True)

    p = sub.add_parser("materials", help="spring constants, dashpots and time step from E, nu, rho")
    add_material_options(p)
    p.add_argument("--dim", type=int, default=3, choices=(2, 3))
    p.set_defaults(handler=run_materials)

    p = sub.add_parser("block", help="a bonded lattice block (optionally on a base, with gravity and shaking)")
    add_material_options(p)
    p.add_argument("--lattice", default="sc", choices=sorted(scenes.lattices.KINDS))
    p.add_argument("--n", type=int, nargs="+", default=[8, 4, 4], help="sites (cells) per axis")
    p.add_argument("--beta", type=float, default=1.002, help="critical strain ratio")
    p.add_argument("--cohesion", type=float, default=1e6, help="pore-spring cohesion C (N)")
    p.add_argument("--mu", type=float, default=0.5, help="friction coefficient")
    p.add_argument("--alpha", type=float, default=1.05, help="pore springs where R0 < alpha (r_i + r_j)")
    p.add_argument("--base", action="store_true", help="hold the bottom layer fixed")
    p.add_argument("--gravity", action="store_true")
    p.add_argument("--excite", type=float, nargs=4, metavar=("F", "AX", "AY", "AZ"),
                   help="sine base acceleration (inertial), Hz and m/s^2")
    p.add_argument("--steps", type=int, default=1000)
    p.add_argument("--out", required=True, help="output folder (new or empty)")
    p.set_defaults(handler=run_block)

    p = sub.add_parser("fault-b", help="seed 003 Model B: stressed strip, rupture incited at the bottom left")
    p.add_argument("--barrier", default="0", help="right-half strength increase: 0, 10, 20, 30 or random (0-50 %%)")
    p.add_argument("--strength-ratio", type=float, default=0.85,
                   help="load / strength of the most loaded spring of each class when stressed")
    p.add_argument("--compression", type=float, default=1e-3, help="wall strain of the compression stage")
    p.add_argument("--shear", type=float, default=4e-3, help="shear strain of the shear stage")
    p.add_argument("--rupture-time", type=float, default=0.8, help="simulated time of the rupture run (s)")
    p.add_argument("--seed", type=int, default=2003, help="random barrier seed")
    p.add_argument("--radius", type=float, default=2.5,
                   help="disk radius (m): 2.5 is the seed's 5 rows of 300; smaller keeps the 1500 m strip")
    add_run_options(p, "also run the rupture and report its velocity")
    p.set_defaults(handler=run_fault_b)

    p = sub.add_parser("fault-a", help="seed 003 Model A: log-normal packing under pressure, sheared sides")
    p.add_argument("--cohesion", type=float, default=1.0e8, help="pore-spring cohesion (N per m thickness)")
    p.add_argument("--mu", type=float, default=0.5, help="friction coefficient")
    p.add_argument("--pressure", type=float, default=2.0e7, help="all-round and normal pressure (Pa)")
    p.add_argument("--shear-rate", type=float, default=0.02, help="top-side speed / height (1/s)")
    p.add_argument("--shear-strain", type=float, default=0.04, help="final top-side displacement / height")
    p.add_argument("--seed", type=int, default=1800, help="seed of the radii")
    add_run_options(p, "also run the shear and plot seed 003 Fig. 5 and 6")
    p.set_defaults(handler=run_fault_a)

    p = sub.add_parser("bridge", help="seed 000: the SR-14 / I-5 south-end frame under gravity and 3 Hz shaking")
    p.add_argument("--radius", type=float, default=0.5, help="element radius (m): the resolution")
    p.add_argument("--duration", type=float, default=6.0, help="simulated time (s)")
    p.add_argument("--amplitude", type=float, default=0.5, help="sine amplitude in x, y, z (g)")
    p.add_argument("--frequency", type=float, default=3.0, help="sine frequency (Hz)")
    add_run_options(p, "also run it and print the failure sequence")
    add_picture_options(p)
    p.set_defaults(handler=run_bridge)

    p = sub.add_parser("frame", help="seeds 001/002: a 2D concrete frame shaken at resonance into a collapse mode")
    p.add_argument("--kind", default="pancake", choices=sorted(frames.KINDS),
                   help="pancake, soft-story, weak-floor, slender, tumbling or cypress (see the module's doc)")
    p.add_argument("--element", type=float, default=0.4, help="element diameter (m): half a section")
    p.add_argument("--story-height", type=float, default=None, help="floor to floor (m), default the kind's")
    p.add_argument("--bay", type=float, default=None, help="column spacing (m), default the kind's")
    p.add_argument("--duration", type=float, default=6.0, help="simulated time of shaking (s)")
    p.add_argument("--amplitude", type=float, default=0.4, help="horizontal sine amplitude (g)")
    add_run_options(p, "also run it and report the failure sequence and the collapse mode")
    add_picture_options(p)
    p.set_defaults(handler=run_frame)

    p = sub.add_parser("beam", help="seed 001 Case 1: a concrete specimen in four-point bending, plain or reinforced")
    p.add_argument("--reinforced", action="store_true", help="a steel bar one row above the bottom face")
    p.add_argument("--element", type=float, default=0.01, help="element diameter (m)")
    p.add_argument("--rate", type=float, default=0.02, help="speed of the loading heads (m/s)")
    p.add_argument("--deflection", type=float, default=0.4e-3, help="how far the heads travel (m)")
    add_run_options(p, "also run it and report the crack types and the peak load")
    add_picture_options(p)
    p.set_defaults(handler=run_beam)

    p = sub.add_parser("calibrate", help="fit the stiffness scale, beta and C to Vp and target strengths by virtual tests")
    p.add_argument("--lattice", default="hex", choices=sorted(calibration.TEST_BLOCK))
    add_elastic_options(p)
    p.add_argument("--tension", type=float, default=3.0e6, help="target tensile strength (Pa)")
    p.add_argument("--shear", type=float, default=6.0e6, help="target shear strength (Pa)")
    p.add_argument("--mu", type=float, default=0.5, help="friction coefficient")
    p.add_argument("--np", type=int, default=2, help="MPI ranks for the runs")
    p.add_argument("--json", help="also write the result to this file")
    p.set_defaults(handler=run_calibrate)

    p = sub.add_parser("validate", help="verification against closed forms: writes validation.md and its figures")
    p.add_argument("--out", required=True, help="folder for validation.md (the project keeps it in doc/)")
    p.add_argument("--np", type=int, default=2, help="MPI ranks for the runs")
    p.set_defaults(handler=run_validate)

    p = sub.add_parser("rupture", help="rupture velocity and crack-location plot of fault-b runs")
    p.add_argument("scenes", nargs="+", help="folders of fault-b scenes that have been run")
    p.add_argument("--out", required=True, help="folder for rupture.json and rupture-front.png")
    p.set_defaults(handler=run_rupture_report)
    return top


def main(argv=None):
    cli = parser()
    args = cli.parse_args(argv)
    try:
        args.handler(args)
    except ParameterError as error:
        cli.exit(2, f"edemgen {args.command}: error: {error}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

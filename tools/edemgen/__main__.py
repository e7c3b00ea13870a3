"""edemgen command line: `python3 -m edemgen SUBCOMMAND --help`."""
import argparse
import sys

from . import materials, scenes
from .materials import ParameterError


def add_material_options(parser):
    parser.add_argument("--E", type=float, default=30e9, help="Young's modulus (Pa), default concrete 30e9")
    parser.add_argument("--nu", type=float, default=0.2, help="Poisson's ratio, default 0.2")
    parser.add_argument("--rho", type=float, default=2400.0, help="density (kg/m^3), default 2400")
    parser.add_argument("--radius", type=float, default=0.5, help="element radius (m), default 0.5")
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


def parser():
    top = argparse.ArgumentParser(prog="edemgen", description="EDEM scene generator for LAMMPS")
    sub = top.add_subparsers(dest="command", required=True)

    p = sub.add_parser("materials", help="spring constants, dashpots and time step from E, nu, rho")
    add_material_options(p)
    p.add_argument("--dim", type=int, default=3, choices=(2, 3))
    p.set_defaults(run=run_materials)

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
    p.set_defaults(run=run_block)
    return top


def main(argv=None):
    cli = parser()
    args = cli.parse_args(argv)
    try:
        args.run(args)
    except ParameterError as error:
        cli.exit(2, f"edemgen {args.command}: error: {error}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

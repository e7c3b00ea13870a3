"""The one place that writes LAMMPS input lines: the preamble every EDEM input starts with, the
data and lattice blocks, the element and pore springs from coefficient records, the ground,
excitation, dumps (named columns) and snapshot pictures, thermo output.

Every function returns lines (a list of str) or one line; the scenes and checks put them in
order. A command is its name padded to 15 columns, then its words. Numbers: an int as it is,
a float to 10 significant digits; a caller that wants another spelling (a parameter written as
the user gave it, repr; a cutoff to 6 digits) passes the text.
"""
import dataclasses
import math
import numbers

from .analysis.viewer import ELEMENT_COLUMNS, ELEMENTS_DUMP, SPRING_COLUMNS, SPRINGS_DUMP
from .edem_outputs import FAILURE_VALUES, SPRINGS_COMPUTE, spring_count
from .materials import G


def word(value):
    """A number or word of a command (see the module's doc)."""
    if isinstance(value, str):
        return value
    if isinstance(value, numbers.Integral):
        return str(int(value))
    return f"{value:.10g}"


def command(name, *words):
    return f"{name:<15} " + " ".join(word(w) for w in words)


# -- preamble, data, lattice ------------------------------------------------------------------

def ghosts(cutoff=None):
    """comm_modify's words: velocities of ghosts (the springs need them), the ghost cutoff."""
    return "vel yes" + ("" if cutoff is None else f" cutoff {word(cutoff)}")


# a cracked spring of the two-stage model is removed once its elements are this many natural
# lengths apart (bond_style edem's remove; two_stage(True) writes it)
REMOVE_RATIO = 1.5


def spring_ghosts(longest_spring, pores, two_stage, skin):
    """ghosts(...) with the smallest ghost cutoff the pore springs need. A spring's elements must
    be each other's atoms or ghosts as long as it exists, and in a run bond_style edem keeps it
    up to beta R0 (intact: the tension limit of eq. 5 of "Three dimensional extended distinct
    element method applied to bridge collapse analysis"), up to REMOVE_RATIO R0 when cracked
    (two_stage: the two-stage model written by two_stage(True); or until its bars rupture, if
    sooner). The skin is the margin for the step by which a spring may overshoot its limit when
    the lists are built. longest_spring: the longest natural length, of the data's springs and of
    those create_pore_springs will make (alpha (r_i + r_j)); pores: the bond types'
    PoreCoefficients. LAMMPS estimates the same for BPM bonds (Comm::get_comm_cutoff: the longest
    stretched bond plus the skin) and warns below it, but from the springs of its first run
    only; the pair style's reach needs no word here (LAMMPS takes the larger of this and the
    neighbour cutoff)."""
    stretch = max([float(pore.beta) for pore in pores] + ([REMOVE_RATIO] if two_stage else []))
    # to the next micrometre above: LAMMPS's estimate, from the same lengths, may be some ulps longer
    return ghosts(f"{(math.floor((longest_spring * stretch + skin) * 1e6) + 1) / 1e6:.10g}")


def preamble(dim, boundary=None, comm=None):
    """SI units, bpm/sphere elements mapped by ID, newton bond off, and the element springs
    acting between bonded elements (special weights lj 0 1 1). boundary, comm (ghosts(...)):
    None writes no boundary or comm_modify line (a later command or the restart file sets it)."""
    lines = [command("units", "si"), command("dimension", dim), command("atom_style", "bpm/sphere"),
             command("atom_modify", "map array")]
    if boundary is not None:
        lines.append(command("boundary", boundary))
    lines.append(command("newton", "on off"))
    if comm is not None:
        lines.append(command("comm_modify", comm))
    return lines + [command("special_bonds", "lj 0 1 1 coul 1 1 1")]


def read_data(name, bonds_per_atom=None, specials_per_atom=None):
    extra = [] if bonds_per_atom is None else ["extra/bond/per/atom", bonds_per_atom]
    extra += [] if specials_per_atom is None else ["extra/special/per/atom", specials_per_atom]
    return command("read_data", name, *extra)


def density(rho, dim, selection="group all"):
    """set's density: per volume for spheres, per area (density/disc) for 2D disks."""
    return command("set", selection, "density/disc" if dim == 2 else "density", rho)


def lattice_block(lattice, scale, box, body, diameter, rho, dim):
    """Elements of `diameter` on a LAMMPS lattice of `scale` filling the region `body` of the
    box (both "xlo xhi ylo yhi zlo zhi" in lattice units), one bond type."""
    return [command("lattice", lattice, scale), command("region", "box block", box, "units lattice"),
            command("create_box", "1 box bond/types 1 extra/bond/per/atom 14 extra/special/per/atom 40"),
            command("region", "body block", body, "units lattice"), command("create_atoms", "1 region body"),
            command("set", "group all diameter", diameter), density(rho, dim)]


# -- springs ----------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Rolling:
    """pair_style edem's rolling keyword: spring, dashpot and rolling friction coefficient."""
    k: float
    gamma: float
    mu: float


@dataclasses.dataclass(frozen=True)
class ContactCoefficients:
    """pair_coeff of pair_style edem: the element springs (rolling: their rolling resistance,
    None for none)."""
    kn: float
    ks: float
    mu: float
    gamma_n: float
    gamma_s: float
    rolling: Rolling = None


@dataclasses.dataclass(frozen=True)
class PoreCoefficients:
    """bond_coeff of bond_style edem: the pore springs. The fields after gamma_s are the
    optional keywords, written as "name value" when set (None: left out)."""
    kn: float
    ks: float
    beta: float
    cohesion: float
    mu: float
    gamma_n: float
    gamma_s: float
    crush: object = None     # compressive strength (force): the spring is crushed beyond it
    steel_k: object = None       # a cracked spring's reinforcement: axial stiffness (force/distance),
    steel_yield: object = None   # yield force
    steel_strain: object = None  # and rupture strain
    crack_mu: object = None      # the friction of a cracked spring's faces (None: mu)
    slip_weakening: object = None  # the slip over which a sliding spring loses its cohesion (None: brittle)


# bond_coeff's positional coefficients: the fields before the first optional one
POSITIONAL_PORE_COEFFICIENTS = tuple(field.name for field in dataclasses.fields(PoreCoefficients)
                                     if field.default is dataclasses.MISSING)


def contact_coefficients(springs, mu, rolling=None):
    """The element springs and dashpots of a material's springs (materials.springs_for), with
    the rolling resistance `rolling` (a Rolling, or None)."""
    return ContactCoefficients(springs.kn_element, springs.ks_element, mu, springs.gamma_n_element,
                               springs.gamma_s_element, rolling)


def debris_contact(springs, debris):
    """The element springs of a material's springs touching as debris (a materials.Debris):
    its friction and rolling resistance (none where debris.rolling_mu is 0)."""
    rolling = (Rolling(debris.rolling_stiffness * springs.kn_element, 0.0, repr(debris.rolling_mu))
               if debris.rolling_mu > 0 else None)
    return contact_coefficients(springs, repr(debris.mu), rolling)


def rolling_keywords(contact, style):
    """The rolling resistance of `contact` as pair_style edem ("edem") or pair granular and
    fix wall/gran ("granular": rolling sds) write it; empty without one."""
    r = contact.rolling
    if r is None:
        return []
    return ["rolling", *(["sds"] if style == "granular" else []), f"{r.k:.6g}", f"{r.gamma:.6g}", r.mu]


def pore_coefficients(springs, beta, cohesion, mu):
    """The pore springs and dashpots of a material's springs with the given strengths."""
    return PoreCoefficients(springs.kn_pore, springs.ks_pore, beta, cohesion, mu, springs.gamma_n_pore,
                            springs.gamma_s_pore)


def pair_coeff(contact):
    """pair_coeff of pair_style edem from a ContactCoefficients record, for every type pair."""
    springs = (contact.kn, contact.ks, contact.mu, contact.gamma_n, contact.gamma_s)
    return command("pair_coeff", "* *", *springs, *rolling_keywords(contact, "edem"))


def pair_edem(contact):
    return [command("pair_style", "edem"), pair_coeff(contact)]


def pair_zero(cutoff):
    """No element springs (pore springs alone), the neighbour lists still built to `cutoff`."""
    return [command("pair_style", "zero", cutoff), command("pair_coeff", "* *")]


def bond_coeff(bond_type, pore, comment=None):
    """One bond_coeff line of bond_style edem from a PoreCoefficients record."""
    values = [getattr(pore, name) for name in POSITIONAL_PORE_COEFFICIENTS]
    for field in dataclasses.fields(pore):
        value = getattr(pore, field.name)
        if field.name not in POSITIONAL_PORE_COEFFICIENTS and value is not None:
            values += [field.name, value]
    line = command("bond_coeff", bond_type, *values)
    return line if comment is None else f"{line}    # {comment}"


def failure_log(every, values=FAILURE_VALUES, fix_id="failures"):
    """bond_style edem's store/local option: the fix `fix_id` records `values` of each failure."""
    return f"store/local {fix_id} {every} " + " ".join(values)


def two_stage(enabled):
    """bond_style edem's words that start the frame paper's two-stage springs, the remove ratio
    spelled out ("" when not enabled: a failed spring is removed)."""
    return f"two-stage yes remove {REMOVE_RATIO!r} " if enabled else ""


def bond_style(options):
    return command("bond_style", "edem" if not options else f"edem {options}")


def neighbor(skin):
    return command("neighbor", skin, "bin")


def create_pore_springs(group1, group2, bond_type, alpha):
    return command("create_pore_springs", group1, group2, bond_type, alpha)


# -- motion, ground, excitation ---------------------------------------------------------------

def integrate(group, dim):
    """Velocity Verlet of spheres, of disks in a plane in 2D."""
    return [command("fix", "integrate", group, "nve/sphere" + (" disc" if dim == 2 else ""))] + \
        ([command("fix", "plane all enforce2d")] if dim == 2 else [])


def viscous_boundary(group, gamma_normal, gamma_tangential, normal):
    """A viscous boundary ("Finite dynamic model for infinite media") on the elements of
    `group`, whose outward normal is the axis `normal` (x or y, 2D): each keeps the force it
    carried at the moment of this command (the static load of a held boundary, fix store/state
    after a run 0) and feels -gamma v, gamma_normal along the normal and gamma_tangential
    across it. With gamma = m c / d a wave of speed c leaves a lattice of elements of mass m at
    spacing d unreflected in the long-wave limit (the exact impedance of a chain: sqrt(K m)).
    The load stays whatever breaks: keep the boundary elements joined to each other (as Model B's
    unbreakable boundary springs do), or an element broken off is pushed away by it."""
    tangential = {"x": "y", "y": "x"}[normal]
    gammas = {normal: gamma_normal, tangential: gamma_tangential}
    return [command("fix", f"{group}_load", group, "store/state 0 fx fy"),
            *(command("variable", f"{group}_f{axis} atom", f"-f_{group}_load[{k}]-{gammas[axis]!r}*v{axis}")
              for k, axis in enumerate("xy", 1)),
            command("fix", f"{group}_boundary", group, "addforce", f"v_{group}_fx", f"v_{group}_fy", 0.0)]


def gravity(group, dim, fix_id="weight"):
    return command("fix", fix_id, group, "gravity", repr(G), "vector", "0 0 -1" if dim == 3 else "0 -1 0")


def granular_model(contact):
    """The element springs' contact law in pair granular's words (hooke and linear_history,
    the tangential dashpot as a fraction of the normal one, rolling sds for the rolling
    resistance), for fix wall/gran and wall/gran/region."""
    damping = contact.gamma_s / contact.gamma_n if contact.gamma_n > 0 else 0.0
    return ["granular hooke", f"{contact.kn:.6g}", f"{contact.gamma_n:.6g}", "tangential linear_history",
            f"{contact.ks:.6g}", f"{damping:.6g}", contact.mu, *rolling_keywords(contact, "granular"),
            "damping velocity limit_damping"]


def ground_wall(fix_id, group, contact, plane, position, upper="NULL"):
    """A granular wall at `plane` (xplane, yplane, zplane) `position` (and a second one at
    `upper`) with the element springs' contact law."""
    return command("fix", fix_id, group, "wall/gran", *granular_model(contact), plane, position, upper)


def excite_sine(group, frequency, amplitudes, ramp):
    """fix edem/excite's sine base acceleration (inertial): amplitudes x y z (NULL: none)."""
    return command("fix", "shake", group, "edem/excite sine", frequency, *amplitudes, "ramp", ramp)


def mass_damping(group, ratio, frequency, masses):
    """The equation of motion's damping term C_i du/dt ("Simulation of concrete frame collapse
    due to dynamic loading", eq. 1) with C_i = 2 ratio omega m_i: a share `ratio` of critical
    damping of the modes near `frequency`, on each element's velocity relative to the ground
    (fix edem/excite's inertial load); none for ratio 0. masses: {atom type: the mass of its
    elements} of the group's types (fix viscous's gamma is per type: the elements of a type
    must weigh the same)."""
    if ratio == 0:
        return []
    omega = 2.0 * math.pi * float(frequency)
    (_, reference), *others = masses.items()
    scales = [word for atom_type, mass in others for word in ("scale", atom_type, f"{mass / reference:.10g}")]
    return [command("fix", "modal_damping", group, "viscous", f"{2.0 * ratio * omega * reference:.10g}", *scales)]


# -- computes, dumps, thermo ------------------------------------------------------------------

def spring_counts():
    """compute edem/springs on every element (edem_outputs.spring_count names its counts)."""
    return command("compute", SPRINGS_COMPUTE, "all edem/springs")


def local_compute(compute_id, group, style, keywords):
    """A compute bond/local or property/local whose values are named by their keywords."""
    return command("compute", compute_id, group, style, *keywords)


def local_dump(dump_id, group, every, path, sources):
    """A dump local of computes' or fixes' values, each column named (dump_modify colname) so
    that the file's ITEM: ENTRIES header says what it holds. sources: [(c_ID or f_ID, names of
    its values in order)]."""
    names = [name for _, source_names in sources for name in source_names]
    return [command("dump", dump_id, group, "local", every, path, *(f"{source}[*]" for source, _ in sources)),
            command("dump_modify", dump_id, *(f"colname {k} {name}" for k, name in enumerate(names, 1)))]


def failure_log_dump(dump_id, every, values=FAILURE_VALUES, fix_id="failures"):
    """The failure log (bond_style edem store/local) dumped to failures.dump."""
    return local_dump(dump_id, "all", every, "failures.dump", [(f"f_{fix_id}", values)])


def positions_dump(every, columns):
    """frames.dump: atom positions by ID (dump custom: its ITEM: ATOMS header names the columns)."""
    return command("dump", "frames all custom", every, "frames.dump", *columns)


def viewer_dumps(every):
    """view.dump and view-springs.dump every `every` steps, for OVITO and ParaView (see
    analysis/viewer.py): the elements with their radius and spring counts, the springs with
    their state (compute bond/local's b4) and length."""
    elements = [command("dump", "view all custom", every, ELEMENTS_DUMP, "id type x y z radius",
                        f"c_{SPRINGS_COMPUTE}[1] c_{SPRINGS_COMPUTE}[2]"),
                command("dump_modify", "view", *(f"colname {k} {name}" for k, name in
                                                 enumerate(ELEMENT_COLUMNS, 1) if k > 6))]
    springs = [local_compute("view_ends", "all", "property/local", ("batom1", "batom2", "btype")),
               local_compute("view_state", "all", "bond/local", ("b4", "dist"))]
    sources = [("c_view_ends", SPRING_COLUMNS[:3]), ("c_view_state", SPRING_COLUMNS[3:])]
    return elements + springs + local_dump("view_springs", "all", every, SPRINGS_DUMP, sources)


def snapshot_images(every, camera, most_springs):
    """The dump image lines of a scene's snapshots: elements coloured by their intact pore
    springs (red: none left, white: most_springs), intact springs drawn as bonds so that
    cracks show as gaps. camera: dump image's view/zoom/size/center keywords."""
    return [command("dump", "snapshots all image", every, "snapshot.*.png", spring_count("intact"), "diameter",
                    camera, "bond atom 0.3 box no 0.0"),
            command("dump_modify", f"snapshots amap 0 {most_springs} ca 0.0 2 min red max white backcolor black")]


def thermo_style(*keywords):
    """thermo_style custom with these keywords: the readers find the columns by them."""
    return command("thermo_style", "custom", *keywords)


def thermo(every, *keywords, modify=None):
    """thermo_style(keywords) every `every` steps; modify: thermo_modify's words (number
    format, normalisation)."""
    return [thermo_style(*keywords), *([] if modify is None else [command("thermo_modify", modify)]),
            command("thermo", every)]


def timestep(dt):
    return command("timestep", dt)


# the line that starts a scene's production runs, the runs checkpoints cover (checkpoints.py)
PRODUCTION = "# -- production: the runs that checkpoints cover and edemgen resume continues"


def run(steps, *options):
    return command("run", steps, *options)


def shaken_run(nsteps, dt, shaking, fix_id="shake"):
    """The run of nsteps with the excitation `fix_id` for the first `shaking` seconds of it (None:
    all of it), then without. The fix applies its ground motion as an inertial force; ended at a
    zero of the sine's acceleration (the caller's `shaking` a whole number of half periods), the
    ground then moves on at a constant velocity, an inertial frame: the structure feels nothing
    more."""
    shaken = nsteps if shaking is None else min(nsteps, round(shaking / dt))
    return [run(shaken)] + ([command("unfix", fix_id), run(nsteps - shaken)] if shaken < nsteps else [])

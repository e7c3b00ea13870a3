"""Material parameters to EDEM spring constants, dashpots and time step (eq. 7-11 of "Three
dimensional extended distinct element method applied to bridge collapse analysis", the bridge
paper).

Wave speeds (eq. 7):  Vp = sqrt(E (1 - nu) / (rho (1 + nu) (1 - 2 nu))),  Vs = sqrt(E / (2 rho (1 + nu)))

Composite stiffness (eq. 8). A chain of elements of mass m at spacing d = 2 r carries waves
at V = d sqrt(K / m), so K = m V^2 / (2 r)^2:
  2D disks (mass per unit thickness m = rho pi r^2):  K = (pi / 4) rho V^2   -- the bridge paper's eq. 8,
                                                       a stiffness per unit thickness;
  3D spheres (m = 4/3 pi r^3 rho):                    K = (pi / 3) rho r V^2.
K_N uses Vp, K_S uses Vs. The composite splits into element and pore spring (eq. 9-10):
K = k_e + k_p with k_p = s k_e, so k_e = K / (1 + s), k_p = s K / (1 + s).

Dashpots from a damping ratio zeta of the two-element oscillator (reduced mass m/2):
gamma = 2 zeta sqrt(k m / 2). Time step (eq. 11): dt = safety * Dmin / Vp with Dmin = 2 r,
which for the chain is exactly its stability limit sqrt(m / K_N); the safety factor (default
0.1) leaves room for the extra stiffness of lattices with many neighbours and of rotations.
"""
import math
from dataclasses import dataclass, replace

from .errors import ParameterError

G = 9.80665    # m/s^2, standard gravity

# The damping of a concrete structure's modes, a share of critical: the term C_i du/dt of the
# equation of motion ("Simulation of concrete frame collapse due to dynamic loading", eq. 1),
# which the shaken structures apply near their sine's frequency (lammps_input.mass_damping).
# The springs' dashpots do not give it: a dashpot of damping ratio zeta on a pair of elements
# damps a mode of frequency omega by zeta omega / omega_pair, and omega_pair = sqrt(2 K_N / m) is
# some 5000 rad/s for concrete elements of radius 0.5 m, so 5 % there is 0.02 % at 3 Hz; under a sine at a
# resonance such a structure's response grows without bound. 2 %: the elastic damping of
# uncracked reinforced and prestressed concrete (5 %, the design codes' value, counts the
# cracking's hysteresis too, which the breaking springs model themselves). Applied to the
# velocity relative to the ground, it also slows what falls: at 3 Hz a free fall of 10 m takes
# 1.74 s instead of 1.43 s.
STRUCTURAL_DAMPING = 0.02


@dataclass(frozen=True)
class Material:
    E: float      # Young's modulus (Pa)
    nu: float     # Poisson's ratio
    rho: float    # density (kg/m^3)

    def __post_init__(self):
        if not self.E > 0:
            raise ParameterError(f"Young's modulus E = {self.E} must be > 0")
        if not self.rho > 0:
            raise ParameterError(f"density rho = {self.rho} must be > 0")
        if not -1.0 < self.nu < 0.5:
            raise ParameterError(f"Poisson's ratio nu = {self.nu} must be in (-1, 0.5)")

    @property
    def vp(self):
        return math.sqrt(self.E * (1 - self.nu) / (self.rho * (1 + self.nu) * (1 - 2 * self.nu)))

    @property
    def vs(self):
        return math.sqrt(self.E / (2 * self.rho * (1 + self.nu)))


@dataclass(frozen=True)
class Debris:
    """How loose elements of broken concrete touch one another (the element springs' friction
    and rolling resistance, pair_style edem's rolling keyword), chosen so that loose elements
    heap up as broken concrete rubble does, at about 30-40 degrees; measured (checks/repose.py,
    doc/structures.md): 31.2 degrees in 2D (three packings), 34.0 in 3D:
      mu = 0.6: concrete sliding on concrete (the shear-friction coefficient of concrete cast
        against hardened concrete not intentionally roughened, ACI 318);
      rolling_mu = 0.5: the rolling couple is capped at rolling_mu R_eff Fn with R_eff = r / 2
        for equal elements, a quarter of the radius times the normal force: the lever arm of
        an angular lump's corners about its centre, which round elements lack (Iwashita and
        Oda 1998; shape by rolling friction as in Wensrich and Katterfeld 2012);
      rolling_stiffness: k_r as a multiple of the element spring's kn.
    Without the rolling resistance the same elements spread at 17.5 degrees (2D), 22.7 (3D)."""
    mu: float = 0.6
    rolling_mu: float = 0.5
    rolling_stiffness: float = 1.0

    def __post_init__(self):
        for name in ("mu", "rolling_mu", "rolling_stiffness"):
            if not getattr(self, name) >= 0:
                raise ParameterError(f"debris {name} = {getattr(self, name)} must be >= 0")


@dataclass(frozen=True)
class Steel:
    """Reinforcing bars as bond_style edem's reinforcement of a cracked pore spring: elastic,
    perfectly plastic, rupturing at `rupture` (ductile grades: 7.5 % and more)."""
    modulus: float = 200e9
    yield_stress: float = 414e6      # Pa: ASTM A615 grade 60, the bars of 1970s Caltrans columns
    rupture: float = 0.1

    def keywords(self, area, length, yield_factor=1.0):
        """bond_coeff's steel keywords of bars of cross-section `area` across a spring of natural
        length `length`: k_s = E A / L and F_y = yield_factor f_y A (a weakened member's bars
        yield sooner, at the same stiffness)."""
        return {"steel_k": f"{self.modulus * area / length:.6g}",
                "steel_yield": f"{yield_factor * self.yield_stress * area:.6g}", "steel_strain": repr(self.rupture)}


def element_mass(rho, radius, dim):
    """Mass of one element: a sphere in 3D, a disk per unit thickness in 2D."""
    check_radius(radius)
    if dim == 3:
        return 4.0 / 3.0 * math.pi * radius ** 3 * rho
    if dim == 2:
        return math.pi * radius ** 2 * rho
    raise ParameterError(f"dimension {dim} must be 2 or 3")


def check_radius(radius):
    if not radius > 0:
        raise ParameterError(f"radius = {radius} must be > 0")


def composite_stiffness(material, radius, dim):
    """(K_N, K_S) = m (Vp^2, Vs^2) / (2 r)^2."""
    m = element_mass(material.rho, radius, dim)
    d2 = (2 * radius) ** 2
    return m * material.vp ** 2 / d2, m * material.vs ** 2 / d2


def split(composite, reduction):
    """(k_element, k_pore) with k_pore = reduction * k_element and their sum the composite."""
    if not reduction >= 0:
        raise ParameterError(f"reduction factor {reduction} must be >= 0")
    element = composite / (1 + reduction)
    return element, reduction * element


def check_damping(zeta):
    """A damping ratio (a share of critical) must be >= 0."""
    if not zeta >= 0:
        raise ParameterError(f"damping ratio {zeta} must be >= 0")


def dashpot(k, mass, zeta):
    """gamma = 2 zeta sqrt(k m / 2) for two elements of mass m joined by a spring k."""
    check_damping(zeta)
    return 2.0 * zeta * math.sqrt(k * mass / 2.0)


def time_step(dmin, vp, safety):
    if not 0 < safety <= 1:
        raise ParameterError(f"time-step safety factor {safety} must be in (0, 1]")
    return safety * dmin / vp


@dataclass(frozen=True)
class Springs:
    """Spring constants, dashpots and time step for elements of one radius."""
    dim: int
    radius: float
    mass: float
    vp: float
    vs: float
    KN: float
    KS: float
    kn_element: float
    ks_element: float
    kn_pore: float
    ks_pore: float
    gamma_n_element: float
    gamma_s_element: float
    gamma_n_pore: float
    gamma_s_pore: float
    dt: float
    safety: float


def springs_for(material, radius, dim, s_n=1.0, s_s=1.0, damping=0.0, safety=0.1):
    mass = element_mass(material.rho, radius, dim)
    KN, KS = composite_stiffness(material, radius, dim)
    kn_e, kn_p = split(KN, s_n)
    ks_e, ks_p = split(KS, s_s)
    return Springs(dim=dim, radius=radius, mass=mass, vp=material.vp, vs=material.vs, KN=KN, KS=KS,
                   kn_element=kn_e, ks_element=ks_e, kn_pore=kn_p, ks_pore=ks_p,
                   gamma_n_element=dashpot(kn_e, mass, damping), gamma_s_element=dashpot(ks_e, mass, damping),
                   gamma_n_pore=dashpot(kn_p, mass, damping), gamma_s_pore=dashpot(ks_p, mass, damping),
                   dt=time_step(2 * radius, material.vp, safety), safety=safety)


def stiffened(springs, scale):
    """The same springs with every stiffness times `scale` and the time step over sqrt(scale): the
    lattice's waves run sqrt(scale) times as fast, its dashpots keep their damping ratio and the
    time step its share of the stability limit (the stiffness scale of a calibration, whose
    impulsive numerical experiment fits the lattice's wave speed to Vp)."""
    if not scale > 0:
        raise ParameterError(f"stiffness scale {scale} must be > 0")
    stiff = {name: getattr(springs, name) * scale for name in ("KN", "KS", "kn_element", "ks_element",
                                                               "kn_pore", "ks_pore")}
    damp = {name: getattr(springs, name) * math.sqrt(scale) for name in ("gamma_n_element", "gamma_s_element",
                                                                         "gamma_n_pore", "gamma_s_pore")}
    return replace(springs, dt=springs.dt / math.sqrt(scale), **stiff, **damp)


def table(springs):
    """The derived parameters as a printable table (SI units)."""
    per = " per m thickness" if springs.dim == 2 else ""
    rows = [
        ("P-wave speed Vp", springs.vp, "m/s"), ("S-wave speed Vs", springs.vs, "m/s"),
        ("element mass", springs.mass, "kg" + per),
        ("composite normal stiffness K_N", springs.KN, "N/m" + per),
        ("composite shear stiffness K_S", springs.KS, "N/m" + per),
        ("element spring k_en", springs.kn_element, "N/m" + per),
        ("element spring k_es", springs.ks_element, "N/m" + per),
        ("pore spring k_pn", springs.kn_pore, "N/m" + per),
        ("pore spring k_ps", springs.ks_pore, "N/m" + per),
        ("element dashpot gamma_n", springs.gamma_n_element, "N s/m" + per),
        ("element dashpot gamma_s", springs.gamma_s_element, "N s/m" + per),
        ("pore dashpot gamma_n", springs.gamma_n_pore, "N s/m" + per),
        ("pore dashpot gamma_s", springs.gamma_s_pore, "N s/m" + per),
        (f"time step ({springs.dt * springs.vp / (2 * springs.radius):.3g} Dmin/Vp)", springs.dt, "s"),
    ]
    width = max(len(name) for name, _, _ in rows)
    return "\n".join(f"{name:<{width}}  {value:12.5g}  {unit}" for name, value, unit in rows)

"""Typed, frozen physics configuration in SI units, with the paper's values as named presets.

Every number of the original experiment (reference-spec sections 0, 3 and 4) lives here and only here.
Variants are one line: ``dataclasses.replace(PRETRAIN, mujoco=replace(PRETRAIN.mujoco, timestep=2e-4))``.

Engine-specific mappings (how a Voxelyze beam becomes MuJoCo tendons and contacts) are in
:class:`MujocoPhysics` and :class:`BeamSolver`, each field with its unit and range. How the values were found
(calibration, stability scans, transfer studies) is in docs/physics.md, "Where the values come from". Reading
older records of these values: mjshift.records.compat; physics settings from text (``--set``): mjshift.settings.
"""

from dataclasses import dataclass, field, fields, is_dataclass
import math
from types import MappingProxyType

from mjshift.errors import ConfigurationError


@dataclass(frozen=True)
class Material:
    """The voxel material ("Base", material 9 of the original palette)."""

    youngs_modulus: float = 1e7  # E, Pa
    density: float = 1e6  # kg/m^3: a 1 cm voxel weighs 1 kg (nominal, independent of its size)
    poisson_ratio: float = 0.35  # nu, dimensionless
    friction_static: float = 1.0  # mu_s, floor static friction coefficient
    friction_dynamic: float = 0.5  # mu_d, floor dynamic friction coefficient


@dataclass(frozen=True)
class Damping:
    """Damping ratios of the original simulator (dimensionless; reference-spec section 3)."""

    bond: float = 1.0  # BondDampingZ: bonds use zeta = 0.5 * bond on 2 sqrt(k m)
    collision: float = 0.8  # ColDampingZ: floor contact damping ratio on 2 sqrt(k m)
    global_: float = 0.01  # SlowDampingZ: drag on every voxel, 0.01 * 2 sqrt(m E L) = 6.32 N s/m


@dataclass(frozen=True)
class Actuation:
    """Shape growth and sinusoidal drive of every voxel (reference-spec section 4)."""

    frequency: float = 5.0  # drive frequency f, Hz (period 0.2 s)
    amplitude: float = 1.44714242553e-3  # A: peak change of a voxel edge, m (CTE 0.01 x TempAmp 14.4714242553 C x L)
    growth_time: float = 0.2  # rest sizes ramp linearly from L to b over [0, growth_time], s
    start_time: float = 0.4  # drive switches on and displacement is measured from here, s
    min_scale: float = 0.1  # MinTempFact: a shrinking voxel never goes below min_scale * L
    max_scale: float = 3.0  # a growing voxel never goes above max_scale * L


@dataclass(frozen=True)
class MujocoPhysics:
    """The MuJoCo settings of a physics: how the voxel lattice maps onto MuJoCo (one slide-jointed particle per
    voxel, tendon springs), with its contact and solver settings (``Physics.mujoco``; named ones: MUJOCO_PRESETS).

    The spring stiffness is the Voxelyze axial bond stiffness k = E L (1e5 N/m for 1 cm voxels);
    diagonal springs give the lattice the shear and bending stiffness that beams have in Voxelyze. The floor and
    voxel contact follow Voxelyze's: a penalty floor that holds feet below the Coulomb limit, voxel-voxel contact,
    contact tested at each voxel's current size. How each default was found (calibration against the reference
    beam model, stability scans, transfer of evolved champions): docs/physics.md, "Where the values come from".
    """

    integrator: str = "euler"  # "euler" (semi-implicit: springs and tendon damping explicit) or "implicitfast"
    #                            (damping implicit too)
    timestep: float = 5e-4  # s, > 0 and at most stable_timestep(physics); 8801 steps per 4.4 s
    spring_damping_ratio: float = 0.0  # zeta of each spring on 2 sqrt(k m / 2), along the spring, on top of the
    #                                    relative damping (Voxelyze has none); explicit in Euler
    relative_damping: bool = True  # damp the whole relative velocity of face neighbours (axial and lateral),
    #                                c = Damping.bond x 0.5 x 2 sqrt(E L m) = 316 N s/m, as Voxelyze's bonds do
    bracing: str = "both"  # face diagonals: "both" per complete square, or "alternate" (one, checkerboard; chiral:
    #                        an x-wave walks diagonally)
    axial_stiffness: float = 1.0  # face-neighbour (axial) spring stiffness as a multiple of E L, > 0; below 1 it
    #                               takes back the stiffness the face diagonals add along an axis
    diagonal_stiffness: float = 0.5  # face-diagonal spring stiffness as a multiple of E L, >= 0
    body_diagonals: bool = False  # add springs along cube body diagonals (stiffer, 30 % more springs)
    self_collision: bool = True  # voxel-voxel contact as Voxelyze has it: frictionless spheres of diameter
    #                              1.5 x scale, stiffness E L per metre of overlap, between surface voxels more than
    #                              three bonds apart (mjshift.lattice.self_collision_pairs)
    self_collision_reach: float = 3.0  # only pairs at most this many cells apart at rest get a contact pair (the
    #                                    rest would have to fold by more than half their distance to touch)
    friction: float = 1.0  # MuJoCo's single Coulomb coefficient, dimensionless (Voxelyze: mu_s 1.0, mu_d 0.5)
    floor_impedance: float = 0.02  # in [0, 1). 0: MuJoCo's default constraint impedance (solimp 0.9-0.95), which
    #                               scales a contact's load by 1 - d. d in (0, 1): a constant impedance, solimp
    #                               (d, d), with the same solref (-k/m, -c/m); for small d this is Voxelyze's
    #                               penalty spring (mjcf.PENALTY_IMPEDANCE explains)
    cone: str = "elliptic"  # friction cone: "pyramidal" or "elliptic" (needed for friction_damping)
    impratio: float = 1e6  # frictional-to-normal impedance ratio (elliptic cones): larger holds a foot harder
    friction_damping: float = 2000.0  # >= 0, 1/s. 0: friction rows share the normal solref. > 0 (elliptic cones
    #                                only): their reference deceleration is -friction_damping x slip speed
    #                                (solreffriction); under MuJoCo's soft friction a foot below the Coulomb limit
    #                                creeps at the lateral force / (m x this damping)
    friction_dynamic: bool = False  # switch each floor contact's coefficient every step between
    #                                 Material.friction_static (voxel at rest) and friction_dynamic (sliding
    #                                 faster than stick_speed), as Voxelyze does; otherwise `friction` throughout
    stick_speed: float = 1e-3  # m/s: a voxel slower than this laterally counts as at rest (friction_dynamic)
    floor_bounds: bool = True  # rewrite each floor sphere's bounding radius (geom_rbound) with its radius every
    #                             step. MuJoCo tests a sphere-plane pair only while the sphere's centre is within
    #                             geom_rbound of the plane; with the compiled 0.5 cm bound a voxel grown past 1 cm
    #                             (rest sizes to 2 cm, or any voxel at the drive's peak, 1.145 cm) has no floor
    #                             contact until it has sunk by the difference. False keeps that behaviour
    solver_iterations: int = 4  # Newton iterations of the contact solve, 1..MAX_SOLVER_ITERATIONS
    divergence_strain: float = 5.0  # a spring stretched beyond this engineering strain means divergence

    def __post_init__(self):
        choices = {"integrator": ("euler", "implicitfast"), "bracing": ("both", "alternate"),
                   "cone": ("pyramidal", "elliptic")}
        for name, allowed in choices.items():
            if getattr(self, name) not in allowed:
                raise ConfigurationError(f"MujocoPhysics.{name} must be one of {allowed}, got {getattr(self, name)!r}")
        if not self.timestep > 0:
            raise ConfigurationError(f"MujocoPhysics.timestep must be positive, got {self.timestep}")
        if not (self.axial_stiffness > 0 and self.diagonal_stiffness >= 0):
            raise ConfigurationError("MujocoPhysics.axial_stiffness must be positive and diagonal_stiffness >= 0, got "
                                     f"{self.axial_stiffness} and {self.diagonal_stiffness}")
        if not 0.0 <= self.floor_impedance < 1.0:
            raise ConfigurationError(f"MujocoPhysics.floor_impedance must lie in [0, 1), got {self.floor_impedance}")
        if self.friction_damping < 0 or (self.friction_damping > 0 and self.cone != "elliptic"):
            raise ConfigurationError("MujocoPhysics.friction_damping must be >= 0, and > 0 only with cone='elliptic'; got "
                             f"{self.friction_damping} with cone {self.cone!r}")
        if not (type(self.solver_iterations) is int and 1 <= self.solver_iterations <= MAX_SOLVER_ITERATIONS):
            raise ConfigurationError(f"MujocoPhysics.solver_iterations must be a whole number in "
                                     f"1..{MAX_SOLVER_ITERATIONS}, got {self.solver_iterations!r}")


@dataclass(frozen=True)
class BeamSolver:
    """Settings of the reference numpy beam model (the Voxelyze algorithm, reference-spec section 3a)."""

    dt_frac: float = 0.9  # DtFrac: the timestep as a fraction of the stable 1/(2 pi sqrt(k/m))
    divergence_strain: float = 100.0  # Voxelyze stops when a bond's strain exceeds this


@dataclass(frozen=True)
class Physics:
    """Everything that decides a simulated robot's displacement, besides the robot itself."""

    voxel_size: float = 0.01  # L: nominal voxel edge (lattice dimension), m
    gravity: float = 9.81  # m/s^2, along -z
    duration: float = 4.4  # simulated time, s (the last 4.0 s = 20 drive cycles are measured)
    material: Material = field(default_factory=Material)
    damping: Damping = field(default_factory=Damping)
    actuation: Actuation = field(default_factory=Actuation)
    mujoco: MujocoPhysics = field(default_factory=MujocoPhysics)
    beam: BeamSolver = field(default_factory=BeamSolver)

    def __post_init__(self):
        for name, value in _floats(self):
            if not math.isfinite(value):
                raise ConfigurationError(f"Physics {name} must be a finite number, got {value!r}")
        positive = {"voxel_size": self.voxel_size, "duration": self.duration,
                    "material.youngs_modulus": self.material.youngs_modulus, "material.density": self.material.density,
                    "actuation.frequency": self.actuation.frequency, "actuation.min_scale": self.actuation.min_scale,
                    "beam.dt_frac": self.beam.dt_frac}
        at_least_zero = {"gravity": self.gravity, "material.friction_static": self.material.friction_static,
                         "material.friction_dynamic": self.material.friction_dynamic, "damping.bond": self.damping.bond,
                         "damping.collision": self.damping.collision, "damping.global_": self.damping.global_,
                         "actuation.amplitude": self.actuation.amplitude,
                         "actuation.growth_time": self.actuation.growth_time,
                         "actuation.start_time": self.actuation.start_time}
        for name, value in positive.items():
            if not value > 0:
                raise ConfigurationError(f"Physics {name} must be positive, got {value}")
        for name, (low, high, unit) in SCALES.items():
            value = self.voxel_size if name == "voxel_size" else getattr(self.material, name.split(".")[1])
            if not low <= value <= high:
                raise ConfigurationError(f"Physics {name} must lie in [{low:g}, {high:g}] {unit} (orders of magnitude a "
                                         f"voxel lattice can hold), got {value:g}")
        for name, value in at_least_zero.items():
            if not value >= 0:
                raise ConfigurationError(f"Physics {name} must be >= 0, got {value}")
        if not self.actuation.max_scale >= self.actuation.min_scale:
            raise ConfigurationError(f"Physics actuation.max_scale must be >= min_scale {self.actuation.min_scale}, got "
                             f"{self.actuation.max_scale}")
        for engine, timestep in (("MuJoCo", self.mujoco.timestep), ("beam model", self.beam_timestep)):
            steps = self.duration / timestep
            if not steps <= MAX_STEPS:
                raise ConfigurationError(f"Physics duration {self.duration:g} s at the {engine} timestep {timestep:.3g} s "
                                         f"is {steps:.3g} steps, more than the {MAX_STEPS:.0e} a simulation may take")

    @property
    def voxel_mass(self) -> float:
        """Mass of one voxel, kg (nominal: it does not change with the voxel's size)."""
        return self.material.density * self.voxel_size**3

    @property
    def spring_stiffness(self) -> float:
        """Axial bond stiffness k = E L, N/m."""
        return self.material.youngs_modulus * self.voxel_size

    @property
    def global_damping(self) -> float:
        """Drag coefficient on every voxel, 2 zeta sqrt(m E L), N s/m (6.32 for the paper)."""
        return 2.0 * self.damping.global_ * math.sqrt(self.voxel_mass * self.spring_stiffness)

    @property
    def bond_damping(self) -> float:
        """Damping of the relative velocity of two bonded voxels, 0.5 BondDampingZ 2 sqrt(E L m), N s/m (316 for
        the paper): the axial damping of Voxelyze's bonds, and of the MuJoCo lattice's relative dampers."""
        return 0.5 * self.damping.bond * 2.0 * math.sqrt(self.spring_stiffness * self.voxel_mass)

    @property
    def floor_stiffness(self) -> float:
        """Floor normal stiffness per voxel, 2 E L, N/m (2e5 for the paper): Voxelyze's penalty floor, in both
        engines."""
        return 2.0 * self.material.youngs_modulus * self.voxel_size

    @property
    def floor_damping(self) -> float:
        """Floor normal damping per voxel, ColDampingZ 2 sqrt(m E L), N s/m (506 for the paper), in both engines."""
        return self.damping.collision * 2.0 * math.sqrt(self.voxel_mass * self.spring_stiffness)

    @property
    def beam_timestep(self) -> float:
        """The original simulator's timestep DtFrac / (2 pi sqrt(k/m)), s."""
        return self.beam.dt_frac / (2.0 * 3.1415926 * math.sqrt(self.spring_stiffness / self.voxel_mass))


def _floats(instance, prefix: str = ""):
    """(dotted name, value) of every float field of a physics dataclass, nested sections included."""
    for f in fields(instance):
        value = getattr(instance, f.name)
        if is_dataclass(value):
            yield from _floats(value, f"{prefix}{f.name}.")
        elif isinstance(value, float):
            yield prefix + f.name, value


SCALES = {"voxel_size": (1e-4, 1.0, "m"), "material.youngs_modulus": (1e3, 1e12, "Pa"),
          "material.density": (1.0, 1e9, "kg/m^3")}
"""Ranges of the lattice's scales: 0.1 mm to 1 m voxels, 1 kPa (gel) to 1 TPa (diamond), a gas's density to
1000 x osmium's (the paper's nominal density, 1e6, makes a 1 cm voxel 1 kg). Outside them a voxel's mass or
stiffness under- or overflows what a timestep can resolve."""
MAX_STEPS = 10**8
"""Most timesteps one simulation may take, in either engine (duration / timestep)."""
MAX_SOLVER_ITERATIONS = 10**4
"""Most Newton iterations of MuJoCo's contact solve per step (the presets use 4)."""
STABLE_TIMESTEP = {"euler": 5.5e-4, "implicitfast": 1e-3}
"""The largest MuJoCo timestep, s, at which every body tried ran, by integrator, for the paper's voxel (k / m =
E L / (rho L^3) = 1e5 1/s^2); measured as docs/physics.md says. An explicit spring's limit scales with
sqrt(m / k): ``stable_timestep`` scales these to a physics' material and voxel size."""
MAX_STEPS_PER_CYCLE = 10
"""Fewest MuJoCo steps in one drive cycle: a faster drive is not resolved (its frequency is aliased)."""


def stable_timestep(physics: Physics) -> float:
    """The largest MuJoCo timestep measured to run for ``physics``' integrator (STABLE_TIMESTEP), scaled to its
    spring-mass ratio by sqrt((m / k) / (m / k of the paper's voxel)), s."""
    settings = physics.mujoco
    stiffest = physics.spring_stiffness * max(settings.axial_stiffness, settings.diagonal_stiffness)
    return STABLE_TIMESTEP[settings.integrator] * math.sqrt(PAPER_STIFFNESS_PER_MASS / (stiffest / physics.voxel_mass))


def check_runnable(physics: Physics, where: str = "physics") -> Physics:
    """``physics``, checked for what a simulation can run, beyond the dataclasses' own checks (finite values, at
    most MAX_STEPS steps in either engine, 1..MAX_SOLVER_ITERATIONS solver iterations): a MuJoCo timestep at most
    ``stable_timestep`` (the measured stable bound, printed in the refusal), at least MAX_STEPS_PER_CYCLE steps per
    drive cycle, and a duration past the drive start (the displacement is measured from there). Every physics read
    from a user or a file goes through this: ``--set``, ``--mujoco``, champion files, campaign.json, .vxa.

    Args:
      physics: the physics to check.
      where: what it came from, for the message (e.g. a file name).

    Raises:
      ConfigurationError: one line naming the value, the bound and ``where``.
    """
    dt, bound = physics.mujoco.timestep, stable_timestep(physics)
    if dt > bound:
        raise ConfigurationError(
            f"{where}: mujoco.timestep {dt:.3g} s is above the stable bound {bound:.3g} s of the {physics.mujoco.integrator} "
            f"integrator for this material and voxel size (measured by experiments/stability_scan.py): use a smaller "
            "timestep")
    cycle = 1.0 / physics.actuation.frequency
    if cycle < MAX_STEPS_PER_CYCLE * dt:
        raise ConfigurationError(
            f"{where}: actuation.frequency {physics.actuation.frequency:.3g} Hz leaves {cycle / dt:.3g} MuJoCo steps "
            f"per drive cycle, fewer than {MAX_STEPS_PER_CYCLE}: at most {1.0 / (MAX_STEPS_PER_CYCLE * dt):.3g} Hz at "
            f"the timestep {dt:g} s")
    if not physics.duration > physics.actuation.start_time:
        raise ConfigurationError(f"{where}: duration {physics.duration:g} s must exceed the drive start "
                                 f"actuation.start_time {physics.actuation.start_time:g} s")
    return physics


PRETRAIN = Physics()
"""Predamage training (quadrupeds.py): DtFrac 0.9, MinTempFact 0.1."""

PAPER_STIFFNESS_PER_MASS = PRETRAIN.spring_stiffness / PRETRAIN.voxel_mass
"""k / m of the paper's voxel, 1/s^2 (1e5), at which STABLE_TIMESTEP was measured."""

CONTROL_RECOVERY = Physics(actuation=Actuation(min_scale=0.25))
"""Controller re-adaptation after damage (RSS_*D scripts): DtFrac 0.9, MinTempFact 0.25."""

SHAPE_RECOVERY = Physics(actuation=Actuation(min_scale=0.25), beam=BeamSolver(dt_frac=0.3))
"""Shapeshifting after damage (RSS_*B scripts): DtFrac 0.3 (the paper's 0.000151 s), MinTempFact 0.25."""

BIG = PRETRAIN
"""Size-effect control (quadrupeds_BIG.py): the pretraining physics; the robot's rest sizes are 2 cm."""

PRESETS = {
    "pretrain": PRETRAIN,
    "control": CONTROL_RECOVERY,
    "shape": SHAPE_RECOVERY,
    "big": BIG,
}

PHYSICS_OF = MappingProxyType({"pretrain": "pretrain", "control": "control", "shape": "shape", "both": "shape",
                               "big": "big"})
"""The PRESETS name each kind of run uses, by option ("pretrain" and "big" for the intact runs): what champion
files and campaign.json record as a run's "physics"."""


SOFT_FLOOR = MujocoPhysics(floor_impedance=0.0, cone="pyramidal", impratio=1.0, friction_damping=0.0,
                           self_collision=False, floor_bounds=False)
"""The MuJoCo settings of mjshift 0.1 (every record that names a physics preset without its values ran it): MuJoCo's
default contact impedance, soft friction that lets a loaded foot creep below the Coulomb limit, no voxel-voxel
contact, and floor contact tested within the sphere's compiled bounding radius (docs/physics.md measures each)."""

MUJOCO_PRESETS = {
    "default": MujocoPhysics(),
    "voxelyze_floor": MujocoPhysics(friction_dynamic=True),
    "soft_floor": SOFT_FLOOR,
}
"""Named MuJoCo settings (``CampaignPreset.lattice``, ``--mujoco``, experiments/transfer_study.py): the default;
"voxelyze_floor" adds Voxelyze's static / dynamic friction switch; "soft_floor" is mjshift 0.1's."""

MujocoLattice = MujocoPhysics
"""Deprecated name of MujocoPhysics (the MuJoCo settings, not a lattice)."""
LATTICES = MUJOCO_PRESETS
"""Deprecated name of MUJOCO_PRESETS."""

_MOVED_TO_RECORDS = ("LEGACY_PRESETS", "ADDED_FIELDS", "REMOVED_FIELDS", "with_added_fields", "physics_from_dict",
                     "_removed_value", "_from_dict", "_mapping", "_equal")
"""Names of the physics-record migration, which moved to mjshift.records.compat."""


_MOVED_TO_SETTINGS = ("setting_names", "with_setting", "with_settings", "setting_value", "_parse_setting",
                      "lattice_variant", "mujoco_variant")
"""Names of the parsing of physics settings (``--set``, named variants), which moved to mjshift.settings."""


def __getattr__(name: str):
    """Deprecated: the physics-record migration names (``_MOVED_TO_RECORDS``) now live in mjshift.records.compat,
    the settings parsing (``_MOVED_TO_SETTINGS``) in mjshift.settings; importing them from here still works,
    without this module importing either until asked."""
    if name in _MOVED_TO_RECORDS:
        from mjshift.records import compat

        return getattr(compat, name)
    if name in _MOVED_TO_SETTINGS:
        from mjshift import settings

        return getattr(settings, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

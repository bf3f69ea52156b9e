"""Typed, frozen physics configuration in SI units, with the paper's values as named presets.

Every number of the original experiment (reference-spec sections 0, 3 and 4) lives here and only here.
Variants are one line: ``dataclasses.replace(PRETRAIN, mujoco=replace(PRETRAIN.mujoco, timestep=2e-4))``.

Engine-specific mappings (how a Voxelyze beam becomes MuJoCo tendons and contacts) are in
:class:`MujocoLattice` and :class:`BeamSolver`, each field documented with how its value was found.
"""

from dataclasses import dataclass, field
import math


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
class MujocoLattice:
    """How the voxel lattice maps onto MuJoCo (one slide-jointed particle per voxel, tendon springs).

    The spring stiffness is the Voxelyze axial bond stiffness k = E L (1e5 N/m for 1 cm voxels);
    diagonal springs give the lattice the shear and bending stiffness that beams have in Voxelyze.
    Calibrated against the reference beam model with experiments/calibrate_mujoco.py (30 random phase CPPNs on
    the quadruped, 30 random shape CPPNs on the legless body; the issue-3 note has the whole table).
    """

    integrator: str = "euler"  # "euler" (semi-implicit: springs and tendon damping explicit) or "implicitfast"
    #                            (damping implicit too)
    timestep: float = 5e-4  # s, 8801 steps per 4.4 s. All bodies tried (uniform, i.i.d. random sizes, alternating
    #                         0.25 / 2 cm) run to 5.5e-4 s and diverge at 6e-4 s; uniform bodies' displacements agree
    #                         within 0.2 % from 1e-4 to 5.5e-4 s, and the calibration statistics are the same at
    #                         4e-4 and 5e-4 s (experiments/stability_scan.py, experiments/calibrate_mujoco.py)
    spring_damping_ratio: float = 0.0  # zeta of each spring on 2 sqrt(k m / 2), along the spring, on top of the
    #                                    relative damping (Voxelyze has none). Explicit in Euler: with 0.5 bodies of
    #                                    mixed voxel sizes diverge at 4e-4 s, with 0 only from 6e-4 s; agreement with
    #                                    the beam model is the same (Spearman 0.72 / 0.74 either way)
    relative_damping: bool = True  # damp the whole relative velocity of face neighbours (axial and lateral),
    #                                c = Damping.bond x 0.5 x 2 sqrt(E L m) = 316 N s/m, as Voxelyze's bonds do.
    #                                Calibration: without it feet flail (3x the beam model's foot motion) and the
    #                                quadruped set's Spearman is 0.53 (median ratio 2.7); with it 0.72 (1.05)
    bracing: str = "both"  # face diagonals: "both" per complete square, or "alternate" (one, checkerboard);
    #                        alternate is 20 % faster but chiral: an x-wave walks diagonally
    diagonal_stiffness: float = 0.5  # face-diagonal spring stiffness as a multiple of E L. Calibration: 0.5 gives
    #                                  median MuJoCo/beam ratios 1.05 (controllers) and 1.07 (shapes); 1.0 gives
    #                                  2.05 and 1.31. Static cantilevers under gravity: at 0.5 a 6x2x2 one sags
    #                                  21 % more than the beam model's, a 6x3x3 one 5 % less (at 1.0: +2 %, -31 %)
    body_diagonals: bool = False  # add springs along cube body diagonals (stiffer, 30 % more springs)
    contact_stiffness: float = 2e5  # floor normal stiffness per voxel, N/m (Voxelyze: 2 E L)
    contact_damping_ratio: float = 0.8  # floor damping c = ratio * 2 sqrt(m E L) = 506 N s/m (ColDampingZ)
    friction: float = 1.0  # MuJoCo's single Coulomb coefficient (Voxelyze: mu_s 1.0, mu_d 0.5). Calibration:
    #                        0.75 and 1.0 agree alike (Spearman 0.73 / 0.72); switching 1.0 / 0.5 by sliding
    #                        speed, as Voxelyze does, did not improve agreement (tried before relative damping)
    solver_iterations: int = 4  # Newton iterations of the contact solve
    divergence_strain: float = 5.0  # a spring stretched beyond this engineering strain means divergence

    def __post_init__(self):
        choices = {"integrator": ("euler", "implicitfast"), "bracing": ("both", "alternate")}
        for name, allowed in choices.items():
            if getattr(self, name) not in allowed:
                raise ValueError(f"MujocoLattice.{name} must be one of {allowed}, got {getattr(self, name)!r}")
        if not self.timestep > 0:
            raise ValueError(f"MujocoLattice.timestep must be positive, got {self.timestep}")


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
    mujoco: MujocoLattice = field(default_factory=MujocoLattice)
    beam: BeamSolver = field(default_factory=BeamSolver)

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
    def beam_timestep(self) -> float:
        """The original simulator's timestep DtFrac / (2 pi sqrt(k/m)), s."""
        return self.beam.dt_frac / (2.0 * 3.1415926 * math.sqrt(self.spring_stiffness / self.voxel_mass))


PRETRAIN = Physics()
"""Predamage training (quadrupeds.py): DtFrac 0.9, MinTempFact 0.1."""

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

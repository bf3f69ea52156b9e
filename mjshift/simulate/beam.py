"""Reference beam model: the original Voxelyze algorithm in numpy (reference-spec sections 3, 3a, 4 and 5).

Every voxel is a rigid cube with a position, linear momentum, orientation quaternion and angular momentum. Face
neighbours are joined by Euler-Bernoulli beams (axial, shear/bending and torsion terms) between their centres, with
the original's small-angle / large-angle modes, finite-difference bond damping, global drag, floor contact with
static and dynamic friction, and sphere contacts between surface voxels more than three bonds apart. Time steps
are symplectic Euler at dt = DtFrac / (2 pi sqrt(k/m)), and the voxel scales follow
:class:`mjshift.actuation.ScaleSchedule`.

Two quirks of the original binary are reproduced because the measured displacements depend on them: a bond
whose mode flips skips damping and keeps its damping memory (the next step's finite difference spans both
modes), and the bond "turn" criterion is inert (:func:`_turn`). With both, the eleven reference cases of
reference-spec section 11 agree with Voxelyze to within 1 % (experiments/beam_vs_voxelyze.py).

Everything is vectorised over all voxels and bonds of a batch of robots with the same structure: the batch is
one flat set of N = n_robots * n_voxels voxels and M = n_robots * n_bonds bonds, robot-major. Per-voxel
state arrays are (3, N) or (4, N) (components first, see :mod:`beam_quat`); per-bond arrays are (3, M).
Robots never interact, so a robot's result does not depend on the batch it was run in.

Public API: :func:`evaluate` (fitness of many robots) and :func:`simulate` (a recorded trajectory). By default they
run the compiled copy of this model, :mod:`mjshift.simulate.beam_fast` (numba; the same numbers, tested state by
state against this module), and fall back to this module's numpy code, which stays the reference, where numba is
missing; ``fast=False`` runs the numpy code.
"""

from __future__ import annotations

import functools
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mjshift.actuation import ScaleSchedule
from mjshift.fitness import displacement, measurement_window, steps_after
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate import beam_quat as quat
from mjshift.structure.bonds import Bonds, bonds
from mjshift.simulate.outcome import Outcome, Trajectory
from mjshift.structure import Structure

SMALL_ANGLE = 1.732e-2
"""rad: a bond may enter small-angle mode only while its relative rotation is below this."""
SMALL_TURN = 0.05
"""(|dy| + |dz|) / dx below which a bond may enter small-angle mode (inert as in the original, see _turn)."""
SMALL_EXTENSION = 1.30
"""dx / rest length below which a bond may enter small-angle mode."""
HYSTERESIS = 1.1
"""A bond leaves small-angle mode only when a quantity exceeds HYSTERESIS times its entry threshold."""
_SMALL_W = math.cos(0.5 * SMALL_ANGLE)  # quaternion w of a rotation by SMALL_ANGLE
_SMALLISH_W = math.cos(0.5 * HYSTERESIS * SMALL_ANGLE)
CONTACT_HORIZON = 2.0
"""CollisionHorizon: contact lists are rebuilt after voxels moved (horizon - 1) / 2 voxel lengths."""
CONTACT_DIAMETER = 1.5
"""A voxel collides as a sphere of this diameter, in units of its current scale."""
_TO_BOND = ((0, 1, 2), (1, 0, 2), (2, 1, 0))  # world rows of bond-local (x, y, z): x (x,y,z); y (y,-x,z); z (z,y,-x)
_TO_BOND_SIGN = ((1, 1, 1), (1, -1, 1), (1, 1, -1))  # (orthogonal: the same rows and signs take loads back)


@dataclass(frozen=True)
class BeamConstants:
    """The constants of one simulation, all from nominal sizes (they ignore voxel scale; reference-spec section 3)."""

    dt: float  # timestep DtFrac / (2 pi sqrt(a1/m)), s
    voxel_size: float  # L, nominal voxel edge, m
    mass: float  # voxel mass, kg
    inertia: float  # voxel moment of inertia m L^2 / 6, kg m^2
    gravity: float  # m/s^2, along -z
    axial_stress: float  # E L^2 / L: axial force per metre of Pos2.x (stress * area over strain), N/m
    a2: float  # torsion stiffness G L^3 / 6, N m/rad
    b1: float  # shear stiffness 12 E I / L^3, N/m
    b2: float  # coupling 6 E I / L^2, N
    b3: float  # bending 2 E I / L, N m/rad
    damp_axial: float  # zeta_b 2 sqrt(a1 m), N s/m
    damp_shear: float  # zeta_b 2 sqrt(b1 m), N s/m
    damp_coupling: float  # zeta_b 2 sqrt(b2 m L/2), N s
    damp_torsion: float  # zeta_b / 2 * 2 sqrt(a2 I), N m s
    damp_bending: float  # zeta_b / 2 * 2 sqrt(b3 I), N m s
    drag: float  # global damping 2 zeta_g sqrt(m E L), N s/m
    angular_decay: float  # angular momentum factor per step, 1 - 10 zeta_g 2 sqrt(I E L^3) / I dt
    floor_stiffness: float  # 2 E L, N/m
    floor_damping: float  # zeta_c 2 sqrt(m E L), N s/m
    friction_static: float
    friction_dynamic: float
    contact_stiffness: float  # E L, N/m
    divergence_strain: float

    @classmethod
    def from_physics(cls, physics: Physics) -> BeamConstants:
        material, damping, size = physics.material, physics.damping, physics.voxel_size
        e, m = material.youngs_modulus, physics.voxel_mass
        inertia = m * size**2 / 6.0
        shear_modulus = e / (2.0 * (1.0 + material.poisson_ratio))
        area, second_moment, polar_moment = size**2, size**4 / 12.0, size**4 / 6.0
        a1 = e * area / size
        a2 = shear_modulus * polar_moment / size
        b1 = 12.0 * e * second_moment / size**3
        b2 = 6.0 * e * second_moment / size**2
        b3 = 2.0 * e * second_moment / size
        zeta_bond = 0.5 * damping.bond
        return cls(
            dt=physics.beam_timestep,
            voxel_size=size,
            mass=m,
            inertia=inertia,
            gravity=physics.gravity,
            axial_stress=a1,
            a2=a2,
            b1=b1,
            b2=b2,
            b3=b3,
            damp_axial=physics.bond_damping,
            damp_shear=zeta_bond * 2.0 * math.sqrt(b1 * m),
            damp_coupling=zeta_bond * 2.0 * math.sqrt(b2 * m * size / 2.0),
            damp_torsion=0.5 * zeta_bond * 2.0 * math.sqrt(a2 * inertia),
            damp_bending=0.5 * zeta_bond * 2.0 * math.sqrt(b3 * inertia),
            drag=physics.global_damping,
            angular_decay=1.0
            - 10.0 * damping.global_ * 2.0 * math.sqrt(inertia * e * size**3) / inertia * physics.beam_timestep,
            floor_stiffness=physics.floor_stiffness,
            floor_damping=physics.floor_damping,
            friction_static=material.friction_static,
            friction_dynamic=material.friction_dynamic,
            contact_stiffness=a1,
            divergence_strain=physics.beam.divergence_strain,
        )


@dataclass(frozen=True, eq=False)
class _Batch:
    """The flat index arrays of n_robots copies of one bond graph (N voxels, M bonds, robot-major).

    Each bond works in its own frame, with the bond along +x: a y bond sees world (x, y, z) as (y, -x, z), a z bond
    as (z, y, -x). These permutations are folded into the gather and scatter indices below, so a gather returns
    bond-local components directly and a scatter takes them back to world components.

    Attributes:
      bonds: the shared structure's bond graph.
      n_robots: B.
      v1, v2: (M,) global voxel indices of each bond's ends.
      gather1, gather2: (3, M) flat indices into a raveled (3, N) array: bond-local component k of voxel 1 / 2.
      gather_q1, gather_q2: (4, M) the same for a raveled (4, N) quaternion array (w first, unpermuted).
      sign: (3, M) sign of each bond-local component relative to the gathered world one; sign_q: (4, M).
      scatter: (3, 2 M) flat indices into a raveled (3, N) array where bond-local loads on voxel 1, then 2, land.
      nominal: (3, N) voxel centres at t = 0, m.
    """

    bonds: Bonds
    n_robots: int
    v1: np.ndarray
    v2: np.ndarray
    gather1: np.ndarray
    gather2: np.ndarray
    gather_q1: np.ndarray
    gather_q2: np.ndarray
    sign: np.ndarray
    sign_q: np.ndarray
    scatter: np.ndarray
    nominal: np.ndarray

    @classmethod
    def build(cls, structure: Structure, n_robots: int, voxel_size: float) -> _Batch:
        lat = bonds(structure)
        n = n_robots * lat.n_voxels
        offset = (np.arange(n_robots) * lat.n_voxels)[:, None]
        v1 = (offset + lat.bond_v1[None, :]).ravel()
        v2 = (offset + lat.bond_v2[None, :]).ravel()
        axis = np.tile(lat.bond_axis, n_robots)
        row = np.array(_TO_BOND)[axis].T  # (3, M) world row of each bond-local component
        sign = np.array(_TO_BOND_SIGN, dtype=float)[axis].T.copy()
        row_q = np.concatenate((np.zeros((1, len(axis)), dtype=np.int64), row + 1))
        sign_q = np.concatenate((np.ones((1, len(axis))), sign))
        scatter = np.concatenate((row * n + v1, row * n + v2), axis=1)
        centre = (lat.cells + 0.5) * voxel_size
        nominal = np.tile(centre.T, (1, n_robots))
        return cls(
            lat,
            n_robots,
            v1,
            v2,
            row * n + v1,
            row * n + v2,
            row_q * n + v1,
            row_q * n + v2,
            sign,
            sign_q,
            scatter,
            nominal,
        )

    @property
    def n_voxels(self) -> int:
        """N, the voxels of all robots."""
        return self.n_robots * self.bonds.n_voxels

    def offsets(self, position: np.ndarray) -> np.ndarray:
        """(3, M) bond-local vectors from voxel 1 to voxel 2, given (3, N) world positions."""
        flat = position.ravel()
        return (flat[self.gather2] - flat[self.gather1]) * self.sign

    def orientations(self, orientation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(q1, q2): the (4, M) orientations of each bond's voxels in bond-local coordinates, from (4, N) ones."""
        flat = orientation.ravel()
        return flat[self.gather_q1] * self.sign_q, flat[self.gather_q2] * self.sign_q

    def sum_at_voxels(self, at_v1: np.ndarray, at_v2: np.ndarray) -> np.ndarray:
        """(3, N) world per-voxel sums of bond-local (3, M) loads applied at voxel 1 and at voxel 2."""
        weights = np.concatenate((at_v1 * self.sign, at_v2 * self.sign), axis=1).ravel()
        total = np.bincount(self.scatter.ravel(), weights, minlength=3 * self.n_voxels)
        return total.reshape(3, self.n_voxels)

    def per_robot(self, values: np.ndarray) -> np.ndarray:
        """(B, n_voxels, ...) view of a per-voxel array (N, ...)."""
        return values.reshape((self.n_robots, self.bonds.n_voxels) + values.shape[1:])


@dataclass
class BeamState:
    """The mutable state of a batch (N voxels, M bonds), updated in place each step.

    Attributes:
      position: (3, N) voxel centres, m.
      momentum: (3, N) linear momenta, kg m/s.
      orientation: (4, N) unit quaternions, body to world.
      angular_momentum: (3, N) kg m^2/s.
      scale: (N,) current edge lengths, m.
      small: (M,) bool, bonds in small-angle mode.
      last_pos2, last_angle1, last_angle2: (3, M) bond-local deformations of the last damped step (m, rad).
    """

    position: np.ndarray
    momentum: np.ndarray
    orientation: np.ndarray
    angular_momentum: np.ndarray
    scale: np.ndarray
    small: np.ndarray
    last_pos2: np.ndarray
    last_angle1: np.ndarray
    last_angle2: np.ndarray

    @classmethod
    def at_rest(cls, batch: _Batch, voxel_size: float) -> BeamState:
        n, m = batch.n_voxels, len(batch.v1)
        orientation = np.zeros((4, n))
        orientation[0] = 1.0
        return cls(
            position=batch.nominal.copy(),
            momentum=np.zeros((3, n)),
            orientation=orientation,
            angular_momentum=np.zeros((3, n)),
            scale=np.full(n, voxel_size),
            small=np.ones(m, dtype=bool),
            last_pos2=np.zeros((3, m)),
            last_angle1=np.zeros((3, m)),
            last_angle2=np.zeros((3, m)),
        )


@dataclass(frozen=True)
class _BondFrames:
    """Bond deformations in bond-local frames (M bonds).

    Attributes:
      pos2: (3, M) voxel 2's offset from its rest place, m (small mode: (dx - rest, dy, dz); large: (|d| - rest, 0, 0)).
      angle1, angle2: (3, M) rotation vectors of the voxels relative to the bond frame, rad.
      frame: (4, M) quaternion taking world-aligned bond-local vectors into the bond frame.
    """

    pos2: np.ndarray
    angle1: np.ndarray
    angle2: np.ndarray
    frame: np.ndarray


def _relative_pose(state: BeamState, batch: _Batch) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(p, q1*, q1* q2): voxel 2's offset (3, M) and orientation (4, M) in voxel 1's frame, and voxel 1's inverse."""
    q1, q2 = batch.orientations(state.orientation)
    q1_inv = quat.conj(q1)
    return quat.rotate(q1_inv, batch.offsets(state.position)), q1_inv, quat.mul(q1_inv, q2)


def _turn(p: np.ndarray) -> np.ndarray:
    """(M,) the original binary's bond "turn" (|dy| + |dz|) / dx, with its integer absolute value.

    The original source calls C's ``int abs(int)`` on these doubles, which truncates offsets in metres to 0, so
    the turn is 0 (or nan for dx = 0) and never takes a bond out of small-angle mode. Measured: with the true
    turn the travelling-wave quadruped at DtFrac 0.3 walks 0.6 cm instead of Voxelyze's 3.39 cm; with this 3.36 cm.
    """
    return (np.abs(np.trunc(p[1])) + np.abs(np.trunc(p[2]))) / p[0]


def _update_mode(small: np.ndarray, p: np.ndarray, relative: np.ndarray, rest: np.ndarray):
    """(small, flipped): the new (M,) small-angle modes with the original's hysteresis, and which changed."""
    turn = _turn(p)
    extension = p[0] / rest
    w = relative[0]
    enter = ~small & (w > _SMALL_W) & (turn < SMALL_TURN) & (extension < SMALL_EXTENSION)
    leave = small & (~(w > _SMALLISH_W) | (turn > HYSTERESIS * SMALL_TURN) | (extension > HYSTERESIS * SMALL_EXTENSION))
    return (small | enter) & ~leave, enter | leave


def _bond_frames(p: np.ndarray, q1_inv: np.ndarray, relative: np.ndarray, rest: np.ndarray, small: np.ndarray):
    """The bond deformations (:class:`_BondFrames`) in the given modes.

    Small-angle bonds use voxel 1's frame. Large-angle bonds are turned further so that voxel 2 lies on +x.
    """
    identity = np.zeros_like(relative)
    identity[0] = 1.0
    align = np.where(small, identity, quat.align_to_x(p))
    frame = quat.mul(align, q1_inv)
    offset_small = p - np.stack((rest, np.zeros_like(rest), np.zeros_like(rest)))
    offset_large = np.stack((quat.norm(p) - rest, np.zeros_like(rest), np.zeros_like(rest)))
    return _BondFrames(
        pos2=np.where(small, offset_small, offset_large),
        angle1=quat.rotation_vector(align),
        angle2=quat.rotation_vector(quat.mul(align, relative)),
        frame=frame,
    )


def _elastic_loads(b: _BondFrames, c: BeamConstants) -> np.ndarray:
    """(3, 3, M) bond-local (Force1, Moment1, Moment2) of the beam equations (reference-spec 3a), N and N m."""
    x, y, z = b.pos2
    a1x, a1y, a1z = b.angle1
    a2x, a2y, a2z = b.angle2
    force1 = (c.axial_stress * x, c.b1 * y - c.b2 * (a1z + a2z), c.b1 * z + c.b2 * (a1y + a2y))
    moment1 = (c.a2 * (a1x - a2x), c.b2 * z + c.b3 * (2 * a1y + a2y), -c.b2 * y + c.b3 * (2 * a1z + a2z))
    moment2 = (c.a2 * (a2x - a1x), c.b2 * z + c.b3 * (a1y + 2 * a2y), -c.b2 * y + c.b3 * (a1z + 2 * a2z))
    return np.array((force1, moment1, moment2)).transpose(1, 0, 2)


def _damping_loads(b: _BondFrames, state: BeamState, c: BeamConstants) -> np.ndarray:
    """(3, 3, M) bond-local damping (Force1, Moment1, Moment2) from finite differences of the deformations.

    The rates are (now - last damped step) / dt, so a changing rest length is damped too.
    """
    vx, vy, vz = (b.pos2 - state.last_pos2) / c.dt
    w1x, w1y, w1z = (b.angle1 - state.last_angle1) / c.dt
    w2x, w2y, w2z = (b.angle2 - state.last_angle2) / c.dt
    force1 = (
        c.damp_axial * vx,
        c.damp_shear * vy - c.damp_coupling * (w1z + w2z),
        c.damp_shear * vz + c.damp_coupling * (w1y + w2y),
    )
    moment1 = (
        -c.damp_torsion * (w2x - w1x),
        0.5 * c.damp_coupling * vz + c.damp_bending * (2 * w1y + w2y),
        -0.5 * c.damp_coupling * vy + c.damp_bending * (2 * w1z + w2z),
    )
    moment2 = (
        c.damp_torsion * (w2x - w1x),
        0.5 * c.damp_coupling * vz + c.damp_bending * (w1y + 2 * w2y),
        -0.5 * c.damp_coupling * vy + c.damp_bending * (w1z + 2 * w2z),
    )
    return np.array((force1, moment1, moment2)).transpose(1, 0, 2)


def _bond_loads(state: BeamState, batch: _Batch, c: BeamConstants) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Advances the bond modes and damping memory; returns (force (3, N) N, moment (3, N) N m, strain (M,)).

    Damping is skipped, and its memory kept, on a step where a bond's mode flips (as in the original).
    """
    rest = 0.5 * (state.scale[batch.v1] + state.scale[batch.v2])
    p, q1_inv, relative = _relative_pose(state, batch)
    small, flipped = _update_mode(state.small, p, relative, rest)
    bonds = _bond_frames(p, q1_inv, relative, rest, small)
    damped = ~flipped
    loads = _elastic_loads(bonds, c) + np.where(damped, _damping_loads(bonds, state, c), 0.0)
    state.small = small
    state.last_pos2 = np.where(damped, bonds.pos2, state.last_pos2)
    state.last_angle1 = np.where(damped, bonds.angle1, state.last_angle1)
    state.last_angle2 = np.where(damped, bonds.angle2, state.last_angle2)
    local = quat.rotate(quat.conj(bonds.frame)[:, None, :], loads)  # bond-local axes, world-aligned
    force = batch.sum_at_voxels(local[:, 0], -local[:, 0])
    moment = -batch.sum_at_voxels(local[:, 1], local[:, 2])
    return force, moment, bonds.pos2[0] / c.voxel_size


def _contact_range2(voxel_size: float) -> float:
    """m^2: a contact list holds only pairs closer than this squared distance (3 L: horizon times 1.5 L)."""
    return (CONTACT_HORIZON * 1.5 * voxel_size) ** 2


class _Contacts:
    """Voxel-voxel contact lists of each robot, rebuilt by the original's collision-horizon rule (spec 3a step 2).

    A robot's list holds its candidate pairs (surface voxels more than three bonds apart) closer than
    3 L and than twice the first voxel's scale (the original uses voxel i's scale twice). It is rebuilt on the
    first step and whenever the robot's fastest voxel has moved (horizon - 1) / 2 voxel lengths since the last build.
    """

    def __init__(self, batch: _Batch, c: BeamConstants):
        self._batch, self._c = batch, c
        self._moved = np.full(batch.n_robots, np.inf)  # forces a build on the first step
        self._lists = [(np.zeros(0, dtype=np.int64),) * 2 for _ in range(batch.n_robots)]
        self.i = self.j = np.zeros(0, dtype=np.int64)
        self._scatter = np.zeros((3, 0), dtype=np.int64)

    def update(self, state: BeamState, max_speed: np.ndarray) -> None:
        """Adds this step's travel (max_speed (B,) m/s times dt) and rebuilds the lists that are due."""
        self._moved += max_speed * self._c.dt / self._c.voxel_size
        due = np.flatnonzero(self._moved > 0.5 * (CONTACT_HORIZON - 1.0))
        if len(due) == 0:
            return
        lat, n, size = self._batch.bonds, self._batch.bonds.n_voxels, self._c.voxel_size
        first = due[:, None] * n + lat.pair_i[None, :]
        second = due[:, None] * n + lat.pair_j[None, :]
        gap = state.position[:, second] - state.position[:, first]
        distance2 = gap[0] ** 2 + gap[1] ** 2 + gap[2] ** 2
        reach = CONTACT_HORIZON * state.scale[first]
        near = (distance2 < _contact_range2(size)) & (distance2 < reach * reach)
        for row, robot in enumerate(due):
            self._lists[robot] = (first[row, near[row]], second[row, near[row]])
        self._moved[due] = 0.0
        self.i = np.concatenate([pair[0] for pair in self._lists])
        self.j = np.concatenate([pair[1] for pair in self._lists])
        self._scatter = np.concatenate((self.i, self.j))[None, :] + (np.arange(3) * self._batch.n_voxels)[:, None]

    def overlap(self, state: BeamState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(gap (3, P) from voxel i to j, m; its length (P,), m; overlap (P,), m) of the listed pairs' spheres."""
        gap = state.position[:, self.j] - state.position[:, self.i]
        distance = quat.norm(gap)
        reach = 0.5 * CONTACT_DIAMETER * (state.scale[self.i] + state.scale[self.j])
        return gap, distance, reach - distance

    def forces(self, state: BeamState) -> np.ndarray:
        """(3, N) repulsive contact forces a1 * overlap along the centre line, N (no damping, no friction)."""
        n = self._batch.n_voxels
        if len(self.i) == 0:
            return np.zeros((3, n))
        gap, distance, overlap = self.overlap(state)
        touching = overlap > 0.0
        on_j = gap * np.where(touching, self._c.contact_stiffness * overlap / np.where(touching, distance, 1.0), 0.0)
        weights = np.concatenate((-on_j, on_j), axis=1).ravel()
        return np.bincount(self._scatter.ravel(), weights, minlength=3 * n).reshape(3, n)


def _add_floor(force: np.ndarray, state: BeamState, c: BeamConstants) -> None:
    """Adds the floor's normal, damping and friction forces to force (3, N) in place (reference-spec 3a, Floor).

    Friction looks at the lateral force before the floor term: a voxel at rest stays put (lateral force zeroed)
    unless that force exceeds mu_s N; a sliding voxel feels mu_d N against its motion, or stops dead (lateral
    momentum and force zeroed) if that would reverse it within the step.
    """
    velocity = state.momentum / c.mass
    penetration = 0.5 * state.scale - state.position[2]
    touching = penetration > 0.0
    normal = np.where(touching, c.floor_stiffness * penetration, 0.0)
    lateral_speed = np.hypot(velocity[0], velocity[1])
    lateral_force = np.hypot(force[0], force[1])
    at_rest = (velocity[0] == 0.0) & (velocity[1] == 0.0)
    held = touching & at_rest & (lateral_force < c.friction_static * normal)
    sliding = touching & ~at_rest
    slows = sliding & (c.friction_dynamic * normal * c.dt < c.mass * lateral_speed)
    stops = sliding & ~slows
    friction = np.where(slows, c.friction_dynamic * normal / np.where(slows, lateral_speed, 1.0), 0.0)
    force[2] += np.where(touching, normal - c.floor_damping * velocity[2], 0.0)
    force[:2] -= friction * velocity[:2]
    force[:2] = np.where(held | stops, 0.0, force[:2])
    state.momentum[:2] = np.where(stops, 0.0, state.momentum[:2])


def _integrate(state: BeamState, force: np.ndarray, moment: np.ndarray, c: BeamConstants) -> None:
    """One symplectic Euler step of every voxel (reference-spec 3a step d), in place."""
    state.momentum += force * c.dt
    state.position += state.momentum * (c.dt / c.mass)
    state.angular_momentum += moment * c.dt
    state.angular_momentum *= c.angular_decay
    spin = np.concatenate((np.zeros((1, state.scale.size)), state.angular_momentum / c.inertia))
    q = state.orientation + (0.5 * c.dt) * quat.mul(spin, state.orientation)
    q /= np.sqrt(np.sum(q * q, axis=0))
    state.orientation = np.where(q[0] >= 1.0, np.array([[1.0], [0.0], [0.0], [0.0]]), q)


def _hold_fixed(state: BeamState, fixed: np.ndarray, nominal: np.ndarray) -> None:
    """Puts the fixed voxels ((N,) bool) back at their nominal pose, at rest."""
    state.position[:, fixed] = nominal[:, fixed]
    state.momentum[:, fixed] = 0.0
    state.angular_momentum[:, fixed] = 0.0
    state.orientation[:, fixed] = np.array([[1.0], [0.0], [0.0], [0.0]])


def _energy(state: BeamState, batch: _Batch, contacts: _Contacts, c: BeamConstants) -> np.ndarray:
    """(B,) total mechanical energy of each robot: kinetic, gravity, floor, beams and contacts, J.

    The beams' strain energy is the quadratic form of the beam equations in the bonds' current modes.
    """
    kinetic = 0.5 * np.sum(state.momentum**2, axis=0) / c.mass
    kinetic += 0.5 * np.sum(state.angular_momentum**2, axis=0) / c.inertia
    penetration = np.maximum(0.0, 0.5 * state.scale - state.position[2])
    voxel = kinetic + c.mass * c.gravity * state.position[2] + 0.5 * c.floor_stiffness * penetration**2
    rest = 0.5 * (state.scale[batch.v1] + state.scale[batch.v2])
    bonds = _bond_frames(*_relative_pose(state, batch), rest, state.small)
    (x, y, z), (a1x, a1y, a1z), (a2x, a2y, a2z) = bonds.pos2, bonds.angle1, bonds.angle2
    beam = 0.5 * c.axial_stress * x**2 + 0.5 * c.a2 * (a1x - a2x) ** 2
    beam += 0.5 * c.b1 * y**2 - c.b2 * y * (a1z + a2z) + c.b3 * (a1z**2 + a1z * a2z + a2z**2)
    beam += 0.5 * c.b1 * z**2 + c.b2 * z * (a1y + a2y) + c.b3 * (a1y**2 + a1y * a2y + a2y**2)
    total = batch.per_robot(voxel).sum(axis=1) + beam.reshape(batch.n_robots, -1).sum(axis=1)
    if len(contacts.i):
        _, _, overlap = contacts.overlap(state)
        robot = contacts.i // batch.bonds.n_voxels
        total += np.bincount(robot, 0.5 * c.contact_stiffness * np.maximum(0.0, overlap) ** 2, batch.n_robots)
    return total


@dataclass(frozen=True)
class BeamTrajectory(Trajectory):
    """States of a batch of robots recorded during one beam simulation: a Trajectory (time, positions, scales;
    the renderer draws it like MuJoCo's) with more.

    Attributes:
      time: (T,) s.
      positions: (B, T, n_voxels, 3) voxel centres, m; None unless asked for.
      scales: (B, T, n_voxels) voxel edge lengths in force at each recorded state, m; None with positions.
      steps: (T,) int indices k of the recorded states; state k is at time k * dt.
      com: (B, T, 3) centres of mass (mean voxel positions; voxels have equal masses), m.
      energy: (B, T) total mechanical energy, J; None unless asked for.
      diverged: (B,) bool, robots whose simulation blew up (their later states are meaningless).
      reasons: (B,) why each diverged robot diverged ("" otherwise).
    """

    steps: np.ndarray
    com: np.ndarray
    energy: np.ndarray | None
    diverged: np.ndarray
    reasons: tuple[str, ...]


def _run(
    structure: Structure,
    rest_size: np.ndarray,
    phase: np.ndarray,
    physics: Physics,
    record_steps: np.ndarray,
    *,
    fixed: np.ndarray | None = None,
    positions: bool = False,
    energy: bool = False,
) -> BeamTrajectory:
    """Simulates B robots of one structure up to state record_steps[-1], recording the listed states.

    Args:
      rest_size, phase: (B, n_voxels) resting sizes (m) and phase offsets (cycles).
      record_steps: (T,) increasing state indices to record.
      fixed: (n_voxels,) bool, voxels held at their nominal pose (all six degrees of freedom), or None.
      positions, energy: also record voxel positions and scales / total energy.
    """
    c = BeamConstants.from_physics(physics)
    n_robots = len(rest_size)
    batch = _Batch.build(structure, n_robots, c.voxel_size)
    state = BeamState.at_rest(batch, c.voxel_size)
    schedule = ScaleSchedule(rest_size.ravel(), phase.ravel(), physics)
    contacts = _Contacts(batch, c)
    held = None if fixed is None else np.tile(np.asarray(fixed, dtype=bool), n_robots)
    max_speed = np.zeros(n_robots)
    reasons = [""] * n_robots
    com, voxels, scales, energies = [], [], [], []
    recorded, last = set(record_steps.tolist()), int(record_steps[-1])
    for k in range(last + 1):
        if k in recorded:
            com.append(batch.per_robot(state.position.T).mean(axis=1))
            if positions:
                voxels.append(batch.per_robot(state.position.T).copy())
                scales.append(batch.per_robot(state.scale).copy())
            if energy:
                energies.append(_energy(state, batch, contacts, c))
        if k == last:
            break
        max_speed = _step(state, batch, contacts, schedule, c, k, max_speed, reasons, held)
    return _trajectory(record_steps, c.dt, com, voxels if positions else None, scales, energies if energy else None,
                       reasons)


def _trajectory(
    record_steps: np.ndarray,
    dt: float,
    com: list[np.ndarray],
    voxels: list[np.ndarray] | None,
    scales: list[np.ndarray],
    energies: list[np.ndarray] | None,
    reasons: list[str],
) -> BeamTrajectory:
    """The BeamTrajectory of a run's records, one list entry per recorded state (T of them).

    Args:
      com: (B, 3) centres of mass, m; voxels: (B, n_voxels, 3) positions, m, with scales (B, n_voxels) m, or None;
        energies: (B,) J, or None.
      reasons: (B,) divergence reasons; robots whose recorded centre of mass is not finite are marked too.
    """
    com = np.stack(com, axis=1)
    reasons = list(reasons)
    for robot in np.flatnonzero(~np.isfinite(com).all(axis=(1, 2))):
        reasons[robot] = reasons[robot] or "non-finite state"
    return BeamTrajectory(
        steps=np.asarray(record_steps),
        time=np.asarray(record_steps) * dt,
        com=com,
        positions=None if voxels is None else np.stack(voxels, axis=1),
        scales=None if voxels is None else np.stack(scales, axis=1),
        energy=None if energies is None else np.stack(energies, axis=1),
        diverged=np.array([bool(r) for r in reasons]),
        reasons=tuple(reasons),
    )


def _step(
    state: BeamState,
    batch: _Batch,
    contacts: _Contacts,
    schedule: ScaleSchedule,
    c: BeamConstants,
    k: int,
    max_speed: np.ndarray,
    reasons: list[str],
    held: np.ndarray | None,
) -> np.ndarray:
    """Advances state (in place) from state k to state k + 1; returns the (B,) fastest voxel speed of each robot, m/s.

    Args:
      contacts, schedule: the run's contact lists and scale schedule, advanced too.
      max_speed: (B,) the previous step's return value (zeros before the first step).
      reasons: (B,) divergence reasons so far, filled in for robots that diverge now.
      held: (N,) bool, voxels held at their nominal pose, or None.
    """
    contacts.update(state, max_speed)
    bond_force, moment, strain = _bond_loads(state, batch, c)
    _check_divergence(strain.reshape(batch.n_robots, -1), k * c.dt, c.divergence_strain, reasons)
    gravity = np.array([0.0, 0.0, -c.mass * c.gravity])[:, None]
    force = bond_force + contacts.forces(state) - c.drag * state.momentum / c.mass + gravity
    _add_floor(force, state, c)
    _integrate(state, force, moment, c)
    if held is not None:
        _hold_fixed(state, held, batch.nominal)
    state.scale = schedule(k * c.dt)
    speed2 = batch.per_robot(np.sum(state.momentum**2, axis=0)).max(axis=1)
    return np.sqrt(speed2) / c.mass


def _check_divergence(strain: np.ndarray, t: float, limit: float, reasons: list[str]) -> None:
    """Marks robots with a bond strain above limit, or a non-finite one ((B, n_bonds) strain), as diverged."""
    if strain.shape[1] == 0:
        return
    worst = strain.max(axis=1)
    for robot in np.flatnonzero(~(worst <= limit)):
        if not reasons[robot]:
            reasons[robot] = divergence_reason(worst[robot], t, limit)


def divergence_reason(worst: float, t: float, limit: float) -> str:
    """Why a robot diverged: its worst bond strain worst (or nan) passed limit at time t, s."""
    return f"bond strain {worst:.3g} exceeds {limit:g} at t = {t:.4f} s"


def _stack_robots(robots: Sequence[Robot]) -> tuple[Structure, np.ndarray, np.ndarray]:
    """(structure, rest_size (B, n) m, phase (B, n) cycles) of robots that share one structure."""
    if len(robots) == 0:
        raise ValueError("robots must not be empty")
    structure = robots[0].structure
    for robot in robots[1:]:
        if robot.structure != structure:
            raise ValueError(
                f"all robots must share one structure, got {structure.name!r} and {robot.structure.name!r}"
            )
    return structure, np.stack([r.rest_size for r in robots]), np.stack([r.phase for r in robots])


def _runner(fast: bool):
    """beam_fast.run (the compiled model) if fast and numba imports, else _run (numpy)."""
    if fast:
        from mjshift.simulate import beam_fast

        if beam_fast.AVAILABLE:
            return beam_fast.run
        _say_no_numba()
    return _run


@functools.cache
def _say_no_numba() -> None:
    print("mjshift: numba not installed; the reference beam model runs in numpy (slower)", file=sys.stderr)


def simulate(
    robots: Sequence[Robot],
    physics: Physics,
    *,
    record_every: int = 100,
    fixed: np.ndarray | None = None,
    positions: bool = True,
    energy: bool = False,
    fast: bool = True,
) -> BeamTrajectory:
    """Simulates robots of one structure for physics.duration and records every record_every-th state.

    The recorded states are k = 0, record_every, 2 record_every, ... and always the last one, the first state after
    physics.duration (the state whose centre of mass the fitness uses).

    Args:
      robots: B robots with the same structure.
      physics: the configuration; its beam.dt_frac sets the timestep.
      record_every: steps between recorded states (>= 1).
      fixed: (n_voxels,) bool, voxels clamped at their initial pose (e.g. a cantilever's root), or None.
      positions: record the voxel positions (B, T, n_voxels, 3) and scales (B, T, n_voxels).
      energy: record the total mechanical energy (B, T) (the numpy model does; the compiled one cannot).
      fast: run the compiled model (mjshift.simulate.beam_fast) where numba imports and energy is not asked for;
        False runs this module's numpy model. Both give the same states to about 1e-15 relative.

    Raises:
      ValueError: if the robots do not share a structure, or record_every or fixed are malformed.
    """
    structure, rest_size, phase = _stack_robots(robots)
    if record_every < 1:
        raise ValueError(f"record_every must be >= 1, got {record_every}")
    if fixed is not None and np.shape(fixed) != (structure.n_voxels,):
        raise ValueError(f"fixed must have shape ({structure.n_voxels},), got {np.shape(fixed)}")
    last = steps_after(physics.duration, physics.beam_timestep)
    steps = np.unique(np.append(np.arange(0, last, record_every), last))
    with np.errstate(all="ignore"):
        run = _runner(fast and not energy)
        return run(structure, rest_size, phase, physics, steps, fixed=fixed, positions=positions, energy=energy)


def evaluate(
    robots: Sequence[Robot], physics: Physics, *, batch_size: int = 50, fast: bool = True
) -> list[Outcome]:
    """The displacement of each robot (reference-spec section 5), in input order.

    Robots are grouped by structure and simulated batch_size at a time; the result of a robot does not depend on
    the others. The displacement is |CM(end) - CM(start)| / L between the first states after
    Actuation.start_time and after physics.duration; a diverged robot gets Outcome.failed. With fast (the
    default) the robots run in the compiled model (mjshift.simulate.beam_fast) where numba imports; fast=False runs
    this module's numpy model.
    """
    if batch_size < 1:
        raise ValueError(f"batch_size must be >= 1, got {batch_size}")
    start, end = measurement_window(physics.actuation.start_time, physics.duration, physics.beam_timestep)
    groups: dict[Structure, list[int]] = {}
    for index, robot in enumerate(robots):
        groups.setdefault(robot.structure, []).append(index)
    outcomes: list[Outcome | None] = [None] * len(robots)
    run_batch = _runner(fast)
    for indices in groups.values():
        for first in range(0, len(indices), batch_size):
            chunk = indices[first : first + batch_size]
            structure, rest_size, phase = _stack_robots([robots[i] for i in chunk])
            with np.errstate(all="ignore"):
                run = run_batch(structure, rest_size, phase, physics, np.array([start, end]))
            for row, index in enumerate(chunk):
                outcomes[index] = _outcome(run, row, physics.voxel_size)
    return outcomes


def _outcome(run: BeamTrajectory, row: int, voxel_size: float) -> Outcome:
    """The Outcome of robot row of a run that recorded exactly the start and end states."""
    if run.diverged[row]:
        return Outcome.failed(run.reasons[row])
    com_start, com_end = run.com[row]
    return Outcome(
        displacement=displacement(com_start, com_end, voxel_size),
        com_start=tuple(float(v) for v in com_start),
        com_end=tuple(float(v) for v in com_end),
    )

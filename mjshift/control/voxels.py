"""The pieces the control task shares with the batched evaluator (mjshift.simulate.mujoco), in one place.

The evaluator compiles ``build_spec(structure, physics)`` at nominal sizes (``compiled``) and, before every physics
step, writes the voxel scales into the model: the spring rest lengths ``lattice.rest_lengths(scale)``, the floor
sphere radii ``0.5 scale`` (and their bounding radii with ``floor_bounds``), the collision hull radii with
``self_collision``, and each floor contact's friction coefficient with ``friction_dynamic``: the evaluator's own
``ScaleWriter``, which the task uses on its one model (``ScaleWriter.for_model``). ``CommandSchedule`` is the
evaluator's ``ScaleSchedule`` (same growth ramp and clamps) with the sinusoid replaced by a per-voxel drive command.
The divergence rule and the centre of mass are the evaluator's too: mjshift.simulate.divergence.
"""

from __future__ import annotations

import copy

import mujoco
import numpy as np

from mjshift.actuation import ScaleSchedule, drive_on, growth_fraction
from mjshift.mjcf import drive_amplitudes
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate import divergence
from mjshift.simulate.divergence import centre_of_mass  # noqa: F401 - its old home; divergence owns it
from mjshift.simulate.mujoco import compiled
from mjshift.structure import Structure
from mjshift.structure.springs import Springs


def model_copy(structure: Structure, physics: Physics) -> tuple[mujoco.MjModel, Springs]:
    """A private copy of the evaluator's compiled model (nominal sizes) and its spring lattice.

    The evaluator's model is cached and shared, and the control task writes into its model every step, so the
    task gets a copy: the same arrays, bit for bit. (``spec.to_xml()`` rounds floats to about six digits, so
    ``Physics.from_xml_string(build_spec(...).to_xml())`` would be a model differing by up to 3e-6 relative.)
    """
    model, lattice = compiled(structure, physics)
    return copy.copy(model), lattice


class CommandSchedule(ScaleSchedule):
    """The evaluator's ScaleSchedule, its sinusoid u_i(t) / A replaced by a drive command held in ``command``.

    scale_i(t) = b_i(t) + xi_i A command_i once the drive is on (t >= start_time), else b_i(t), with the same
    growth ramp b_i(t) and the same stateful clamps (ScaleSchedule.__call__). With
    command_i = sin(2 pi (f t + phi_i)) it is ScaleSchedule up to rounding (the evaluator sums the angle-sum terms
    A xi_i cos(2 pi phi_i) sin(2 pi f t) + A xi_i sin(2 pi phi_i) cos(2 pi f t); this multiplies A xi_i by one sine).

    Args:
      robot: supplies the rest sizes b_i (its phases are not used).
      physics: supplies L and the Actuation settings.
    """

    def __init__(self, robot: Robot, physics: Physics):
        super().__init__(robot.rest_size, np.zeros(robot.n_voxels), physics)
        self.amplitude = drive_amplitudes(robot.structure, physics, robot)
        """(n_voxels,) xi_i A: each voxel's size change at command 1, m."""
        self.command = np.zeros(robot.n_voxels)
        """(n_voxels,) drive commands in [-1, 1], dimensionless; read from the drive start on."""
        self._growth = self._rest - self._size
        self._drive = np.empty(robot.n_voxels)
        self._fraction, self._grown = None, None  # the latest growth fraction and its grown sizes b_i(t), m

    def target(self, t: float) -> np.ndarray:
        fraction = growth_fraction(t, self._act.growth_time)
        if fraction != self._fraction:  # size + g (rest - size), as ScaleSchedule; constant once grown
            self._grown = fraction * self._growth
            np.add(self._grown, self._size, out=self._grown)
            self._fraction = fraction
        if not drive_on(t, self._act.start_time):
            return self._grown.copy()
        np.multiply(self.amplitude, self.command, out=self._drive)
        return self._grown + self._drive

    def __call__(self, t: float) -> np.ndarray:
        """ScaleSchedule.__call__: advances to time t, s, and returns the clamped scales, m (a new array)."""
        new = self.target(t)
        if new.min() >= self._low and new.max() <= self._high:  # no clamp can hold a voxel: ScaleSchedule's new
            self._last = new
            return new
        return super().__call__(t)

    def current(self) -> np.ndarray:
        """The scales of the latest call (L after reset), m: ``last`` without the read-only view; do not write."""
        return self._last


def voxel_positions(model: mujoco.MjModel, qpos: np.ndarray) -> np.ndarray:
    """(n_voxels, 3) voxel centres, m: the nominal centres plus the slide displacements, as the evaluator."""
    return model.body_pos[1:] + qpos.reshape(-1, 3)


def max_strain(positions: np.ndarray, lattice: Springs, rest: np.ndarray) -> float:
    """The largest |length / rest - 1| over the springs (0 without springs; nan for non-finite positions) of
    (n_voxels, 3) positions, m, and (n_springs,) rest lengths, m. Deprecated: use
    mjshift.simulate.divergence.spring_strain, which this calls on a batch of one."""
    return float(divergence.spring_strain(positions[None], lattice.pairs, np.asarray(rest)[None])[0])

"""The damaged, shapeshifting voxel robot as a dm-control task: ``VoxelPhysics`` steps it, ``WalkTask`` scores it.

A ``dm_control.suite.base.Task`` (not composer): the model is the evaluator's compiled MjModel, which composer's
MJCF element tree (``mjcf.Physics.from_mjcf_model``) would rebuild from XML and round; and the body has no
entities to compose, only one robot on a floor.

Timing (the evaluator's, mjshift.simulate.mujoco): the state after k physics steps is at t_k = k dt. A physics step
first writes the scales in force (spring rest lengths, sphere radii), then runs ``mj_step``, then computes the next
scales from its start time t_k and the held drive command (growth ramp, drive, clamps: ``CommandSchedule``). So an
action given at t_j (control step j) first moves the voxels in the physics step after t_j: one physics step of
latency, as in the evaluator, where the forces of step k use the scales of time t_(k-1). The first step uses the
nominal size L. Actions before the drive starts (Actuation.start_time) are ignored: the body only grows.

Action: (n_voxels,) drive commands in [-1, 1], dimensionless, held for the control step: voxel i's edge is
b_i(t) + xi_i A action_i, m (b_i(t): the growth ramp to its rest size, A = Actuation.amplitude, xi_i = min(1, b_i / L)),
clamped as ScaleSchedule clamps. ``paper_policy`` gives action_i = sin(2 pi (f t_j + phi_i)), the evaluator's drive.

Observations (float64): ``com_position`` (3,) m; ``com_velocity`` (3,) m/s; ``voxel_positions`` (n, 3) m, relative
to the centre of mass; ``voxel_velocities`` (n, 3) m/s; ``floor_contact`` (n,) 1.0 where the voxel's floor sphere
had a contact in the latest physics step, else 0.0; ``phase_clock`` (2,) (sin, cos) of 2 pi f t, t = k dt.

Reward: by default the paper's fitness, paid as it grows. The fitness (the evaluator's Outcome.displacement) is the
straight-line distance of the centre of mass from where it stood at the evaluator's start state (the first state
after the drive starts), |com - com_start| / L in voxel lengths (cm), in any direction, vertical motion included.
Each control step's reward is how much that distance grew in the step (negative where the body comes back towards
its start); 0 before the start state. The episode ends at the first control step at or after the evaluator's end
state (fitness.measurement_window), so the return (the sum of the rewards) telescopes to the distance at the last
state: at one physics step per action, the evaluator's fitness of the robot, to rounding (measured: 2e-15
relative; never a sign apart). ``task.displacement()`` is that fitness at the current state, computed as
the evaluator does.

With a ``direction`` (a (3,) vector, normalised) the reward is instead the centre of mass's advance along it in the
step, cm, from the same start state: the return is then (com_end - com_start) . direction / L, signed (the
x-wave on the legless body returns -11.25 cm with direction +x: it walks towards -x, 11.25 cm from its start).

Divergence (the evaluator's rule and reasons, mjshift.simulate.divergence: a MuJoCo warning or error, checked after
every physics step; a non-finite state, after every control step; a spring strain above
MujocoPhysics.divergence_strain, at the states the evaluator checks: every CHECK_EVERY physics steps and the start
and end states, or the first control step reaching one) ends the episode with discount 0, reward 0 and the last
finite observation, and sets ``task.diverged`` and ``task.reason``. MuJoCo's own warning is
counted (mjshift.simulate.mujoco.quiet_warnings), not printed: ``task.reason`` names it.
"""

from __future__ import annotations

import collections
import math
from pathlib import Path

from dm_control.mujoco import Physics as MujocoPhysics
from dm_control.mujoco import wrapper
from dm_control.suite import base
from dm_env import specs
import mujoco
import numpy as np

from mjshift.control.voxels import CommandSchedule, model_copy
from mjshift.errors import MjshiftError
from mjshift.fitness import displacement as fitness_displacement
from mjshift.fitness import measurement_window, steps_after
from mjshift.mjcf import FLOOR, voxel_geoms
from mjshift.physics import MAX_STEPS, PRETRAIN, Physics
from mjshift.robot import Robot, RobotError
from mjshift.simulate import divergence
from mjshift.simulate.divergence import centre_of_mass
from mjshift.simulate.mujoco import ScaleWriter, quiet_warnings, warning_reason
from mjshift.structure import BODIES, DAMAGES, GRID_SHAPE, QUADRUPED, BodyError, Structure, StructureError, load_body
from mjshift.structure.bodies import BODY_SUFFIXES

OBSERVATIONS = ("com_position", "com_velocity", "voxel_positions", "voxel_velocities", "floor_contact", "phase_clock")
"""The observation names, in the order of the observation dict."""


class ControlError(MjshiftError, ValueError):
    """A bad argument of the control environment: an action, a body name, a size, a setting."""


def body_structure(body) -> Structure:
    """A Structure from a built-in body's name (mjshift.structure.BODIES: "quadruped", "hexapod", "worm"), a key of
    DAMAGES (the damaged quadruped), the path of a body file (.vxa, .vxc, .npz: mjshift.structure.load_body), a
    Structure, or a GRID_SHAPE bool mask of cells cut from the quadruped."""
    if isinstance(body, Structure):
        return body
    if isinstance(body, str):
        if body in DAMAGES:
            return DAMAGES[body]
        if body in BODIES or Path(body).suffix.lower() in BODY_SUFFIXES:
            try:
                return load_body(body)
            except BodyError as error:
                raise ControlError(str(error)) from None
        raise ControlError(f"unknown body {body!r}; choose one of {', '.join(BODIES)}, a damaged quadruped "
                           f"({', '.join(DAMAGES)}), or a body file ({', '.join(BODY_SUFFIXES)})")
    mask = np.asarray(body)
    if mask.shape != GRID_SHAPE or mask.dtype != bool:
        raise ControlError(f"a damage mask must be a bool {GRID_SHAPE} array of cells to cut, got {mask.dtype} "
                           f"{mask.shape}")
    try:
        return QUADRUPED.with_cells_removed(mask, name="custom_damage")
    except StructureError as error:
        raise ControlError(f"damage mask: {error}") from None


def checked_robot(structure: Structure, rest_size) -> Robot:
    """Robot(structure, rest_size) with its RobotError as a ControlError (None: 1 cm everywhere)."""
    try:
        return Robot(structure, rest_size)
    except RobotError as error:
        raise ControlError(str(error)) from None


class VoxelPhysics(MujocoPhysics):
    """dm-control Physics of one voxel robot whose ``step`` runs the evaluator's per-step actuation.

    Build with ``VoxelPhysics.build(robot, physics)``. State beyond MjData: ``steps`` (physics steps since reset),
    ``com_start`` ((3,) m, the CM at the evaluator's start state, nan before), ``failure`` ("" or why a MuJoCo
    warning or error stopped it).
    """

    @classmethod
    def build(cls, robot: Robot, physics: Physics) -> VoxelPhysics:
        model, lattice = model_copy(robot.structure, physics)
        instance = cls.from_model(wrapper.MjModel(model))
        instance.rebuild(robot, physics, model=(model, lattice))
        return instance

    def rebuild(self, robot: Robot, physics: Physics, model=None) -> None:
        """Switches to another robot; a new structure or physics compiles a new model (rendering contexts too)."""
        same = getattr(self, "robot", None) is not None and robot.structure == self.robot.structure \
            and physics == self.config
        if not same:
            if model is None:
                model = model_copy(robot.structure, physics)
                self._reload_from_model(wrapper.MjModel(model[0]))
            self.lattice = model[1]
        self.robot, self.config = robot, physics
        self.writer = ScaleWriter.for_model(self.model.ptr, self.lattice, physics)
        self.schedule = CommandSchedule(robot, physics)
        self.start_step = steps_after(physics.actuation.start_time, self.model.opt.timestep)
        spheres = voxel_geoms(physics)[0]
        self.floor = self.model.name2id(FLOOR, "geom")
        self.sphere_voxel = np.full(self.model.ngeom, -1)
        self.sphere_voxel[np.arange(self.model.ngeom)[spheres]] = np.arange(robot.n_voxels)
        # floor_contact's lookup: a contact's second geom -> its voxel if it is a floor sphere, else n_voxels. The
        # model's only contacts are its explicit pairs (every geom has contype = conaffinity = 0): (floor, sphere)
        # and (hull, hull), so a floor sphere as a contact's second geom is a floor contact.
        self._sphere_slot = np.where(self.sphere_voxel >= 0, self.sphere_voxel, robot.n_voxels)
        self._bound = None  # the MjData whose field views _bind holds
        self._n, self._dt = robot.n_voxels, self.model.opt.timestep
        self.reset_drive()

    def reset_drive(self) -> None:
        self.schedule.reset()
        self.schedule.command[:] = 0.0
        self.steps = 0
        self.com_start = np.full(3, np.nan)
        self.failure = ""

    def reset(self, keyframe_id=None):
        if hasattr(self, "schedule"):
            self.reset_drive()
        super().reset(keyframe_id)

    def _bind(self, data) -> None:
        """Views of the MjData fields read every step (dm-control may swap MjData: reload, copy)."""
        self._bound = data
        self._origin = self.model.ptr.body_pos[1:]
        self._qpos3 = data.qpos.reshape(-1, 3)
        self._qvel = data.qvel
        self._qvel3 = self._qvel.reshape(-1, 3)
        self._qvel_row = self._qvel[None]  # (1, 3 n_voxels): the writer's batch of one
        self._warnings = data.warning.number

    def positions(self) -> np.ndarray:
        """(n_voxels, 3) voxel centres, m."""
        data = self.data.ptr
        if data is not self._bound:
            self._bind(data)
        return self._origin + self._qpos3

    def state(self, out: np.ndarray) -> np.ndarray:
        """``out``, (n_voxels, 6): each voxel's centre, m (positions), then its velocity, m/s."""
        data = self.data.ptr
        if data is not self._bound:
            self._bind(data)
        np.add(self._origin, self._qpos3, out=out[:, :3])
        np.copyto(out[:, 3:], self._qvel3)
        return out

    def command_time(self) -> float:
        """t = steps x dt, s: the evaluator's time of the current state (MjData.time accumulates dt instead)."""
        return self.steps * self._dt

    def step(self, nstep: int = 1) -> None:
        """Advances nstep physics steps of the drive (module docstring); stops early after a warning or error."""
        model, data = self.model.ptr, self.data.ptr
        if data is not self._bound:
            self._bind(data)
        dt = model.opt.timestep
        write, schedule, qvel, warnings = self.writer.write, self.schedule, self._qvel_row, self._warnings
        with quiet_warnings():  # counted, not printed: a warning is reported as task.reason
            for _ in range(nstep):
                if self.failure:
                    return
                write(schedule.current()[None], qvel)
                try:
                    mujoco.mj_step(model, data)
                except Exception as error:  # MuJoCo's mjError, raised as a Python exception
                    self.failure = divergence.error_reason(error)
                    return
                if np.count_nonzero(warnings):
                    self.failure = warning_reason(warnings)
                    return
                schedule(self.steps * dt)
                self.steps += 1
                if self.steps == self.start_step:
                    self.com_start = centre_of_mass(self.positions())

    def floor_contact(self) -> np.ndarray:
        """(n_voxels,) 1.0 where the voxel's floor sphere had a floor contact in the latest step, else 0.0."""
        n = self._n
        contact = np.zeros(n + 1)  # the last entry collects the contacts that are not (floor, sphere)
        data = self._bound
        if data.ncon:
            contact[self._sphere_slot[data.contact.geom2]] = 1.0  # (ncon,) a sphere (after the floor) or a hull
        return contact[:n]


def _unit(direction) -> np.ndarray:
    """direction as a (3,) unit vector; ControlError for another shape, a zero or a non-finite vector."""
    try:
        vector = np.asarray(direction, dtype=float)
    except (TypeError, ValueError):
        raise ControlError(f"direction must be None or a non-zero finite (3,) vector, got {direction!r}") from None
    norm = np.linalg.norm(vector) if vector.shape == (3,) else float("nan")
    if not (np.isfinite(norm) and norm > 0):
        raise ControlError(f"direction must be None or a non-zero finite (3,) vector, got {vector.tolist()}")
    return vector / norm


def _means(weights: np.ndarray, state: np.ndarray) -> np.ndarray:
    """(6,) the centre of mass, m, and the mean velocity, m/s, of a (n_voxels, 6) VoxelPhysics.state: one
    matrix-vector product with the (n_voxels,) weights 1 / n_voxels (every voxel weighs the same). It rounds
    otherwise than centre_of_mass's row-by-row sum, by about 1e-16 relative: the reward's start state is
    VoxelPhysics.com_start, the evaluator's sum."""
    return weights @ state


class WalkTask(base.Task):
    """Walk away from the start: reward the growth of the paper's fitness (the centre of mass's distance from its
    start state), cm per control step, so that the return is the fitness; or, with a direction, the advance along
    it (module docstring).

    Args:
      robot: structure and rest sizes (its phases are not used: the policy drives).
      physics: the physics configuration (a mjshift.physics.Physics).
      episode_length: simulated time, s; the episode ends at the first control step at or after the evaluator's
        end state for this duration.
      direction: None (the paper's fitness, in any direction), or a (3,) direction of the rewarded motion,
        normalised here (``self.direction``: None or the unit vector).
      observations: the observation names to return, a subset of OBSERVATIONS.
      random: dm-control's random_state (an int seed, a RandomState or None); the start state is deterministic.
    """

    def __init__(self, robot: Robot, physics: Physics = PRETRAIN, episode_length: float | None = None,
                 direction=None, observations=OBSERVATIONS, random=None):
        super().__init__(random=random)
        if not isinstance(physics, Physics):
            raise ControlError(f"physics must be a mjshift.physics.Physics, got {type(physics).__name__}")
        self.config = physics
        self.episode_length = physics.duration if episode_length is None else float(episode_length)
        if not (math.isfinite(self.episode_length) and self.episode_length / physics.mujoco.timestep <= MAX_STEPS):
            raise ControlError(f"episode_length must be a finite time of at most {MAX_STEPS:.0e} steps of "
                               f"{physics.mujoco.timestep:g} s, got {self.episode_length!r}")
        try:
            self.start_step, self.end_step = measurement_window(physics.actuation.start_time, self.episode_length,
                                                                physics.mujoco.timestep)
        except ValueError as error:
            raise ControlError(f"episode_length: {error}") from None
        self.direction = None if direction is None else _unit(direction)
        unknown = [name for name in observations if name not in OBSERVATIONS]
        if unknown or not observations:
            raise ControlError(f"unknown observations {unknown}; choose from {', '.join(OBSERVATIONS)}")
        self.observations = tuple(observations)
        self._clock = 2.0 * math.pi * physics.actuation.frequency  # rad/s: phase_clock's angle is this x t
        self.robot = robot
        self._pending: Robot | None = None
        self._physics: VoxelPhysics | None = None
        self._observation = self._state = self._means = None
        self._buffer: np.ndarray | None = None  # (n_voxels, 6) VoxelPhysics.state's buffer (never handed out)
        self._weights: np.ndarray | None = None  # (n_voxels,) 1 / n_voxels, _means's weights
        self._last_steps = 0
        self.diverged, self.reason, self.last_reward = False, "", 0.0

    # Bodies between episodes -----------------------------------------------------------------------------------
    def damage(self, body) -> None:
        """Switches the body for the next episode: any body of ``body_structure`` (a name, a body file, a Structure,
        a bool GRID_SHAPE mask of cells to cut from the quadruped). Surviving voxels keep their rest sizes (on
        another grid every voxel is at 1 cm). A new structure is a new model, compiled at the next env.reset();
        the action and observation shapes change with the voxel count."""
        structure = body_structure(body)
        current = self._pending or self.robot
        sizes = None  # another grid: every voxel at 1 cm
        if structure.shape == current.structure.shape:
            sizes = structure.from_grid(current.structure.to_grid(current.rest_size, fill=self.config.voxel_size))
        self._pending = checked_robot(structure, sizes)

    def set_rest_size(self, rest_size) -> None:
        """Sets (n_voxels,) rest sizes, m, in [0.25 cm, 2 cm], for the next episode (env.reset()). The evaluator's
        model is compiled at nominal sizes and the schedule grows the body, so this compiles nothing."""
        self._pending = checked_robot((self._pending or self.robot).structure, rest_size)

    # dm-control Task -------------------------------------------------------------------------------------------
    def initialize_episode(self, physics: VoxelPhysics) -> None:
        if self._pending is not None:
            self.robot, self._pending = self._pending, None
        if physics.robot is not self.robot:
            physics.rebuild(self.robot, self.config)
            physics.reset()
        self._physics = physics
        self.diverged, self.reason, self.last_reward = False, "", 0.0
        self._progress = 0.0  # at the latest state counted for reward: |CM - com_start|, or CM . direction, m
        self._last_steps = 0  # physics steps at the end of the previous control step
        self._observation = self._state = self._means = None
        self._buffer = np.empty((self.robot.n_voxels, 6))
        self._weights = np.full(self.robot.n_voxels, 1.0 / self.robot.n_voxels)
        super().initialize_episode(physics)

    def action_spec(self, physics):
        n = self.robot.n_voxels
        return specs.BoundedArray((n,), np.float64, -np.ones(n), np.ones(n), name="drive")

    def observation_spec(self, physics):
        n = self.robot.n_voxels
        shapes = {"com_position": (3,), "com_velocity": (3,), "voxel_positions": (n, 3), "voxel_velocities": (n, 3),
                  "floor_contact": (n,), "phase_clock": (2,)}
        return collections.OrderedDict((name, specs.Array(shapes[name], np.float64, name=name))
                                       for name in self.observations)

    def before_step(self, action, physics: VoxelPhysics) -> None:
        if self._pending is not None:
            raise ControlError("the body or rest sizes changed: call env.reset() before stepping")
        n = physics._n
        try:
            action = np.asarray(action, dtype=float)
        except (TypeError, ValueError):
            raise ControlError(f"action must be a ({n},) float array, got {type(action).__name__}") from None
        if action.shape != (n,):
            raise ControlError(f"action must have shape ({n},), one drive command per voxel, got {action.shape}")
        if np.abs(action).max() <= 1.0:  # finite and in range (a nan or inf fails it): the one check per step
            np.copyto(physics.schedule.command, action)
            return
        bad = ~np.isfinite(action)
        if bad.any():
            raise ControlError(f"action must be finite; voxel {int(np.flatnonzero(bad)[0])} is {action[bad][0]}")
        out = np.abs(action) > 1.0
        if out.any():
            i = int(np.flatnonzero(out)[0])
            raise ControlError(f"action must lie in [-1, 1]; voxel {i} is {float(action[i])!r}")
        physics.schedule.command[:] = action

    def after_step(self, physics: VoxelPhysics) -> None:
        state = physics.state(self._buffer)
        positions = state[:, :3]
        means = _means(self._weights, state)
        reason = physics.failure
        # positions and velocities: finite column sums mean finite entries (a finite state whose sum overflows
        # goes to the full check)
        if not reason and not math.isfinite(sum(means.tolist())) and not divergence.finite(state[None])[0]:
            reason = divergence.reason(divergence.NON_FINITE)
        limit = self.config.mujoco.divergence_strain
        if not reason and self._strain_due(physics.steps) and \
                divergence.spring_strain(positions[None], physics.lattice.pairs, physics.writer.rest)[0] > limit:
            reason = divergence.reason(divergence.STRAIN, limit=limit)
        if reason:
            self.diverged, self.reason, self.last_reward = True, reason, 0.0
            return
        self._state, self._means = state, means
        com = means[:3]
        reward = 0.0
        if physics.steps >= self.start_step:
            if self._last_steps < self.start_step:  # the start state lies in this control step
                self._progress = self._measure(physics.com_start, physics.com_start)
            progress = self._measure(com, physics.com_start)
            reward = (progress - self._progress) / self.config.voxel_size
            self._progress = progress
        self._last_steps = physics.steps
        self.last_reward = reward
        self._observation = None

    def _measure(self, com: np.ndarray, com_start: np.ndarray) -> float:
        """The rewarded quantity at a state, m: the fitness's distance |com - com_start| (the evaluator's norm),
        or the position along direction."""
        if self.direction is None:
            return math.sqrt(sum(x * x for x in (com - com_start).tolist()))
        return float(com @ self.direction)

    def _strain_due(self, steps: int) -> bool:
        """Whether this control step reached a state the evaluator checks strain at (divergence.check_states:
        every CHECK_EVERY steps, the start and the end state)."""
        return divergence.check_due(self._last_steps, steps, self.start_step, self.end_step)

    def get_reward(self, physics) -> float:
        return self.last_reward

    def get_termination(self, physics):
        if self.diverged:
            return 0.0
        if physics.steps >= self.end_step:
            return 1.0
        return None

    def get_observation(self, physics: VoxelPhysics):
        if self.diverged and self._observation is not None:
            return self._observation
        state, means = self._state, self._means
        if state is None:  # reset's observation (after_step gives the others theirs)
            if self._buffer is None or len(self._buffer) != physics._n:
                self._buffer = np.empty((physics._n, 6))
                self._weights = np.full(physics._n, 1.0 / physics._n)
            state = physics.state(self._buffer)
            means = _means(self._weights, state)
        com = means[:3]
        observation = collections.OrderedDict()
        for name in self.observations:  # only the requested ones are computed
            if name == "com_position":
                value = com
            elif name == "com_velocity":
                value = means[3:]
            elif name == "voxel_positions":
                value = state[:, :3] - com
            elif name == "voxel_velocities":
                value = state[:, 3:].copy()
            elif name == "floor_contact":
                value = physics.floor_contact()
            else:  # phase_clock
                angle = self._clock * physics.command_time()
                value = np.array([math.sin(angle), math.cos(angle)])
            observation[name] = value
        self._observation, self._state = observation, None  # reset's observation is finite: the start state
        return observation

    # Measurements ----------------------------------------------------------------------------------------------
    def displacement(self, physics: VoxelPhysics | None = None) -> float:
        """The paper's fitness so far, as the evaluator computes it (Outcome.displacement): |CM now - CM at the
        start state| / L, cm (0 before the start state, nan once diverged). After the last step of an episode it
        is the robot's fitness; with the default reward, the episode's return equals it to rounding."""
        physics = physics or self._physics
        if self.diverged:
            return float("nan")
        if physics.steps < self.start_step:
            return 0.0
        return fitness_displacement(physics.com_start, centre_of_mass(physics.positions()), self.config.voxel_size)

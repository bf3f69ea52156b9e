"""The damaged, shapeshifting voxel robot as a dm_env control task (dm-control's ``rl.control.Environment``).

    env = mjshift.control.load("all_legs", "walk")          # or make(body, rest_size, physics, ...)
    policy = mjshift.control.paper_policy(env, phase)        # the evaluator's open-loop drive
    step, ret = env.reset(), 0.0
    while not step.last():
        step = env.step(policy(step))
        ret += step.reward                                   # the growth of the fitness in the step, cm
    print(ret, env.task.displacement())                      # the return is the fitness: the same number

The model is the evaluator's (mjshift.simulate.mujoco.compiled, copied), and each physics step makes the evaluator's
writes (mjshift.control.voxels), so the paper's controller through the environment, one physics step per action,
reproduces ``evaluate``'s displacement. The reward is paid so that the return is the paper's fitness (the centre of
mass's straight-line distance from its start state, in any direction); ``make(..., direction=(1, 0, 0))`` rewards
the signed advance along +x instead. Units, timing, observations and reward: mjshift.control.task.
"""

from __future__ import annotations

import math
from pathlib import Path

from dm_control.rl import control
import numpy as np

from mjshift.control.task import OBSERVATIONS, ControlError, VoxelPhysics, WalkTask, body_structure, checked_robot
from mjshift.physics import PRETRAIN, Physics
from mjshift.robot import Robot
from mjshift.structure import BODIES as BUILT_IN_BODIES
from mjshift.structure import DAMAGES, Structure
from mjshift.structure.bodies import BODY_SUFFIXES

BODIES = (*BUILT_IN_BODIES, *DAMAGES)
TASKS = tuple((body, "walk") for body in BODIES)
"""Every registered (body, task) pair: the built-in bodies (the quadruped, the hexapod and the worm) and the
nine damage scenarios of the quadruped, each "walk"; ``load`` also takes a body file or a Structure."""

__all__ = ["BODIES", "OBSERVATIONS", "TASKS", "ControlError", "OpenLoopPolicy", "VoxelPhysics", "WalkTask", "load",
           "make", "paper_policy"]


def make(body="quadruped", rest_size=None, physics: Physics = PRETRAIN, episode_length: float | None = None,
         control_timestep: float | None = None, random_state=None, observations=OBSERVATIONS,
         direction=None) -> control.Environment:
    """A walking environment for one robot.

    Args:
      body: a name of BODIES (a built-in body or a damaged quadruped), a body file (.vxa, .vxc or .npz, as
        mjshift.structure.load_body reads it), a Structure, or a bool GRID_SHAPE mask of cells cut from the
        quadruped.
      rest_size: (n_voxels,) rest edge lengths, m, in [0.25 cm, 2 cm]; None: 1 cm.
      physics: a mjshift.physics.Physics (default PRETRAIN).
      episode_length: simulated time, s; default physics.duration.
      control_timestep: s, a whole number of physics steps; default one physics step (physics.mujoco.timestep),
        the only one at which the paper's controller is the evaluator's drive exactly (a longer one holds it).
      random_state: dm-control's task seed (int, RandomState or None).
      observations: names from OBSERVATIONS.
      direction: None: the reward is the growth of the paper's fitness (its distance from the start state, in any
        direction), so the return is ``evaluate``'s displacement; a (3,) vector: the reward is the advance along
        it, and the return signed (mjshift.control.task).
    """
    if not isinstance(physics, Physics):
        raise ControlError(f"physics must be a mjshift.physics.Physics, got {type(physics).__name__}")
    robot = checked_robot(body_structure(body), rest_size)
    dt = physics.mujoco.timestep
    control_timestep = dt if control_timestep is None else float(control_timestep)
    n_sub = round(control_timestep / dt) if math.isfinite(control_timestep) else 0
    if not (n_sub >= 1 and abs(control_timestep / dt - n_sub) < 1e-8):
        raise ControlError(f"control_timestep must be a whole number of physics steps of {dt:g} s, got "
                           f"{control_timestep:g}")
    task = WalkTask(robot, physics, episode_length, direction, observations, random=random_state)
    return control.Environment(VoxelPhysics.build(robot, physics), task, n_sub_steps=n_sub, legacy_step=False)


def load(body, task: str = "walk", **kwargs) -> control.Environment:
    """A registered task (TASKS), as dm_control.suite.load: load("quadruped", "walk"); or the walk task of any
    body: a body file (load("my_robot.vxa", "walk"): mjshift.structure.load_body) or a Structure. kwargs go to
    make."""
    own = isinstance(body, Structure) or (isinstance(body, str) and Path(body).suffix.lower() in BODY_SUFFIXES)
    if task != "walk" or not (own or (body, task) in TASKS):
        raise ControlError(f"unknown task ({body!r}, {task!r}); registered: body in {', '.join(BODIES)}, or a body "
                           f"file ({', '.join(BODY_SUFFIXES)}) or Structure; task 'walk'")
    return make(body, **kwargs)


class OpenLoopPolicy:
    """The paper's controller: action_i = sin(2 pi (f t + phi_i)) at the time t of the timestep's state.

    Call it with each dm_env TimeStep; it counts the steps since the latest FIRST one, so t = count x
    control_timestep (the environment's t_j, exactly as the evaluator computes its times).

    Args:
      phase: (n_voxels,) phase offsets phi_i, cycles.
      frequency: f, Hz.
      control_timestep: s.
    """

    def __init__(self, phase, frequency: float, control_timestep: float):
        self.phase = np.asarray(phase, dtype=float)
        self.frequency, self.control_timestep = float(frequency), float(control_timestep)
        self._count = 0
        self._phase_angle = 2.0 * np.pi * self.phase  # (n_voxels,) 2 pi phi_i, rad

    def action(self, t: float) -> np.ndarray:
        """(n_voxels,) drive commands at time t, s: sin(2 pi f t + 2 pi phi_i), in place on one new array."""
        angle = np.add(self._phase_angle, 2.0 * np.pi * self.frequency * t)
        return np.sin(angle, out=angle)

    def __call__(self, time_step) -> np.ndarray:
        self._count = 0 if time_step.first() else self._count + 1
        return self.action(self._count * self.control_timestep)


def paper_policy(source, phase=None) -> OpenLoopPolicy:
    """The open-loop policy of a robot's phases.

    Args:
      source: an environment of make/load, or a Robot (then one physics step per action, PRETRAIN's frequency
        and timestep: pass an environment for others).
      phase: (n_voxels,) phases, cycles; default the Robot's phases (required with an environment).
    """
    if isinstance(source, Robot):
        phase = source.phase if phase is None else phase
        return OpenLoopPolicy(phase, PRETRAIN.actuation.frequency, PRETRAIN.mujoco.timestep)
    if not isinstance(getattr(source, "task", None), WalkTask):
        raise ControlError(f"paper_policy needs an environment of mjshift.control.make or a Robot, got "
                           f"{type(source).__name__}")
    n = source.task.robot.n_voxels
    if phase is None or np.shape(phase) != (n,):
        raise ControlError(f"phase must have shape ({n},), one per voxel, got {np.shape(phase)}")
    return OpenLoopPolicy(phase, source.task.config.actuation.frequency, source.control_timestep())

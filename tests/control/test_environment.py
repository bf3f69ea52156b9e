"""The dm-control environment: dm_env's conformance, the paper's controller against the evaluator, bad input."""

from dataclasses import replace
import os
import subprocess
import sys

from absl.testing import absltest
from dm_env import test_utils
import numpy as np
import pytest

import mjshift.control as mc
from mjshift.errors import MjshiftError
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate.mujoco import evaluate
from mjshift.structure import DAMAGES, GRID_SHAPE, QUADRUPED
from mjshift.units import CM

SHORT = replace(PRETRAIN, duration=0.6)
REPRODUCTION_TOLERANCE = 1e-9
"""Relative: the environment makes the evaluator's steps on a copy of its model, so the two agree to rounding
(measured: 1e-15; the drive is summed in another order, see mjshift.control.voxels.CommandSchedule)."""


class _Conformance(test_utils.EnvironmentTestMixin):
    """dm_env's conformance tests on one registered task (subclasses below, one per entry of mc.TASKS)."""
    body = "quadruped"
    task = "walk"

    def make_object_under_test(self):
        return mc.load(self.body, self.task, physics=SHORT, control_timestep=0.01, random_state=0)

    def make_action_sequence(self):  # 61 control steps end the 0.6 s episode: run past it, into the next
        for _ in range(70):
            yield self.make_action()


for _body, _task in mc.TASKS:  # every registered task, as its own absltest.TestCase
    _name = "".join(part.title() for part in f"{_body}_{_task}".split("_")) + "ConformanceTest"
    globals()[_name] = type(_name, (_Conformance, absltest.TestCase), {"body": _body, "task": _task})


def run_episode(env, policy):
    step, total = env.reset(), 0.0
    while not step.last():
        step = env.step(policy(step))
        total += step.reward
    return total, step


@pytest.mark.parametrize("body", ["quadruped", "all_legs"])
def test_paper_controller_reproduces_the_evaluator(body):
    """The default return is the evaluator's fitness (its displacement, in any direction); with direction +x it is
    the signed advance along x. The all-legs body walks towards -x: the two differ in sign there."""
    structure = mc.body_structure(body)
    sizes = np.random.default_rng(3).uniform(0.8 * CM, 1.3 * CM, structure.n_voxels)
    for rest_size in (None, sizes):
        robot = Robot(structure, rest_size, phase=structure.coords[:, 0] / 6)
        (outcome,) = evaluate([robot], SHORT, nthread=1)
        env = mc.make(body, rest_size=rest_size, physics=SHORT)
        total, last = run_episode(env, mc.paper_policy(env, robot.phase))
        assert not env.task.diverged and last.discount == 1.0 and env.task.direction is None
        assert abs(total - outcome.displacement) <= REPRODUCTION_TOLERANCE * outcome.displacement
        assert env.task.displacement() == pytest.approx(outcome.displacement, rel=REPRODUCTION_TOLERANCE)
        assert env.physics.steps == 1201  # the evaluator's end state for 0.6 s at 0.5 ms
        along = mc.make(body, rest_size=rest_size, physics=SHORT, direction=(2.0, 0.0, 0.0))  # normalised
        signed, _ = run_episode(along, mc.paper_policy(along, robot.phase))
        along_x = (outcome.com_end[0] - outcome.com_start[0]) / SHORT.voxel_size
        assert abs(signed - along_x) <= REPRODUCTION_TOLERANCE * abs(along_x)
        assert along.task.displacement() == env.task.displacement()  # the fitness, whatever is rewarded
        if body == "all_legs":
            assert signed < 0 < total


def test_a_users_body_file_loads_and_its_return_is_the_evaluators_fitness(tmp_path):
    """A 10 x 4 x 3 body from an .npz (larger than the quadruped's grid), and a built-in body, under x / nx."""
    grid = np.ones((10, 4, 3), dtype=bool)
    grid[1:9, 1:3, 2] = False
    np.savez(tmp_path / "tray.npz", occupied=grid)
    for body in (str(tmp_path / "tray.npz"), "worm"):
        structure = mc.body_structure(body)
        robot = Robot(structure, phase=structure.coords[:, 0] / structure.shape[0])
        (outcome,) = evaluate([robot], SHORT, nthread=1)
        env = mc.load(body, "walk", physics=SHORT)
        total, _ = run_episode(env, mc.paper_policy(env, robot.phase))
        assert abs(total - outcome.displacement) <= REPRODUCTION_TOLERANCE * outcome.displacement
    assert mc.body_structure(str(tmp_path / "tray.npz")).shape == (10, 4, 3)
    env.task.damage("quadruped")  # another grid: every voxel at 1 cm
    env.reset()
    assert env.task.robot.n_voxels == 140
    with pytest.raises(mc.ControlError, match="body file .*none.vxa does not exist"):
        mc.load(str(tmp_path / "none.vxa"), "walk")


def test_the_default_reward_is_the_fitness_growing_in_any_direction():
    """Each reward is the growth of |CM - CM at the start| in the step: the running return is the evaluator's
    displacement so far at every step, and positive for a wave either way along the body, though the two walk
    opposite ways along x."""
    coords = DAMAGES["all_legs"].coords[:, 0]
    returns = {}
    for sign in (1, -1):
        env = mc.make("all_legs", physics=SHORT, control_timestep=0.01)
        policy = mc.paper_policy(env, sign * coords / 6)
        step, total = env.reset(), 0.0
        while not step.last():
            step = env.step(policy(step))
            total += step.reward
            assert total == pytest.approx(env.task.displacement(), rel=1e-9, abs=1e-12)
        along = mc.make("all_legs", physics=SHORT, control_timestep=0.01, direction=(1, 0, 0))
        returns[sign] = total, run_episode(along, mc.paper_policy(along, sign * coords / 6))[0]
    (forward, x_forward), (backward, x_backward) = returns[1], returns[-1]
    assert forward > 0 and backward > 0 and x_forward < 0 < x_backward  # the x-wave walks towards -x
    with pytest.raises(mc.ControlError, match="direction must be None or a non-zero finite"):
        mc.make(physics=SHORT, direction=(0.0, 0.0, 0.0))
    with pytest.raises(mc.ControlError, match="direction must be None or a non-zero finite"):
        mc.make(physics=SHORT, direction="x")


def test_robot_policy_and_held_actions():
    robot = Robot(QUADRUPED, phase=QUADRUPED.coords[:, 0] / 6)
    policy = mc.paper_policy(robot)
    assert policy.control_timestep == PRETRAIN.mujoco.timestep
    env = mc.make("quadruped", physics=SHORT, control_timestep=0.005)  # 10 physics steps an action
    total, last = run_episode(env, mc.paper_policy(env, robot.phase))
    (outcome,) = evaluate([robot], SHORT, nthread=1)
    assert env.physics.steps == 1210 and np.isfinite(total)  # first control step at or after state 1201
    assert total == pytest.approx(env.task.displacement(), rel=1e-9)  # the fitness at the last state
    assert abs(total - outcome.displacement) < 0.2  # a held drive: close, not equal


def test_observations_have_documented_shapes():
    env = mc.load("all_legs", "walk", physics=SHORT, control_timestep=0.05)
    n = DAMAGES["all_legs"].n_voxels
    step = env.reset()
    for _ in range(7):  # to 0.35 s, before the drive starts
        step = env.step(np.zeros(n))
    obs = step.observation
    assert list(obs) == list(mc.OBSERVATIONS)
    assert obs["voxel_positions"].shape == obs["voxel_velocities"].shape == (n, 3)
    assert obs["floor_contact"].shape == (n,) and set(np.unique(obs["floor_contact"])) <= {0.0, 1.0}
    assert obs["floor_contact"].sum() > 0  # it stands on the floor
    assert np.allclose(obs["voxel_positions"].mean(axis=0), 0.0, atol=1e-15)
    t = env.physics.command_time()
    assert np.allclose(obs["phase_clock"], [np.sin(2 * np.pi * 5 * t), np.cos(2 * np.pi * 5 * t)])
    assert step.reward == 0.0  # the reward counts from the drive start, 0.4 s
    only = mc.make("all_legs", physics=SHORT, observations=("com_position",)).reset().observation
    assert list(only) == ["com_position"]


def test_every_registered_task_loads():
    assert ("quadruped", "walk") in mc.TASKS and ("all_legs", "walk") in mc.TASKS and len(mc.TASKS) == 12
    assert ("hexapod", "walk") in mc.TASKS and ("worm", "walk") in mc.TASKS
    for body, task in mc.TASKS:
        env = mc.load(body, task, physics=SHORT)
        n = mc.body_structure(body).n_voxels
        assert env.action_spec().shape == (n,) and env.reset().observation["floor_contact"].shape == (n,)


def test_damage_and_rest_sizes_between_episodes():
    env = mc.make("quadruped", physics=SHORT, control_timestep=0.1)
    env.reset()
    env.task.damage("all_legs")
    with pytest.raises(mc.ControlError, match="call env.reset"):
        env.step(np.zeros(140))
    env.reset()
    assert env.action_spec().shape == (108,) and env.physics.model.nbody == 109
    env.step(np.zeros(108))
    mask = np.zeros(GRID_SHAPE, dtype=bool)
    mask[:, :, 0] = True  # the lower half of every leg
    env.task.set_rest_size(np.full(108, 1.5 * CM))
    env.task.damage("quadruped")  # back to four legs: the torso keeps its 1.5 cm, the legs come back at 1 cm
    env.reset()
    assert env.task.robot.rest_size.max() == 1.5 * CM and env.task.robot.rest_size.min() == CM
    env.task.damage(mask)
    env.reset()
    assert env.task.robot.n_voxels == 140 - 16


@pytest.mark.parametrize("action, match", [
    (np.zeros(139), r"shape \(140,\)"), (np.full(140, np.nan), "finite"), (np.full(140, 1.5), r"\[-1, 1\]"),
    ("fast", "action"),
])
def test_bad_actions_are_refused(action, match):
    env = mc.make("quadruped", physics=SHORT, control_timestep=0.1)
    env.reset()
    with pytest.raises(mc.ControlError, match=match) as error:
        env.step(action)
    assert isinstance(error.value, MjshiftError) and "\n" not in str(error.value)


def test_bad_construction_is_refused():
    cases = [
        (lambda: mc.load("no_legs"), "unknown task"),
        (lambda: mc.make("no_legs"), "unknown body 'no_legs'"),
        (lambda: mc.make(rest_size=np.full(140, 3 * CM)), "rest_size must lie in"),
        (lambda: mc.make(rest_size=np.full(3, CM)), r"shape \(140,\)"),
        (lambda: mc.make(physics=SHORT, control_timestep=7e-4), "whole number"),
        (lambda: mc.make(physics=SHORT, episode_length=0.3), "episode_length"),
        (lambda: mc.make(observations=("speed",)), "unknown observations"),
        (lambda: mc.make(np.ones(GRID_SHAPE, dtype=bool)), "damage mask"),
    ]
    for build, match in cases:
        with pytest.raises(MjshiftError, match=match) as error:
            build()
        assert "\n" not in str(error.value)
    env = mc.make(physics=SHORT)
    with pytest.raises(mc.ControlError, match="unknown body"):
        env.task.damage("legs")
    with pytest.raises(mc.ControlError, match="rest_size"):
        env.task.set_rest_size(np.full(140, 0.1 * CM))


@pytest.mark.parametrize("physics, reason", [
    (replace(SHORT, mujoco=replace(SHORT.mujoco, divergence_strain=1e-6)), "spring strain"),
    (replace(SHORT, mujoco=replace(SHORT.mujoco, timestep=2e-2)), ""),  # explicit Euler far past its limit
])
def test_divergence_ends_the_episode_with_a_flag(physics, reason):
    env = mc.make("quadruped", physics=physics)
    step, steps = env.reset(), 0
    while not step.last():
        step = env.step(np.zeros(140))
        steps += 1
        assert all(np.isfinite(v).all() for v in step.observation.values()) and np.isfinite(step.reward)
    assert env.task.diverged and reason in env.task.reason and step.discount == 0.0
    assert np.isnan(env.task.displacement())
    assert env.step(np.zeros(140)).first()  # the next step starts a new episode


def test_render_when_gl_is_available():
    script = ("import os\nfrom mjshift.render import RenderError, choose_backend\n"
              "try:\n    os.environ['MUJOCO_GL'] = choose_backend()\nexcept RenderError:\n    raise SystemExit(3)\n"
              "import mjshift.control as mc\nenv = mc.load('quadruped', 'walk')\nenv.reset()\n"
              "image = env.physics.render(48, 64)\nprint(image.shape, image.dtype, image.std() > 0)\n")
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                            env={k: v for k, v in os.environ.items() if k != "MUJOCO_GL"})
    if result.returncode == 3:
        pytest.skip("no offscreen OpenGL back-end")
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.split() == ["(48,", "64,", "3)", "uint8", "True"]


def test_fast_paths_match_their_references():
    """floor_contact's lookup table against a loop over data.contact; CommandSchedule (its clamp-free shortcut and
    cached growth) against ScaleSchedule's clamps with the drive written out; ScaleWriter's buffers against
    Springs.rest_lengths. Bit for bit."""
    from mjshift.actuation import ScaleSchedule
    from mjshift.control.voxels import CommandSchedule
    tight = replace(SHORT, actuation=replace(SHORT.actuation, min_scale=0.95, max_scale=1.05),
                    mujoco=replace(SHORT.mujoco, self_collision=True))
    env = mc.make("quadruped", physics=tight)
    physics, rng, seen = env.physics, np.random.default_rng(5), 0
    env.reset()
    for _ in range(1000):
        env.step(np.sign(rng.uniform(-1, 1, 140)))
        data = physics.data.ptr
        expected = np.zeros(140)
        for i in range(data.ncon):
            g1, g2 = data.contact.geom[i]
            if g1 == physics.floor and physics.sphere_voxel[g2] >= 0:
                expected[physics.sphere_voxel[g2]] = 1.0
        assert np.array_equal(physics.floor_contact(), expected)
        scale = physics.schedule.current()
        physics.writer.write(scale[None], physics.data.qvel[None])  # the next step's writes, made early: the same
        rest = physics.lattice.rest_lengths(scale)
        assert np.array_equal(physics.writer.rest[0], rest)
        assert np.array_equal(physics.model.tendon_lengthspring[:len(rest)], np.stack([rest, rest], axis=1))
        assert np.array_equal(physics.model.geom_size[1::2, 0], 0.5 * scale)
        seen += expected.any()
    assert seen
    robot = Robot(QUADRUPED, rng.uniform(0.8 * CM, 1.3 * CM, 140))
    fast, reference = CommandSchedule(robot, tight), ScaleSchedule(robot.rest_size, np.zeros(140), tight)
    clamped = 0
    for k in range(1200):
        t = k * tight.mujoco.timestep
        fast.command[:] = reference_command = np.sign(rng.uniform(-1, 1, 140))
        grown = reference._size + min(1.0, t / tight.actuation.growth_time) * (reference._rest - reference._size)
        new = grown + fast.amplitude * reference_command if t >= tight.actuation.start_time else grown
        last = reference._last
        keep = ((new < last) & (new < reference._low)) | ((new > last) & (new > reference._high))
        reference._last = np.where(keep, last, new)
        clamped += keep.any()
        assert np.array_equal(fast(t), reference._last)
    assert clamped

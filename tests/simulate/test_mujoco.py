"""The MuJoCo engine: standing, growing, walking, determinism and failure handling."""

from dataclasses import replace

import mujoco
from mujoco import batch as mj_batch
import numpy as np
import pytest

from mjshift.fitness import WORST_FITNESS, measurement_window
from mjshift.mjcf import voxel_geoms, write_model
from mjshift.physics import PRETRAIN, SOFT_FLOOR
from mjshift.robot import Robot
from mjshift.simulate.mujoco import evaluate, simulate
from mjshift.structure import QUADRUPED, damage
from mjshift.units import CM

STILL = replace(PRETRAIN, actuation=replace(PRETRAIN.actuation, amplitude=0.0))
SHORT = replace(PRETRAIN, duration=1.0)
X_WAVE = QUADRUPED.coords[:, 0] / 6.0


@pytest.fixture(scope="module")
def paper_runs():
    """Full 4.4 s runs of the quadruped: synchronous (all-zero phases) and the travelling wave phi = x/6."""
    zero, wave = evaluate([Robot(QUADRUPED), Robot(QUADRUPED, phase=X_WAVE)], PRETRAIN)
    return {"zero": zero, "wave": wave}


def com_trajectory(robot, physics, duration, every=25):
    _, traj = simulate([robot], physics, nthread=1, record_every=every, duration=duration)
    return traj.time, traj.positions[0].mean(axis=1)


def test_quadruped_stands_without_drive_and_does_not_drift():
    time, com = com_trajectory(Robot(QUADRUPED), STILL, duration=3.0)
    nominal = (QUADRUPED.coords[:, 2].mean() + 0.5) * CM
    settled = com[time >= 2.0]
    assert abs(settled[-1, 2] - nominal) < 0.1 * nominal
    assert np.ptp(settled, axis=0).max() < 0.001 * CM  # no drift over the last second
    assert np.abs(settled[-1, :2] - com[0, :2]).max() < 0.01 * CM


def test_uniform_rest_size_grows_the_body_1_5_times():
    robot = Robot(QUADRUPED, rest_size=np.full(140, 1.5 * CM))
    _, traj = simulate([robot], STILL, nthread=1, record_every=250, duration=1.0)
    start, end = traj.positions[0, 0], traj.positions[0, -1]
    ratio = np.ptp(end[:, :2], axis=0) / np.ptp(start[:, :2], axis=0)
    np.testing.assert_allclose(ratio, 1.5, rtol=0.05)
    assert np.ptp(end[:, 2]) / np.ptp(start[:, 2]) == pytest.approx(1.5, rel=0.1)


def test_synchronous_pulsing_goes_nowhere(paper_runs):
    assert not paper_runs["zero"].diverged
    assert paper_runs["zero"].displacement < 0.5


def test_travelling_wave_walks_along_x(paper_runs):
    wave = paper_runs["wave"]
    dx, dy, dz = np.subtract(wave.com_end, wave.com_start) / CM
    assert wave.displacement > 1.0
    assert abs(dx) > 0.9 * wave.displacement
    assert abs(dy) < 0.1 * abs(dx)


def test_batching_and_threads_change_speed_not_results():
    rng = np.random.default_rng(3)
    robots = [Robot(QUADRUPED, phase=rng.uniform(-1, 1, 140)) for _ in range(3)]
    robots.append(Robot(damage("all_legs"), phase=rng.uniform(-1, 1, 108)))
    together = evaluate(robots, SHORT, nthread=2)
    alone = [evaluate([r], SHORT, nthread=1)[0] for r in robots]
    assert together == alone
    assert evaluate(robots, SHORT, nthread=2) == together


def test_robots_of_one_shape_share_the_steps_before_the_drive(monkeypatch):
    """Three controllers on one body and one on another: the steps before the drive starts are simulated once
    per shape, and the outcomes are those of each robot simulated alone."""
    sim_steps = []
    original_step = mj_batch.Batch.step

    def counting_step(self, ids=None, **kwargs):
        sim_steps.append(self.nsim if ids is None else len(ids))
        return original_step(self, ids, **kwargs)

    rng = np.random.default_rng(4)
    grown = np.full(140, 1.2 * CM)
    robots = [Robot(QUADRUPED, phase=rng.uniform(-1, 1, 140)) for _ in range(3)]
    robots.append(Robot(QUADRUPED, rest_size=grown, phase=X_WAVE))
    alone = [evaluate([r], SHORT, nthread=1)[0] for r in robots]
    monkeypatch.setattr(mj_batch.Batch, "step", counting_step)
    together = evaluate(robots, SHORT, nthread=2)
    assert together == alone
    start, end = measurement_window(SHORT.actuation.start_time, SHORT.duration, SHORT.mujoco.timestep)
    assert len(sim_steps) == end
    assert set(sim_steps[:start - 1]) == {2} and set(sim_steps[start:]) == {4}


def test_evaluate_keeps_input_order_across_structures():
    legless = Robot(damage("all_legs"), phase=damage("all_legs").coords[:, 0] / 6)
    quad = Robot(QUADRUPED, phase=X_WAVE)
    a = evaluate([legless, quad], SHORT)
    b = evaluate([quad, legless], SHORT)
    assert a == b[::-1]


def test_an_unstable_robot_fails_alone_in_its_batch():
    """Just past the stability limit a body of 1 cm voxels blows up (MuJoCo's bad-acceleration warning) while one
    of 0.25 cm voxels does not; the survivor's outcome is the one it has alone."""
    rough = replace(SHORT, mujoco=replace(SOFT_FLOOR, timestep=5.9e-4))
    unstable = Robot(QUADRUPED)
    small = Robot(QUADRUPED, rest_size=np.full(140, 0.25 * CM))
    twin = Robot(QUADRUPED, phase=X_WAVE)  # unstable's shape: it fails with it, before the drive starts
    together = evaluate([unstable, small, twin], rough)
    assert together[0].diverged and together[0].fitness == WORST_FITNESS
    assert together[0].reason
    assert not together[1].diverged
    assert together[1] == evaluate([small], rough)[0]
    assert together[2].diverged and together[2].reason == together[0].reason == evaluate([twin], rough)[0].reason


def test_an_overstretched_robot_is_caught_by_the_strain_rule():
    """A body alternating 0.25 and 2 cm voxels cannot meet its springs' rest lengths; with a strict strain limit
    it is reported as diverged, and a uniform body beside it is not (no drive, so no lagging rest lengths)."""
    strict = replace(STILL, duration=1.0, mujoco=replace(STILL.mujoco, divergence_strain=0.5))
    rng = np.random.default_rng(0)
    uniform = Robot(QUADRUPED)
    mixed = Robot(QUADRUPED, rest_size=rng.choice([0.25 * CM, 2 * CM], 140))
    together = evaluate([uniform, mixed], strict)
    assert together[1].diverged and "strain" in together[1].reason
    assert together[0] == evaluate([uniform], strict)[0] and not together[0].diverged


def test_exported_model_loads_and_runs_in_plain_mujoco(tmp_path):
    robot = Robot(damage("half_body"), rest_size=np.full(70, 1.2 * CM))
    path = write_model(robot.structure, PRETRAIN, tmp_path / "half_body.xml", robot)
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    assert model.nbody == 71 and model.ntendon > 0
    spheres, hulls = voxel_geoms(PRETRAIN)
    np.testing.assert_allclose(model.geom_size[spheres, 0], 0.6 * CM)
    np.testing.assert_allclose(model.geom_size[hulls, 0], 0.75 * 1.2 * CM)
    for _ in range(500):
        mujoco.mj_step(model, data)
    assert np.isfinite(data.qpos).all()
    assert data.ncon > 0  # standing on the floor


def test_bad_inputs_raise_clear_errors():
    with pytest.raises(TypeError, match=r"robots\[1\] must be a Robot"):
        evaluate([Robot(QUADRUPED), "robot"], SHORT)
    with pytest.raises(ValueError, match="one structure"):
        simulate([Robot(QUADRUPED), Robot(damage("all_legs"))], SHORT)
    assert evaluate([], SHORT) == []


def test_relative_dampers_damp_lateral_motion_of_bonded_voxels():
    """Voxelyze damps the lateral relative velocity of bonded voxels; spring tendons alone do not."""
    from mjshift.structure.springs import AXIAL, springs
    from mjshift.mjcf import build_spec
    from mjshift.structure import Structure

    pair = Structure(np.ones((2, 1, 1), bool), name="pair")
    plain = replace(STILL, gravity=0.0, mujoco=replace(STILL.mujoco, spring_damping_ratio=0.0, relative_damping=False))
    damped = replace(plain, mujoco=replace(plain.mujoco, relative_damping=True))
    n_axial = int((springs(pair).kind == AXIAL).sum())
    speeds = {}
    for name, physics in (("plain", plain), ("damped", damped)):
        model = build_spec(pair, physics).compile()
        assert model.ntendon == len(springs(pair)) + (3 * n_axial if name == "damped" else 0)
        data = mujoco.MjData(model)
        data.qvel[1], data.qvel[4] = 0.01, -0.01  # opposite y velocities: shear, no stretch
        for _ in range(100):
            mujoco.mj_step(model, data)
        speeds[name] = abs(data.qvel[4] - data.qvel[1])
    assert PRETRAIN.bond_damping == pytest.approx(316.23, rel=1e-4)
    assert speeds["damped"] < 0.01 * speeds["plain"]

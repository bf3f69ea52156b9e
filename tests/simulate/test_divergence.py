"""The divergence rule (mjshift.simulate.divergence) on hand-made states, and the engines that share it: the MuJoCo
engine, the control task and the Warp engine's check kernel give the rule's reasons."""

from dataclasses import replace
import math

import numpy as np
import pytest

import mjshift.control as mc
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import divergence
from mjshift.simulate.divergence import (CHECK_EVERY, MUJOCO_ERROR, MUJOCO_WARNING, NON_FINITE, REASONS, STRAIN,
                                         centre_of_mass, check_due, check_states, finite, reason, spring_strain,
                                         state_reasons)
from mjshift.simulate.mujoco import compiled, evaluate
from mjshift.structure import QUADRUPED, Structure
from mjshift.structure.springs import springs
from mjshift.units import CM

BLOCK = Structure(np.ones((3, 2, 2), dtype=bool), name="block_3x2x2")
LIMIT = 0.5


def nominal_state(nsim: int):
    """(positions (nsim, n_voxels, 3) m, rest (nsim, n_springs) m, pairs) of the block at rest: every spring at its
    rest length up to rounding."""
    model, lattice = compiled(BLOCK, PRETRAIN)
    positions = np.repeat(model.body_pos[1:][None], nsim, axis=0)
    rest = lattice.rest_lengths(np.full((nsim, BLOCK.n_voxels), PRETRAIN.voxel_size))
    return positions, rest, lattice.pairs


def test_the_reason_texts_are_the_recorded_ones():
    """The texts outcomes record and campaigns print, exactly."""
    assert dict(REASONS) == {NON_FINITE: "non-finite state", STRAIN: "spring strain above {limit}",
                             MUJOCO_WARNING: "MuJoCo warning {kinds}", MUJOCO_ERROR: "MuJoCo error: {message}"}
    assert reason(0) == ""
    assert reason(NON_FINITE) == "non-finite state"
    limit = 1e-6
    assert reason(STRAIN, limit=limit) == f"spring strain above {limit}" == "spring strain above 1e-06"
    assert reason(STRAIN, limit=5.0) == "spring strain above 5.0"
    assert divergence.warning_reason(["mjWARN_BADQACC"]) == "MuJoCo warning mjWARN_BADQACC"
    assert divergence.warning_reason(["mjWARN_BADQACC", "mjWARN_BADQVEL"]) == \
        "MuJoCo warning mjWARN_BADQACC, mjWARN_BADQVEL"
    assert divergence.error_reason(RuntimeError("bad")) == "MuJoCo error: bad"
    with pytest.raises(KeyError):
        reason(STRAIN)  # the strain text needs its limit


def test_hand_made_states_get_the_expected_reasons():
    """A state at rest passes; a nan or an infinite coordinate is a non-finite state; a voxel pulled 0.8 cm out
    strains its springs beyond 0.5; a non-finite state is reported as such even where its strain is nan."""
    positions, rest, pairs = nominal_state(5)
    positions[1, 3, 2] = np.nan
    positions[2, 0, 0] -= 0.8 * CM
    positions[3, 7, 1] = np.inf
    positions[4, 0, 0] -= 0.3 * CM  # strained, but below the limit
    strain = spring_strain(positions, pairs, rest)
    assert strain[0] < 1e-12 and strain[2] > LIMIT and 0.1 < strain[4] < LIMIT
    assert finite(positions).tolist() == [True, False, True, False, True]
    codes = state_reasons(positions, pairs, rest, LIMIT)
    assert codes.tolist() == [0, NON_FINITE, STRAIN, NON_FINITE, 0]
    assert [reason(code, limit=LIMIT) for code in codes] == [
        "", "non-finite state", "spring strain above 0.5", "non-finite state", ""]


def test_spring_strain_is_the_plain_formula_and_batches_change_nothing():
    """Each spring's |length / rest - 1| written out per spring; a batch of one gives the batch's bits; a body
    without springs has strain 0."""
    rng = np.random.default_rng(0)
    positions, rest, pairs = nominal_state(3)
    positions = positions + rng.normal(0.0, 0.05 * CM, positions.shape)
    rest = rest * rng.uniform(0.9, 1.1, rest.shape)
    strain = spring_strain(positions, pairs, rest)
    for sim in range(3):
        written = max(abs(math.dist(positions[sim, j], positions[sim, i]) / rest[sim, n] - 1.0)
                      for n, (i, j) in enumerate(pairs))
        assert strain[sim] == pytest.approx(written, rel=1e-12)
        assert spring_strain(positions[sim:sim + 1], pairs, rest[sim:sim + 1])[0] == strain[sim]
    single = Structure(np.ones((1, 1, 1), dtype=bool), name="single")
    assert len(springs(single)) == 0
    assert spring_strain(np.zeros((2, 1, 3)), springs(single).pairs, np.zeros((2, 0))).tolist() == [0.0, 0.0]


def test_centre_of_mass_is_numpys_mean_for_a_batch_and_for_one():
    positions = np.random.default_rng(1).normal(0.0, 1.0, (4, 140, 3))
    com = centre_of_mass(positions)
    assert com.shape == (4, 3)
    assert np.array_equal(com, positions.mean(axis=1))
    for sim in range(4):
        assert np.array_equal(centre_of_mass(positions[sim]), com[sim])


def test_check_states_and_check_due_agree():
    """The states tested: every CHECK_EVERY-th, the window's ends, not the initial state; a stretch of steps is
    due when it reaches one."""
    start, end = 133, 420
    due = check_states(start, end)
    assert due.shape == (end + 1,)
    assert np.flatnonzero(due).tolist() == sorted({*range(CHECK_EVERY, end + 1, CHECK_EVERY), start, end})
    for state in range(1, end + 1):
        assert check_due(state - 1, state, start, end) == due[state]
    for last, state in [(0, 10), (10, 60), (120, 140), (390, 420), (395, 430)]:  # control steps of several steps
        assert check_due(last, state, start, end) == due[last + 1:state + 1].any() or state > end


@pytest.mark.parametrize("mujoco_settings, expected", [
    ({"divergence_strain": 1e-6}, "spring strain above 1e-06"),
    ({"timestep": 2e-2}, "MuJoCo warning mjWARN_BADQACC"),  # explicit Euler far past its stability limit
])
def test_a_diverging_robot_gets_one_reason_in_the_engine_and_the_control_task(mujoco_settings, expected):
    physics = replace(PRETRAIN, duration=0.6, mujoco=replace(PRETRAIN.mujoco, **mujoco_settings))
    outcome = evaluate([Robot(QUADRUPED)], physics, nthread=1)[0]
    env = mc.make(QUADRUPED, physics=physics)
    step = env.reset()
    while not step.last():
        step = env.step(np.zeros(QUADRUPED.n_voxels))
    assert outcome.diverged and env.task.diverged
    assert outcome.reason == env.task.reason == expected


def test_the_warp_check_kernel_gives_the_rules_codes_and_centre_of_mass():
    """The check kernel on hand-made states on Warp's CPU device: its reason codes are state_reasons' (so their
    texts are REASONS'), its strain spring_strain's, its centre of mass centre_of_mass's, from the same float32
    positions."""
    pytest.importorskip("mujoco_warp", reason='mujoco-warp is not installed (pip install -e ".[gpu]")')
    import warp as wp

    from mjshift.simulate import warp as warp_engine

    positions, rest, pairs = nominal_state(5)
    model, lattice = compiled(BLOCK, PRETRAIN)
    origin = model.body_pos[1:]
    qpos = (positions - origin).astype(np.float32)
    qpos[1, 3, 2] = np.nan
    qpos[2, 0, 0] -= np.float32(0.8 * CM)
    qpos[3, 7, 1] = np.inf
    qpos[4] += np.random.default_rng(2).normal(0.0, 0.05 * CM, qpos[4].shape).astype(np.float32)
    nworld = len(qpos)
    seen = origin + qpos.astype(np.float64)  # the positions the kernel computes, in float64
    expected = state_reasons(seen, pairs, rest, LIMIT)
    assert expected.tolist() == [0, NON_FINITE, STRAIN, NON_FINITE, 0]

    kernels = warp_engine._kernels()
    with warp_engine.quiet(), wp.ScopedDevice("cpu"):
        alive, code = wp.ones(nworld, dtype=wp.int32), wp.zeros(nworld, dtype=wp.int32)
        strain = wp.zeros(nworld, dtype=wp.float64)
        com_start, com_end = wp.zeros(nworld, dtype=wp.vec3d), wp.zeros(nworld, dtype=wp.vec3d)
        wp.launch(kernels.check, dim=nworld, inputs=[
            wp.array([CHECK_EVERY - 1], dtype=wp.int32),  # after that step: state CHECK_EVERY, the window's start
            wp.array([CHECK_EVERY, CHECK_EVERY, 3 * CHECK_EVERY], dtype=wp.int32), LIMIT,
            wp.array(qpos.reshape(nworld, -1)), wp.array(origin, dtype=wp.vec3d),
            wp.array(pairs[:, 0].astype(np.int32)), wp.array(pairs[:, 1].astype(np.int32)),
            wp.array(0.5 * lattice.length_factor, dtype=wp.float64),
            wp.array(np.full((nworld, BLOCK.n_voxels), PRETRAIN.voxel_size), dtype=wp.float64)],
            outputs=[alive, code, strain, com_start, com_end])
        wp.synchronize_device("cpu")
    codes = code.numpy()
    assert codes.tolist() == expected.tolist()
    assert alive.numpy().tolist() == (expected == 0).astype(int).tolist()
    assert [reason(c, limit=LIMIT) for c in codes] == [reason(c, limit=LIMIT) for c in expected]
    tested = codes != NON_FINITE  # the kernel records strain for finite worlds only
    np.testing.assert_allclose(strain.numpy()[tested], spring_strain(seen, pairs, rest)[tested], rtol=1e-12)
    np.testing.assert_allclose(com_start.numpy(), centre_of_mass(seen), rtol=1e-15, atol=0)

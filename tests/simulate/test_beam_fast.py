"""The compiled beam model (mjshift.simulate.beam_fast) against the numpy model it copies, and against Voxelyze.

Every state array is compared after a number of steps with a norm-based relative error, and must be bit-identical
where the compiled model takes atan2 from numpy's own routine (beam_fast._numpy_atan2; with the C library's atan2
on a CPU where numpy uses SVML, the last-bit differences leave about 1e-13 after 100 steps).
"""

import sys
from dataclasses import replace

import numpy as np
import pytest

from mjshift.actuation import ScaleSchedule
from mjshift.physics import PRETRAIN
from mjshift.reference import load_reference
from mjshift.robot import Robot
from mjshift.simulate import beam, beam_fast
from mjshift.structure import DAMAGES, QUADRUPED, Structure, damage
from mjshift.units import CM

pytestmark = pytest.mark.skipif(not beam_fast.AVAILABLE, reason="numba is not installed")

STATE = ("position", "momentum", "orientation", "angular_momentum", "scale", "last_pos2", "last_angle1", "last_angle2")
"""The float arrays of beam.BeamState (small, the bond modes, is compared for equality)."""
TOLERANCE = 1e-12
"""Largest relative error of a state array after 100 steps."""
FAST_GROWTH = replace(PRETRAIN, actuation=replace(PRETRAIN.actuation, growth_time=0.005))
"""Rest sizes reached within 11 steps: bonds flip modes and voxels collide within the first 100 steps."""


def relative_error(value: np.ndarray, reference: np.ndarray) -> float:
    """|value - reference| / |reference| (Frobenius norms), with a tiny floor for an all-zero reference."""
    return float(np.linalg.norm(value - reference) / max(np.linalg.norm(reference), 1e-300))


def random_batch(structure: Structure, n: int, seed: int, low: float = 0.25, high: float = 2.0):
    """(rest_size (n, n_voxels) m, phase (n, n_voxels) cycles): uniform rest sizes in [low, high] cm and phases."""
    rng = np.random.default_rng(seed)
    shape = (n, structure.n_voxels)
    return rng.uniform(low, high, shape) * CM, rng.uniform(-1.0, 1.0, shape)


def numpy_steps(structure, rest_size, phase, physics, steps, fixed=None):
    """(state, reasons, flips, touching) of the numpy model after steps steps: its BeamState, divergence reasons,
    the bond mode changes and the touching contact pairs summed over the steps."""
    c = beam.BeamConstants.from_physics(physics)
    n_robots = len(rest_size)
    batch = beam._Batch.build(structure, n_robots, c.voxel_size)
    state = beam.BeamState.at_rest(batch, c.voxel_size)
    schedule = ScaleSchedule(rest_size.ravel(), phase.ravel(), physics)
    contacts = beam._Contacts(batch, c)
    held = None if fixed is None else np.tile(fixed, n_robots)
    max_speed, reasons, flips, touching = np.zeros(n_robots), [""] * n_robots, 0, 0
    with np.errstate(all="ignore"):
        for k in range(steps):
            small = state.small
            max_speed = beam._step(state, batch, contacts, schedule, c, k, max_speed, reasons, held)
            flips += int(np.sum(small != state.small))
            if len(contacts.i):
                touching += int(np.sum(contacts.overlap(state)[2] > 0))
    return state, reasons, flips, touching


def assert_states_equal(state, reference):
    """Every BeamState array within TOLERANCE (relative), the modes equal; bit-identical where atan2 is numpy's."""
    for field in STATE:
        assert relative_error(getattr(state, field), getattr(reference, field)) < TOLERANCE, field
        if beam_fast._numpy_atan2():
            np.testing.assert_array_equal(getattr(state, field), getattr(reference, field), err_msg=field)
    np.testing.assert_array_equal(state.small, reference.small)


def fast_steps(structure, rest_size, phase, physics, steps, fixed=None):
    """(state, reasons) of the compiled model after steps steps."""
    simulation = beam_fast.Simulation(structure, rest_size, phase, physics, fixed)
    simulation.advance(np.array([steps]))
    return simulation.state, simulation.reasons()


def bar(n: int, height: int = 4) -> Structure:
    """n voxels in a row along x at cell height z = height."""
    grid = np.zeros((n, 1, height + 1), dtype=bool)
    grid[:, 0, height] = True
    return Structure(grid, name=f"bar{n}")


CASES = {
    "quadruped, batch 1": (QUADRUPED, 1, 0, PRETRAIN, None),
    "quadruped, batch 3, DtFrac 0.3": (QUADRUPED, 3, 1, replace(PRETRAIN, beam=replace(PRETRAIN.beam, dt_frac=0.3)),
                                       None),
    "half_body, batch 4": (damage("half_body"), 4, 2, PRETRAIN, None),
    "three_legs, batch 2": (damage("three_legs"), 2, 3, PRETRAIN, None),
    "three_quarter_body, batch 5": (damage("three_quarter_body"), 5, 4, PRETRAIN, None),
    "clamped bar": (bar(6), 2, 5, PRETRAIN, np.arange(6) == 0),
}


@pytest.mark.parametrize("name", CASES)
def test_states_equal_the_numpy_models_after_100_steps(name):
    structure, n, seed, physics, fixed = CASES[name]
    rest_size, phase = random_batch(structure, n, seed)
    reference, reasons, flips, _ = numpy_steps(structure, rest_size, phase, physics, 100, fixed)
    state, fast_reasons = fast_steps(structure, rest_size, phase, physics, 100, fixed)
    assert flips > 0 or name == "clamped bar"
    assert_states_equal(state, reference)
    assert fast_reasons == reasons == [""] * n


def test_mode_flips_and_contacts_agree():
    """Voxels grown to 0.25-2 cm in 11 steps collide and turn their bonds in and out of small-angle mode; their
    contact lists (13 rebuilds) hold different pairs with the first voxel's scale than they would with the second's."""
    rest_size, phase = random_batch(QUADRUPED, 2, 6)
    reference, _, flips, touching = numpy_steps(QUADRUPED, rest_size, phase, FAST_GROWTH, 100)
    state, _ = fast_steps(QUADRUPED, rest_size, phase, FAST_GROWTH, 100)
    assert flips > 100 and touching > 100
    assert_states_equal(state, reference)


def test_a_diverging_robot_diverges_at_the_same_step_for_the_same_reason():
    """Beyond the stable timestep (DtFrac 3) bond strains pass 100 after 15 steps, in both models."""
    physics = replace(PRETRAIN, beam=replace(PRETRAIN.beam, dt_frac=3.0))
    rest_size, phase = np.full((2, 35), CM), np.zeros((2, 35))
    structure = damage("three_quarter_body")
    _, reasons, _, _ = numpy_steps(structure, rest_size, phase, physics, 30)
    _, fast_reasons = fast_steps(structure, rest_size, phase, physics, 30)
    assert fast_reasons == reasons
    assert "bond strain" in reasons[0] and "t = 0.0226 s" in reasons[0]


def test_the_compiled_scale_schedule_is_bit_identical():
    """The voxel scales of a whole 4.4 s run at DtFrac 0.3, clamps included (MinTempFact 0.5 clamps the drive)."""
    physics = replace(PRETRAIN, actuation=replace(PRETRAIN.actuation, min_scale=0.5))
    rest_size, phase = random_batch(QUADRUPED, 2, 7)
    schedule = ScaleSchedule(rest_size.ravel(), phase.ravel(), physics)
    constants = beam_fast._constants(beam.BeamConstants.from_physics(physics), schedule, physics)
    rest, amp_cos, amp_sin, _, _ = schedule.coefficients
    scale = np.full(rest.size, physics.voxel_size)
    dt, clamped = beam.BeamConstants.from_physics(physics).dt, 0
    for k in range(int(physics.duration / dt)):
        target = schedule.target(k * dt)
        expected = schedule(k * dt)
        beam_fast._schedule(constants, k * dt, scale, rest, amp_cos, amp_sin)
        np.testing.assert_array_equal(scale, expected)
        clamped += int(np.sum(expected != target))
    assert clamped > 0


def evaluate_both(robots, physics):
    fast = beam.evaluate(robots, physics)
    slow = beam.evaluate(robots, physics, fast=False)
    assert [o.diverged for o in fast] == [o.diverged for o in slow]
    assert [o.reason for o in fast] == [o.reason for o in slow]
    return fast, slow


@pytest.mark.parametrize(
    "dt_frac, bodies", [(0.9, ("quadruped", "two_diagonal_legs", "half_body")), (0.3, ("quadruped",))]
)
def test_evaluate_equals_the_numpy_model_on_short_runs(dt_frac, bodies):
    """0.5 s runs (0.1 s of drive) of random robots of several bodies, in batches by structure."""
    physics = replace(PRETRAIN, duration=0.5, beam=replace(PRETRAIN.beam, dt_frac=dt_frac))
    robots = []
    for seed, body in enumerate(bodies):
        structure = QUADRUPED if body == "quadruped" else DAMAGES[body]
        rest_size, phase = random_batch(structure, 2, 10 + seed)
        robots += [Robot(structure, r, p) for r, p in zip(rest_size, phase)]
        robots.append(Robot(structure, phase=phase[0]))
    fast, slow = evaluate_both(robots, physics)
    assert not any(o.diverged for o in slow)
    for a, b in zip(fast, slow):
        assert a.displacement == pytest.approx(b.displacement, rel=1e-9, abs=0)


def test_evaluate_gives_diverged_robots_the_same_verdict():
    """At DtFrac 1.6 the half body diverges and the three-quarter body does not (its gait is so sensitive there that
    the C library's atan2 moves it from 5.4 to 1.4 cm)."""
    physics = replace(PRETRAIN, duration=0.45, beam=replace(PRETRAIN.beam, dt_frac=1.6))
    fast, slow = evaluate_both([Robot(damage("half_body")), Robot(damage("three_quarter_body"))], physics)
    assert fast[0].diverged and "strain" in fast[0].reason
    assert not fast[1].diverged
    assert fast[1].displacement == pytest.approx(slow[1].displacement, rel=1e-9, abs=0)


def test_simulate_records_the_same_trajectory():
    """A clamped cantilever: positions, scales and centres of mass of every recorded state."""
    structure = bar(6)
    physics = replace(PRETRAIN, duration=0.2)
    robots = [Robot(structure, rest_size=r) for r in random_batch(structure, 2, 8, low=0.8, high=1.2)[0]]
    fixed = structure.coords[:, 0] == 0
    fast = beam.simulate(robots, physics, record_every=50, fixed=fixed)
    slow = beam.simulate(robots, physics, record_every=50, fixed=fixed, fast=False)
    np.testing.assert_array_equal(fast.steps, slow.steps)
    np.testing.assert_array_equal(fast.scales, slow.scales)
    assert relative_error(fast.positions, slow.positions) < TOLERANCE
    assert relative_error(fast.com, slow.com) < TOLERANCE
    np.testing.assert_allclose(fast.positions[:, :, 0], slow.positions[:, :, 0], rtol=0, atol=0)  # the clamp
    assert fast.energy is None and beam.simulate(robots, physics, record_every=50, energy=True).energy is not None


def test_without_numba_the_numpy_model_runs_and_says_so_once(monkeypatch, capsys):
    monkeypatch.setattr(beam_fast, "AVAILABLE", False)
    beam._say_no_numba.cache_clear()
    physics = replace(PRETRAIN, duration=0.45)
    robots = [Robot(damage("three_quarter_body"))]
    first, second = beam.evaluate(robots, physics), beam.evaluate(robots, physics)
    lines = capsys.readouterr().err.splitlines()
    assert lines == ["mjshift: numba not installed; the reference beam model runs in numpy (slower)"]
    assert first == second == beam.evaluate(robots, physics, fast=False)
    beam._say_no_numba.cache_clear()


MOVING = 1.0
"""cm: reference cases that move further than this are walking gaits (as in test_beam)."""
REFERENCE = load_reference()  # shipped with the package (mjshift/data/voxelyze_reference.json)


@pytest.fixture(scope="module")
def fast_reference(reference_outcomes):
    return reference_outcomes(fast=True)


@pytest.mark.parametrize("index", range(len(REFERENCE)), ids=[c.name for c in REFERENCE])
def test_agrees_with_the_original_voxelyze(fast_reference, index):
    """As test_beam's bound for the numpy model: within 15 % for the gaits, 0.02 cm for those that barely move."""
    case, outcome = REFERENCE[index], fast_reference[index]
    assert not outcome.diverged
    if case.displacement > MOVING:
        assert outcome.displacement == pytest.approx(case.displacement, rel=0.15)
    else:
        assert outcome.displacement == pytest.approx(case.displacement, abs=0.02)


@pytest.mark.slow
def test_agrees_with_voxelyze_at_least_as_closely_as_the_numpy_model(fast_reference, reference_outcomes):
    """Every reference case: the same verdict, and no further from the original than the numpy model (+1e-9)."""
    slow = reference_outcomes(fast=False)  # shared with test_beam's check of the numpy model
    for case, a, b in zip(REFERENCE, fast_reference, slow):
        assert a.diverged == b.diverged, case.name
        assert abs(a.displacement - case.displacement) <= abs(b.displacement - case.displacement) + 1e-9 * abs(
            case.displacement
        ), case.name
        assert a.displacement == pytest.approx(b.displacement, rel=1e-9, abs=0), case.name

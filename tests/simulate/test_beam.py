"""The reference beam model: beam theory, growth, floor, energy, contacts, batching, divergence, and Voxelyze.

These test the numpy model (fast=False); test_beam_fast.py checks that the compiled one reproduces it.
"""

from dataclasses import replace
from functools import partial

import numpy as np
import pytest

from mjshift.fitness import WORST_FITNESS
from mjshift.physics import PRETRAIN
from mjshift.reference import load_reference
from mjshift.robot import Robot
from mjshift.simulate import beam_quat as quat
from mjshift.simulate import beam
from mjshift.simulate.beam import BeamConstants, BeamState, _Batch, _bond_loads
from mjshift.structure.bonds import NEARBY_HOPS, _hops, bonds
from mjshift.structure import QUADRUPED, Structure, damage
from mjshift.units import CM

evaluate = partial(beam.evaluate, fast=False)
simulate = partial(beam.simulate, fast=False)
STILL = replace(PRETRAIN, actuation=replace(PRETRAIN.actuation, amplitude=0.0))
"""The paper's physics with the drive off (growth still on)."""
E, L = PRETRAIN.material.youngs_modulus, PRETRAIN.voxel_size
EI = E * L**4 / 12.0  # Voxelyze's section stiffness: square section of side L, N m^2


def bar(n: int, height: int = 4) -> Structure:
    """n voxels in a row along x, at cell height z = height (clear of the floor)."""
    grid = np.zeros((n, 1, height + 1), dtype=bool)
    grid[:, 0, height] = True
    return Structure(grid, name=f"bar{n}")


def test_cantilever_deflects_as_euler_bernoulli_predicts():
    """A chain clamped at voxel 0 sags under its own weight as beam theory says.

    The model is a clamped Euler-Bernoulli beam of length l = (n - 1) L (the clamp is voxel 0's centre) whose
    weight is lumped at the n - 1 free voxel centres x_k = k L, P = m g each. For these point loads the exact tip
    deflection is sum_k P x_k^2 (3 l - x_k) / (6 EI). As a uniform load w = m g / L that is w l^4 / (8 EI) plus
    the tip voxel's unmatched half weight, (P / 2) l^3 / (3 EI); w l^4 / (8 EI) alone is 22 % low for 5 elements.
    Gravity is 0.1 m/s^2 so that the deflection (1.2 mm over 5 cm) stays in the linear range.
    """
    n, g = 6, 0.1
    structure = bar(n)
    physics = replace(STILL, gravity=g, duration=1.5)
    run = simulate([Robot(structure)], physics, record_every=500, fixed=structure.coords[:, 0] == 0)
    sag = run.positions[0, 0, -1, 2] - run.positions[0, -1, -1, 2]
    load, length = PRETRAIN.voxel_mass * g, (n - 1) * L
    x = np.arange(1, n) * L
    point_loads = np.sum(load * x**2 * (3 * length - x) / (6 * EI))
    uniform_plus_tip = (load / L) * length**4 / (8 * EI) + 0.5 * load * length**3 / (3 * EI)
    assert sag == pytest.approx(point_loads, rel=0.10)
    assert sag == pytest.approx(uniform_plus_tip, rel=0.10)
    np.testing.assert_allclose(run.positions[0, -1, 0], run.positions[0, 0, 0], atol=1e-9)  # the clamp holds


def test_free_chain_with_rest_size_1_5_cm_grows_to_1_5_times_its_length():
    structure = bar(5)
    physics = replace(STILL, gravity=0.0, duration=0.4)
    run = simulate([Robot(structure, rest_size=np.full(5, 1.5 * CM))], physics, record_every=1000)
    start, end = run.positions[0, 0], run.positions[0, -1]
    assert end[-1, 0] - end[0, 0] == pytest.approx(1.5 * (start[-1, 0] - start[0, 0]), rel=0.01)
    np.testing.assert_allclose(run.scales[0, -1], 1.5 * CM)


@pytest.fixture(scope="module")
def dropped_block():
    """A 3 x 3 x 2 block released 1 cm above the floor, drive off."""
    grid = np.zeros((3, 3, 3), dtype=bool)
    grid[:, :, 1:] = True
    structure = Structure(grid, name="block")
    return structure, simulate([Robot(structure)], replace(STILL, duration=0.8), record_every=20)


def test_dropped_block_comes_to_rest_on_the_floor_at_the_right_height(dropped_block):
    """Each bottom voxel carries two voxels' weight, so it sinks N / (2 E L) below z = L / 2."""
    structure, run = dropped_block
    bottom = structure.coords[:, 2] == 1
    sink = 2 * PRETRAIN.voxel_mass * PRETRAIN.gravity / (2 * E * L)
    final = run.positions[0, -1]
    assert final[bottom, 2].mean() == pytest.approx(0.5 * L - sink, abs=0.05 * sink)
    assert np.abs(run.positions[0, -1] - run.positions[0, -10]).max() < 1e-6  # at rest
    np.testing.assert_allclose(final[:, :2], run.positions[0, 0, :, :2], atol=1e-6)  # no lateral drift


def test_energy_never_grows_without_drive():
    """Kinetic + gravitational + elastic + floor + contact energy only falls while a lopsided body topples.

    The three-quarter body falls over during the init (reference-spec section 11): large rotations, large-angle
    bonds, friction and floor impacts. Its energy may rise by at most 1e-5 of itself between records (the
    symplectic integrator's energy error), and the fall is dissipated.
    """
    physics = replace(STILL, duration=1.0)
    run = simulate([Robot(damage("three_quarter_body"))], physics, record_every=10, energy=True, positions=False)
    energy = run.energy[0]
    assert run.com[0, -1, 2] < run.com[0, 0, 2] - 0.5 * CM  # it did fall over
    assert np.diff(energy).max() <= 1e-5 * energy[0]
    assert energy[-1] < energy[0] - PRETRAIN.voxel_mass * PRETRAIN.gravity * 35 * 0.5 * CM


def _rotated(state: BeamState, rotation: np.ndarray) -> BeamState:
    """A copy of state with every voxel's pose turned by the unit quaternion rotation (4,) about the origin."""
    q = rotation[:, None]
    return replace(
        state,
        position=quat.rotate(q, state.position),
        orientation=quat.mul(np.broadcast_to(q, state.orientation.shape), state.orientation),
        small=state.small.copy(),
    )


def test_beam_loads_turn_with_the_body_and_vanish_for_a_rigid_turn():
    """Bond forces are frame-independent in both angle modes, and a rigidly turned body at rest feels none."""
    rng = np.random.default_rng(1)
    c = BeamConstants.from_physics(PRETRAIN)
    batch = _Batch.build(damage("quarter_body"), 1, L)
    rest = BeamState.at_rest(batch, L)
    axis = rng.normal(size=3)
    rotation = np.concatenate(([np.cos(0.6)], np.sin(0.6) * axis / np.linalg.norm(axis)))
    rigid_force, rigid_moment, _ = _bond_loads(_rotated(rest, rotation), batch, c)
    assert np.abs(rigid_force).max() < 1e-9 and np.abs(rigid_moment).max() < 1e-11

    deformed = replace(rest, position=rest.position + rng.normal(scale=0.05 * L, size=rest.position.shape))
    twist = np.concatenate((np.ones((1, batch.n_voxels)), rng.normal(scale=0.02, size=(3, batch.n_voxels))))
    deformed.orientation = twist / np.linalg.norm(twist, axis=0)
    turned = _rotated(deformed, rotation)
    force, moment, _ = _bond_loads(deformed, batch, c)
    turned_force, turned_moment, _ = _bond_loads(turned, batch, c)
    assert 0 < (~deformed.small).sum() < len(deformed.small)  # both modes in use
    np.testing.assert_array_equal(turned.small, deformed.small)
    q = rotation[:, None]
    np.testing.assert_allclose(turned_force, quat.rotate(q, force), atol=1e-9 * np.abs(force).max())
    np.testing.assert_allclose(turned_moment, quat.rotate(q, moment), atol=1e-9 * np.abs(moment).max())


def test_bond_graph_of_the_quadruped():
    lat = bonds(QUADRUPED)
    assert np.bincount(lat.bond_axis).tolist() == [106, 106, 104]
    assert lat.surface.sum() == 120
    hops = _hops(lat.n_voxels, lat.bond_v1, lat.bond_v2)
    assert hops[lat.pair_i, lat.pair_j].min() == NEARBY_HOPS + 1
    assert lat.surface[lat.pair_i].all() and lat.surface[lat.pair_j].all()


def test_contact_pushes_apart_voxels_far_apart_in_the_bond_graph():
    """The grown tips of a U's arms (2 cm apart, 10 bonds apart) collide as 1.5 x 2 cm spheres."""
    grid = np.zeros((3, 1, 5), dtype=bool)
    grid[:, 0, 0] = True
    grid[[0, 2], 0, :] = True
    structure = Structure(grid, name="u")
    tips = np.flatnonzero(structure.coords[:, 2] == 4)
    robot = Robot(structure, rest_size=np.where(structure.coords[:, 2] == 4, 2 * CM, CM))
    run = simulate([robot], replace(STILL, gravity=0.0, duration=0.6), record_every=50)
    gap = run.positions[0, :, tips[1], 0] - run.positions[0, :, tips[0], 0]
    assert gap[0] == pytest.approx(2 * CM)
    assert gap.max() > 3 * CM  # without contact the arms would stay 2 cm apart


def test_travelling_wave_moves_the_legless_slab_along_minus_x():
    """A short run of one reference gait: Voxelyze's slab covers 8 cm in 4 s, along -x."""
    slab = damage("all_legs")
    (outcome,) = evaluate([Robot(slab, phase=slab.coords[:, 0] / 6.0)], replace(PRETRAIN, duration=1.4))
    dx = (outcome.com_end[0] - outcome.com_start[0]) / CM
    assert not outcome.diverged
    assert -2.5 < dx < -1.5


def test_batching_changes_speed_not_results():
    """Mixed structures, in any grouping: identical outcomes, in input order, run after run."""
    rng = np.random.default_rng(7)
    physics = replace(PRETRAIN, duration=0.45)
    robots = [
        Robot(s, rest_size=rng.uniform(0.5, 1.5, s.n_voxels) * CM, phase=rng.uniform(-1, 1, s.n_voxels))
        for s in (damage("three_quarter_body"), damage("half_body"), damage("three_quarter_body"))
    ]
    together = evaluate(robots, physics)
    alone = [evaluate([robot], physics)[0] for robot in robots]
    assert together == alone
    assert evaluate(robots, physics, batch_size=1) == together
    assert together[0] != together[2]


def test_diverged_robot_gets_the_worst_fitness():
    """Far beyond the stable timestep the bonds blow up; Voxelyze's strain > 100 rule catches it."""
    (outcome,) = evaluate(
        [Robot(damage("three_quarter_body"))], replace(PRETRAIN, beam=replace(PRETRAIN.beam, dt_frac=3.0), duration=0.5)
    )
    assert outcome.diverged and outcome.fitness == WORST_FITNESS
    assert "strain" in outcome.reason


MOVING = 1.0
"""cm: reference cases that move further than this are walking gaits; the others barely move."""
REFERENCE = load_reference()  # shipped with the package (mjshift/data/voxelyze_reference.json)


@pytest.fixture(scope="module")
def voxelyze_runs(reference_outcomes):
    """The numpy model's outcomes of every reference case (tests/simulate/conftest.py)."""
    return reference_outcomes(fast=False)


@pytest.mark.slow
@pytest.mark.parametrize("index", range(len(REFERENCE)), ids=[c.name for c in REFERENCE])
def test_agrees_with_the_original_voxelyze(voxelyze_runs, index):
    """Within 15 % of the original binary for the walking gaits; within 0.02 cm for the ones that barely move."""
    case, outcome = REFERENCE[index], voxelyze_runs[index]
    assert not outcome.diverged
    if case.displacement > MOVING:
        assert outcome.displacement == pytest.approx(case.displacement, rel=0.15)
    else:
        assert outcome.displacement == pytest.approx(case.displacement, abs=0.02)

from dataclasses import replace
from itertools import combinations
import math

import numpy as np
import pytest

from mjshift.export.inlets import GroupingCost, cluster_inlets, grouping_costs, kmeans_1d, largest_on_one_inlet
from mjshift.export.pressure import PURPLE, plan_pressures
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import mujoco
from mjshift.simulate.outcome import Outcome
from mjshift.structure import QUADRUPED, Structure
from mjshift.units import CM

ROW = Structure(np.ones((6, 1, 1), dtype=bool), name="row")
SHORT = replace(PRETRAIN, duration=0.7)


def row(sizes_cm, phase=None):
    return Robot(ROW, np.array(sizes_cm) * CM, phase)


def brute_force_cost(values, k):
    x = np.sort(values)
    best = math.inf
    for cuts in combinations(range(1, len(x)), k - 1):
        parts = np.split(x, cuts)
        best = min(best, sum(((p - p.mean()) ** 2).sum() for p in parts))
    return best


def test_kmeans_is_the_exact_least_squares_partition():
    rng = np.random.default_rng(3)
    for _ in range(20):
        values = rng.uniform(0.25, 2.0, 9)
        k = int(rng.integers(1, 5))
        labels = kmeans_1d(values, k)
        cost = sum(((values[labels == g] - values[labels == g].mean()) ** 2).sum() for g in range(k))
        assert cost == pytest.approx(brute_force_cost(values, k), abs=1e-12)
        means = [values[labels == g].mean() for g in range(k)]
        assert means == sorted(means)  # label 0: smallest values


def test_kmeans_never_splits_equal_values():
    labels = kmeans_1d(np.array([0.25] * 5 + [1.0, 2.0, 2.0]), 3)
    assert list(labels) == [0] * 5 + [1, 2, 2]
    with pytest.raises(ValueError, match="distinct"):
        kmeans_1d(np.array([1.0, 1.0, 2.0]), 3)


def test_paper_rule_largest_voxels_on_one_inlet():
    robot = row([0.5, 1.9, 1.2, 2.0, 1.5, 1.0], phase=np.linspace(-1, 1, 6))
    g = largest_on_one_inlet(robot, 3)
    assert list(g.inlet) == [0, 1, 0, 1, 1, 0]
    assert g.sizes == pytest.approx(((1.9 + 2.0 + 1.5) / 3 * CM,))
    np.testing.assert_allclose(g.robot.rest_size / CM, [1.0, 1.8, 1.0, 1.8, 1.8, 1.0])  # punctured: nominal
    np.testing.assert_array_equal(g.robot.phase, robot.phase)
    deflated = largest_on_one_inlet(robot, 3, punctured="deflated")
    np.testing.assert_allclose(deflated.robot.rest_size / CM, [0.5, 1.8, 1.0, 1.8, 1.8, 1.0])
    assert "inlet 1: 3 voxels at 1.800 cm; 3 atmospheric, 0 to deflate; rms change" in g.summary()
    assert "2 atmospheric, 1 to deflate (designed sizes below" in deflated.summary()  # 0.5 cm kept, 1.2 cm at 1 cm
    for grouping in (g, deflated):  # the grouping's counts are the grouped design's build actions
        counts = plan_pressures(grouping.robot, PURPLE, inlet=grouping.inlet).counts()
        assert f"{counts['atmospheric']} atmospheric, {counts['deflate']} to deflate" in grouping.summary()
        assert "punctured" not in grouping.summary()


def test_paper_rule_ties_and_limits():
    robot = row([1.5, 1.5, 1.5, 1.2, 0.9, 1.0])
    assert list(largest_on_one_inlet(robot, 2).inlet) == [1, 1, 0, 0, 0, 0]  # tie: earlier voxels first
    with pytest.raises(ValueError, match="more voxels than the 4 above the nominal"):
        largest_on_one_inlet(robot, 5)
    with pytest.raises(ValueError, match="count must lie in 1..6"):
        largest_on_one_inlet(robot, 0)
    with pytest.raises(ValueError, match="punctured must be one of"):
        largest_on_one_inlet(robot, 2, punctured="flat")


def test_cluster_inlets_puncture_the_smallest_group():
    robot = row([0.5, 0.5, 1.5, 1.5, 1.9, 1.9])
    two = cluster_inlets(robot, 2)
    assert list(two.inlet) == [0, 0, 2, 2, 1, 1] and two.sizes == pytest.approx((1.9 * CM, 1.5 * CM))
    np.testing.assert_allclose(two.robot.rest_size / CM, [1.0, 1.0, 1.5, 1.5, 1.9, 1.9])
    one = cluster_inlets(robot, 1)
    assert list(one.inlet) == [0, 0, 1, 1, 1, 1] and one.sizes == pytest.approx((1.7 * CM,))
    many = cluster_inlets(robot, 5)  # only three distinct sizes: two inlets at most
    assert many.n_inlets == 2 and list(many.inlet) == list(two.inlet)
    with pytest.raises(ValueError, match="n_inlets must be >= 1"):
        cluster_inlets(robot, 0)


def test_cluster_inlets_puncture_nominal_voxels_and_handle_uniform_robots():
    g = cluster_inlets(row([0.25, 0.25, 0.25, 0.25, 1.0, 1.2]), 1)  # 1.0 cm clusters with 1.2 cm but cannot inflate
    assert list(g.inlet) == [0, 0, 0, 0, 0, 1] and g.sizes == pytest.approx((1.2 * CM,))
    big = cluster_inlets(row([2.0] * 6), 1)
    assert list(big.inlet) == [1] * 6 and big.robot == big.original
    nominal = cluster_inlets(row([1.0] * 6), 3)
    assert nominal.n_inlets == 0 and list(nominal.inlet) == [0] * 6 and "no inlet" in nominal.summary()


def test_grouped_shape_has_one_pressure_per_line():
    rng = np.random.default_rng(5)
    robot = Robot(QUADRUPED, rng.uniform(0.25, 2.0, QUADRUPED.n_voxels) * CM)
    for g in (cluster_inlets(robot, 1), cluster_inlets(robot, 4), largest_on_one_inlet(robot, 44)):
        plan = plan_pressures(g.robot, PURPLE, inlet=g.inlet)  # raises if a line mixed sizes
        assert plan.n_inlets == g.n_inlets
        assert [n for _, _, n in plan.inlet_pressures()] == [int(np.sum(g.inlet == k + 1)) for k in range(g.n_inlets)]
    assert largest_on_one_inlet(robot, 44).robot.label.endswith("(1 inlet)")


def test_grouping_cost_simulates_both_robots():
    rng = np.random.default_rng(7)
    robot = Robot(QUADRUPED, rng.uniform(0.25, 2.0, QUADRUPED.n_voxels) * CM, QUADRUPED.coords[:, 0] / 6)
    grouping = largest_on_one_inlet(robot, 44)
    unchanged = cluster_inlets(Robot(QUADRUPED, np.full(QUADRUPED.n_voxels, 2 * CM), robot.phase), 1)
    cost, same = grouping_costs([grouping, unchanged], SHORT, nthread=1)
    expected = mujoco.evaluate([robot, grouping.robot], SHORT, nthread=1)
    assert (cost.original, cost.grouped) == tuple(expected)
    assert cost.ratio == pytest.approx(expected[1].displacement / expected[0].displacement)
    assert same.ratio == 1.0
    assert "designed" in cost.summary() and "grouped" in cost.summary()


def test_grouping_cost_ratio_is_nan_when_either_fails():
    moved = Outcome(2.0, (0.0, 0.0, 0.0), (0.02, 0.0, 0.0))
    assert math.isnan(GroupingCost(moved, Outcome.failed("boom")).ratio)
    assert math.isnan(GroupingCost(Outcome(0.0, (0, 0, 0), (0, 0, 0)), moved).ratio)
    assert "diverged" in GroupingCost(moved, Outcome.failed("boom")).summary()

"""Fewer air lines than voxels: group a shape's voxels onto inlets and see what the simplification costs.

The paper's physical robots had a single air inlet (Sec. "The transferal of recovery strategies to reality"): the
voxels with the largest rest volumes were connected to it, so they share one pressure and one rest size, and every
other voxel was punctured. Here:

- :func:`largest_on_one_inlet` is that rule with the number of connected voxels given (the paper connected 44: the
  36-voxel top layer and 8 torso corners below it).
- :func:`cluster_inlets` chooses the groups itself: the rest sizes are split into n_inlets + 1 groups by exact 1-D
  k-means (least squares, dynamic programming over the sorted sizes); the group of smallest sizes is punctured and
  the others become inlets 1..n (inlet 1 the largest). ``cluster_inlets(robot, 1)`` is the single-inlet case.

A line holds one pressure, so each inlet's voxels get one rest size: the mean of their sizes (the k-means centre).
A voxel at or below nominal size cannot be held above atmospheric pressure, so one that lands in an inlet's group
is punctured instead. A punctured voxel (pierced, open to the air, on no inlet) has no pressure difference across
its wall: it rests at the nominal size L (``punctured="nominal"``, the default: what the silicone cube does
unloaded). With ``punctured="deflated"`` voxels designed smaller than L keep their size, min(b, L), which mimics
the paper's intent that punctured voxels stand in for contraction. Phase offsets are kept: the cost measured is
that of the shape alone.

In the build actions of mjshift.export.pressure (inflate / atmospheric / deflate) the voxels on an inlet are
"inflate", the punctured ones at L "atmospheric" and the punctured ones kept below L "deflate"; the grouping's
summary counts them so.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Sequence

import numpy as np

from mjshift.export.pressure import ATMOSPHERIC_TOLERANCE
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate import mujoco
from mjshift.simulate.outcome import Outcome, displacement_ratio
from mjshift.units import CM

PUNCTURED_SIZES = ("nominal", "deflated")
"""What a punctured voxel's (one on no inlet) rest size becomes in the grouped design: L, or min(b, L)."""


@dataclass(frozen=True, eq=False)
class InletGrouping:
    """A shape simplified to a few air lines.

    Attributes:
      original: the designed robot.
      robot: the same robot with the grouped, quantised rest sizes.
      inlet: (n_voxels,) air line of each voxel, 1..n_inlets (1: largest size); 0 for punctured voxels.
      sizes: rest size of inlet k at index k - 1, m.
      punctured: what punctured voxels rest at, one of PUNCTURED_SIZES.
      voxel_size: the nominal edge L, m.
    """

    original: Robot
    robot: Robot
    inlet: np.ndarray
    sizes: tuple[float, ...]
    punctured: str
    voxel_size: float = CM

    @property
    def n_inlets(self) -> int:
        return len(self.sizes)

    def summary(self) -> str:
        """One line: each inlet's voxels and size, then the punctured voxels (on no inlet) in the build actions'
        words, "atmospheric" (resting at the nominal size) and "to deflate" (kept below it), and how far the rest
        sizes moved."""
        lines = ", ".join(f"inlet {k + 1}: {int(np.sum(self.inlet == k + 1))} voxels at {size / CM:.3f} cm"
                          for k, size in enumerate(self.sizes))
        off = self.inlet == 0
        below = off & (self.robot.rest_size / self.voxel_size - 1.0 < -ATMOSPHERIC_TOLERANCE)  # as plan_pressures
        kept = "" if self.punctured == "nominal" else " (designed sizes below nominal kept)"
        return (f"{lines or 'no inlet'}; {int(np.sum(off & ~below))} atmospheric, {int(np.sum(below))} to deflate"
                f"{kept}; rms change of rest size "
                f"{np.sqrt(np.mean((self.robot.rest_size - self.original.rest_size) ** 2)) / CM:.3f} cm")


def largest_on_one_inlet(robot: Robot, count: int, voxel_size: float = CM, punctured: str = "nominal") -> InletGrouping:
    """The paper's rule: the count voxels of largest rest size share one inlet; all others are punctured.

    Ties in rest size go to the voxel earlier in voxel order.

    Raises:
      ValueError: if count is not in 1..n_voxels, or the count-th largest voxel is not above nominal size.
    """
    n = robot.n_voxels
    if not 1 <= count <= n:
        raise ValueError(f"count must lie in 1..{n} (the robot's voxels), got {count}")
    order = np.argsort(-robot.rest_size, kind="stable")
    chosen = order[:count]
    n_inflated = int(np.sum(robot.rest_size > voxel_size))
    if count > n_inflated:
        raise ValueError(f"count {count} asks for more voxels than the {n_inflated} above the nominal "
                         f"{voxel_size / CM:g} cm: a voxel at or below nominal size cannot be inflated")
    groups = np.zeros(n, dtype=int)
    groups[chosen] = 1
    return _grouped(robot, groups, voxel_size, punctured)


def cluster_inlets(robot: Robot, n_inlets: int, voxel_size: float = CM, punctured: str = "nominal") -> InletGrouping:
    """Up to n_inlets air lines by 1-D k-means of the rest sizes into n_inlets + 1 groups; the smallest is punctured.

    With fewer distinct rest sizes than n_inlets + 1 there are that many groups. A robot with a single rest size
    has one group: on inlet 1 if it is above nominal, else punctured.

    Raises:
      ValueError: if n_inlets < 1.
    """
    if n_inlets < 1:
        raise ValueError(f"n_inlets must be >= 1, got {n_inlets}")
    rest = robot.rest_size
    n_groups = min(n_inlets + 1, len(np.unique(rest)))
    labels = kmeans_1d(rest, n_groups)  # 0: smallest sizes
    if n_groups == 1:
        groups = np.ones(len(rest), dtype=int)
    else:
        groups = np.where(labels == 0, 0, n_groups - labels)  # largest group -> inlet 1
    groups[rest <= voxel_size] = 0
    return _grouped(robot, groups, voxel_size, punctured)


def kmeans_1d(values: np.ndarray, k: int) -> np.ndarray:
    """Exact least-squares partition of 1-D values into k groups (Fisher's dynamic programme over sorted values).

    Equal values always share a group: the programme runs over the distinct values, weighted by their counts.

    Args:
      values: (n,) numbers.
      k: number of groups, 1 <= k <= number of distinct values.

    Returns:
      (n,) int labels 0..k-1, label 0 for the smallest values; every group is non-empty.
    """
    distinct, index, counts = np.unique(np.asarray(values, dtype=float), return_inverse=True, return_counts=True)
    n = len(distinct)
    if not 1 <= k <= n:
        raise ValueError(f"k must lie in 1..{n} (the number of distinct values), got {k}")
    w = np.concatenate([[0.0], np.cumsum(counts)])
    s1 = np.concatenate([[0.0], np.cumsum(counts * distinct)])
    s2 = np.concatenate([[0.0], np.cumsum(counts * distinct**2)])

    def cost(i, j):
        """Weighted sum of squared deviations of distinct[i:j] from their mean (i or j may be arrays)."""
        total = s1[j] - s1[i]
        return (s2[j] - s2[i]) - total * total / (w[j] - w[i])

    best = np.full((k, n + 1), math.inf)  # best[g, j]: distinct[:j] split into g + 1 groups
    start = np.zeros((k, n + 1), dtype=int)  # start[g, j]: where the last of those groups begins
    best[0, 1:] = cost(0, np.arange(1, n + 1))
    for g in range(1, k):
        for j in range(g + 1, n + 1):
            i = np.arange(g, j)
            candidates = best[g - 1, i] + cost(i, j)
            pick = int(np.argmin(candidates))
            best[g, j] = candidates[pick]
            start[g, j] = i[pick]
    group_of_distinct = np.zeros(n, dtype=int)
    j = n
    for g in range(k - 1, 0, -1):
        group_of_distinct[start[g, j]:j] = g
        j = start[g, j]
    return group_of_distinct[index.ravel()]


def _grouped(robot: Robot, groups: np.ndarray, voxel_size: float, punctured: str) -> InletGrouping:
    if punctured not in PUNCTURED_SIZES:
        raise ValueError(f"punctured must be one of {PUNCTURED_SIZES}, got {punctured!r}")
    rest = robot.rest_size
    grouped = np.full(len(rest), voxel_size) if punctured == "nominal" else np.minimum(rest, voxel_size)
    sizes = []
    for k in range(1, int(groups.max(initial=0)) + 1):  # lines emptied by puncturing are the last (smallest) ones
        members = groups == k
        sizes.append(float(np.mean(rest[members])))
        grouped[members] = sizes[-1]
    label = f"{robot.label} ({len(sizes)} inlet{'s' if len(sizes) != 1 else ''})".strip()
    return InletGrouping(robot, Robot(robot.structure, grouped, robot.phase, label=label), groups, tuple(sizes),
                         punctured, voxel_size)


@dataclass(frozen=True)
class GroupingCost:
    """The designed and the grouped robot simulated with the same physics (MuJoCo engine)."""

    original: Outcome
    grouped: Outcome

    @property
    def ratio(self) -> float:
        """Grouped / designed displacement; nan if either diverged or the designed robot did not move."""
        return displacement_ratio(self.grouped, self.original)

    def summary(self) -> str:
        def shown(outcome: Outcome) -> str:
            return "diverged" if outcome.diverged else f"{outcome.displacement:.3f} cm"
        return (f"displacement designed {shown(self.original)}, grouped {shown(self.grouped)} "
                f"(ratio {self.ratio:.3f})")


def grouping_costs(groupings: Sequence[InletGrouping], physics: Physics, nthread: int = 0) -> list[GroupingCost]:
    """Simulates each grouping's designed and grouped robot in one MuJoCo batch; one GroupingCost per grouping."""
    robots = [robot for g in groupings for robot in (g.original, g.robot)]
    outcomes = mujoco.evaluate(robots, physics, nthread=nthread)
    return [GroupingCost(outcomes[2 * i], outcomes[2 * i + 1]) for i in range(len(groupings))]

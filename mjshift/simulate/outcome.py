"""What an engine returns: an Outcome per robot, and on request the recorded Trajectory of a batch."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mjshift.fitness import WORST_FITNESS, displacement


@dataclass(frozen=True)
class Outcome:
    """The result of simulating one robot; a frozen value, so outcomes compare with ==.

    Attributes:
      displacement: |CM(end) - CM(start)| in voxel lengths (cm), or nan if diverged.
      com_start: (x, y, z) centre of mass at the first state after the drive starts, m.
      com_end: (x, y, z) centre of mass at the end, m.
      diverged: True if the simulation blew up; then ``fitness`` is WORST_FITNESS.
      reason: why it diverged ("" otherwise).
    """

    displacement: float
    com_start: tuple[float, float, float]
    com_end: tuple[float, float, float]
    diverged: bool = False
    reason: str = ""

    @property
    def fitness(self) -> float:
        """The displacement, or WORST_FITNESS for a diverged robot."""
        return WORST_FITNESS if self.diverged else self.displacement

    @classmethod
    def failed(cls, reason: str) -> Outcome:
        nan3 = (float("nan"),) * 3
        return cls(float("nan"), nan3, nan3, diverged=True, reason=reason)


def batch_outcomes(alive: np.ndarray, reasons, com_start: np.ndarray, com_end: np.ndarray,
                   voxel_size: float) -> list[Outcome]:
    """One Outcome per simulation of a batch: failed with its reason where not alive, else the displacement of the
    centre of mass from com_start to com_end.

    Args:
      alive: (nsim,) bool; reasons: (nsim,) failure reasons; com_start, com_end: (nsim, 3) m; voxel_size: L, m.
    """
    outcomes = []
    for sim in range(len(alive)):
        if not alive[sim]:
            outcomes.append(Outcome.failed(reasons[sim]))
            continue
        outcomes.append(Outcome(
            displacement=displacement(com_start[sim], com_end[sim], voxel_size),
            com_start=tuple(float(v) for v in com_start[sim]),
            com_end=tuple(float(v) for v in com_end[sim]),
        ))
    return outcomes


def displacement_ratio(numerator: Outcome, denominator: Outcome) -> float:
    """numerator / denominator displacement; nan if either diverged or the denominator did not move."""
    if numerator.diverged or denominator.diverged or denominator.displacement == 0:
        return float("nan")
    return numerator.displacement / denominator.displacement


def transfer(mujoco: Outcome, reference: Outcome) -> float:
    """How much of a robot's MuJoCo displacement holds in the reference beam model: reference / MuJoCo
    displacement, dimensionless (1 = all of it). The one definition of "transfer" in mjshift: the cross-check, the
    pre-export check and a campaign's transfer.csv all use it. nan if either engine diverged or the robot did not
    move in MuJoCo."""
    return displacement_ratio(reference, mujoco)


@dataclass(frozen=True)
class Trajectory:
    """Recorded states of a batch of robots of one structure (what the renderer draws).

    Attributes:
      time: (nframe,) times of the frames, s.
      positions: (nsim, nframe, n_voxels, 3) voxel centres, m.
      scales: (nsim, nframe, n_voxels) voxel edge lengths in force at each frame, m.
    """

    time: np.ndarray
    positions: np.ndarray
    scales: np.ndarray

"""Cross-check before export: does the design also move in the reference beam model (the Voxelyze algorithm)?

A shape evolved in MuJoCo may exploit something the lattice gets wrong. Before a design is sent to hardware or to
Voxelyze it is re-simulated in :mod:`mjshift.simulate.beam`, and its transfer

    beam displacement / MuJoCo displacement     (mjshift.simulate.outcome.transfer)

is compared with a threshold: below it (or if either engine diverged, or it did not move in MuJoCo) export is
refused unless forced.
"""

from __future__ import annotations

from dataclasses import dataclass
import math

from mjshift.crosscheck import crosscheck
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate.outcome import Outcome, transfer
from mjshift.errors import MjshiftError

DEFAULT_THRESHOLD = 0.5
"""Refuse export when the beam model gives less than half the MuJoCo displacement."""


class TransferRefused(MjshiftError, RuntimeError):
    """The design failed the pre-export cross-check and export was not forced."""


@dataclass(frozen=True)
class TransferCheck:
    """One robot in both engines, and the verdict.

    Attributes:
      mujoco: the MuJoCo outcome (displacement in cm).
      beam: the reference beam model's outcome.
      threshold: the smallest acceptable transfer (beam / MuJoCo displacement).
    """

    mujoco: Outcome
    beam: Outcome
    threshold: float = DEFAULT_THRESHOLD

    @property
    def transfer(self) -> float:
        """beam / MuJoCo displacement (mjshift.simulate.outcome.transfer); nan if either diverged or the design
        did not move in MuJoCo."""
        return transfer(self.mujoco, self.beam)

    @property
    def ratio(self) -> float:
        """Deprecated name of ``transfer``."""
        return self.transfer

    @property
    def passed(self) -> bool:
        return not math.isnan(self.transfer) and self.transfer >= self.threshold

    def summary(self) -> str:
        def shown(outcome: Outcome) -> str:
            return f"diverged ({outcome.reason})" if outcome.diverged else f"{outcome.displacement:.3f} cm"
        verdict = "passes" if self.passed else "FAILS"
        return (f"transfer ratio beam/MuJoCo {self.transfer:.3f} (MuJoCo {shown(self.mujoco)}, beam {shown(self.beam)}): "
                f"{verdict} the threshold {self.threshold:g}")


def transfer_check(robot: Robot, physics: Physics, threshold: float = DEFAULT_THRESHOLD,
                   nthread: int = 0) -> TransferCheck:
    """Simulates the robot in both engines with the same physics (the beam model costs ~5 s per 4.4 s quadruped).

    Raises:
      ValueError: if threshold is negative or not finite.
    """
    if not (math.isfinite(threshold) and threshold >= 0):
        raise ValueError(f"threshold must be a finite number >= 0, got {threshold}")
    (row,) = crosscheck([robot], physics, nthread=nthread).rows
    return TransferCheck(mujoco=row.mujoco, beam=row.beam, threshold=threshold)


def require_transfer(check: TransferCheck, force: bool = False) -> None:
    """Raises TransferRefused if the check failed, unless force is set."""
    if not check.passed and not force:
        raise TransferRefused(f"export refused: {check.summary()}; the design does not transfer to the reference "
                              "beam model. Pass force to export it anyway.")

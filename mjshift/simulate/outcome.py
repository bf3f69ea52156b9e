"""What an engine returns for one robot."""

from __future__ import annotations

from dataclasses import dataclass

from mjshift.fitness import WORST_FITNESS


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

"""Cross-check: the same robots in a MuJoCo engine and in the reference beam model (Voxelyze's algorithm).

The MuJoCo engine is MuJoCo C ("mujoco", the default) or MuJoCo Warp ("warp", the gpu extra): the same lattice in
float32 (mjshift.simulate.MUJOCO_ENGINES). Over a set of robots it reports each displacement in both engines,
its transfer (beam / MuJoCo, mjshift.simulate.outcome.transfer), the median transfer and the Spearman rank
correlation: the question evolution cares about is whether MuJoCo ranks robots as the original simulator would.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
import io
import math
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
from scipy import stats

from mjshift.evolve.genome import Encoding, random_genome
from mjshift.physics import Physics
from mjshift.records.atomic import atomic_write, output_directory
from mjshift.robot import Robot
from mjshift.simulate import LABELS, MUJOCO_ENGINES, beam, check, evaluator, require
from mjshift.simulate.outcome import Outcome, transfer
from mjshift.structure import Structure

BEAM_BATCH = 50
"""Robots the beam model simulates together (beam.evaluate's default batch size)."""


@dataclass(frozen=True)
class CrossCheckRow:
    """One robot in both engines: ``mujoco`` is the outcome in the cross-check's MuJoCo engine (C or Warp)."""

    label: str
    mujoco: Outcome
    beam: Outcome

    @property
    def transfer(self) -> float:
        """beam / MuJoCo displacement (mjshift.simulate.outcome.transfer); nan if either diverged or MuJoCo's
        displacement is 0."""
        return transfer(self.mujoco, self.beam)

    @property
    def ratio(self) -> float:
        """Deprecated (use ``transfer``): MuJoCo / beam displacement, the inverse of the transfer."""
        return transfer(self.beam, self.mujoco)


@dataclass(frozen=True)
class CrossCheck:
    """A set of robots in both engines, with the agreement statistics over those that diverged in neither.

    Attributes:
      rows: one CrossCheckRow per robot.
      engine: the MuJoCo engine of the rows' ``mujoco`` outcomes, "mujoco" or "warp".
    """

    rows: tuple[CrossCheckRow, ...]
    engine: str = "mujoco"

    @property
    def valid(self) -> list[CrossCheckRow]:
        return [r for r in self.rows if not (r.mujoco.diverged or r.beam.diverged)]

    @property
    def spearman(self) -> float:
        """Spearman rank correlation of the two engines' displacements (nan for fewer than 3 robots)."""
        valid = self.valid
        if len(valid) < 3:
            return math.nan
        return float(stats.spearmanr([r.mujoco.displacement for r in valid],
                                     [r.beam.displacement for r in valid]).statistic)

    @property
    def median_transfer(self) -> float:
        """The median of the rows' transfer (beam / MuJoCo) over those with one; nan if none has."""
        transfers = [r.transfer for r in self.valid if not math.isnan(r.transfer)]
        return float(np.median(transfers)) if transfers else math.nan

    @property
    def median_ratio(self) -> float:
        """Deprecated (use ``median_transfer``): the median of the rows' MuJoCo / beam displacement."""
        ratios = [r.ratio for r in self.valid if not math.isnan(r.ratio)]
        return float(np.median(ratios)) if ratios else math.nan

    def summary(self) -> str:
        diverged = len(self.rows) - len(self.valid)
        return (f"{len(self.rows)} robots ({diverged} diverged in either engine): Spearman {self.spearman:.3f}, "
                f"median transfer (beam / {LABELS[self.engine]}) {self.median_transfer:.3f}")


def crosscheck(robots: Sequence[Robot], physics: Physics, labels: Sequence[str] | None = None,
               nthread: int = 0, beam_outcomes: Sequence[Outcome] | None = None,
               progress: Callable[[str, int], None] | None = None, engine: str = "mujoco") -> CrossCheck:
    """Simulates robots in a MuJoCo engine and in the beam model with the same physics.

    Args:
      robots: the robots (any structures).
      physics: one configuration for both (MuJoCo uses physics.mujoco, the beam model physics.beam).
      labels: a name per robot (default: robot.label or its index).
      nthread: MuJoCo threads (0: all CPUs; Warp ignores it).
      beam_outcomes: the beam model's outcomes if already known (it is the slow engine on a CPU), else simulated.
      progress: if given, called as progress(name, 0) when an engine ("beam", then ``engine``) starts and
        progress(name, n) each time it has simulated n more robots (the beam model in its batches of
        BEAM_BATCH robots, the MuJoCo engine all at once); the numbers do not depend on it.
      engine: the MuJoCo engine, "mujoco" (MuJoCo C) or "warp" (MuJoCo Warp; the gpu extra).

    Raises:
      ConfigurationError: for an engine that is not a MuJoCo engine.
      MjshiftError: for "warp" without mujoco-warp installed (one line naming the extra), before any simulation.
    """
    require(check(engine, MUJOCO_ENGINES))
    labels = list(labels) if labels is not None else [r.label or str(i) for i, r in enumerate(robots)]
    if len(labels) != len(robots):
        raise ValueError(f"got {len(labels)} labels for {len(robots)} robots")
    report = progress or (lambda engine, n: None)
    if beam_outcomes is not None:
        reference = list(beam_outcomes)
    else:
        report("beam", 0)
        reference = []
        for first in range(0, len(robots), BEAM_BATCH):  # beam.evaluate's own batches: the same numbers and speed
            reference += beam.evaluate(robots[first:first + BEAM_BATCH], physics, batch_size=BEAM_BATCH)
            report("beam", len(robots[first:first + BEAM_BATCH]))
    if len(reference) != len(robots):
        raise ValueError(f"got {len(reference)} beam outcomes for {len(robots)} robots")
    report(engine, 0)
    ours = evaluator(engine)(robots, physics, nthread=nthread)
    report(engine, len(robots))
    return CrossCheck(tuple(CrossCheckRow(l, m, b) for l, m, b in zip(labels, ours, reference)), engine)


def random_controllers(structure: Structure, n: int, rng: np.random.Generator) -> list[Robot]:
    """n robots of 1 cm voxels driven by fresh random phase CPPNs (as evolution's generation 0 draws them)."""
    encoding = Encoding(evolve="phase", grid_shape=structure.shape)
    return [Robot.from_grids(structure, phase_grid=random_genome(encoding, rng)[1].phase, label=f"controller {i}")
            for i in range(n)]


def random_shapes(structure: Structure, n: int, rng: np.random.Generator, phase: np.ndarray) -> list[Robot]:
    """n robots with one controller, (n_voxels,) cycles, and fresh random rest-size CPPNs (0.25-2 cm)."""
    encoding = Encoding(evolve="rest_size", grid_shape=structure.shape)
    return [Robot(structure, structure.from_grid(random_genome(encoding, rng)[1].rest_size), phase,
                  label=f"shape {i}") for i in range(n)]


def write_csv(check: CrossCheck, path: str | Path) -> Path:
    """One row per robot: label, both displacements (cm), transfer (beam / MuJoCo), divergence flags, and the
    MuJoCo engine of mujoco_cm ("mujoco" or "warp")."""
    path = Path(path)
    output_directory(path.parent)
    f = io.StringIO(newline="")
    writer = csv.writer(f)
    writer.writerow(["label", "mujoco_cm", "beam_cm", "transfer", "mujoco_diverged", "beam_diverged", "engine"])
    for r in check.rows:
        writer.writerow([r.label, f"{r.mujoco.displacement:.6g}", f"{r.beam.displacement:.6g}", f"{r.transfer:.6g}",
                         int(r.mujoco.diverged), int(r.beam.diverged), check.engine])
    return atomic_write(path, f.getvalue())

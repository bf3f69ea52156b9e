"""What a campaign has run so far against what its design asks for.

Expected cells: pretrain (scenario "intact", option "pretrain") with n_pretrain runs, recovery with n_controllers
runs per scenario and option, and size_effect ("intact", "big") with size_effect_runs runs. Controllers and runs
are numbered from 0. A run is finished when its last logged generation reaches the design's generation count for
its experiment (generations run 0..G) and its relative value is known; a run in which every robot diverged is
present but said so, and left out of the statistics.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mjshift.fitness import WORST_FITNESS
from mjshift.records.layout import INTACT
from mjshift.report.load import Campaign


@dataclass(frozen=True)
class CellStatus:
    """Progress of one (experiment, scenario, option) cell.

    Attributes:
      experiment, scenario, option: the cell.
      expected: runs the design asks for, or None if it does not say.
      present: controller indices with at least one logged generation.
      target_generation: the design's last generation for this experiment, or None if it does not say.
      short: (controller, last logged generation) of present runs that have not reached target_generation.
      unscored: controllers whose last relative value is NaN (their predamage reference is not known yet); they
        are left out of the statistics on relative displacement.
      diverged: controllers in which every robot diverged (RunCurve.diverged: best -1e7, the failed-evaluation
        fitness); they are present, and left out of every statistic and figure.
    """

    experiment: str
    scenario: str
    option: str
    expected: int | None
    present: tuple[int, ...]
    target_generation: int | None
    short: tuple[tuple[int, int], ...]
    unscored: tuple[int, ...]
    diverged: tuple[int, ...] = ()

    @property
    def name(self) -> str:
        return f"{self.experiment}/{self.scenario}/{self.option}"

    @property
    def complete(self) -> bool:
        """True only if the expected count and generations are known and met."""
        return (self.expected is not None and self.target_generation is not None
                and len(self.present) >= self.expected and not self.short and not self.unscored
                and not self.diverged)

    def describe(self) -> list[str]:
        """Lines saying what is missing; empty when complete."""
        lines = []
        if self.expected is None:
            lines.append(f"{self.name}: {len(self.present)} runs present, expected count unknown")
        elif len(self.present) < self.expected:
            absent = sorted(set(range(self.expected)) - set(self.present))
            lines.append(f"{self.name}: {len(self.present)} of {self.expected} runs present"
                         f" (missing {_ranges(absent)})")
        if self.target_generation is None:
            lines.append(f"{self.name}: target generation unknown")
        for controller, last in self.short:
            lines.append(f"{self.name}: run {controller} at generation {last} of {self.target_generation}")
        if self.unscored:
            lines.append(f"{self.name}: no relative value yet for runs {_ranges(list(self.unscored))}")
        if self.diverged:
            lines.append(f"{self.name}: every robot diverged in run{'s' * (len(self.diverged) > 1)} "
                         f"{_ranges(list(self.diverged))} (best {WORST_FITNESS:.4g} cm, the failed-evaluation "
                         "fitness); left out of the statistics, champions marked diverged")
        return lines


def expected_cells(campaign: Campaign) -> list[tuple[str, str, str, int | None]]:
    """(experiment, scenario, option, expected runs) of every cell the design asks for, in report order."""
    design = campaign.design
    cells = [("pretrain", INTACT, "pretrain", design.n_pretrain)]
    cells += [("recovery", scenario, option, design.n_controllers)
              for scenario in design.scenarios for option in design.options]
    cells.append(("size_effect", INTACT, "big", design.size_effect_runs))
    return cells


def completeness(campaign: Campaign) -> list[CellStatus]:
    """The status of every expected cell, in report order."""
    statuses = []
    for experiment, scenario, option, expected in expected_cells(campaign):
        target = campaign.design.generations.get(experiment)
        runs = campaign.cell(experiment, scenario, option, diverged=True)
        short = tuple((run.controller, run.last_generation) for run in runs
                      if target is not None and run.last_generation < target)
        unscored = tuple(run.controller for run in runs if np.isnan(run.final_relative) and not run.diverged)
        diverged = tuple(run.controller for run in runs if run.diverged)
        statuses.append(CellStatus(experiment, scenario, option, expected,
                                   tuple(run.controller for run in runs), target, short, unscored, diverged))
    return statuses


def unexpected_cells(campaign: Campaign) -> list[str]:
    """Names of cells in curves.csv that the design does not ask for (reported, not analysed)."""
    wanted = {cell[:3] for cell in expected_cells(campaign)}
    found = {key[:3] for key in campaign.runs}
    return sorted("/".join(cell) for cell in found - wanted)


def missing_lines(campaign: Campaign) -> list[str]:
    """Everything a reader should know is missing or odd, one line each; empty for a finished campaign."""
    lines = list(campaign.design.problems) + list(campaign.problems)
    for status in completeness(campaign):
        lines += status.describe()
    lines += [f"{name}: in curves.csv but not in the design; not analysed" for name in unexpected_cells(campaign)]
    return lines


def _ranges(numbers: list[int]) -> str:
    """Sorted integers as "0-3, 7, 9-10"."""
    spans = []
    for number in numbers:
        if spans and number == spans[-1][1] + 1:
            spans[-1][1] = number
        else:
            spans.append([number, number])
    return ", ".join(f"{a}" if a == b else f"{a}-{b}" for a, b in spans)

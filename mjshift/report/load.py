"""Reading a campaign directory for the report: its design, its curves and its champions.

The files and their layout are mjshift.records' (layout, curves, campaign_file, champion). A run is one (experiment, scenario, option, controller) quadruple. Nothing here assumes the campaign is finished:
missing keys, runs and files are reported by :mod:`mjshift.report.completeness`, not raised.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from mjshift.records.curves import RunCurve, read_curves
from mjshift.records.campaign_file import Design, read_design, recorded_confirmation
from mjshift.records.layout import CURVES_FILE, RunKey, campaign_directory
from mjshift.structure import DAMAGES


@dataclass(frozen=True)
class Campaign:
    """A campaign directory as read, finished or not.

    Attributes:
      path: the directory.
      design: what was meant to run.
      runs: every run found in curves.csv, by key (experiment, scenario, option, controller), diverged ones
        included (``cell`` leaves them out).
      problems: lines about unreadable or absent files (e.g. no curves.csv yet).
    """

    path: Path
    design: Design
    runs: dict[tuple[str, str, str, int], RunCurve]
    problems: tuple[str, ...]

    def cell(self, experiment: str, scenario: str, option: str, diverged: bool = False) -> list[RunCurve]:
        """The runs of one experiment, scenario and option that the statistics use, by controller index (empty if
        none): those in which every robot diverged (RunCurve.diverged, best_fitness -1e7) are left out, unless
        ``diverged`` is True (then every run of the cell is given)."""
        found = [run for key, run in self.runs.items() if key[:3] == (experiment, scenario, option)
                 and (diverged or not run.diverged)]
        return sorted(found, key=lambda run: run.controller)

    @property
    def diverged(self) -> list[RunCurve]:
        """The runs in which every robot diverged (RunCurve.diverged), in curves.csv order."""
        return [run for run in self.runs.values() if run.diverged]


def champion_path(campaign_dir: Path, key: tuple[str, str, str, int]) -> Path:
    """Where the run with key (experiment, scenario, option, controller) keeps its champion.npz."""
    return RunKey(*key).champion_path(campaign_dir)


def _paper_order(names) -> tuple[str, ...]:
    order = {name: i for i, name in enumerate(DAMAGES)}
    return tuple(sorted(set(names), key=lambda name: (order.get(name, len(order)), name)))


def load_campaign(campaign_dir: Path) -> Campaign:
    """Reads a campaign directory, finished or partial.

    Args:
      campaign_dir: the directory holding campaign.json (and, once runs have started, curves.csv).

    Returns:
      The campaign. If the design lacks scenarios or options, those found in curves.csv are used instead (damage
      scenarios in the paper's order) and the design's problems say so.

    Raises:
      CampaignFileError: if there is no readable campaign.json (mjshift.records.campaign_file).
    """
    campaign_dir = campaign_directory(campaign_dir)
    design = read_design(campaign_dir)
    curves_path = campaign_dir / CURVES_FILE
    if curves_path.is_file():
        runs, problems = read_curves(curves_path)
    else:
        runs, problems = {}, ("no curves.csv yet: no run has logged a generation",)
    recovery = [key for key in runs if key[0] == "recovery"]
    if not design.scenarios:
        design = replace(design, scenarios=_paper_order(key[1] for key in recovery),
                          problems=design.problems + ("scenarios taken from curves.csv",))
    if not design.options:
        design = replace(design, options=tuple(sorted({key[2] for key in recovery})),
                          problems=design.problems + ("options taken from curves.csv",))
    return Campaign(campaign_dir, design, runs, problems)


def champion_code_versions(campaign: Campaign) -> dict[str, int]:
    """How many of the campaign's champion files each code version finished (their metadata's code_version), in
    order of first appearance over the runs of curves.csv; runs without a readable champion are not counted (the
    completeness check names them)."""
    from mjshift.records.champion import ChampionError, load_champion

    counts: dict[str, int] = {}
    for key in campaign.runs:
        path = champion_path(campaign.path, key)
        if not path.is_file():
            continue
        try:
            version = str(load_champion(path).metadata.get("code_version", "unknown"))
        except ChampionError:
            continue
        counts[version] = counts.get(version, 0) + 1
    return counts


def confirmations(campaign: Campaign) -> int:
    """How many robots per generation the campaign's evolution confirmed in the reference (its recorded
    transfer_aware, K: mjshift.records.campaign_file.recorded_confirmation): above 0, every fitness it recorded
    (champion files, curves.csv) is the confirmed fitness of mjshift.evolve.confirm, not a MuJoCo displacement;
    0 for MuJoCo-only evolution or a record that does not say."""
    recorded = recorded_confirmation(campaign.path)
    return recorded[0] if recorded is not None else 0


def stack_runs(runs: list[RunCurve], column: str) -> tuple[np.ndarray, np.ndarray]:
    """Aligns runs on their generations.

    Args:
      runs: the runs of one cell.
      column: "relative" or "best_fitness".

    Returns:
      (generation, values): (g,) int, the union of the runs' generations, and (n_runs, g) float values, NaN where
      a run has not logged that generation.
    """
    if not runs:
        return np.zeros(0, dtype=int), np.zeros((0, 0))
    generation = np.unique(np.concatenate([run.generation for run in runs]))
    values = np.full((len(runs), len(generation)), np.nan)
    for row, run in enumerate(runs):
        values[row, np.searchsorted(generation, run.generation)] = getattr(run, column)
    return generation, values

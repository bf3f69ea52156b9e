"""Reading a campaign directory: its design (campaign.json), its curves (curves.csv) and its champions (.npz).

The directory layout is fixed by the campaign layer::

    campaign.json   {"preset", "config", "code_version", "design": {"scenarios", "options", "n_pretrain",
                     "n_controllers", "generations": {"pretrain", "recovery", "size_effect"}}}
    curves.csv      experiment,scenario,option,controller,generation,best_fitness,relative
    pretrain/run_<k>/champion.npz
    recovery/<scenario>/<option>/controller_<c>/champion.npz
    size_effect/big/run_<k>/champion.npz

A run is one (experiment, scenario, option, controller) quadruple. Nothing here assumes the campaign is finished:
missing keys, runs and files are reported by :mod:`mjshift.report.completeness`, not raised.
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from mjshift.structure import DAMAGES

EXPERIMENTS = ("pretrain", "recovery", "size_effect")
"""The three kinds of run in curves.csv, in the order a campaign runs them."""
INTACT = "intact"
"""The scenario name of pretrain and size-effect runs."""
CURVE_COLUMNS = ("experiment", "scenario", "option", "controller", "generation", "best_fitness", "relative")


@dataclass(frozen=True)
class Design:
    """What the campaign was meant to run, from campaign.json's "design".

    Attributes:
      preset: the campaign preset's name, e.g. "smoke" or "paper".
      code_version: the package version that ran it.
      scenarios: damage scenario names in the order to report them.
      options: recovery options, e.g. ("shape", "control").
      n_pretrain: predamage runs expected, or None if the design does not say.
      n_controllers: runs expected per scenario and option, or None if the design does not say.
      size_effect_runs: enlarged-quadruped runs expected (the optional design key "size_effect_runs"), or None.
      generations: last generation per experiment ({"pretrain": G, ...}); an experiment absent here is unknown.
      problems: one line per key the design lacks (empty for a complete design).
    """

    preset: str
    code_version: str
    scenarios: tuple[str, ...]
    options: tuple[str, ...]
    n_pretrain: int | None
    n_controllers: int | None
    size_effect_runs: int | None
    generations: dict[str, int]
    problems: tuple[str, ...]


@dataclass(frozen=True)
class RunCurve:
    """One run's best-so-far curve.

    Attributes:
      experiment, scenario, option, controller: the run's key, as in curves.csv.
      generation: (g,) int generations logged, increasing.
      best_fitness: (g,) best displacement so far, cm.
      relative: (g,) best_fitness / the predamage reference displacement (recovery: the paired champion's;
        pretrain and size_effect: the mean champion's), dimensionless; NaN while that reference is not known.
    """

    experiment: str
    scenario: str
    option: str
    controller: int
    generation: np.ndarray
    best_fitness: np.ndarray
    relative: np.ndarray

    @property
    def key(self) -> tuple[str, str, str, int]:
        return (self.experiment, self.scenario, self.option, self.controller)

    @property
    def last_generation(self) -> int:
        return int(self.generation[-1])

    @property
    def final_relative(self) -> float:
        """The run's statistic: relative at its last logged generation (NaN if not known yet)."""
        return float(self.relative[-1])

    @property
    def final_fitness(self) -> float:
        """best_fitness at the last logged generation, cm."""
        return float(self.best_fitness[-1])


@dataclass(frozen=True)
class Campaign:
    """A campaign directory as read, finished or not.

    Attributes:
      path: the directory.
      design: what was meant to run.
      runs: every run found in curves.csv, by key (experiment, scenario, option, controller).
      problems: lines about unreadable or absent files (e.g. no curves.csv yet).
    """

    path: Path
    design: Design
    runs: dict[tuple[str, str, str, int], RunCurve]
    problems: tuple[str, ...]

    def cell(self, experiment: str, scenario: str, option: str) -> list[RunCurve]:
        """The runs of one experiment, scenario and option, by controller index (empty if none)."""
        found = [run for key, run in self.runs.items() if key[:3] == (experiment, scenario, option)]
        return sorted(found, key=lambda run: run.controller)


@dataclass(frozen=True)
class Champion:
    """A run's best individual, from champion.npz.

    Attributes:
      occupied: (6, 6, 5) bool cells holding a voxel.
      rest_size: (6, 6, 5) resting edge length per cell, m (0 where empty).
      phase: (6, 6, 5) phase offset per cell, cycles.
      fitness: its displacement, cm.
      metadata: the decoded metadata_json (experiment, scenario, option, controller, generation, ...).
    """

    occupied: np.ndarray
    rest_size: np.ndarray
    phase: np.ndarray
    fitness: float
    metadata: dict


def read_design(path: Path) -> Design:
    """Reads campaign.json.

    Args:
      path: the campaign.json file.

    Returns:
      The design; keys it lacks become None (or empty) with a line in ``problems``. Unknown extra keys are ignored.

    Raises:
      FileNotFoundError: if the file does not exist (the directory is not a campaign).
      ValueError: if it is not a JSON object.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path.parent} is not a campaign directory: no campaign.json")
    document = json.loads(path.read_text())
    if not isinstance(document, dict):
        raise ValueError(f"{path}: expected a JSON object, got {type(document).__name__}")
    design = document.get("design", {})
    problems = []
    if "design" not in document:
        problems.append("campaign.json has no 'design': expected runs and generations are unknown")

    def need(key, default):
        if key in design:
            return design[key]
        if "design" in document:
            problems.append(f"campaign.json design has no {key!r}")
        return default

    generations = need("generations", {})
    for experiment in EXPERIMENTS:
        if "generations" in design and experiment not in generations:
            problems.append(f"campaign.json design.generations has no {experiment!r}")
    n_pretrain, n_controllers = need("n_pretrain", None), need("n_controllers", None)
    return Design(
        preset=str(document.get("preset", "unknown")),
        code_version=str(document.get("code_version", "unknown")),
        scenarios=tuple(need("scenarios", ())),
        options=tuple(need("options", ())),
        n_pretrain=None if n_pretrain is None else int(n_pretrain),
        n_controllers=None if n_controllers is None else int(n_controllers),
        size_effect_runs=None if design.get("size_effect_runs") is None else int(design["size_effect_runs"]),
        generations={name: int(g) for name, g in generations.items()},
        problems=tuple(problems),
    )


def read_curves(path: Path) -> tuple[dict[tuple[str, str, str, int], RunCurve], tuple[str, ...]]:
    """Reads curves.csv into one RunCurve per run.

    Args:
      path: the curves.csv file, columns as in CURVE_COLUMNS (extra columns are ignored).

    Returns:
      (runs, problems): runs by key, each sorted by generation (if a generation is logged twice, as by a resumed
      run, the later row wins); problems holds a line if the last row was cut short (a campaign still writing)
      and was skipped.

    Raises:
      ValueError: if a column is missing or a row other than the last does not parse; the message names the line.
    """
    with open(path, newline="") as file:
        reader = csv.DictReader(file)
        absent = [column for column in CURVE_COLUMNS if column not in (reader.fieldnames or ())]
        if absent:
            raise ValueError(f"{path}: missing columns {absent}; expected {list(CURVE_COLUMNS)}")
        table = list(reader)
    rows: dict[tuple[str, str, str, int], dict[int, tuple[float, float]]] = {}
    problems = []
    for line, row in enumerate(table, start=2):
        try:
            key = (row["experiment"], row["scenario"], row["option"], int(row["controller"]))
            values = (float(row["best_fitness"]), float(row["relative"]))
            generation = int(row["generation"])
        except (TypeError, ValueError) as error:
            if line == len(table) + 1:
                problems.append(f"curves.csv: skipped its last line ({line}), cut short: {error}")
                continue
            raise ValueError(f"{path}, line {line}: cannot parse {row}: {error}") from None
        rows.setdefault(key, {})[generation] = values
    runs = {}
    for key, by_generation in rows.items():
        generation = np.array(sorted(by_generation), dtype=int)
        values = np.array([by_generation[g] for g in generation], dtype=float)
        runs[key] = RunCurve(*key, generation=generation, best_fitness=values[:, 0], relative=values[:, 1])
    return runs, tuple(problems)


def read_champion(path: Path) -> Champion:
    """Reads one champion.npz (see Champion for the arrays and units)."""
    with np.load(path, allow_pickle=False) as arrays:
        return Champion(
            occupied=arrays["occupied"].astype(bool),
            rest_size=arrays["rest_size"].astype(float),
            phase=arrays["phase"].astype(float),
            fitness=float(arrays["fitness"]),
            metadata=json.loads(str(arrays["metadata_json"])),
        )


def champion_path(campaign_dir: Path, key: tuple[str, str, str, int]) -> Path:
    """Where the run with key (experiment, scenario, option, controller) keeps its champion.npz."""
    experiment, scenario, option, controller = key
    campaign_dir = Path(campaign_dir)
    if experiment == "recovery":
        return campaign_dir / "recovery" / scenario / option / f"controller_{controller}" / "champion.npz"
    if experiment == "pretrain":
        return campaign_dir / "pretrain" / f"run_{controller}" / "champion.npz"
    return campaign_dir / "size_effect" / option / f"run_{controller}" / "champion.npz"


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
      FileNotFoundError: if there is no campaign.json.
    """
    campaign_dir = Path(campaign_dir)
    design = read_design(campaign_dir / "campaign.json")
    curves_path = campaign_dir / "curves.csv"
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

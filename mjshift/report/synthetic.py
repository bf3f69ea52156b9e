"""A synthetic campaign directory with a known answer, for trying the report and for its tests.

It writes the campaign layer's files through mjshift.records without simulating anything: each run's
best-so-far curve rises smoothly from a fraction of its final value at generation 0 to exactly its final value at
the last generation, and its champion.npz holds the damaged structure with made-up genes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mjshift.physics import PHYSICS_OF
from mjshift.records.campaign_file import new_record, write_record
from mjshift.records.champion import Champion, save_champion
from mjshift.records.curves import write_curves
from mjshift.records.layout import CURVES_FILE, INTACT, RunKey
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE
from mjshift.structure import DAMAGES, QUADRUPED
from mjshift.units import CM

START_FRACTION = 0.4
"""A run's relative value at generation 0, as a fraction of its final value."""


def example_finals(n_controllers: int, equal_scenario: str = "two_adjacent_legs") -> dict[tuple[str, str], list[float]]:
    """Final relative displacements where shape change clearly beats control in eight scenarios and ties in one.

    Shape runs end at 0.9 + 0.01 i and control runs at 0.5 + 0.01 i (i = controller), so in the eight scenarios
    every shape run beats every control run (U = n^2). In equal_scenario both options end at 0.7 + 0.01 i
    (identical samples, U = n^2 / 2, p = 1).

    Returns:
      {(scenario, option): n_controllers final values}, for the nine scenarios and options shape and control.
    """
    steps = 0.01 * np.arange(n_controllers)
    finals = {}
    for scenario in DAMAGES:
        shape, control = (0.7, 0.7) if scenario == equal_scenario else (0.9, 0.5)
        finals[(scenario, "shape")] = list(shape + steps)
        finals[(scenario, "control")] = list(control + steps)
    return finals


def _curve(final: float, generations: int, last: int) -> np.ndarray:
    g = np.arange(last + 1) / max(generations, 1)
    return final * (START_FRACTION + (1 - START_FRACTION) * (1 - (1 - g) ** 3))


def _write_champion(path: Path, structure_grid: np.ndarray, rest_size: float | np.ndarray, fitness: float,
                    metadata: dict, rng: np.random.Generator) -> None:
    """A champion file with made-up genes and the metadata a real one has (no genome: nothing was evolved)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    occupied = np.asarray(structure_grid, dtype=bool)
    metadata = {**metadata, "physics": PHYSICS_OF[metadata["option"]], "seed": 0, "code_version": "synthetic",
                "genome": {"phase": None, "rest_size": None}}
    save_champion(path, Champion(occupied, np.where(occupied, rest_size, 0.0),
                                 np.where(occupied, rng.uniform(-1, 1, occupied.shape), 0.0), float(fitness), metadata))


def write_synthetic_campaign(path: Path, finals: dict[tuple[str, str], list[float]], *, n_controllers: int,
                             n_pretrain: int, generations: dict[str, int], big_finals: list[float],
                             n_size_effect: int | None = None,
                             stop_at: dict[tuple[str, str, str, int], int] | None = None,
                             preset: str = "synthetic", seed: int = 0) -> Path:
    """Writes campaign.json, curves.csv and one champion.npz per run.

    Args:
      path: the campaign directory (created).
      finals: {(scenario, option): final relative value per controller 0, 1, ...}; fewer values than
        n_controllers make the missing controllers absent (a partial campaign). Scenarios and options are written
        to the design in the order they first appear.
      n_controllers: runs per scenario and option the design asks for.
      n_pretrain: predamage runs (all written); pretrain run k ends at a displacement of 40 + k cm and is the
        paired champion of recovery controller c when k = c % n_pretrain. As in the campaign layer, pretrain and
        size-effect runs are relative to the mean of these displacements.
      generations: last generation per experiment, {"pretrain": G, "recovery": G, "size_effect": G}.
      big_finals: final relative value of each size-effect ("big") run present.
      n_size_effect: size-effect runs the design asks for; default len(big_finals), more leaves runs absent.
      stop_at: {(experiment, scenario, option, controller): last logged generation} for runs cut short; their
        final value is then the curve's value there, below the one in finals.
      preset, seed: the preset name written to campaign.json; the seed of the made-up genes.

    Returns:
      path.
    """
    path = Path(path)
    path.mkdir(parents=True, exist_ok=True)
    stop_at = stop_at or {}
    n_size_effect = len(big_finals) if n_size_effect is None else n_size_effect
    rng = np.random.default_rng(seed)
    scenarios = list(dict.fromkeys(scenario for scenario, _ in finals))
    options = list(dict.fromkeys(option for _, option in finals))
    design = {"scenarios": scenarios, "options": options, "n_pretrain": n_pretrain, "n_controllers": n_controllers,
              "size_effect_runs": n_size_effect, "generations": dict(generations)}
    write_record(path, new_record(preset, {}, "synthetic", design))
    predamage = 40.0 + np.arange(n_pretrain)
    mean = predamage.mean()
    runs = [("pretrain", INTACT, "pretrain", k, predamage[k] / mean, mean) for k in range(n_pretrain)]
    runs += [("recovery", scenario, option, c, final, predamage[c % n_pretrain])
             for (scenario, option), values in finals.items() for c, final in enumerate(values)]
    runs += [("size_effect", INTACT, "big", k, final, mean) for k, final in enumerate(big_finals)]
    rows = []
    for experiment, scenario, option, controller, final, reference in runs:
        key = RunKey(experiment, scenario, option, controller)
        relative = _curve(final, generations[experiment], stop_at.get(key, generations[experiment]))
        rows += [(*key, generation, round(value * reference, 6), round(value, 6))
                 for generation, value in enumerate(relative)]
        metadata = dict(zip(("experiment", "scenario", "option", "controller"), key), generation=len(relative) - 1)
        _write_champion(key.champion_path(path), _grid(scenario), _rest_size(option, rng),
                        relative[-1] * reference, metadata, rng)
    write_curves(path / CURVES_FILE, rows)
    return path


def _grid(scenario: str) -> np.ndarray:
    return QUADRUPED.occupied if scenario == INTACT else DAMAGES[scenario].occupied


def _rest_size(option: str, rng: np.random.Generator) -> float | np.ndarray:
    if option in ("shape", "both"):
        return rng.uniform(MIN_REST_SIZE, MAX_REST_SIZE, QUADRUPED.shape)
    return MAX_REST_SIZE if option == "big" else CM

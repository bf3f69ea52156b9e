"""The campaign's table of learning curves, ``curves.csv``, built from the runs' logs.

Columns (one row per run and generation; the report layer reads them):
  experiment    "pretrain", "recovery" or "size_effect"
  scenario      the damage name; "intact" for pretrain and size_effect
  option        "control", "shape" or "both" for recovery; "pretrain" or "big" otherwise
  controller    the recovery controller c, or the pretraining / size-effect run k
  generation    0 = the random start
  best_fitness  the run's best displacement up to this generation, cm
  relative      best_fitness / the paired predamage champion's displacement (recovery), or / the mean of all
                predamage champions' displacements (pretrain, size_effect); nan while that is not known yet
"""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path

from mjshift.campaign.design import RunSpec

CURVE_COLUMNS = ("experiment", "scenario", "option", "controller", "generation", "best_fitness", "relative")


def best_so_far(log_path: Path) -> list[tuple[int, float]]:
    """[(generation, best fitness up to it), ...] from an evolve log.csv; [] when the run has no log yet."""
    log_path = Path(log_path)
    if not log_path.exists():
        return []
    best: dict[int, float] = {}
    with open(log_path, newline="") as file:
        for row in csv.DictReader(file):
            generation, fitness = int(row["gen"]), float(row["fitness"])
            best[generation] = max(fitness, best.get(generation, fitness))
    curve, running = [], None
    for generation in sorted(best):
        running = best[generation] if running is None else max(running, best[generation])
        curve.append((generation, running))
    return curve


def curve_rows(spec: RunSpec, curve: list[tuple[int, float]], denominator: float | None) -> list[tuple]:
    """The curves.csv rows of one run; ``denominator`` None (not known yet) gives relative nan."""
    rows = []
    for generation, best in curve:
        relative = float("nan") if denominator is None else best / denominator
        rows.append((spec.experiment, spec.scenario, spec.option, spec.index, generation, best, relative))
    return rows


def write_curves(path: Path, rows: list[tuple]) -> Path:
    """Writes curves.csv atomically (temporary file, fsync, rename); floats as their shortest exact repr."""
    path = Path(path)
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(CURVE_COLUMNS)
    for row in rows:
        writer.writerow([repr(v) if isinstance(v, float) else v for v in row])
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as file:
        file.write(text.getvalue())
        file.flush()
        os.fsync(file.fileno())
    os.replace(tmp, path)
    return path

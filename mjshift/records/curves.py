"""``curves.csv``: every run's best-so-far learning curve, one row per run and generation.

Columns:
  experiment    "pretrain", "recovery" or "size_effect" (records.layout.Experiment)
  scenario      the damage name; "intact" for pretrain and size_effect
  option        "control", "shape" or "both" for recovery; "pretrain" or "big" otherwise
  controller    the recovery controller c, or the pretraining / size-effect run k
  generation    0 = the random start
  best_fitness  the run's best displacement up to this generation, cm
  relative      best_fitness / the paired predamage champion's displacement (recovery), or / the mean of all
                predamage champions' displacements (pretrain, size_effect); nan while that is not known yet

A run whose best_fitness is still WORST_FITNESS (-1e7, mjshift.fitness) at its last generation is one in which
every robot diverged (or could not be simulated): that value is its mark here (``RunCurve.diverged``; its champion
file says ``"diverged": true``), not a displacement, and the report leaves such runs out of its statistics. The
table has no column of its own for it, so files written before the mark was read stay readable as they are.

The campaign layer derives the rows from the runs' logs (mjshift.campaign.curves) and writes them here; the
report layer reads them back as one RunCurve per run. Floats are written as their shortest exact repr.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mjshift.errors import MjshiftError
from mjshift.fitness import WORST_FITNESS
from mjshift.records.atomic import FileRefused, atomic_write, read_file
from mjshift.records.layout import RunKey

_HINT = "delete it: the next `mjshift campaign` on the directory rebuilds it from the run logs"


class CurvesError(MjshiftError, ValueError):
    """A curves.csv that cannot be read; the message names the file and line and says what to do."""


CURVE_COLUMNS = ("experiment", "scenario", "option", "controller", "generation", "best_fitness", "relative")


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
    def key(self) -> RunKey:
        return RunKey(self.experiment, self.scenario, self.option, self.controller)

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

    @property
    def diverged(self) -> bool:
        """Whether every robot of the run so far diverged: its best is the failed-evaluation fitness WORST_FITNESS
        at its last logged generation (best_fitness then is no displacement)."""
        return bool(self.best_fitness[-1] <= WORST_FITNESS)


def write_curves(path: Path, rows: list[tuple]) -> Path:
    """Writes curves.csv atomically; ``rows`` are tuples in CURVE_COLUMNS order. Returns the path."""
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(CURVE_COLUMNS)
    for row in rows:
        if len(row) != len(CURVE_COLUMNS):
            raise ValueError(f"a curves.csv row has {len(CURVE_COLUMNS)} values ({', '.join(CURVE_COLUMNS)}), "
                             f"got {row!r}")
        writer.writerow([repr(float(v)) if isinstance(v, (float, np.floating)) else v for v in row])
    return atomic_write(Path(path), text.getvalue())


def read_curves(path: Path) -> tuple[dict[RunKey, RunCurve], tuple[str, ...]]:
    """Reads curves.csv into one RunCurve per run.

    Args:
      path: the curves.csv file, columns as in CURVE_COLUMNS (extra columns are ignored).

    Returns:
      (runs, problems): runs by key, each sorted by generation (if a generation is logged twice, as by a resumed
      run, the later row wins); problems holds a line if the last row was cut short (a campaign still writing)
      and was skipped.

    Raises:
      CurvesError: if a column is missing or a row other than the last does not parse; the message names the line.
    """
    try:
        text = read_file(path).decode()
    except FileRefused as error:
        raise CurvesError(f"{error}; {_HINT}") from None
    except UnicodeDecodeError as error:
        raise CurvesError(f"{path} is not a text table (byte {error.start} is not UTF-8); {_HINT}") from None
    try:
        reader = csv.DictReader(io.StringIO(text, newline=""))
        absent = [column for column in CURVE_COLUMNS if column not in (reader.fieldnames or ())]
        if absent:
            raise CurvesError(f"{path}: missing columns {absent}; expected {list(CURVE_COLUMNS)}; {_HINT}")
        table = list(reader)
    except csv.Error as error:
        raise CurvesError(f"{path} is not a readable table ({error}); {_HINT}") from None
    rows: dict[RunKey, dict[int, tuple[float, float]]] = {}
    problems = []
    for line, row in enumerate(table, start=2):
        try:
            key = RunKey(row["experiment"], row["scenario"], row["option"], int(row["controller"]))
            values = (float(row["best_fitness"]), float(row["relative"]))
            generation = int(row["generation"])
        except (TypeError, ValueError) as error:
            if line == len(table) + 1:
                problems.append(f"curves.csv: skipped its last line ({line}), cut short: {error}")
                continue
            raise CurvesError(f"{path}, line {line}: cannot parse {row}: {error}; {_HINT}") from None
        rows.setdefault(key, {})[generation] = values
    runs = {}
    for key, by_generation in rows.items():
        generation = np.array(sorted(by_generation), dtype=int)
        values = np.array([by_generation[g] for g in generation], dtype=float)
        runs[key] = RunCurve(*key, generation=generation, best_fitness=values[:, 0], relative=values[:, 1])
    return runs, tuple(problems)

"""The report's tables: recovery per damage scenario (shape vs control) and the size-effect control.

Each table is built as typed rows, then written as CSV (numbers, "n/a" where a cell has no data) or Markdown
(rounded, CI in brackets). The statistic of a run is its final value, at the last generation it logged.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mjshift.records.atomic import atomic_write
from mjshift.records.layout import INTACT
from mjshift.report.load import Campaign
from mjshift.report.stats import ALPHA, N_RESAMPLES, Comparison, MeanCI, compare, mean_ci

NOT_AVAILABLE = "n/a"
TREATMENT, CONTROL = "shape", "control"
"""The two recovery options the paper compares; any further option (e.g. "both") is summarised, not tested."""
SIZE_SCENARIO = "all_legs"
"""The damage whose shape recovery the paper sets against the enlarged quadruped."""


@dataclass(frozen=True)
class RecoveryRow:
    """One damage scenario.

    Attributes:
      scenario: its name.
      summaries: {option: mean final relative displacement with CI}, for every option of the design.
      comparison: shape against control (n/a winner when either has no runs).
    """

    scenario: str
    summaries: dict[str, MeanCI]
    comparison: Comparison

    @property
    def has_runs(self) -> bool:
        """Whether any option of the scenario has a run with a final value (the report leaves the others out)."""
        return any(summary.n for summary in self.summaries.values())


def recovery_rows(campaign: Campaign, alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
                  seed: int = 0) -> list[RecoveryRow]:
    """Final relative displacement per scenario and option, and shape vs control with Bonferroni correction.

    The Bonferroni family is one comparison per scenario of the design (the paper: nine).

    Args:
      campaign: the campaign as read.
      alpha: significance level for the corrected p.
      n_resamples, seed: bootstrap settings for the CIs.

    Returns:
      One row per design scenario, in design order.
    """
    design = campaign.design
    n_comparisons = max(1, len(design.scenarios))
    rows = []
    for scenario in design.scenarios:
        finals = {option: _finals(campaign, "recovery", scenario, option, "relative")
                  for option in dict.fromkeys((*design.options, TREATMENT, CONTROL))}
        summaries = {option: mean_ci(finals[option], n_resamples=n_resamples, seed=seed) for option in design.options}
        comparison = compare(finals[TREATMENT], finals[CONTROL], (TREATMENT, CONTROL), n_comparisons, alpha)
        rows.append(RecoveryRow(scenario, summaries, comparison))
    return rows


@dataclass(frozen=True)
class SizeGroup:
    """One group of the size-effect control.

    Attributes:
      label: e.g. "enlarged quadruped (control)".
      experiment, scenario, option: its cell in the campaign.
      displacement: mean final best displacement with CI, cm.
      relative: mean final relative displacement with CI.
    """

    label: str
    experiment: str
    scenario: str
    option: str
    displacement: MeanCI
    relative: MeanCI


SIZE_GROUPS = (
    ("original quadruped (control)", "pretrain", INTACT, "pretrain"),
    ("enlarged quadruped (control)", "size_effect", INTACT, "big"),
    (f"{SIZE_SCENARIO} cut (shape)", "recovery", SIZE_SCENARIO, TREATMENT),
)
"""(label, experiment, scenario, option) of the paper's size-effect groups, in the order they are reported."""
SIZE_COMPARISONS = ((1, 0), (2, 1), (2, 0))
"""Pairs of SIZE_GROUPS indices tested: enlarged vs original, shape vs enlarged, shape vs original."""


def size_effect_rows(campaign: Campaign, alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
                     seed: int = 0) -> tuple[list[SizeGroup], list[Comparison]]:
    """The enlarged quadruped against the original and against shape recovery after the all-legs cut.

    Only groups with runs are given, and only the comparisons between two of them. Tests compare final
    displacement in cm (the paper's "speed"), two-sided, Bonferroni-corrected for the comparisons given (the
    len(SIZE_COMPARISONS) of a campaign with every group).

    Returns:
      (groups, comparisons): one SizeGroup per SIZE_GROUPS entry with runs, in that order; one Comparison per
      SIZE_COMPARISONS pair of two such groups, named by the groups' labels. Both empty for a campaign without
      enlarged-quadruped runs: the section is about them (SIZE_GROUPS[1]).
    """
    groups, displacements = {}, {}
    for index, (label, experiment, scenario, option) in enumerate(SIZE_GROUPS):
        displacement = _finals(campaign, experiment, scenario, option, "best_fitness")
        if not len(displacement):
            continue
        relative = _finals(campaign, experiment, scenario, option, "relative")
        displacements[index] = displacement
        groups[index] = SizeGroup(label, experiment, scenario, option,
                                  mean_ci(displacement, n_resamples=n_resamples, seed=seed),
                                  mean_ci(relative, n_resamples=n_resamples, seed=seed))
    if 1 not in groups:
        return [], []
    pairs = [(a, b) for a, b in SIZE_COMPARISONS if a in groups and b in groups]
    comparisons = [compare(displacements[a], displacements[b], (groups[a].label, groups[b].label), len(pairs),
                           alpha) for a, b in pairs]
    return list(groups.values()), comparisons


def _finals(campaign: Campaign, experiment: str, scenario: str, option: str, column: str) -> np.ndarray:
    runs = campaign.cell(experiment, scenario, option)
    return np.array([getattr(run, column)[-1] for run in runs], dtype=float)


def recovery_records(rows: list[RecoveryRow]) -> list[dict[str, object]]:
    """The recovery table as flat records (CSV columns), NaN kept as NaN."""
    records = []
    for row in rows:
        record: dict[str, object] = {"scenario": row.scenario}
        for option, summary in row.summaries.items():
            record |= {f"n_{option}": summary.n, f"mean_{option}": summary.mean,
                       f"ci_low_{option}": summary.low, f"ci_high_{option}": summary.high}
        test = row.comparison
        record |= {"u_shape": test.test.u, "p": test.test.p, "p_bonferroni": test.p_corrected,
                   "rank_biserial": test.rank_biserial, "hodges_lehmann_shift": test.shift, "winner": test.winner}
        records.append(record)
    return records


def size_effect_records(groups: list[SizeGroup], comparisons: list[Comparison]) -> list[dict[str, object]]:
    """The size-effect groups, then the tests, as flat records (CSV columns; empty where not applicable)."""
    records = []
    for group in groups:
        records.append({"row": "group", "label": group.label, "n": group.displacement.n,
                        "mean_cm": group.displacement.mean, "ci_low_cm": group.displacement.low,
                        "ci_high_cm": group.displacement.high, "mean_relative": group.relative.mean,
                        "ci_low_relative": group.relative.low, "ci_high_relative": group.relative.high})
    for test in comparisons:
        records.append({"row": "test", "label": f"{test.names[0]} vs {test.names[1]}", "u": test.test.u,
                        "p": test.test.p, "p_bonferroni": test.p_corrected, "rank_biserial": test.rank_biserial,
                        "hodges_lehmann_shift_cm": test.shift, "winner": test.winner})
    return records


def write_csv(records: list[dict[str, object]], path: Path) -> Path:
    """Writes records as CSV: the union of their keys as columns, floats to 6 significant digits, NaN as "n/a"."""
    columns = list(dict.fromkeys(key for record in records for key in record))
    file = io.StringIO(newline="")
    writer = csv.DictWriter(file, fieldnames=columns, restval="")
    writer.writeheader()
    for record in records:
        writer.writerow({key: _csv_value(value) for key, value in record.items()})
    return atomic_write(Path(path), file.getvalue())


def _csv_value(value):
    if isinstance(value, float):
        return NOT_AVAILABLE if np.isnan(value) else f"{value:.6g}"
    return value


def recovery_markdown(rows: list[RecoveryRow], alpha: float = ALPHA, n_comparisons: int | None = None) -> str:
    """The recovery table in Markdown: n, mean [99 % CI] per option, U, corrected p and the winner.

    n_comparisons: the Bonferroni family the rows' p were corrected for (recovery_rows: the design's scenarios),
    named in the header; default len(rows), for rows of every scenario."""
    options = list(rows[0].summaries) if rows else [TREATMENT, CONTROL]
    n_comparisons = max(1, len(rows)) if n_comparisons is None else n_comparisons
    header = (["scenario"] + [f"n {option}" for option in options] + [f"{option} mean [99% CI]" for option in options]
              + ["U (shape)", f"p (Bonferroni x{n_comparisons})", "rank-biserial r", f"winner (alpha = {alpha:g})"])
    lines = [_markdown_row(header), _markdown_row(["---"] * len(header))]
    for row in rows:
        test = row.comparison
        lines.append(_markdown_row(
            [row.scenario] + [str(row.summaries[option].n) for option in options]
            + [_interval(row.summaries[option]) for option in options]
            + [_number(test.test.u, "{:.1f}"), _number(test.p_corrected, "{:.3g}"),
               _number(test.rank_biserial, "{:+.2f}"), test.winner]))
    return "\n".join(lines) + "\n"


def size_effect_markdown(groups: list[SizeGroup], comparisons: list[Comparison], alpha: float = ALPHA) -> str:
    """The size-effect groups (n, displacement and relative displacement with CIs) and their tests, in Markdown."""
    lines = [_markdown_row(["group", "n", "displacement, cm [99% CI]", "relative [99% CI]"]),
             _markdown_row(["---"] * 4)]
    for group in groups:
        lines.append(_markdown_row([group.label, str(group.displacement.n), _interval(group.displacement, "{:.2f}"),
                                    _interval(group.relative)]))
    lines += ["", _markdown_row(["comparison (displacement)", "U", f"p (Bonferroni x{len(comparisons)})",
                                 f"winner (alpha = {alpha:g})"]), _markdown_row(["---"] * 4)]
    for test in comparisons:
        lines.append(_markdown_row([f"{test.names[0]} vs {test.names[1]}", _number(test.test.u, "{:.1f}"),
                                    _number(test.p_corrected, "{:.3g}"), test.winner]))
    return "\n".join(lines) + "\n"


def _markdown_row(cells: list[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def _number(value: float, form: str) -> str:
    return NOT_AVAILABLE if np.isnan(value) else form.format(value)


def _interval(summary: MeanCI, form: str = "{:.3f}") -> str:
    if np.isnan(summary.mean):
        return NOT_AVAILABLE
    if summary.n == 1:
        return f"{form.format(summary.mean)} (one run: no CI)"
    if np.isnan(summary.low):
        return f"{form.format(summary.mean)} [n/a]"
    return f"{form.format(summary.mean)} [{form.format(summary.low)}, {form.format(summary.high)}]"

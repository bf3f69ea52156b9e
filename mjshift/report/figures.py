"""The paper's plots: recovery curves per damage scenario and the size-effect control, as PNG and SVG.

Curves are means over runs with a shaded 99 % bootstrap CI at every generation; at each generation only the runs
that have logged it count (a partial campaign's curves thin out where runs stopped). A curve of one run has no CI,
and its legend and the figure's title say so (ci_title). Figures are built with
matplotlib's object API (no pyplot, no display, no global state) and saved by the Agg and SVG canvases.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

from matplotlib import rc_context
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from mjshift.records.atomic import atomic_write, output_directory
from mjshift.records.curves import RunCurve
from mjshift.report.load import Campaign, stack_runs
from mjshift.report.stats import CONFIDENCE, N_RESAMPLES, mean_ci, mean_ci_columns
from mjshift.report.tables import SIZE_GROUPS

FORMATS = ("png", "svg")
COLORS = {"shape": "tab:red", "control": "tab:blue", "both": "tab:purple", "big": "tab:green",
          "pretrain": "tab:gray"}
"""Line colour per option; the treatment is red, the paper's controls blue, gray and green."""
DPI = 150
SVG_SALT = "mjshift"
"""The salt of the SVG canvas's element ids: fixed, with no date written, so that a figure redrawn from the same
data is the same file (a re-made report changes only where its numbers do)."""


def save_figure(figure: Figure, stem: Path) -> list[Path]:
    """Writes a figure as stem.png (Agg) and stem.svg, the same bytes each time for the same figure.

    Returns:
      The written paths.
    """
    stem = Path(stem)
    output_directory(stem.parent)
    paths = []
    for extension in FORMATS:
        path = stem.with_suffix(f".{extension}")
        buffer = io.BytesIO()
        with rc_context({"svg.hashsalt": SVG_SALT}):
            figure.savefig(buffer, format=extension, dpi=DPI, bbox_inches="tight",
                           metadata={"Date": None} if extension == "svg" else None)
        paths.append(atomic_write(path, buffer.getvalue()))
    return paths


def plot_band(axes, runs: list[RunCurve], column: str, color: str, label: str, n_resamples: int,
              seed: int) -> int:
    """Draws the runs' mean curve and its shaded CI on axes (a single run: its curve, no band).

    Args:
      axes: matplotlib axes.
      runs: the runs of one cell.
      column: "relative" or "best_fitness" (cm).
      color, label: line colour and legend label (the label gets the number of runs appended, and "no CI" for
        one run).
      n_resamples, seed: bootstrap settings.

    Returns:
      The number of runs drawn: 0 (and nothing drawn) when there are none.
    """
    if not runs:
        return 0
    generation, values = stack_runs(runs, column)
    curve = mean_ci_columns(values, CONFIDENCE, n_resamples, seed)
    count = f"n = {len(runs)}" if len(runs) > 1 else "n = 1, no CI"
    axes.plot(generation, curve.mean, color=color, linewidth=1.5, label=f"{label} ({count})")
    axes.fill_between(generation, curve.low, curve.high, color=color, alpha=0.25, linewidth=0)
    return len(runs)


def ci_title(subject: str, counts, preset: str, prefix: str = "") -> str:
    """A figure's title that says which curves have CIs, from the run counts of its curves (0: not drawn):
    "Mean <subject> with 99% CIs (preset)"; "<Subject>, no CI (one run) (preset)" when every curve is one run;
    "Mean <subject> with 99% CIs where n > 1 (preset)" when some are. A prefix ("Size effect: ") goes first, and
    the text after it starts in lower case."""
    counts = [n for n in counts if n]
    if counts and max(counts) == 1:
        body = f"{subject}, no CI (one run)"
    else:
        body = f"mean {subject} with {CONFIDENCE:.0%} CIs{' where n > 1' if counts and min(counts) == 1 else ''}"
    return f"{prefix}{body if prefix else body[0].upper() + body[1:]} ({preset})"


def scenarios_with_runs(campaign: Campaign) -> tuple[str, ...]:
    """The design's scenarios (in design order) with a recovery run of any option: the recovery figure's panels."""
    return tuple(scenario for scenario in campaign.design.scenarios
                 if any(campaign.cell("recovery", scenario, option) for option in campaign.design.options))


def recovery_figure(campaign: Campaign, stem: Path, n_resamples: int = N_RESAMPLES, seed: int = 0) -> list[Path]:
    """The paper's recovery figure: relative displacement over postdamage generations, one panel per scenario
    with runs (scenarios_with_runs; the report draws no figure for a campaign without any).

    Args:
      campaign: the campaign as read.
      stem: output path without extension (written as .png and .svg).
      n_resamples, seed: bootstrap settings.

    Returns:
      The written paths.
    """
    scenarios = scenarios_with_runs(campaign) or ("(no runs yet)",)
    ncols = min(3, len(scenarios))
    nrows = math.ceil(len(scenarios) / ncols)
    figure = Figure(figsize=(3.6 * ncols, 2.8 * nrows))
    grid = figure.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False)
    for axes in grid.ravel()[len(scenarios):]:
        axes.set_visible(False)
    counts = []
    for axes, scenario in zip(grid.ravel(), scenarios):
        drawn = [plot_band(axes, campaign.cell("recovery", scenario, option), "relative",
                           COLORS.get(option, "black"), option, n_resamples, seed)
                 for option in campaign.design.options]
        axes.axhline(1.0, color="black", linestyle=":", linewidth=0.8)
        counts += drawn
        axes.set_title(scenario.replace("_", " "), fontsize=10)
        if any(drawn):
            axes.legend(fontsize=7, loc="best")
        else:
            axes.text(0.5, 0.5, "no runs yet", transform=axes.transAxes, ha="center", va="center", color="gray")
    for axes in grid[-1]:
        axes.set_xlabel("generation since damage")
        axes.xaxis.set_major_locator(MaxNLocator(integer=True))
    for axes in grid[:, 0]:
        axes.set_ylabel("relative displacement")
    figure.suptitle(ci_title("relative displacement", counts, campaign.design.preset))
    figure.tight_layout()
    return save_figure(figure, stem)


def size_effect_figure(campaign: Campaign, stem: Path, n_resamples: int = N_RESAMPLES, seed: int = 0) -> list[Path]:
    """The paper's size-effect figure: the enlarged quadruped's controller optimisation against shape optimisation
    after the all-legs cut, over generations, in relative displacement (left) and in cm (right).

    The original quadruped's final displacement (pretrain champions) is drawn as a horizontal mean line with its CI.

    Args:
      campaign: the campaign as read.
      stem: output path without extension.
      n_resamples, seed: bootstrap settings.

    Returns:
      The written paths.
    """
    figure = Figure(figsize=(10, 3.6))
    relative_axes, cm_axes = figure.subplots(1, 2)
    original, big, shape = SIZE_GROUPS
    counts = []
    for axes, column in ((relative_axes, "relative"), (cm_axes, "best_fitness")):
        for label, experiment, scenario, option in (big, shape):
            runs = campaign.cell(experiment, scenario, option)
            counts.append(plot_band(axes, runs, column, COLORS[option], label, n_resamples, seed))
        axes.set_xlabel("generation")
        axes.xaxis.set_major_locator(MaxNLocator(integer=True))
    drawn = any(counts)
    relative_axes.axhline(1.0, color=COLORS["pretrain"], linestyle=":", linewidth=1, label=original[0])
    pretrain = campaign.cell(*original[1:])
    if pretrain:
        level = mean_ci([run.final_fitness for run in pretrain], CONFIDENCE, n_resamples, seed)
        counts.append(level.n)
        cm_axes.axhline(level.mean, color=COLORS["pretrain"], linestyle=":", linewidth=1,
                        label=f"{original[0]}, final (n = {level.n}{', no CI' if level.n == 1 else ''})")
        if not math.isnan(level.low):
            cm_axes.axhspan(level.low, level.high, color=COLORS["pretrain"], alpha=0.15, linewidth=0)
    relative_axes.set_ylabel("relative displacement")
    cm_axes.set_ylabel("displacement (cm)")
    for axes in (relative_axes, cm_axes):
        if axes.get_legend_handles_labels()[0]:
            axes.legend(fontsize=7, loc="best")
    if not drawn:
        relative_axes.text(0.5, 0.5, "no runs yet", transform=relative_axes.transAxes, ha="center", color="gray")
    figure.suptitle(ci_title("displacement", counts, campaign.design.preset, prefix="Size effect: "))
    figure.tight_layout(w_pad=3.0)  # room between the panels for the right one's axis label
    return save_figure(figure, stem)

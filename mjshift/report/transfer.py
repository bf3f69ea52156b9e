"""The report's "How much holds in the reference" section: the champions' transfer from MuJoCo to the beam model.

Read from DIR/transfer.csv (written by ``mjshift transfer DIR``, read only through
mjshift.records.transfer_table.read_transfer). Three parts: the transfer ratio (reference cm / MuJoCo cm) per
experiment, scenario and option; the recovery table's relative performance computed in both engines side by side;
and a strip plot of every champion's ratio (transfer.png / .svg). The summary lands in transfer_summary.csv.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from mjshift.records.transfer_table import RelativeRow, out_of_date, relative_performance
from mjshift.records.layout import TRANSFER_FILE
from mjshift.records.transfer_table import GOOD_TRANSFER, POOR_TRANSFER, TransferError, TransferTable, read_transfer
from mjshift.report.figures import COLORS, save_figure
from mjshift.report.load import Campaign
from mjshift.report.tables import NOT_AVAILABLE, write_csv
from mjshift.simulate import LABELS

TITLE = "## How much holds in the reference"
SUMMARY_FILE = "transfer_summary.csv"
FIGURE_STEM = "transfer"


def _number(value: float, form: str = "{:.3f}") -> str:
    return NOT_AVAILABLE if math.isnan(value) else form.format(value)


def _row(cells: list[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def _n_pretrain(campaign: Campaign, table: TransferTable) -> int:
    """The design's pretraining runs, else one more than the highest pretraining run in the table."""
    if campaign.design.n_pretrain:
        return campaign.design.n_pretrain
    return 1 + max((row.controller for row in table.rows if row.experiment == "pretrain"), default=0)


def engine_label(table: TransferTable) -> str:
    """The MuJoCo engine(s) of the table's rows in words ("MuJoCo", "MuJoCo Warp"); "MuJoCo" for an empty table."""
    engines = dict.fromkeys(row.engine for row in table.rows)
    return " and ".join(LABELS[engine] for engine in engines) or LABELS["mujoco"]


def transfer_markdown(table: TransferTable) -> str:
    """Per (experiment, scenario, option): champions, how many have a ratio, median and minimum transfer."""
    lines = [_row(["experiment", "scenario", "option", "runs", "with a ratio", "median transfer", "min transfer"]),
             _row(["---"] * 7)]
    for kind in table.by_kind().values():
        lines.append(_row([kind.experiment, kind.scenario, kind.option, str(kind.runs), str(kind.with_ratio),
                           _number(kind.median), _number(kind.min)]))
    return "\n".join(lines) + "\n"


def relative_cells(relatives: tuple[RelativeRow, ...], scenarios, options) -> list[dict[str, object]]:
    """Mean relative performance per scenario and option, in MuJoCo and in the reference.

    Only runs with a value in both engines count, so the two means are over the same runs.

    Args:
      relatives: from mjshift.records.transfer_table.relative_performance.
      scenarios, options: the cells to report, in order.

    Returns:
      One record per (scenario, option): scenario, option, n, mean_mujoco, mean_reference (NaN when n is 0).
    """
    records = []
    for scenario in scenarios:
        for option in options:
            pairs = [(r.mujoco, r.reference) for r in relatives if (r.scenario, r.option) == (scenario, option)
                     and math.isfinite(r.mujoco) and math.isfinite(r.reference)]
            mujoco, reference = (np.mean(np.array(pairs), axis=0) if pairs else (math.nan, math.nan))
            records.append({"scenario": scenario, "option": option, "n": len(pairs),
                            "mean_mujoco": float(mujoco), "mean_reference": float(reference)})
    return records


def relative_markdown(records: list[dict[str, object]], options, engine: str = LABELS["mujoco"]) -> str:
    """The recovery table in both engines: per scenario, n and mean relative performance per option and engine,
    and which option is higher in each engine; `engine` names the simulating engine in the headers."""
    header = ["scenario"]
    for option in options:
        header += [f"n {option}", f"{option} {engine}", f"{option} reference"]
    header += [f"higher in {engine}", "higher in reference"]
    lines = [_row(header), _row(["---"] * len(header))]
    by_scenario: dict[str, dict[str, dict]] = {}
    for record in records:
        by_scenario.setdefault(record["scenario"], {})[record["option"]] = record
    for scenario, cells in by_scenario.items():
        row = [scenario]
        for option in options:
            cell = cells[option]
            row += [str(cell["n"]), _number(cell["mean_mujoco"]), _number(cell["mean_reference"])]
        for engine in ("mean_mujoco", "mean_reference"):
            known = {option: cells[option][engine] for option in options if not math.isnan(cells[option][engine])}
            row.append(max(known, key=known.get) if len(known) >= 2 else NOT_AVAILABLE)
        lines.append(_row(row))
    return "\n".join(lines) + "\n"


def transfer_figure(table: TransferTable, stem: Path, title: str = "") -> list[Path]:
    """Every champion's transfer ratio, one column per (experiment, scenario, option), lines at 1.0 and 0.8.

    Champions without a ratio (an engine diverged, or MuJoCo did not move) are drawn as gray crosses at 0.

    Args:
      table: the transfer table.
      stem: output path without extension (written as .png and .svg).
      title: figure title.

    Returns:
      The written paths.
    """
    kinds = list(table.by_kind())
    engine = engine_label(table)
    figure = Figure(figsize=(max(4.0, 0.5 * len(kinds) + 1.5), 3.6))
    axes = figure.subplots()
    rng = np.random.default_rng(0)  # fixed jitter: the same table gives the same picture
    for x, kind in enumerate(kinds):
        ratios = np.array([row.transfer for row in table.rows if row.kind == kind], dtype=float)
        jitter = rng.uniform(-0.15, 0.15, len(ratios)) if len(ratios) > 1 else np.zeros(len(ratios))
        finite = np.isfinite(ratios)
        axes.scatter(x + jitter[finite], ratios[finite], s=14, color=COLORS.get(kind[2], "black"), alpha=0.8,
                     linewidths=0, zorder=3)
        if not finite.all():
            axes.scatter(x + jitter[~finite], np.zeros(int((~finite).sum())), s=20, marker="x", color="gray",
                         zorder=3)
    axes.axhline(1.0, color="black", linestyle=":", linewidth=0.8, label=f"1.0: moves as far as in {engine}")
    axes.axhline(GOOD_TRANSFER, color="tab:orange", linestyle="--", linewidth=0.8,
                 label=f"{GOOD_TRANSFER:g}: keeps {GOOD_TRANSFER:.0%}")
    axes.set_xticks(range(len(kinds)))
    axes.set_xticklabels([f"{scenario.replace('_', ' ')}, {option}" for _, scenario, option in kinds], fontsize=7,
                         rotation=45, ha="right", rotation_mode="anchor")
    axes.set_xlim(-0.6, max(len(kinds), 1) - 0.4)
    axes.set_ylim(bottom=0)
    axes.set_ylabel(f"transfer (reference cm / {engine} cm)")
    axes.legend(fontsize=7, loc="best")
    if not kinds:
        axes.text(0.5, 0.5, "no champions in transfer.csv", transform=axes.transAxes, ha="center", color="gray")
    figure.suptitle(title or "Transfer of every champion to the reference beam model", fontsize=10)
    figure.tight_layout()
    return save_figure(figure, stem)


def transfer_section(campaign: Campaign, out_dir: Path) -> tuple[str, list[Path]]:
    """The report's transfer section and its files.

    Args:
      campaign: the campaign as read (its directory holds transfer.csv, if transferred).
      out_dir: the report directory.

    Returns:
      (markdown, files): the section, starting with its heading; files written (transfer_summary.csv,
      transfer.png, transfer.svg), none when transfer.csv is absent or unreadable (then those of an earlier
      report in out_dir are removed, so no stale figure stays beside the new report.md).
    """
    directory = Path(campaign.path)
    path = directory / TRANSFER_FILE
    lines = [TITLE, ""]
    try:
        table = read_transfer(path) if path.is_file() else None
    except TransferError as error:
        table, lines = None, lines + [f"{TRANSFER_FILE} cannot be read: {error}", ""]
    if table is None:
        if not path.is_file():
            lines += [f"No {TRANSFER_FILE} yet: run `mjshift transfer {directory}` first to simulate every champion "
                      "in the reference beam model, then run the report again.", ""]
        for name in (SUMMARY_FILE, f"{FIGURE_STEM}.png", f"{FIGURE_STEM}.svg"):  # an earlier report's, now stale
            (Path(out_dir) / name).unlink(missing_ok=True)
        return "\n".join(lines), []
    design = campaign.design
    relatives = relative_performance(table, _n_pretrain(campaign, table))
    scenarios = design.scenarios or tuple(dict.fromkeys(r.scenario for r in relatives))
    options = design.options or tuple(dict.fromkeys(r.option for r in relatives))
    records = relative_cells(relatives, scenarios, options)
    summary = [{"row": "transfer", "experiment": kind.experiment, "scenario": kind.scenario, "option": kind.option,
                "runs": kind.runs, "with_ratio": kind.with_ratio, "median_transfer": kind.median,
                "min_transfer": kind.min} for kind in table.by_kind().values()]
    summary += [{"row": "relative", "experiment": "recovery", "scenario": record["scenario"],
                 "option": record["option"], "runs": record["n"], "mean_relative_mujoco": record["mean_mujoco"],
                 "mean_relative_reference": record["mean_reference"]} for record in records]
    files = [write_csv(summary, out_dir / SUMMARY_FILE)]
    files += transfer_figure(table, out_dir / FIGURE_STEM, f"Transfer to the reference beam model ({design.preset})")
    stale = out_of_date(directory, table)
    engine = engine_label(table)
    lines += [
        (f"Every champion simulated again, with its run's recorded physics, in {engine} and in the "
         f"reference beam model (Voxelyze's algorithm); transfer = reference displacement / {engine} displacement "
         f"(`mjshift transfer`, {TRANSFER_FILE}). {table.summary()}."),
        "",
        *([f"Not in {TRANSFER_FILE}, or changed since it was written: {len(stale)} champion"
           f"{'' if len(stale) == 1 else 's'} (e.g. {stale[0]}); run `mjshift transfer {directory}` again to "
           "include them.", ""] if stale else []),
        f"Transfer per experiment, scenario and option (>= {GOOD_TRANSFER:g}: holds; < {POOR_TRANSFER:g}: mostly "
        f"a {engine} effect):",
        "",
        transfer_markdown(table),
        ("Recovery in both engines: mean relative performance (the run's displacement / its paired predamage "
         "champion's, each engine divided by its own), over the runs with a value in both:"),
        "",
        relative_markdown(records, options, engine) if records else "No recovery runs in the table.\n",
        f"![transfer]({FIGURE_STEM}.png)",
        "",
    ]
    return "\n".join(lines), files

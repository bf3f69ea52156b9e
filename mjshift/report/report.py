"""``mjshift report RUN_DIR``: every table and figure of a campaign, and a report.md that ties them together.

Works on a finished, partial or smoke campaign: what is missing is listed first, everything else is computed from
the runs present, and empty cells read "n/a". A section or a table row without runs is left out (the size-effect
section of a design without enlarged-quadruped runs, e.g. the demo's, is absent; one whose runs have not logged
yet says so in a line), and so are its files.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from mjshift.records.atomic import atomic_write, output_directory
from mjshift.report.claims import claims_section
from mjshift.report.completeness import missing_lines
from mjshift.report.figures import FORMATS, recovery_figure, size_effect_figure
from mjshift.report.load import champion_code_versions, confirmations, load_campaign
from mjshift.report.shapes import best_shapes_figures
from mjshift.report.stats import ALPHA, CONFIDENCE, N_RESAMPLES
from mjshift.report.tables import (
    recovery_markdown,
    recovery_records,
    recovery_rows,
    size_effect_markdown,
    size_effect_records,
    size_effect_rows,
    write_csv,
)
from mjshift.report.transfer import transfer_section


REPORT_FILE = "report.md"
"""The report's markdown page in its --out folder."""


@dataclass(frozen=True)
class Report:
    """What report_main wrote.

    Attributes:
      out_dir: the report directory.
      files: every file written, report.md first.
      missing: one line per missing or unfinished part of the campaign (empty when it is complete).
    """

    out_dir: Path
    files: tuple[Path, ...]
    missing: tuple[str, ...]

    def summary(self) -> str:
        """A few lines for the terminal: where the report is and what is missing."""
        lines = [f"wrote {len(self.files)} files to {self.out_dir} (start with {self.files[0].name})"]
        if self.missing:
            lines.append(f"campaign incomplete, {len(self.missing)} items missing (see report.md), e.g.:")
            lines += [f"  {line}" for line in self.missing[:10]]
        else:
            lines.append("campaign complete")
        return "\n".join(lines)


def report_main(campaign_dir: Path, out_dir: Path | None = None, n_resamples: int = N_RESAMPLES, seed: int = 0,
                alpha: float = ALPHA, progress: Callable[[str], None] | None = None) -> Report:
    """Writes the campaign's report.

    Files in out_dir: report.md; results.csv and results.md (recovery per scenario with runs: n per option, mean
    final relative displacement with 99 % CI, U of shape vs control, Bonferroni-corrected p, effect sizes, winner
    at alpha) and recovery.png/.svg, once a recovery run has logged; size_effect.csv, size_effect.md and
    size_effect.png/.svg, once an enlarged-quadruped run has (else an earlier report's are removed, so that no
    stale table or figure stays beside the new report.md); best_shapes.png/.svg and
    shapes/<scenario>.png/.svg; when campaign_dir holds transfer.csv (``mjshift transfer``), transfer_summary.csv
    and transfer.png/.svg, with report.md's section "How much holds in the reference" (else a hint to run it);
    claims.csv, with report.md's section "The paper's claims" (mjshift.report.claims).

    Args:
      campaign_dir: the campaign directory (campaign.json, curves.csv, champions).
      out_dir: where to write; default campaign_dir / "report". Created if needed; files are overwritten.
      n_resamples: bootstrap resamples per CI.
      seed: bootstrap seed; the same campaign and seed give the same numbers.
      alpha: significance level for the corrected p-values.
      progress: called with one line as each stage starts (the bootstraps of a large campaign take a while).

    Returns:
      Report (files written and what is missing).

    Raises:
      CampaignFileError: if campaign_dir has no readable campaign.json.
    """
    start = time.perf_counter()

    def stage(text: str) -> None:
        if progress is not None:
            progress(f"[{time.perf_counter() - start:5.1f} s] {text}")

    campaign = load_campaign(campaign_dir)
    out_dir = Path(out_dir) if out_dir is not None else Path(campaign_dir) / "report"
    output_directory(out_dir)
    missing = missing_lines(campaign)
    stage(f"recovery statistics ({len(campaign.design.scenarios)} scenarios, {n_resamples} bootstrap resamples)")
    rows = [row for row in recovery_rows(campaign, alpha, n_resamples, seed) if row.has_runs]
    stage("size-effect statistics")
    groups, comparisons = size_effect_rows(campaign, alpha, n_resamples, seed)  # empty without enlarged runs
    family = max(1, len(campaign.design.scenarios))  # recovery_rows' Bonferroni family: every design scenario
    results_md = recovery_markdown(rows, alpha, family) if rows else ""
    size_md = size_effect_markdown(groups, comparisons, alpha) if groups else ""
    files = []
    if rows:
        files += [write_csv(recovery_records(rows), out_dir / "results.csv"),
                  _write(out_dir / "results.md", results_md)]
    if groups:
        files += [write_csv(size_effect_records(groups, comparisons), out_dir / "size_effect.csv"),
                  _write(out_dir / "size_effect.md", size_md)]
    stage("figures")
    files += recovery_figure(campaign, out_dir / "recovery", n_resamples, seed) if rows else []
    files += size_effect_figure(campaign, out_dir / "size_effect", n_resamples, seed) if groups else []
    _remove_stale(out_dir, ([] if rows else ["results.csv", "results.md", *_figure_files("recovery")])
                  + ([] if groups else ["size_effect.csv", "size_effect.md", *_figure_files("size_effect")]))
    shape_files, no_picture = best_shapes_figures(campaign, out_dir)
    files += shape_files
    missing += no_picture
    stage("transfer section")
    transfer_md, transfer_files = transfer_section(campaign, out_dir)
    files += transfer_files
    text = _report_text(campaign, missing, results_md, size_md, bool(shape_files), n_resamples, seed, alpha)
    claims_md, claims_files = claims_section(campaign, out_dir, alpha, n_resamples, seed)
    files += claims_files
    text += claims_md + "\n" + transfer_md
    report_path = _write(out_dir / REPORT_FILE, text)
    return Report(out_dir, (report_path, *files), tuple(missing))


def _fitness_note(campaign) -> str:
    """What the fitness of curves.csv is, when it is not a MuJoCo displacement: the confirmed fitness."""
    k = confirmations(campaign)
    if not k:
        return ""
    return (f" (evolution was confirmed in the reference, {k} robots per generation: each fitness is the "
            "confirmed fitness it selected on, the reference's displacement less the penalty times MuJoCo's "
            "overshoot, mjshift.evolve.confirm; the claims below test each engine's re-simulated displacements "
            "from transfer.csv)")


def _report_text(campaign, missing: list[str], results_md: str, size_md: str, has_shapes: bool, n_resamples: int,
                 seed: int, alpha: float) -> str:
    """report.md up to the transfer section; results_md or size_md empty: that section has no runs."""
    design = campaign.design
    recovery = ([results_md, "![recovery curves](recovery.png)"] if results_md else
                [_no_runs_line(campaign, "recovery", "recovery run")])
    size_effect = [] if design.size_effect_runs == 0 and not size_md else [  # the design has none: left out
        "## Size effect: enlarged quadruped vs shape recovery after the all-legs cut",
        "",
        *([size_md, "![size effect](size_effect.png)"] if size_md else
          [_no_runs_line(campaign, "size_effect", "enlarged-quadruped run")]),
        "",
    ]
    return "\n".join([
        f"# Campaign report: {design.preset}",
        "",
        (f"Campaign `{campaign.path}`, code version {design.code_version}{_finished_by(campaign)}; "
         f"{len(campaign.runs)} runs in "
         f"curves.csv{_diverged_note(campaign)}. Statistic per run: its relative displacement (best fitness / its paired "
         f"predamage champion's, as in curves.csv) at its last logged generation{_fitness_note(campaign)}. "
         f"CIs: {CONFIDENCE:.0%} percentile bootstrap of the mean "
         f"({n_resamples} resamples, seed {seed}). Tests: two-sided Mann-Whitney U, Bonferroni-corrected, "
         f"alpha = {alpha:g}."),
        "",
        "## What is missing",
        "",
        *([f"- {line}" for line in missing] or ["Nothing: every expected run reached its last generation."]),
        "",
        "## Recovery per damage scenario (shape vs control)",
        "",
        *recovery,
        "",
        *size_effect,
        "## Best shape per scenario",
        "",
        "Cubes at their cells, edges at their resting sizes, coloured by resting size (a schematic, not a pose).",
        "",
        ("![best shapes](best_shapes.png)" if has_shapes else "No shape runs with champions yet."),
        "",
    ])


def _finished_by(campaign) -> str:
    """", champions finished by VERSION (n), ..." when a champion was finished by other code than the campaign's
    recorded start (a campaign resumed under a later release); "" otherwise."""
    versions = champion_code_versions(campaign)
    if not versions or set(versions) == {campaign.design.code_version}:
        return ""
    return " when it started; champions finished by " + ", ".join(f"{v} ({n})" for v, n in versions.items())


def _no_runs_line(campaign, experiment: str, what: str) -> str:
    """The line in place of a section without runs in its statistics: none logged yet, or every one diverged."""
    if any(run.experiment == experiment for run in campaign.diverged):
        return f"Every {what} diverged entirely (see What is missing): none is in a statistic."
    return f"No {what} has logged a generation yet (see What is missing)."


def _diverged_note(campaign) -> str:
    """", of which N diverged entirely (...)" for a campaign with runs in which every robot diverged; else ""."""
    diverged = len(campaign.diverged)
    if not diverged:
        return ""
    return (f", {diverged} of them diverged entirely (every robot failed: best -1e+07 cm, the failed-evaluation "
            "fitness) and left out of every table and figure (see What is missing)")


def _write(path: Path, text: str) -> Path:
    return atomic_write(path, text)


def _figure_files(stem: str) -> list[str]:
    return [f"{stem}.{extension}" for extension in FORMATS]


def _remove_stale(out_dir: Path, names: list[str]) -> None:
    """Removes an earlier report's files of a section this report leaves out (regular files only)."""
    for name in names:
        path = Path(out_dir) / name
        if path.is_file() and not path.is_symlink():
            path.unlink()

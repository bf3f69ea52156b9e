"""The reproduction study's committed results, made from its campaign directory (issue 27; the held-out check of
issue 24).

    python experiments/study_results.py runs/study experiments/results/study            # as it goes
    python experiments/study_results.py runs/study experiments/results/study --final    # when every run is done

Without --final it copies what the campaign has finished: campaign.json, campaign_log.txt, curves.csv, and each
finished run's champion.npz and log.csv (never a checkpoint or a lock), and prints how many runs are done.
With --final, once every run of the campaign's design has its champion, it also writes, with the commands a user
would run (their output goes to the terminal):

  transfer.csv    mjshift transfer CAMPAIGN (every champion in MuJoCo and in the reference beam model)
  report/         mjshift report CAMPAIGN --out OUT/report (tables, figures, the claims against the paper)
  pictures/       mjshift render CAMPAIGN --best (a video and a still per scenario and option, 320 x 240), and
                  pictures/README.md, a page of the stills, each linked to its video (and linked from report.md)
  export/         mjshift export of the best all_legs shape champion (pressures, inlet grouping)

and prints the held-out figures of issue 24: median and minimum transfer, how many champions fall below 0.5, and
the median reference displacement (cm) of the champions.

Every file goes inside OUT; a source or a destination that is a symbolic link is refused.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
from pathlib import Path

import numpy as np

from mjshift.cli import main as mjshift
from mjshift.cli.robots import CONTACT_SHEET
from mjshift.evolve.loop import LOG_NAME
from mjshift.records.atomic import FileRefused, atomic_write
from mjshift.records.campaign_file import read_record
from mjshift.records.champion import best_of_each_group, campaign_champions
from mjshift.records.layout import CAMPAIGN_FILE, CHAMPION_FILE, CURVES_FILE, TRANSFER_FILE, Experiment, runs_on_disk
from mjshift.records.transfer_table import POOR_TRANSFER, read_transfer
from mjshift.report.report import REPORT_FILE

SITTINGS_LOG = "campaign_log.txt"
"""What the campaign printed, sitting after sitting (its output appended there by the command that resumes it)."""
CAMPAIGN_FILES = (CAMPAIGN_FILE, SITTINGS_LOG, CURVES_FILE)
"""The campaign-level files copied from the campaign directory."""
RUN_FILES = (CHAMPION_FILE, LOG_NAME)
"""The files copied from each finished run's folder (its checkpoint and lock are resume state)."""
PICTURE_SIZE = ("--width", "320", "--height", "240")


def copy_file(source: Path, target: Path) -> None:
    """Copies ``source`` to ``target`` (making its folder), refusing a symbolic link at either end."""
    for path in (source, target):
        if path.is_symlink():
            sys.exit(f"study_results: {path} is a symbolic link; refusing to copy through it")
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, target)


def sync(campaign: Path, out: Path) -> tuple[int, int]:
    """Copies the campaign-level files and every finished run's files into ``out``.

    Returns:
      (finished, present): runs with a champion, and run folders on disk.
    """
    for name in CAMPAIGN_FILES:
        if (campaign / name).is_file():
            copy_file(campaign / name, out / name)
    keys = runs_on_disk(campaign)
    finished = 0
    for key in keys:
        if not key.champion_path(campaign).is_file():
            continue
        finished += 1
        for name in RUN_FILES:
            source = campaign / key.path / name
            if source.is_file():
                copy_file(source, out / key.path / name)
    return finished, len(keys)


def run(*argv: str) -> None:
    """One mjshift command, in this process; stops the script if it fails."""
    print(f"$ mjshift {' '.join(argv)}", flush=True)
    status = mjshift(list(argv))
    if status != 0:
        sys.exit(f"study_results: `mjshift {' '.join(argv)}` failed with status {status}")


def write_gallery(pictures: Path) -> Path:
    """pictures/README.md: one row per rendered champion (its still, linked to its video), in file-name order."""
    rows = ["# The best champion of each scenario and option", "",
            "Made by `mjshift render CAMPAIGN --best` (the champion of highest confirmed fitness per scenario and "
            "option; MuJoCo, its run's recorded physics). Each still is the last frame; click it for the video.", "",
            "| run | last frame (click for the video) |", "| --- | --- |"]
    for still in sorted(pictures.glob("*.png")):
        if still.name == CONTACT_SHEET:
            continue
        videos = [still.with_suffix(suffix) for suffix in (".mp4", ".gif") if still.with_suffix(suffix).is_file()]
        image = f"![{still.stem}]({still.name})"
        rows.append(f"| {still.stem.replace('-', '/')} | {f'[{image}]({videos[0].name})' if videos else image} |")
    return write_page(pictures / "README.md", "\n".join(rows) + "\n")


def write_page(target: Path, text: str) -> Path:
    """Writes ``text`` to ``target`` atomically (atomic_write); a symbolic link or special file there stops the
    script in one line."""
    try:
        return atomic_write(target, text)
    except FileRefused as error:
        sys.exit(f"study_results: {error}")


def link_gallery(report: Path, gallery: Path) -> None:
    """Ends the report's page with a section that links the gallery (a relative link), once."""
    if report.is_symlink():  # before reading it; write_page refuses to write through one too
        sys.exit(f"study_results: {report} is a symbolic link; refusing to read or write through it")
    link = Path(os.path.relpath(gallery, report.parent)).as_posix()
    text = report.read_text()
    if f"]({link})" not in text:
        write_page(report, text.rstrip("\n") + "\n\n## Pictures\n\nThe best champion of each scenario and option, "
                   f"a still and a video each (MuJoCo): [{link}]({link}).\n")


def best_champion(campaign: Path, scenario: str, option: str) -> Path:
    """The champion file of highest recorded fitness among the recovery runs of (scenario, option)."""
    group = {key: champion for key, champion in campaign_champions(campaign).items()
             if key.experiment == Experiment.RECOVERY and (key.scenario, key.option) == (scenario, option)}
    if not group:
        sys.exit(f"study_results: {campaign} has no finished {scenario} {option} run")
    (key,) = best_of_each_group(group)
    return key.champion_path(campaign)


def held_out_figures(transfer_csv: Path) -> str:
    """Issue 24's held-out check over every champion of transfer.csv, as text."""
    table = read_transfer(transfer_csv)
    ratios = table.ratios
    reference = np.array([row.reference_cm for row in table.rows], dtype=float)
    poor = int(np.sum(ratios < POOR_TRANSFER))
    return (f"held-out check ({len(table.rows)} champions): median transfer {table.median:.3f} (target >= 0.9), "
            f"min {table.min:.3f}, {poor} below {POOR_TRANSFER} (target 0); median reference displacement "
            f"{np.nanmedian(reference):.2f} cm (target: not below the plain campaigns' 4.55-5.52 cm)")


def finish(campaign: Path, out: Path) -> None:
    """transfer.csv, the report, the pictures and the export of the best all_legs shape champion, into ``out``."""
    run("transfer", str(campaign), "--no-progress")
    copy_file(campaign / TRANSFER_FILE, out / TRANSFER_FILE)
    run("report", str(campaign), "--out", str(out / "report"))
    run("render", str(campaign), "--best", *PICTURE_SIZE, "--out", str(out / "pictures"), "--no-progress")
    gallery = write_gallery(out / "pictures")
    link_gallery(out / "report" / REPORT_FILE, gallery)
    print(f"written {gallery}, linked from {out / 'report' / REPORT_FILE}")
    champion = best_champion(campaign, "all_legs", "shape")
    print(f"best all_legs shape champion: {champion.relative_to(campaign)}")
    run("export", str(champion), "--out", str(out / "export"))
    print(held_out_figures(out / TRANSFER_FILE))


def load_design(campaign: Path) -> list[str]:
    """The run paths of the campaign's design, as its campaign.json records them."""
    return [str(run) for run in read_record(campaign)["design"]["runs"]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("campaign", type=Path, help="the study's campaign directory (e.g. runs/study)")
    parser.add_argument("out", type=Path, help="the results folder (e.g. experiments/results/study)")
    parser.add_argument("--final", action="store_true",
                        help="also transfer.csv, the report, pictures and the export (every run must be done)")
    args = parser.parse_args()
    if not (args.campaign / CAMPAIGN_FILE).is_file():
        sys.exit(f"study_results: {args.campaign} is not a campaign directory (no {CAMPAIGN_FILE})")
    if args.out.resolve() == args.campaign.resolve() or args.campaign.resolve() in args.out.resolve().parents:
        sys.exit(f"study_results: the results folder {args.out} must lie outside the campaign {args.campaign}")
    finished, present = sync(args.campaign, args.out)
    expected = len(load_design(args.campaign))
    print(f"{finished} of {expected} runs finished ({present} run folders on disk) copied into {args.out}")
    if args.final:
        if finished < expected:
            sys.exit(f"study_results: --final needs every run done; {expected - finished} are not "
                     f"(`mjshift campaign {args.campaign} --preset study` resumes them)")
        finish(args.campaign, args.out)


if __name__ == "__main__":
    main()

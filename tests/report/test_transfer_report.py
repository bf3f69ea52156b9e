"""The report's "How much holds in the reference" section: with a real transfer.csv, without one, stale, corrupt."""

import csv
import shutil

import pytest

from mjshift.campaign import run_campaign
from mjshift.campaign.presets import preset
from mjshift.campaign.transfer import transfer_campaign
from mjshift.records.transfer_table import relative_performance
from mjshift.records.layout import TRANSFER_FILE
from mjshift.records.transfer_table import read_transfer
from mjshift.report import example_finals, report_main, write_synthetic_campaign
from mjshift.report.transfer import TITLE

PRESET = preset("smoke", scenarios=("all_legs",), options=("control", "shape"), n_controllers=1, size_effect_runs=0)
RESAMPLES = 50
EARLIER_SECTIONS = ["## What is missing", "## Recovery per damage scenario (shape vs control)",
                    "## Size effect: enlarged quadruped vs shape recovery after the all-legs cut",
                    "## Best shape per scenario"]


def _read_csv(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


@pytest.fixture(scope="module")
def transferred(tmp_path_factory):
    """A real tiny campaign (pretrain, all_legs control and shape; 0.6 s) and its transfer.csv."""
    directory = tmp_path_factory.mktemp("tiny") / "campaign"
    run_campaign(directory, PRESET, nthread=1, report=lambda line: None)
    transfer_campaign(directory, nthread=1, report=lambda line: None)
    return directory


@pytest.fixture(scope="module")
def report(transferred):
    return report_main(transferred, n_resamples=RESAMPLES)


def test_the_section_shows_the_transfer_table_of_the_csv(report, transferred):
    text = (report.out_dir / "report.md").read_text()
    table = read_transfer(transferred / TRANSFER_FILE)
    assert all(heading in text for heading in EARLIER_SECTIONS if "Size effect" not in heading)
    assert "## Size effect" not in text  # the design has no size-effect runs: the section is left out
    section = text[text.index(TITLE):]
    assert text.index(TITLE) > text.index("## Best shape per scenario")
    assert table.summary() in section and "run `mjshift transfer" not in section
    for kind in table.by_kind().values():
        assert (f"| {kind.experiment} | {kind.scenario} | {kind.option} | {kind.runs} | {kind.with_ratio} | "
                f"{kind.median:.3f} | {kind.min:.3f} |") in section
    assert "![transfer](transfer.png)" in section and "Not in transfer.csv" not in section


def test_the_recovery_table_is_shown_in_both_engines(report, transferred):
    section = (report.out_dir / "report.md").read_text().split(TITLE)[1]
    relatives = {r.option: r for r in relative_performance(read_transfer(transferred / TRANSFER_FILE), 1)}
    control, shape = relatives["control"], relatives["shape"]
    higher = {engine: max(relatives, key=lambda o: getattr(relatives[o], engine)) for engine in ("mujoco", "reference")}
    assert (f"| all_legs | 1 | {control.mujoco:.3f} | {control.reference:.3f} | 1 | {shape.mujoco:.3f} | "
            f"{shape.reference:.3f} | {higher['mujoco']} | {higher['reference']} |") in section
    # the MuJoCo column is the campaign's own relative performance, as in results.csv
    results = _read_csv(report.out_dir / "results.csv")[0]
    assert float(results["mean_control"]) == pytest.approx(control.mujoco, rel=1e-5)
    assert float(results["mean_shape"]) == pytest.approx(shape.mujoco, rel=1e-5)


def test_the_summary_csv_and_the_figure_are_written(report, transferred):
    table = read_transfer(transferred / TRANSFER_FILE)
    rows = _read_csv(report.out_dir / "transfer_summary.csv")
    kinds = [row for row in rows if row["row"] == "transfer"]
    assert [(r["experiment"], r["scenario"], r["option"]) for r in kinds] == list(table.by_kind())
    for row, kind in zip(kinds, table.by_kind().values()):
        assert int(row["runs"]) == kind.runs == 1
        assert float(row["median_transfer"]) == pytest.approx(kind.median, rel=1e-5)
        assert float(row["min_transfer"]) == pytest.approx(kind.min, rel=1e-5)
    relative = {row["option"]: row for row in rows if row["row"] == "relative"}
    assert set(relative) == {"control", "shape"} and relative["shape"]["runs"] == "1"
    for name in ("transfer_summary.csv", "transfer.png", "transfer.svg"):
        assert report.out_dir / name in report.files
    png = (report.out_dir / "transfer.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    assert b"<svg" in (report.out_dir / "transfer.svg").read_bytes()[:1000]


def test_a_stale_transfer_csv_is_flagged(transferred, tmp_path):
    directory = tmp_path / "campaign"
    shutil.copytree(transferred, directory)
    path = directory / TRANSFER_FILE
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(lines[:-1]))  # drop recovery/all_legs/shape/controller_0
    text = (report_main(directory, n_resamples=RESAMPLES).out_dir / "report.md").read_text()
    assert ("Not in transfer.csv, or changed since it was written: 1 champion "
            "(e.g. recovery/all_legs/shape/controller_0)") in text


def test_a_corrupt_transfer_csv_is_reported_not_raised(transferred, tmp_path):
    directory = tmp_path / "campaign"
    shutil.copytree(transferred, directory)
    (directory / TRANSFER_FILE).write_text("run,transfer\nx,1\n")
    result = report_main(directory, n_resamples=RESAMPLES)
    section = (result.out_dir / "report.md").read_text().split(TITLE)[1]
    assert "transfer.csv cannot be read:" in section and "line 1: expected the header" in section
    assert not (result.out_dir / "transfer.png").exists()


def test_without_transfer_csv_the_section_says_to_run_mjshift_transfer(tmp_path):
    path = write_synthetic_campaign(tmp_path / "synthetic", example_finals(2), n_controllers=2, n_pretrain=2,
                                    generations={"pretrain": 3, "recovery": 2, "size_effect": 3}, big_finals=[1.0])
    result = report_main(path, n_resamples=RESAMPLES)
    text = (result.out_dir / "report.md").read_text()
    assert text.endswith(f"{TITLE}\n\nNo transfer.csv yet: run `mjshift transfer {path}` first to simulate every "
                         "champion in the reference beam model, then run the report again.\n")
    assert all(heading in text for heading in EARLIER_SECTIONS)
    assert result.missing == ()
    for name in ("transfer_summary.csv", "transfer.png", "transfer.svg"):
        assert not (result.out_dir / name).exists()


def test_the_section_names_the_engine_the_champions_ran_in(transferred):
    from dataclasses import replace

    from mjshift.report.transfer import engine_label, relative_markdown
    from mjshift.records.transfer_table import TransferTable
    table = read_transfer(transferred / TRANSFER_FILE)
    assert {row.engine for row in table.rows} == {"mujoco"} and engine_label(table) == "MuJoCo"
    warp = replace(table, rows=tuple(replace(row, engine="warp") for row in table.rows))
    assert engine_label(warp) == "MuJoCo Warp"
    assert engine_label(TransferTable(rows=())) == "MuJoCo"
    records = [{"scenario": "all_legs", "option": option, "n": 1, "mean_mujoco": 0.5, "mean_reference": 0.4}
               for option in ("control", "shape")]
    header = relative_markdown(records, ("control", "shape"), engine_label(warp)).splitlines()[0]
    assert "| control MuJoCo Warp | control reference |" in header and "| higher in MuJoCo Warp |" in header

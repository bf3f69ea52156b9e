"""The report on the real smoke campaign (not a synthetic one): complete, and its numbers are the champions'."""

import csv

import numpy as np
import pytest

from mjshift.campaign import SMOKE, design
from mjshift.records.champion import load_champion
from mjshift.report import report_main
from mjshift.structure import DAMAGES


STAGES = []


@pytest.fixture(scope="module")
def report(smoke, tmp_path_factory):
    return report_main(smoke[0], tmp_path_factory.mktemp("report"), n_resamples=200, progress=STAGES.append)


def test_the_smoke_campaign_reports_complete_with_every_figure(report):
    assert report.missing == ()
    assert [line.split("] ", 1)[1].split(" (")[0] for line in STAGES] == [
        "recovery statistics", "size-effect statistics", "figures", "transfer section"]
    names = {path.relative_to(report.out_dir).as_posix() for path in report.files}
    assert names >= {"report.md", "results.csv", "size_effect.csv", "recovery.png", "best_shapes.png",
                     *(f"shapes/{scenario}.png" for scenario in DAMAGES)}
    text = (report.out_dir / "report.md").read_text()
    assert "No transfer.csv yet: run `mjshift transfer" in text
    # one size-effect run and one pretraining run: the table says they have no CI, and no row is empty
    size = text.split("## Size effect")[1].split("## Best shape")[0]
    assert "| enlarged quadruped (control) | 1 | " in size and "(one run: no CI)" in size
    assert "| 0 |" not in size and "Bonferroni x3" in size


def test_the_recovery_table_is_the_champions_relative_displacement(smoke, report):
    directory = smoke[0]
    with open(report.out_dir / "results.csv", newline="") as file:
        rows = {row["scenario"]: row for row in csv.DictReader(file)}
    assert list(rows) == list(DAMAGES)
    predamage = load_champion(directory / "pretrain/run_0/champion.npz").fitness
    for scenario in DAMAGES:
        for option in ("shape", "control"):
            runs = [s for s in design(SMOKE) if s.scenario == scenario and s.option == option]
            relative = [load_champion(directory / s.path / "champion.npz").fitness / predamage for s in runs]
            assert int(rows[scenario][f"n_{option}"]) == SMOKE.n_controllers
            assert float(rows[scenario][f"mean_{option}"]) == pytest.approx(np.mean(relative), rel=1e-5)  # 6 digits

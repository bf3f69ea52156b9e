"""Reading campaign directories, finished and partial, and saying what is missing."""

import json

import numpy as np
import pytest

from mjshift.report.completeness import missing_lines
from mjshift.errors import ConfigurationError
from mjshift.records.campaign_file import CampaignFileError
from mjshift.records.champion import load_champion
from mjshift.report.load import load_campaign, stack_runs
from mjshift.report.synthetic import example_finals, write_synthetic_campaign
from mjshift.report.tables import recovery_rows
from mjshift.structure import DAMAGES

GENERATIONS = {"pretrain": 6, "recovery": 5, "size_effect": 6}


def _campaign(path, n_present=3, n_controllers=3, stop_at=None, big=(1.0, 1.0)):
    finals = {key: values[:n_present] for key, values in example_finals(3).items()}
    return write_synthetic_campaign(path, finals, n_controllers=n_controllers, n_pretrain=2, generations=GENERATIONS,
                                    big_finals=list(big), n_size_effect=2, stop_at=stop_at)


def test_reads_design_runs_and_finals(tmp_path):
    campaign = load_campaign(_campaign(tmp_path))
    assert campaign.design.scenarios == tuple(DAMAGES)
    assert campaign.design.options == ("shape", "control")
    assert (campaign.design.n_pretrain, campaign.design.n_controllers) == (2, 3)
    assert len(campaign.runs) == 2 + 9 * 2 * 3 + 2
    runs = campaign.cell("recovery", "one_leg", "shape")
    assert [run.controller for run in runs] == [0, 1, 2]
    assert [run.final_relative for run in runs] == pytest.approx([0.9, 0.91, 0.92])
    np.testing.assert_array_equal(runs[0].generation, np.arange(6))
    # best_fitness = relative * the paired predamage champion's displacement (40 + k cm for controller k % 2)
    assert runs[1].final_fitness == pytest.approx(0.91 * 41.0)
    assert missing_lines(campaign) == []


def test_a_generation_logged_twice_keeps_the_later_row_and_a_cut_last_line_is_skipped(tmp_path):
    path = _campaign(tmp_path)
    with open(path / "curves.csv", "a") as file:
        file.write("recovery,one_leg,shape,0,5,1.0,0.5\n")
        file.write("recovery,one_leg,shape,1,5,40.0")
    campaign = load_campaign(path)
    assert campaign.cell("recovery", "one_leg", "shape")[0].final_relative == 0.5
    assert campaign.cell("recovery", "one_leg", "shape")[1].final_relative == pytest.approx(0.91)
    assert any("skipped its last line" in line for line in missing_lines(campaign))


def test_runs_without_a_relative_value_yet_are_reported_and_left_out(tmp_path):
    path = _campaign(tmp_path)
    with open(path / "curves.csv", "a") as file:
        file.write("recovery,one_leg,control,1,6,30.0,nan\n")
    campaign = load_campaign(path)
    assert "recovery/one_leg/control: no relative value yet for runs 1" in missing_lines(campaign)
    rows = {row.scenario: row for row in recovery_rows(campaign, n_resamples=100)}
    assert rows["one_leg"].summaries["control"].n == 2 and rows["one_leg"].comparison.test.n_b == 2


def test_a_bad_row_inside_the_file_is_an_error_naming_its_line(tmp_path):
    path = _campaign(tmp_path)
    lines = (path / "curves.csv").read_text().splitlines()
    lines[3] = "recovery,one_leg,shape,zero,5,1.0,0.5"
    (path / "curves.csv").write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match="line 4"):
        load_campaign(path)


def test_partial_campaign_says_what_is_missing(tmp_path):
    stop_at = {("recovery", "half_body", "control", 1): 2, ("pretrain", "intact", "pretrain", 0): 4}
    campaign = load_campaign(_campaign(tmp_path, n_present=2, n_controllers=4, stop_at=stop_at, big=(1.0,)))
    lines = missing_lines(campaign)
    assert "recovery/half_leg/shape: 2 of 4 runs present (missing 2-3)" in lines
    assert "recovery/half_body/control: run 1 at generation 2 of 5" in lines
    assert "pretrain/intact/pretrain: run 0 at generation 4 of 6" in lines
    assert "size_effect/intact/big: 1 of 2 runs present (missing 1)" in lines
    assert len(lines) == 9 * 2 + 3


def test_design_without_keys_is_reported_and_falls_back_to_the_curves(tmp_path):
    path = _campaign(tmp_path)
    document = json.loads((path / "campaign.json").read_text())
    for key in ("scenarios", "n_controllers"):
        del document["design"][key]
    del document["design"]["generations"]["recovery"]
    document["extra"] = {"anything": 1}
    (path / "campaign.json").write_text(json.dumps(document))
    campaign = load_campaign(path)
    assert campaign.design.scenarios == tuple(DAMAGES)  # found in curves.csv, in the paper's order
    lines = missing_lines(campaign)
    for expected in ("campaign.json design has no 'scenarios'", "campaign.json design has no 'n_controllers'",
                     "campaign.json design.generations has no 'recovery'", "scenarios taken from curves.csv",
                     "recovery/one_leg/shape: 3 runs present, expected count unknown",
                     "recovery/one_leg/shape: target generation unknown"):
        assert expected in lines


def test_a_campaign_without_curves_or_json(tmp_path, tmp_path_factory):
    path = _campaign(tmp_path)
    (path / "curves.csv").unlink()
    campaign = load_campaign(path)
    assert campaign.runs == {}
    lines = missing_lines(campaign)
    assert "no curves.csv yet: no run has logged a generation" in lines
    assert "recovery/all_legs/control: 0 of 3 runs present (missing 0-2)" in lines
    elsewhere = tmp_path_factory.mktemp("elsewhere")
    with pytest.raises(CampaignFileError, match="is not a campaign directory: no campaign.json"):
        load_campaign(elsewhere)
    with pytest.raises(CampaignFileError, match="does not exist"):
        load_campaign(elsewhere / "nowhere")
    (path / "elsewhere").mkdir()  # a folder inside the campaign: named for what it is
    with pytest.raises(ConfigurationError, match=f"elsewhere is inside the campaign {path} "):
        load_campaign(path / "elsewhere")


def test_stack_runs_aligns_generations_with_nan(tmp_path):
    stop_at = {("recovery", "one_leg", "shape", 1): 2}
    campaign = load_campaign(_campaign(tmp_path, stop_at=stop_at))
    generation, values = stack_runs(campaign.cell("recovery", "one_leg", "shape"), "relative")
    np.testing.assert_array_equal(generation, np.arange(6))
    assert values.shape == (3, 6)
    np.testing.assert_array_equal(np.isnan(values[1]), [False] * 3 + [True] * 3)
    assert not np.isnan(values[[0, 2]]).any()


def test_champion_files_round_trip(tmp_path):
    path = _campaign(tmp_path)
    champion = load_champion(path / "recovery" / "all_legs" / "shape" / "controller_2" / "champion.npz")
    np.testing.assert_array_equal(champion.occupied, DAMAGES["all_legs"].occupied)
    assert np.all(champion.rest_size[~champion.occupied] == 0)
    assert champion.metadata["scenario"] == "all_legs" and champion.metadata["controller"] == 2
    assert champion.fitness == pytest.approx(0.92 * 40.0)

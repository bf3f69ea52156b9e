"""The campaign layout: run keys to directories and back, and finding the runs present on disk."""

from pathlib import PurePosixPath

import pytest

from mjshift.campaign import QUICK, design
from mjshift.records.layout import EXPERIMENTS, Experiment, RunKey, runs_on_disk


def test_every_run_of_a_design_parses_back_to_its_key():
    for spec in design(QUICK):
        assert RunKey.parse(spec.path) == spec.key == tuple(spec.key)
        assert RunKey.parse(str(spec.path)).path == spec.path
    assert RunKey.pretrain(3).path == PurePosixPath("pretrain/run_3")
    assert RunKey.size_effect(1).path == PurePosixPath("size_effect/big/run_1")
    assert RunKey.recovery("one_leg", "shape", 2).path == PurePosixPath("recovery/one_leg/shape/controller_2")
    assert EXPERIMENTS == ("pretrain", "recovery", "size_effect") and Experiment.RECOVERY == "recovery"


@pytest.mark.parametrize("bad", ["pretrain", "pretrain/run_x", "pretrain/run_-1", "recovery/a/b", "size_effect/small/run_0",
                                 "recovery/../b/controller_0", "elsewhere/run_0", "pretrain/run_٣", ""])
def test_a_path_outside_the_layout_is_refused(bad):
    with pytest.raises(ValueError, match="is not a run of the campaign layout"):
        RunKey.parse(bad)


def test_runs_on_disk_lists_the_run_directories_with_files(tmp_path):
    for path in ("pretrain/run_0", "recovery/one_leg/shape/controller_1", "size_effect/big/run_0"):
        (tmp_path / path).mkdir(parents=True)
        (tmp_path / path / "log.csv").write_text("gen\n")
    (tmp_path / "recovery/one_leg/control/controller_0").mkdir(parents=True)  # empty: not a run yet
    (tmp_path / "pretrain/notes").mkdir()
    assert [str(k.path) for k in runs_on_disk(tmp_path)] == [
        "pretrain/run_0", "recovery/one_leg/shape/controller_1", "size_effect/big/run_0"]


def test_a_directory_inside_a_campaign_is_found_and_refused(tmp_path, monkeypatch):
    from mjshift.errors import ConfigurationError
    from mjshift.records.layout import campaign_directory, enclosing_campaign

    (tmp_path / "runs" / "demo" / "pretrain").mkdir(parents=True)
    (tmp_path / "runs" / "demo" / "campaign.json").write_text("{}")
    monkeypatch.chdir(tmp_path)
    assert enclosing_campaign("runs/demo/pretrain") == PurePosixPath("runs/demo")  # named as written
    assert enclosing_campaign("runs/demo/not/yet/made") == PurePosixPath("runs/demo")
    assert enclosing_campaign(tmp_path / "runs" / "demo" / "pretrain") == tmp_path / "runs" / "demo"
    assert enclosing_campaign("runs/demo") is None and enclosing_campaign("runs/other") is None  # itself: no
    monkeypatch.chdir(tmp_path / "runs" / "demo" / "pretrain")
    assert enclosing_campaign(".") == tmp_path / "runs" / "demo"  # the working directory's folders count too
    assert enclosing_campaign("..") is None  # runs/demo itself
    with pytest.raises(ConfigurationError, match=r"^\. is inside the campaign .*runs/demo \(it holds campaign.json\)"):
        campaign_directory(".")
    assert campaign_directory("..") == PurePosixPath("..")
    (tmp_path / "runs" / "demo" / "pretrain" / "campaign.json").write_text("{}")  # made before the check existed
    assert campaign_directory(".") == PurePosixPath(".")  # a campaign itself: read and resumed as it is

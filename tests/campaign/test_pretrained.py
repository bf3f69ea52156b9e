"""Recovery from released predamage champions (mjshift campaign --pretrained): recorded, copied, checked."""

import json
from dataclasses import replace

import numpy as np
import pytest

from mjshift.campaign import SMOKE, preset, run_campaign
from mjshift.campaign.pretrained import PretrainedError, digest, pretrained_files, with_pretrained
from mjshift.cli import main
from mjshift.records.champion import load_champion, save_champion
from mjshift.simulate import evaluator

RECOVERY = replace(SMOKE, scenarios=("all_legs",), options=("shape", "control"), n_controllers=2,
                   size_effect_runs=0)


def test_a_campaign_from_released_champions_runs_recovery_only_and_its_champions_resimulate(smoke, tmp_path):
    source, _, _ = smoke
    files = pretrained_files([source])  # a campaign directory: its pretrain/run_<k>/champion.npz
    assert [f.relative_to(source).as_posix() for f in files] == ["pretrain/run_0/champion.npz"]
    chosen = with_pretrained(RECOVERY, files)
    assert chosen.pretrained == (digest(files[0].read_bytes()),) and chosen.n_pretrain == 1
    lines = []
    summary = run_campaign(tmp_path / "c", chosen, nthread=2, report=lines.append, pretrained=files)
    assert lines[0].startswith("pretrain/run_0: the released champion ")
    assert not any("pretrain/run_0: 2 generations" in line for line in lines)  # never trained here
    copied = tmp_path / "c" / "pretrain" / "run_0" / "champion.npz"
    assert copied.read_bytes() == files[0].read_bytes()
    record = json.loads((tmp_path / "c" / "campaign.json").read_text())
    assert record["configuration"]["preset"]["pretrained"] == [chosen.pretrained[0]]
    assert summary.ran == 4 and summary.skipped == 1
    for path, champion in summary.champions.items():
        if path.parts[0] == "recovery":
            again = evaluator("mujoco")([champion.robot()], champion.physics)[0]
            assert again.fitness == champion.fitness or champion.metadata.get("transfer_aware")
    # a resume needs the files no longer, and refuses a directory whose copy was swapped
    assert run_campaign(tmp_path / "c", chosen, nthread=2, report=lines.append).ran == 0
    other = load_champion(copied)
    save_champion(copied, replace(other, fitness=other.fitness + 1.0))
    with pytest.raises(PretrainedError, match="is not the pretrained champion this campaign recorded"):
        run_campaign(tmp_path / "c", chosen, nthread=2, report=lines.append)


def test_champions_of_another_body_or_physics_are_refused_in_one_line(smoke, tmp_path, capsys):
    source, _, _ = smoke
    damaged = source / "recovery" / "all_legs" / "shape" / "controller_0" / "champion.npz"
    with pytest.raises(PretrainedError, match="is a champion of another body"):
        with_pretrained(RECOVERY, [damaged])
    pretrain = source / "pretrain" / "run_0" / "champion.npz"
    with pytest.raises(PretrainedError, match=r"other physics than this campaign's pretraining \(duration 0.6 there, "
                                              r"4.4 here\)"):
        with_pretrained(preset("demo", transfer_aware=0), [pretrain])
    with pytest.raises(PretrainedError, match="evolved with --transfer-aware 0 --transfer-penalty 0, this campaign "
                                              "with 2 and 1"):
        with_pretrained(replace(RECOVERY, transfer_aware=2, transfer_penalty=1.0), [pretrain])
    with pytest.raises(PretrainedError, match="does not exist"):
        pretrained_files([tmp_path / "nothing.npz"])
    with pytest.raises(PretrainedError, match="holds no pretrained champion"):
        pretrained_files([tmp_path])
    # the command line: one line, exit 2, nothing written
    code = main(["campaign", str(tmp_path / "new"), "--scenarios", "all_legs", "--pretrained", str(damaged)])
    assert code == 2 and "is a champion of another body" in capsys.readouterr().err
    assert not (tmp_path / "new").exists()


def test_a_recorded_campaign_without_its_released_champions_says_what_to_give(smoke, tmp_path):
    source, _, _ = smoke
    chosen = with_pretrained(RECOVERY, pretrained_files([source]))
    with pytest.raises(PretrainedError, match="give them with --pretrained"):
        run_campaign(tmp_path / "c", chosen, nthread=2, report=lambda line: None)
    assert not (tmp_path / "c" / "campaign.json").exists()  # refused before anything was recorded
    assert np.all(load_champion(source / "pretrain" / "run_0" / "champion.npz").occupied.shape == (6, 6, 5))


def test_the_pretrained_field_holds_one_digest_per_pretraining_run():
    with pytest.raises(ValueError, match="one sha256 hex digest per pretraining run"):
        replace(SMOKE, pretrained=("abc",))
    with pytest.raises(ValueError, match="one sha256 hex digest per pretraining run"):
        replace(SMOKE, pretrained=("0" * 64, "1" * 64))


def test_a_campaign_from_released_champions_is_priced_without_pretraining(smoke):
    from mjshift.campaign import cost_table, estimate

    source, _, _ = smoke
    chosen = with_pretrained(RECOVERY, pretrained_files([source]))
    pretrain, recovery, _, total = estimate(chosen)
    assert (pretrain.runs, pretrain.evaluations, pretrain.hours) == (1, 0, 0.0)
    assert recovery == estimate(RECOVERY)[1] and total.hours == recovery.hours
    assert "recovering from 1 released champion (no pretraining)" in cost_table(chosen).splitlines()[0]

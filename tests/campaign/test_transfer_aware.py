"""Transfer-aware campaigns: the beam engine of BodyFitness, the preset option, its cost, the command line, old
campaign records, and a tiny real campaign whose champions are confirmed in the beam model."""

import json
import pickle
from dataclasses import replace

import numpy as np
import pytest

import mjshift.cli.campaigns as cli_campaigns
from mjshift.cli import main
from mjshift.campaign import DEMO, QUICK, SMOKE, BodyFitness, CampaignError, cost_table, estimate, preset, run_campaign
from mjshift.campaign.design import FALLBACK_SPEED, Speed, design, max_reference_evaluations
from mjshift.campaign.evaluation import _digest
from mjshift.campaign.recovery import confirmation
from mjshift.campaign.presets import PRESETS
from mjshift.campaign.runner import CAMPAIGN_FILE, comparison_table, configuration, open_campaign, resumed_confirmation
from mjshift.records.campaign_file import recorded_confirmation
from mjshift.evolve import Confirmation, Phenotype, load_checkpoint
from mjshift.evolve.loop import CHECKPOINT_NAME
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import beam, mujoco
from mjshift.structure import damage

BODY = damage("three_quarter_body")
SHORT = replace(PRETRAIN, duration=0.6)
TINY = replace(SMOKE, scenarios=("three_quarter_body",), options=("shape",), n_controllers=1, size_effect_runs=0,
               transfer_aware=1)


def test_the_beam_engine_evaluates_in_the_reference_model_and_says_so_in_its_fingerprint():
    rng = np.random.default_rng(0)
    phenotypes = [Phenotype(phase=rng.uniform(-1, 1, (6, 6, 5))) for _ in range(2)]
    fitness = BodyFitness(BODY, "phase", SHORT, "pretrain", engine="beam")
    robots = [Robot.from_grids(BODY, None, p.phase) for p in phenotypes]
    assert fitness(phenotypes).tolist() == [o.fitness for o in beam.evaluate(robots, SHORT)]
    assert pickle.loads(pickle.dumps(fitness))(phenotypes[:1]).tolist() == fitness(phenotypes[:1]).tolist()
    mujoco_fitness = BodyFitness(BODY, "phase", SHORT, "pretrain")
    old_text = (f"BodyFitness(structure='three_quarter_body' {_digest(BODY.occupied)}, evolve='phase', "
                f"physics='pretrain' {SHORT!r}, rest_size=None, phase=None)")
    assert repr(mujoco_fitness) == repr(replace(fitness, engine="mujoco")) == old_text  # old runs resume
    assert repr(fitness) == old_text[:-1] + ", engine='beam')"
    with pytest.raises(ValueError, match="engine must be one of mujoco, beam, warp, got 'voxelyze'"):
        BodyFitness(BODY, "phase", SHORT, "pretrain", engine="voxelyze")


def test_the_preset_option_is_checked_and_recorded():
    assert QUICK.transfer_aware == 2 and preset("quick", transfer_aware=None) == QUICK
    assert preset("quick", transfer_aware=9).transfer_aware == 9  # population 8 + 1 immigrant
    with pytest.raises(ValueError, match=r"transfer_aware must lie in 0..9 \(population \+ immigrants"):
        preset("quick", transfer_aware=10)
    with pytest.raises(ValueError, match=r"transfer_aware must lie in 0..9 .* got -1"):
        preset("quick", transfer_aware=-1)
    with pytest.raises(ValueError, match="transfer_aware must be an integer number of robots, got 1.5"):
        preset("quick", transfer_aware=1.5)
    assert configuration(replace(SMOKE, transfer_aware=2))["preset"]["transfer_aware"] == 2
    assert configuration(SMOKE)["preset"]["transfer_aware"] == 0
    assert preset("quick", transfer_aware=1, transfer_penalty=2).transfer_penalty == 2.0
    for bad in (-1.0, float("nan"), True, "1"):
        with pytest.raises(ValueError, match="transfer_penalty must be a finite number >= 0, got"):
            preset("quick", transfer_aware=1, transfer_penalty=bad)
    with pytest.raises(ValueError, match="transfer_penalty needs transfer_aware > 0"):
        preset("smoke", transfer_penalty=1.0)
    assert [PRESETS[name].transfer_hold for name in PRESETS] == [0.0, 0.5, 0.5, 0.5, 0.5]  # smoke, then the users'
    assert preset("quick", transfer_aware=0).transfer_hold == 0.0
    assert configuration(QUICK)["preset"]["transfer_hold"] == 0.5
    for bad in (-0.1, 1.1, float("nan"), True, "0.5"):
        with pytest.raises(ValueError, match=r"transfer_hold must be a share in \[0, 1\], got"):
            preset("quick", transfer_hold=bad)
    with pytest.raises(ValueError, match="transfer_hold needs transfer_aware > 0"):
        preset("smoke", transfer_hold=0.5)


def test_runs_confirm_in_the_beam_model_only_when_asked():
    fitness = BodyFitness(BODY, "rest_size", SHORT, "pretrain", phase=np.zeros((6, 6, 5)), nthread=1)
    assert confirmation(SMOKE, fitness) is None
    check = confirmation(replace(SMOKE, transfer_aware=2), fitness)
    assert check == Confirmation(check.reference, top=2)
    assert check.reference.engine == "beam" and repr(check.reference) == repr(fitness)[:-1] + ", engine='beam')"
    assert confirmation(replace(SMOKE, transfer_aware=2, transfer_penalty=1.5), fitness).overshoot == 1.5
    assert confirmation(replace(SMOKE, transfer_aware=2, transfer_hold=0.5), fitness).hold == 0.5


def test_a_campaign_recorded_before_the_option_existed_opens_as_not_transfer_aware(tmp_path):
    open_campaign(tmp_path, SMOKE, "old code")
    record = json.loads((tmp_path / CAMPAIGN_FILE).read_text())
    del record["configuration"]["preset"]["transfer_aware"]
    (tmp_path / CAMPAIGN_FILE).write_text(json.dumps(record))
    assert open_campaign(tmp_path, SMOKE, "new code")["code_version"] == "old code"
    with pytest.raises(CampaignError, match="preset.transfer_aware: 0 there, 1 now"):
        open_campaign(tmp_path, replace(SMOKE, transfer_aware=1), "new code")
    assert "transfer_aware" not in json.loads((tmp_path / CAMPAIGN_FILE).read_text())["configuration"]["preset"]


def test_a_campaign_recorded_before_widening_resumes_without_it(tmp_path):
    made = replace(QUICK, transfer_hold=0.0)
    open_campaign(tmp_path, made, "old code")
    record = json.loads((tmp_path / CAMPAIGN_FILE).read_text())
    del record["configuration"]["preset"]["transfer_hold"]
    (tmp_path / CAMPAIGN_FILE).write_text(json.dumps(record))
    assert recorded_confirmation(tmp_path) == (2, 1.0, 0.0)
    assert preset("quick", **resumed_confirmation(tmp_path, None, None)) == made
    assert open_campaign(tmp_path, made, "new code")["code_version"] == "old code"
    with pytest.raises(CampaignError, match="preset.transfer_hold: 0.0 there, 0.5 now"):
        open_campaign(tmp_path, QUICK, "new code")


def test_the_cost_grows_with_the_confirmations():
    costs = [estimate(replace(QUICK, transfer_aware=k, transfer_penalty=0.0, transfer_hold=0.0)) for k in range(4)]
    assert all(c.reference_evaluations == 0 == c.reference_hours for c in costs[0])
    totals = [c[-1] for c in costs]
    assert all(a.hours < b.hours for a, b in zip(totals, totals[1:]))
    assert all(t.evaluations == totals[0].evaluations for t in totals)  # MuJoCo's share does not change
    for k, total in enumerate(totals):
        assert total.hours == pytest.approx(totals[0].hours + total.reference_hours)
        assert total.reference_evaluations == sum(k * (s.generations + 1) for s in design(QUICK))
    assert max_reference_evaluations(replace(SMOKE, transfer_aware=4), 2) == 3 + 2 * 4  # 3 robots at the start
    slower = Speed(FALLBACK_SPEED.seconds_per_voxel_step, "test", 3 * FALLBACK_SPEED.reference_seconds_per_voxel_step,
                   "thrice the stored reference speed (test)")
    assert estimate(QUICK, slower)[-1].reference_hours == pytest.approx(3 * estimate(QUICK)[-1].reference_hours)
    plain = cost_table(replace(QUICK, transfer_aware=0, transfer_penalty=0.0, transfer_hold=0.0))
    aware = cost_table(QUICK)
    assert "reference confirmations" not in plain
    assert plain.splitlines()[-1].startswith("MuJoCo alone (--transfer-aware 0): nothing is confirmed")
    total = estimate(QUICK)[-1]
    last = aware.splitlines()[-1]
    assert last.startswith(f"reference confirmations (top 2 new robots per generation in the beam model, overshoot "
                           f"penalty 1): {total.reference_evaluations} evaluations, +{total.reference_hours:.3g} h "
                           "(included above, ")
    assert "thrice the stored reference speed (test))" in cost_table(QUICK, slower)
    assert aware.splitlines()[0] == plain.splitlines()[0] and len(aware.splitlines()) == len(plain.splitlines())


def test_the_command_line_passes_transfer_aware_to_the_preset(tmp_path, capsys, monkeypatch):
    assert main(["campaign", str(tmp_path / "p"), "--preset", "quick", "--transfer-aware", "2", "--plan"]) == 0
    assert "reference confirmations (top 2" in capsys.readouterr().out
    assert main(["campaign", str(tmp_path / "p"), "--preset", "quick", "--transfer-aware", "-1", "--plan"]) == 2
    assert "transfer_aware must lie in 0..9" in capsys.readouterr().err
    assert main(["campaign", str(tmp_path / "p"), "--preset", "quick", "--transfer-hold", "0", "--plan"]) == 0
    assert "confirms its next" not in capsys.readouterr().out
    assert main(["campaign", str(tmp_path / "p"), "--preset", "quick", "--plan"]) == 0
    assert "none of whose confirmed robots keeps 50% of its MuJoCo displacement there confirms its next 2 too, up " \
           "to all 9" in capsys.readouterr().out
    with pytest.raises(SystemExit) as refused:
        main(["campaign", str(tmp_path / "p"), "--preset", "quick", "--transfer-hold", "2", "--plan"])
    assert refused.value.code == 2 and "--transfer-hold: must lie between 0 and 1, got 2" in capsys.readouterr().err
    assert main(["campaign", str(tmp_path / "p"), "--preset", "quick", "--transfer-aware", "-1", "--plan"]) == 2
    assert "transfer_aware must lie in 0..9" in capsys.readouterr().err
    seen = []
    monkeypatch.setattr(cli_campaigns, "_run_campaign", lambda directory, chosen, args, files=(): seen.append(chosen)
                        or 0)
    monkeypatch.setattr(cli_campaigns, "_transfer", lambda directory, args, **options: 0)  # the demo's closing transfer
    assert main(["demo", "--out", str(tmp_path / "d"), "--transfer-aware", "0", "--train"]) == 0
    assert main(["demo", "--out", str(tmp_path / "d"), "--train"]) == 0
    assert main(["campaign", str(tmp_path / "c"), "--preset", "smoke", "--transfer-aware", "1"]) == 0
    assert main(["campaign", str(tmp_path / "c"), "--preset", "smoke", "--transfer-aware", "1",
                     "--transfer-penalty", "1"]) == 0
    assert seen == [replace(DEMO, transfer_aware=0, transfer_penalty=0.0, transfer_hold=0.0), DEMO,
                    replace(SMOKE, transfer_aware=1), replace(SMOKE, transfer_aware=1, transfer_penalty=1.0)]
    assert main(["campaign", str(tmp_path / "c"), "--preset", "smoke", "--transfer-penalty", "1"]) == 2
    assert "transfer_penalty needs transfer_aware > 0" in capsys.readouterr().err
    # a campaign made under other defaults (MuJoCo alone) resumes as it was made when not told otherwise
    old = replace(DEMO, transfer_aware=0, transfer_penalty=0.0, transfer_hold=0.0)
    open_campaign(tmp_path / "old", old, "old code")
    seen.clear()
    assert main(["demo", "--out", str(tmp_path / "old")]) == 0  # it pretrained itself: resumed so, not released
    assert main(["campaign", str(tmp_path / "old"), "--preset", "demo"]) == 0
    assert seen == [old, old]


@pytest.fixture(scope="module")
def tiny_campaign(tmp_path_factory):
    directory = tmp_path_factory.mktemp("transfer_aware")
    lines = []
    summary = run_campaign(directory, TINY, nthread=2, report=lines.append)
    return directory, summary, lines


def test_a_transfer_aware_campaign_has_champions_confirmed_in_the_beam_model(tiny_campaign):
    directory, summary, lines = tiny_campaign
    assert summary.ran == len(design(TINY)) == 2
    bests = [line for line in lines if ": best " in line]
    assert len(bests) == 2 and all(": best confirmed fitness " in line for line in bests)  # what the number is
    assert comparison_table(summary).splitlines()[-1].startswith("best: the mean confirmed fitness")
    for spec in design(TINY):
        champion = summary.champions[spec.path]
        physics = TINY.physics(spec.option)
        (in_mujoco,) = mujoco.evaluate([champion.robot()], physics)
        (in_beam,) = beam.evaluate([champion.robot()], physics)
        assert champion.fitness == min(in_mujoco.fitness, in_beam.fitness)
        checkpoint = load_checkpoint(directory / spec.path / CHECKPOINT_NAME)
        assert checkpoint.reference_evaluations == champion.metadata["reference_evaluations"] > 0
        assert checkpoint.reference_evaluations <= spec.generations + 1
        assert champion.metadata["transfer_aware"] == 1
        assert checkpoint.configuration.endswith("engine='beam'), top=1)")
    record = json.loads((directory / CAMPAIGN_FILE).read_text())
    assert record["configuration"]["preset"]["transfer_aware"] == 1


def test_a_finished_transfer_aware_campaign_is_skipped_and_refuses_another_setting(tiny_campaign):
    directory, _, _ = tiny_campaign
    again = run_campaign(directory, TINY, report=lambda line: None)
    assert (again.ran, again.skipped, again.evaluations) == (0, 2, 0)
    with pytest.raises(CampaignError, match="preset.transfer_aware: 1 there, 2 now"):
        run_campaign(directory, replace(TINY, transfer_aware=2), report=lambda line: None)

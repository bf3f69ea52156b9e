"""A tiny campaign evolved on MuJoCo Warp (Warp's CPU device where there is no GPU), end to end: campaign.json, the
champions, the checkpoints' fingerprints, skipping on a rerun, and ``mjshift transfer`` re-simulating in Warp.

The design is as small as a campaign gets: one predamage run (its random generation only) and one shape recovery
of the 35-voxel three_quarter_body (two generations), population 2, 0.45 s simulations (the drive starts at
0.4 s). Warp's CPU device spends about 17 ms per step on a batch of this size whatever the voxel count, so the
campaign takes about a minute here and its transfer half a minute more. Warp computes in float32: the champions'
fitnesses agree with MuJoCo C to the tolerance tests/simulate/test_warp.py states (1e-3 of each displacement).
"""

import json
import shutil
from dataclasses import replace

import pytest

pytest.importorskip("mujoco_warp", reason='mujoco-warp is not installed (pip install -e ".[gpu]")')

import mjshift.simulate.warp as warp_module  # noqa: E402
from mjshift.campaign import SMOKE, design, load_champion, run_campaign  # noqa: E402
from mjshift.campaign.recovery import recover  # noqa: E402
from mjshift.campaign.transfer import transfer_campaign  # noqa: E402
from mjshift.cli import main  # noqa: E402
from mjshift.evolve import CheckpointError  # noqa: E402
from mjshift.evolve.checkpoint import load_checkpoint  # noqa: E402
from mjshift.evolve.loop import CHECKPOINT_NAME  # noqa: E402
from mjshift.records.layout import TRANSFER_FILE  # noqa: E402
from mjshift.simulate import beam, mujoco  # noqa: E402

RTOL = 1e-3  # of each displacement: tests/simulate/test_warp.py's float32 tolerance
TINY = replace(SMOKE, scenarios=("three_quarter_body",), options=("shape",), n_controllers=1, size_effect_runs=0,
               population=2, pretrain_generations=0, recovery_generations=1, duration=0.45, engine="warp")
RUNS = ["pretrain/run_0", "recovery/three_quarter_body/shape/controller_0"]


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    import warp

    warp.config.quiet = True
    directory = tmp_path_factory.mktemp("warp") / "campaign"
    lines = []
    summary = run_campaign(directory, TINY, nthread=1, report=lines.append)
    return directory, summary, lines


def test_the_campaign_runs_on_warp_and_records_its_engine(campaign):
    directory, summary, lines = campaign
    assert [str(spec.path) for spec in design(TINY)] == RUNS
    assert (summary.ran, summary.skipped) == (2, 0) and summary.evaluations > 0
    record = json.loads((directory / "campaign.json").read_text())
    assert record["configuration"]["preset"]["engine"] == "warp"
    assert "mujoco-warp " in record["code_version"] and "warp-lang " in record["code_version"]
    for run in RUNS:
        champion = load_champion(directory / run / "champion.npz")
        assert champion.metadata["engine"] == "warp" and champion.fitness > 0.01  # cm: it moved
        assert champion.physics == TINY.physics("pretrain" if run.startswith("pretrain") else "shape")
        # evolved in float32 Warp: MuJoCo C's displacement of the same robot to the stated tolerance
        (in_c,) = mujoco.evaluate([champion.robot()], champion.physics, nthread=1)
        assert champion.fitness == pytest.approx(in_c.fitness, rel=RTOL)
        # and the checkpoint's fingerprint names the engine, so the run resumes only on Warp
        assert "engine='warp'" in load_checkpoint(directory / run / CHECKPOINT_NAME).configuration
    assert any(line.startswith("[2/2] recovery/three_quarter_body/shape/controller_0: best") for line in lines)


def test_a_run_resumed_on_another_engine_is_refused_by_its_checkpoint(campaign, tmp_path):
    directory = tmp_path / "campaign"
    shutil.copytree(campaign[0], directory)
    spec = design(TINY)[1]
    (directory / spec.path / "champion.npz").unlink()  # the run is unfinished now
    predamage = load_champion(directory / RUNS[0] / "champion.npz")
    with pytest.raises(CheckpointError, match="belongs to a run with another configuration"):
        recover(spec, replace(TINY, engine="mujoco"), directory / spec.path, predamage, nthread=1)


def test_a_second_call_skips_every_run_and_simulates_nothing(campaign, monkeypatch):
    directory, _, _ = campaign
    monkeypatch.setattr(warp_module, "evaluate", lambda *a, **k: pytest.fail("nothing may be simulated"))
    lines = []
    summary = run_campaign(directory, TINY, report=lines.append)
    assert (summary.ran, summary.skipped, summary.evaluations) == (0, 2, 0)
    assert lines == ["2 of 2 runs were already done"]


def test_transfer_re_simulates_each_champion_in_warp_and_in_the_beam_model(campaign, tmp_path, capsys):
    directory = tmp_path / "campaign"
    shutil.copytree(campaign[0], directory)
    assert main(["transfer", str(directory), "--no-progress"]) == 0  # the engine comes from campaign.json
    out = capsys.readouterr().out
    assert "transfer: 2 champions simulated now (in MuJoCo Warp and the beam model), 0 unchanged" in out
    table = transfer_campaign(directory, report=lambda line: None)  # nothing left to simulate
    assert [row.run for row in table.rows] == RUNS
    for row in table.rows:
        champion = load_champion(directory / row.run / "champion.npz")
        assert row.engine == "warp"
        # the champion again in Warp, in a batch of its own: the fitness it evolved with
        assert row.mujoco_cm == pytest.approx(champion.fitness, rel=1e-6)
        (reference,) = beam.evaluate([champion.robot()], champion.physics)
        assert row.reference_cm == reference.displacement
    header = (directory / TRANSFER_FILE).read_text().splitlines()[0]
    assert header.endswith(",champion_digest,engine")

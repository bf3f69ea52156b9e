"""The engine a campaign evolves on: one registry of names, recorded in campaign.json, resumed only on the engine it
ran, and the warp engine's one-line message where its extra is missing. No test here runs Warp (that is
tests/campaign/test_warp_campaign.py): the refusals work on configuration data, the missing extra is simulated by
setting mjshift.simulate.warp's import error, as tests/simulate/test_warp.py does."""

import json
from dataclasses import replace

import numpy as np
import pytest

import mjshift.simulate as engines
import mjshift.simulate.warp as warp_module
from mjshift.campaign import SMOKE, BodyFitness, CampaignError, preset
from mjshift.campaign.runner import configuration, open_campaign
from mjshift.cli import main
from mjshift.errors import ConfigurationError, MjshiftError
from mjshift.evolve import Phenotype
from mjshift.records.campaign_file import CampaignFileError, read_record, recorded_engine
from mjshift.structure import damage

WARP = replace(SMOKE, engine="warp")
ARGS = ["--preset", "smoke", "--scenarios", "three_quarter_body", "--options", "shape", "--no-progress"]
HINT = 'pip install -e ".[gpu]"'


@pytest.fixture
def no_extra(monkeypatch):
    """mjshift.simulate.warp as it is where mujoco-warp is not installed."""
    monkeypatch.setattr(warp_module, "_IMPORT_ERROR", ImportError("No module named 'mujoco_warp'"))
    assert not warp_module.available()


def test_one_registry_names_the_engines_and_every_user_takes_its_names():
    from mjshift.cli import parser

    assert engines.ENGINES == ("mujoco", "beam", "warp") and engines.MUJOCO_ENGINES == ("mujoco", "warp")
    assert set(engines.LABELS) == set(engines.ENGINES) and engines.REFERENCE == "beam"
    commands = parser()._subparsers._group_actions[0].choices
    choices = {name: next(a.choices for a in commands[name]._actions if "--engine" in a.option_strings)
               for name in ("simulate", "campaign", "crosscheck", "transfer")}
    assert choices == {"simulate": engines.ENGINES, "campaign": engines.MUJOCO_ENGINES,
                       "crosscheck": engines.MUJOCO_ENGINES, "transfer": engines.MUJOCO_ENGINES}
    with pytest.raises(ConfigurationError, match="engine must be one of mujoco, beam, warp, got 'bullet'"):
        engines.evaluator("bullet")
    with pytest.raises(ConfigurationError, match="engine must be one of mujoco, beam, warp"):
        BodyFitness(damage("three_quarter_body"), "phase", SMOKE.physics("pretrain"), "pretrain", engine="bullet")
    with pytest.raises(ConfigurationError, match="engine must be one of mujoco, warp .*got 'beam'"):
        replace(SMOKE, engine="beam")


def test_the_engine_is_part_of_the_recorded_configuration_and_of_the_fingerprint():
    assert configuration(SMOKE)["preset"]["engine"] == "mujoco"
    assert configuration(WARP)["preset"]["engine"] == "warp"
    assert preset("smoke", engine="warp") == WARP
    body, physics = damage("three_quarter_body"), SMOKE.physics("pretrain")
    mujoco_fitness = BodyFitness(body, "phase", physics, "pretrain")
    warp_fitness = BodyFitness(body, "phase", physics, "pretrain", engine="warp")  # needs no extra to exist
    assert "engine" not in repr(mujoco_fitness)  # runs made before engines were named resume
    assert repr(warp_fitness) == repr(mujoco_fitness)[:-1] + ", engine='warp')"


def test_a_campaign_resumed_on_another_engine_is_refused_naming_the_flag(tmp_path):
    open_campaign(tmp_path / "w", WARP, "test")
    assert recorded_engine(read_record(tmp_path / "w")) == "warp"
    with pytest.raises(CampaignError) as refused:
        open_campaign(tmp_path / "w", SMOKE, "test")
    message = refused.value
    assert "\n" not in message.message and "another configuration" in message.message
    assert "preset.engine: 'warp' there, 'mujoco' now" in message.details
    assert "it ran the engine 'warp': resume it with --engine warp" in message.details
    assert open_campaign(tmp_path / "w", WARP, "other code")["code_version"] == "test"  # its own engine resumes

    open_campaign(tmp_path / "m", SMOKE, "test")
    with pytest.raises(CampaignError, match="it ran the engine 'mujoco': resume it with --engine mujoco"):
        open_campaign(tmp_path / "m", WARP, "test")


def test_a_record_without_the_engine_ran_mujoco_and_resumes_unchanged(tmp_path):
    open_campaign(tmp_path, SMOKE, "old code")
    record = json.loads((tmp_path / "campaign.json").read_text())
    del record["configuration"]["preset"]["engine"]
    (tmp_path / "campaign.json").write_text(json.dumps(record))
    assert recorded_engine(read_record(tmp_path)) == "mujoco"
    assert open_campaign(tmp_path, SMOKE, "new code") == record  # nothing rewritten
    with pytest.raises(CampaignError, match="it ran the engine 'mujoco': resume it with --engine mujoco"):
        open_campaign(tmp_path, WARP, "new code")
    record["configuration"]["preset"]["engine"] = "bullet"
    with pytest.raises(CampaignFileError, match="records the engine 'bullet'"):
        recorded_engine(record)


def test_the_cli_refuses_to_resume_on_another_engine_in_one_line_with_the_flag(tmp_path, capsys):
    chosen = preset("smoke", scenarios=("three_quarter_body",), options=("shape",), engine="warp")
    open_campaign(tmp_path / "c", chosen, "test")  # a warp campaign, as far as its record goes
    assert main(["campaign", str(tmp_path / "c"), *ARGS]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"mjshift campaign: {tmp_path / 'c'} holds a campaign with another configuration")
    assert "it ran the engine 'warp': resume it with --engine warp" in err
    assert "Traceback" not in err


def test_the_cli_passes_the_engine_to_the_campaign_and_prices_it_honestly(tmp_path, capsys, monkeypatch):
    import mjshift.cli.campaigns as cli

    chosen = []
    monkeypatch.setattr(warp_module, "_IMPORT_ERROR", None)  # as with the extra: the run itself is stubbed
    monkeypatch.setattr(cli, "_run_campaign", lambda directory, preset, args, files=(): chosen.append(preset) or 0)
    assert main(["campaign", str(tmp_path / "c"), *ARGS, "--engine", "warp"]) == 0
    assert [p.engine for p in chosen] == ["warp"]
    assert main(["campaign", str(tmp_path / "c"), *ARGS]) == 0 and chosen[-1].engine == "mujoco"

    class Args:
        backend, nthread = "local", 0

    speed = cli._speed(chosen[0], Args, finished=False)  # not MuJoCo C's speed measured as if it were Warp's
    assert speed.source.endswith("; not measured here for the warp engine")


def test_the_plan_of_a_warp_campaign_names_its_engine(tmp_path, capsys):
    assert main(["campaign", str(tmp_path / "p"), *ARGS, "--engine", "warp", "--plan"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "(shape) x 2 controllers" in lines[0] and lines[0].endswith(", engine warp")
    assert lines[-1].startswith("engine warp: the hours are at MuJoCo C's speed; MuJoCo Warp's on a GPU is unmeasured")
    assert main(["campaign", str(tmp_path / "p"), *ARGS, "--plan"]) == 0
    assert "engine" not in capsys.readouterr().out
    assert not (tmp_path / "p").exists()


def test_without_the_extra_every_warp_command_says_what_to_install_in_one_line(tmp_path, capsys, no_extra):
    open_campaign(tmp_path / "m", SMOKE, "test")
    commands = {
        "campaign": ["campaign", str(tmp_path / "new"), *ARGS, "--engine", "warp"],
        "simulate": ["simulate", "--structure", "three_quarter_body", "--engine", "warp"],
        "crosscheck": ["crosscheck", "--structure", "three_quarter_body", "--robots", "1", "--engine", "warp"],
        "transfer": ["transfer", str(tmp_path / "m"), "--engine", "warp"],
    }
    for name, argv in commands.items():
        assert main(argv) == 2, name
        captured = capsys.readouterr()
        assert captured.err.startswith(f"mjshift {name}: the warp engine needs mujoco-warp and warp-lang"), name
        assert HINT in captured.err and captured.err.count("\n") == 1 and "Traceback" not in captured.err, name
    assert not (tmp_path / "new").exists()  # refused before anything was written
    assert not (tmp_path / "m" / "transfer.csv").exists()
    fitness = BodyFitness(damage("three_quarter_body"), "phase", SMOKE.physics("pretrain"), "pretrain", engine="warp")
    with pytest.raises(MjshiftError, match=r'install them with pip install -e "\.\[gpu\]"$'):
        fitness([Phenotype(phase=np.zeros((6, 6, 5)))])

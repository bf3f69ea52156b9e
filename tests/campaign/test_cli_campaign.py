"""The campaign commands: plan, run, skip on a second call, refusals, and the Dask backend."""

import csv
from dataclasses import replace

import pytest

from mjshift.campaign import SMOKE, load_champion, run_campaign
from mjshift.cli import main
from mjshift.evolve import make_backend

ARGS = ["--preset", "smoke", "--scenarios", "three_quarter_body", "--options", "shape", "--no-progress"]


def test_campaign_prints_its_cost_runs_then_skips_on_a_second_call(tmp_path, capsys):
    directory = str(tmp_path / "c")
    assert main(["campaign", directory, *ARGS]) == 0
    out = capsys.readouterr().out
    assert out.startswith("preset smoke: 1 scenarios x 1 options (shape) x 2 controllers")
    assert "       hours" in out and "recovery/three_quarter_body/shape/controller_1: best" in out
    assert "three_quarter_body    shape     2" in out and "4 runs done now, 0 already done" in out
    assert main(["campaign", directory, *ARGS]) == 0
    out = capsys.readouterr().out
    assert "4 of 4 runs were already done" in out and "0 runs done now, 4 already done, 0 evaluations" in out


def test_plan_runs_nothing_and_bad_configurations_are_refused(tmp_path, capsys):
    assert main(["campaign", str(tmp_path / "p"), "--preset", "paper", "--plan"]) == 0
    assert "recovery    360      9198000" in capsys.readouterr().out
    assert not (tmp_path / "p").exists()
    assert main(["campaign", str(tmp_path / "c"), *ARGS, "--plan"]) == 0
    with pytest.raises(SystemExit):
        main(["campaign", str(tmp_path / "c"), "--options", "regrow"])
    assert "invalid choice: 'regrow'" in capsys.readouterr().err
    assert main(["campaign", str(tmp_path / "c"), "--controllers", "9"]) == 2
    assert "n_controllers must lie in 1..4" in capsys.readouterr().err


def test_presets_prints_every_preset(capsys):
    assert main(["presets"]) == 0
    out = capsys.readouterr().out
    assert all(f"preset {name}:" in out for name in ("smoke", "demo", "quick", "paper"))


def test_a_campaign_over_another_configuration_fails_with_a_message(tmp_path, capsys):
    directory = str(tmp_path / "c")
    run_campaign(directory, replace(SMOKE, scenarios=("three_quarter_body",), options=("shape",), n_controllers=1,
                                    pretrain_generations=0, size_effect_runs=0), report=lambda line: None)
    assert main(["campaign", directory, *ARGS]) == 2
    err = capsys.readouterr().err
    assert "another configuration" in err and "preset.n_controllers: 1 there, 2 now" in err


def test_the_dask_backend_gives_the_same_campaign(tmp_path):
    distributed = pytest.importorskip("distributed")
    preset = replace(SMOKE, scenarios=("three_quarter_body",), options=("both",), n_controllers=1,
                     size_effect_runs=0)
    local = run_campaign(tmp_path / "local", preset, report=lambda line: None)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=":0") as cluster:
        backend = make_backend("dask", scheduler=cluster.scheduler_address)
        try:
            dask = run_campaign(tmp_path / "dask", preset, backend=backend, report=lambda line: None)
        finally:
            backend.close()
    assert dask.evaluations == local.evaluations > 0
    for path in local.champions:
        assert load_champion(tmp_path / "dask" / path / "champion.npz").fitness == local.champions[path].fitness
    with open(tmp_path / "dask" / "curves.csv") as a, open(tmp_path / "local" / "curves.csv") as b:
        assert list(csv.reader(a)) == list(csv.reader(b))


def test_ctrl_c_prints_how_to_resume_and_exits_130(tmp_path, capsys, monkeypatch):
    import mjshift.campaign

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(mjshift.campaign, "run_campaign", interrupted)
    assert main(["campaign", str(tmp_path / "c"), *ARGS]) == 130
    assert "run the same command again to resume" in capsys.readouterr().err


def test_a_campaign_on_a_named_lattice_records_it_and_its_champions_use_it(tmp_path, capsys):
    import json

    from mjshift.physics import MUJOCO_PRESETS

    directory = tmp_path / "v"
    assert main(["campaign", str(directory), *ARGS, "--mujoco", "voxelyze_floor"]) == 0
    assert "MuJoCo preset voxelyze_floor" in capsys.readouterr().out
    record = json.loads((directory / "campaign.json").read_text())
    assert record["configuration"]["physics"]["shape"]["mujoco"]["friction_dynamic"] is True
    champion = load_champion(directory / "recovery/three_quarter_body/shape/controller_0/champion.npz")
    from mjshift.simulate.mujoco import evaluate

    physics = replace(SMOKE.physics("shape"), mujoco=MUJOCO_PRESETS["voxelyze_floor"])
    assert evaluate([champion.robot()], physics)[0].displacement == pytest.approx(champion.fitness, rel=1e-12)
    # the same directory without the lattice is another configuration
    assert main(["campaign", str(directory), *ARGS]) == 2


def test_the_demo_recovers_the_released_quadruped_and_ends_by_saying_how_much_holds(tmp_path, capsys, monkeypatch):
    """The demo starts recovery from the released champion and, after its campaign, runs the transfer of its
    champions and prints them one by one (the campaign and the transfer are stubbed here; both are tested on real
    campaigns in tests/campaign/test_pretrained.py and tests/campaign/test_transfer.py)."""
    import mjshift.campaign.transfer as transfer
    import mjshift.cli.campaigns as cli
    from mjshift.campaign.pretrained import digest, released_champions

    calls = []

    class Table:
        def summary(self):
            return "3 champions: median transfer 0.5"

    def campaign(directory, preset, args, files=()):
        calls.append(("campaign", preset.name, preset.pretrained, tuple(files)))
        return 0

    monkeypatch.setattr(cli, "_run_campaign", campaign)
    monkeypatch.setattr(transfer, "transfer_campaign", lambda directory, **kw: calls.append(("transfer", directory)) or Table())
    monkeypatch.setattr(transfer, "champion_table", lambda directory, table: "per champion")
    assert main(["demo", "--out", str(tmp_path / "d"), "--no-progress"]) == 0
    released = released_champions()
    assert calls == [("campaign", "demo", tuple(digest(f.read_bytes()) for f in released), tuple(released)),
                     ("transfer", str(tmp_path / "d"))]
    out = capsys.readouterr().out
    assert out.startswith("mjshift demo: the paper's experiment in miniature.")
    assert "How much of it holds in the reference" in out and "median transfer 0.5" in out and "per champion" in out
    calls.clear()
    assert main(["demo", "--out", str(tmp_path / "t"), "--no-progress", "--train"]) == 0
    assert calls[0] == ("campaign", "demo", (), ())  # --train: pretraining here, as before


def test_the_released_champion_fits_the_demo_and_a_changed_physics_says_to_train(tmp_path, capsys):
    from mjshift.campaign import preset
    from mjshift.campaign.pretrained import released_champions, with_pretrained

    chosen = with_pretrained(preset("demo"), released_champions())
    assert chosen.n_pretrain == len(released_champions()) >= 1
    code = main(["demo", "--out", str(tmp_path / "d"), "--set", "mujoco.solver_iterations=8"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and err.rstrip().endswith(
        "or add --train to train a quadruped here with these settings")
    assert "mujoco.solver_iterations 4 there, 8 here" in err
    assert not (tmp_path / "d").exists()


def test_a_campaign_directory_in_use_by_another_process_fails_with_one_line(tmp_path, capsys, lock_holder):
    holder = lock_holder(tmp_path)
    assert main(["campaign", str(tmp_path), "--preset", "smoke", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"mjshift campaign: {tmp_path} is in use by process {holder.pid} on ")
    assert err.count("\n") == 1 and "Traceback" not in err and "wait for it to finish or stop it" in err
    assert [p.name for p in tmp_path.iterdir()] == [".mjshift.lock"]


def test_the_deprecated_lattice_flag_still_names_the_mujoco_settings_and_is_not_shown():
    from mjshift.cli import parser

    assert parser().parse_args(["campaign", "d", "--lattice", "soft_floor"]).mujoco == "soft_floor"
    assert parser().parse_args(["demo", "--mujoco", "voxelyze_floor"]).mujoco == "voxelyze_floor"
    for command in ("campaign", "demo"):
        text = parser()._subparsers._group_actions[0].choices[command].format_help()
        assert "--mujoco" in text and "--lattice" not in text

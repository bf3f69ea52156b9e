"""The campaign runner end to end: the smoke design, skipping, resuming after Ctrl-C, refusals, corrupt files."""

import csv
import json
import shutil
from dataclasses import replace

import numpy as np
import pytest

import mjshift.simulate.mujoco as mujoco_engine  # BodyFitness looks its evaluate up there at each call
from mjshift.campaign import (
    CURVE_COLUMNS,
    OPTIONS,
    SMOKE,
    CampaignError,
    ChampionError,
    design,
    load_champion,
    run_campaign,
)
from mjshift.campaign.runner import open_campaign
from mjshift.evolve.loop import CHECKPOINT_NAME
from mjshift.structure import DAMAGES


def read_curves(directory):
    with open(directory / "curves.csv", newline="") as file:
        reader = csv.reader(file)
        header = next(reader)
        return header, list(reader)


def test_the_smoke_campaign_covers_every_scenario_and_option(smoke):
    directory, summary, lines = smoke
    specs = design(SMOKE)
    assert summary.ran == len(specs) == 1 + 9 * 3 * 2 + 1 and summary.skipped == 0
    assert summary.evaluations > 0
    assert {s.scenario for s in specs if s.experiment == "recovery"} == set(DAMAGES)
    assert {s.option for s in specs if s.experiment == "recovery"} == set(OPTIONS)
    for spec in specs:
        champion = load_champion(directory / spec.path / "champion.npz")
        assert (directory / spec.path / "log.csv").exists() and (directory / spec.path / CHECKPOINT_NAME).exists()
        assert champion.metadata["experiment"] == spec.experiment and champion.metadata["option"] == spec.option
        assert champion.metadata["generation"] == spec.generations
        assert np.array_equal(champion.occupied, spec.structure.occupied)
    record = json.loads((directory / "campaign.json").read_text())
    assert record["preset"] == "smoke" and record["code_version"]
    assert record["design"]["runs"] == [str(s.path) for s in specs]
    assert record["configuration"]["physics"]["shape"]["duration"] == 0.6
    assert any("recovery/all_legs/both/controller_1: best" in line for line in lines)


def test_curves_hold_every_run_and_generation_with_paired_relatives(smoke):
    directory, summary, _ = smoke
    header, rows = read_curves(directory)
    assert tuple(header) == CURVE_COLUMNS
    predamage = load_champion(directory / "pretrain/run_0/champion.npz").fitness
    seen = {}
    for experiment, scenario, option, controller, generation, best, relative in rows:
        seen.setdefault((experiment, scenario, option, int(controller)), []).append(int(generation))
        assert float(relative) == pytest.approx(float(best) / predamage, rel=1e-12)
    expected = {(s.experiment, s.scenario, s.option, s.index): list(range(s.generations + 1)) for s in design(SMOKE)}
    assert seen == expected
    # best so far never decreases, and its last value is the run's champion
    for spec in design(SMOKE):
        bests = [float(r[5]) for r in rows if tuple(r[:4]) == (spec.experiment, spec.scenario, spec.option,
                                                               str(spec.index))]
        assert bests == sorted(bests)
        assert bests[-1] == summary.champions[spec.path].fitness


def test_a_second_invocation_skips_every_run_and_evaluates_nothing(smoke, monkeypatch):
    directory, _, _ = smoke
    before = (directory / "curves.csv").read_bytes()

    def no_simulation(*args, **kwargs):
        raise AssertionError("a finished campaign must not simulate anything")

    monkeypatch.setattr(mujoco_engine, "evaluate", no_simulation)
    lines = []
    summary = run_campaign(directory, SMOKE, report=lines.append)
    assert (summary.ran, summary.skipped, summary.evaluations) == (0, len(design(SMOKE)), 0)
    assert lines == ["56 of 56 runs were already done"]
    original = (directory / "campaign.json").read_text()
    record = json.loads(original)
    record["code_version"] = "0.0.1+git.old"
    (directory / "campaign.json").write_text(json.dumps(record))
    lines.clear()
    run_campaign(directory, SMOKE, report=lines.append)
    (directory / "campaign.json").write_text(original)
    assert lines[0].startswith(f"note: {directory} was started with code 0.0.1+git.old, continuing with")
    assert (directory / "curves.csv").read_bytes() == before


def test_ctrl_c_inside_runs_leaves_everything_resumable_to_identical_results(smoke, tiny, tmp_path, monkeypatch):
    """Interrupted in the middle of an evaluation batch, then between the last checkpoint of a run and its
    champion file, the campaign resumes to the same logs, champions and curves as the uninterrupted smoke run."""
    smoke_dir = smoke[0]
    real = mujoco_engine.evaluate
    calls = {"n": 0}

    def interrupt_on_third_batch(robots, physics, nthread=0):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return real(robots, physics, nthread)

    monkeypatch.setattr(mujoco_engine, "evaluate", interrupt_on_third_batch)
    with pytest.raises(KeyboardInterrupt):
        run_campaign(tmp_path, tiny, report=lambda line: None)
    monkeypatch.setattr(mujoco_engine, "evaluate", real)
    assert (tmp_path / "pretrain/run_0" / CHECKPOINT_NAME).exists()
    assert not (tmp_path / "pretrain/run_0/champion.npz").exists()
    assert read_curves(tmp_path)[1]  # the partial table has the generations done so far

    def interrupt_after_the_last_generation(status):
        if status.generation == status.generations:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_campaign(tmp_path, tiny, hooks=[interrupt_after_the_last_generation], report=lambda line: None)
    assert not (tmp_path / "pretrain/run_0/champion.npz").exists()

    summary = run_campaign(tmp_path, tiny, report=lambda line: None)
    assert summary.ran == len(design(tiny))
    for spec in design(tiny):
        assert (tmp_path / spec.path / "log.csv").read_bytes() == (smoke_dir / spec.path / "log.csv").read_bytes()
        mine, theirs = load_champion(tmp_path / spec.path / "champion.npz"), summary.champions[spec.path]
        reference = load_champion(smoke_dir / spec.path / "champion.npz")
        assert mine.fitness == theirs.fitness == reference.fitness
        assert np.array_equal(mine.rest_size, reference.rest_size) and np.array_equal(mine.phase, reference.phase)
    smoke_rows = {tuple(r[:5]): r for r in read_curves(smoke_dir)[1]}
    for row in read_curves(tmp_path)[1]:
        assert smoke_rows[tuple(row[:5])] == row


def test_a_different_configuration_is_refused_with_the_differences(tmp_path):
    open_campaign(tmp_path, SMOKE, "test")
    with pytest.raises(CampaignError, match=r"(?s)another configuration.*preset.population: 3 there, 4 now"):
        run_campaign(tmp_path, replace(SMOKE, population=4))
    with pytest.raises(CampaignError, match=r"physics.pretrain.duration: 0.6 there, 1.0 now"):
        run_campaign(tmp_path, replace(SMOKE, duration=1.0))
    with pytest.raises(CampaignError, match=r"preset.options: \['control', 'shape', 'both'\] there, \['shape'\] now"):
        run_campaign(tmp_path, replace(SMOKE, options=("shape",)))
    assert open_campaign(tmp_path, SMOKE, "another code version")["code_version"] == "test"


def test_run_folders_without_a_campaign_record_and_an_unreadable_record_are_refused(tmp_path):
    (tmp_path / "a" / "pretrain").mkdir(parents=True)
    with pytest.raises(CampaignError, match="holds run folders but no campaign.json"):
        run_campaign(tmp_path / "a", SMOKE)
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "campaign.json").write_text("{not json")
    with pytest.raises(CampaignError, match="not a readable campaign record"):
        run_campaign(tmp_path / "b", SMOKE)


def test_a_corrupt_champion_file_stops_the_campaign_with_its_path(smoke, tiny, tmp_path):
    copy = tmp_path / "campaign"
    open_campaign(copy, tiny, "test")
    shutil.copytree(smoke[0] / "pretrain", copy / "pretrain")
    (copy / "pretrain/run_0/champion.npz").write_bytes(b"not an npz file")
    with pytest.raises(ChampionError, match=r"pretrain/run_0/champion.npz is not a readable champion file.*delete it"):
        run_campaign(copy, tiny, report=lambda line: None)


def test_a_rerun_stopped_by_a_bad_file_keeps_every_finished_run_in_curves(smoke, tmp_path, monkeypatch):
    """curves.csv is rebuilt from the logs on disk, not from what the stopped rerun saw before the bad file."""
    copy = tmp_path / "campaign"
    shutil.copytree(smoke[0], copy)
    before = (copy / "curves.csv").read_bytes()
    last = design(SMOKE)[-1]
    (copy / last.path / "champion.npz").write_bytes(b"damaged")  # the rerun stops here, after 55 good runs
    monkeypatch.setattr(mujoco_engine, "evaluate", lambda *a, **k: pytest.fail("nothing may be simulated"))
    with pytest.raises(ChampionError, match="is not a readable champion file"):
        run_campaign(copy, SMOKE, report=lambda line: None)
    assert (copy / "curves.csv").read_bytes() == before
    (copy / "curves.csv").unlink()  # and a lost table comes back whole from the files
    with pytest.raises(ChampionError):
        run_campaign(copy, SMOKE, report=lambda line: None)
    assert (copy / "curves.csv").read_bytes() == before


def test_a_campaign_recorded_before_the_lattice_fields_existed_opens_with_the_lattice_it_ran(tmp_path):
    """A record without the preset's lattice field and without the lattice options added since means mjshift 0.1's
    lattice with those options off: it reopens with --mujoco soft_floor, and today's default is refused with a
    line that says so."""
    from mjshift.physics import ADDED_FIELDS, SOFT_FLOOR

    old = replace(SMOKE, lattice=SOFT_FLOOR)
    open_campaign(tmp_path, old, "old code")
    record = json.loads((tmp_path / "campaign.json").read_text())
    del record["configuration"]["preset"]["lattice"]
    for physics in record["configuration"]["physics"].values():
        for name in ADDED_FIELDS["mujoco"]:
            del physics["mujoco"][name]
    (tmp_path / "campaign.json").write_text(json.dumps(record))
    assert open_campaign(tmp_path, old, "new code")["code_version"] == "old code"
    with pytest.raises(CampaignError, match="self_collision") as refused:
        open_campaign(tmp_path, SMOKE, "new code")
    assert "it ran the MuJoCo preset 'soft_floor': resume it with --mujoco soft_floor" in str(refused.value)


def test_a_campaign_directory_in_use_is_refused_before_anything_is_written(tiny, tmp_path, lock_holder, monkeypatch):
    from mjshift.records import LockError

    def no_simulation(*args, **kwargs):
        raise AssertionError("a refused campaign must not simulate anything")

    monkeypatch.setattr(mujoco_engine, "evaluate", no_simulation)
    holder = lock_holder(tmp_path)
    lines = []
    with pytest.raises(LockError, match=f"in use by process {holder.pid} "):
        run_campaign(tmp_path, tiny, report=lines.append)
    assert lines == [] and [p.name for p in tmp_path.iterdir()] == [".mjshift.lock"]


def test_a_set_campaign_records_its_physics_and_its_champion_re_simulates_to_its_fitness(tmp_path):
    from mjshift.campaign import preset
    from mjshift.records.campaign_file import read_record, recorded_physics
    from mjshift.simulate import mujoco

    variant = preset("smoke", scenarios=("one_leg",), options=("control",), n_controllers=1, size_effect_runs=0,
                     physics_settings=(("mujoco.timestep", "4e-4"), ("control:actuation.frequency", "4")))
    summary = run_campaign(tmp_path, variant, nthread=1, report=lambda line: None)
    record = read_record(tmp_path)
    assert record["configuration"]["preset"]["physics_settings"] == [["mujoco.timestep", 4e-4],
                                                                     ["control:actuation.frequency", 4.0]]
    for path, champion in summary.champions.items():
        kind = "control" if "control" in str(path) else "pretrain"
        physics = load_champion(tmp_path / path / "champion.npz").physics
        assert physics == recorded_physics(record, kind) == variant.physics(kind)
        assert physics.mujoco.timestep == 4e-4 and physics.actuation.frequency == (4.0 if kind == "control" else 5.0)
        (outcome,) = mujoco.evaluate([champion.robot()], physics, nthread=1)
        assert outcome.fitness == champion.fitness


def test_the_code_version_names_the_libraries_that_decide_the_numbers():
    import mujoco
    import numpy

    from mjshift.campaign.runner import code_version

    assert code_version().endswith(f"(mujoco {mujoco.__version__}, numpy {numpy.__version__})")

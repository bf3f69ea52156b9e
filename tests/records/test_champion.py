"""Champion files: one validated reader and writer, exact physics recorded, older files and damaged ones."""

import io
import json
from dataclasses import replace

import numpy as np
import pytest

from mjshift.export.command import load_design
from mjshift.physics import MUJOCO_PRESETS, PRESETS, SHAPE_RECOVERY
from mjshift.records.compat import LEGACY_PRESETS
from mjshift.records.champion import (ChampionError, best_of_each_group, campaign_champions, champion_from_robot,
                                      load_champion, save_champion)
from mjshift.records.layout import RunKey
from mjshift.robot import Robot
from mjshift.structure import damage

BODY = damage("all_legs")
METADATA = {"experiment": "recovery", "scenario": "all_legs", "option": "shape", "controller": 0, "generation": 3,
            "physics": "shape", "seed": 1, "code_version": "test", "genome": {"phase": None, "rest_size": None}}
SHORT = replace(SHAPE_RECOVERY, duration=0.6)


def _robot():
    rng = np.random.default_rng(0)
    return Robot.from_grids(BODY, rng.uniform(0.005, 0.02, BODY.shape), rng.uniform(-1, 1, BODY.shape))


def test_a_champion_round_trips_with_its_exact_physics(tmp_path):
    champion = champion_from_robot(_robot(), 3.25, METADATA, physics=SHORT)
    loaded = load_champion(save_champion(tmp_path / "champion.npz", champion))
    assert loaded.exact_physics and loaded.physics == SHORT and loaded.fitness == 3.25
    np.testing.assert_array_equal(loaded.rest_size, champion.rest_size)
    np.testing.assert_array_equal(loaded.robot().phase, _robot().phase)
    assert load_design(tmp_path / "champion.npz", report=pytest.fail)[1] == SHORT


def test_an_older_file_without_physics_values_gets_its_preset_and_export_says_so(tmp_path):
    save_champion(tmp_path / "old.npz", champion_from_robot(_robot(), 1.0, METADATA))
    old = load_champion(tmp_path / "old.npz")
    assert not old.exact_physics and old.physics == LEGACY_PRESETS["shape"] != PRESETS["shape"]
    assert old.physics == replace(PRESETS["shape"], mujoco=MUJOCO_PRESETS["soft_floor"])
    notes = []
    assert load_design(tmp_path / "old.npz", report=notes.append)[1] == LEGACY_PRESETS["shape"]
    assert len(notes) == 1 and "predates champions that record their physics; using the preset 'shape'" in notes[0]


def _write(path, **changes):
    champion = champion_from_robot(_robot(), 1.0, METADATA, physics=SHORT)
    arrays = {"occupied": champion.occupied, "rest_size": champion.rest_size, "phase": champion.phase,
              "fitness": np.float64(1.0), "metadata_json": np.str_(json.dumps(champion.metadata))}
    arrays.update(changes)
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    path.write_bytes(buffer.getvalue())
    return path


@pytest.mark.parametrize("changes, message", [
    ({"rest_size": np.full(BODY.shape, np.nan)}, "rest_size must hold finite floats"),
    ({"phase": np.zeros(BODY.shape, dtype=int)}, "phase must hold finite floats"),
    ({"fitness": np.float64(np.inf)}, "fitness must hold finite floats"),
    ({"metadata_json": np.str_("[1, 2]")}, "metadata_json must be a JSON object"),
    ({"metadata_json": np.array([1, 2])}, "metadata_json must be one string"),
    ({"metadata_json": np.str_(json.dumps({**METADATA, "physics": "warp"}))}, "its physics cannot be read"),
    ({"metadata_json": np.str_(json.dumps({**METADATA, "physics_values": {"duration": 1}}))},
     "its physics cannot be read"),
    ({"metadata_json": np.array([{"x": 1}], dtype=object)}, "not a readable champion file"),  # needs pickle
])
def test_a_damaged_or_crafted_file_is_refused_with_one_line(tmp_path, changes, message):
    path = _write(tmp_path / "champion.npz", **changes)
    with pytest.raises(ChampionError, match=message) as error:
        load_champion(path)
    assert "\n" not in str(error.value) and "delete it" in str(error.value)


def test_a_missing_file_is_refused(tmp_path):
    with pytest.raises(ChampionError, match="does not exist"):
        load_champion(tmp_path / "none.npz")


def test_a_campaigns_champions_are_its_finished_runs_and_the_best_of_each_group_wins(tmp_path):
    fitness = {RunKey.pretrain(0): 5.0, RunKey.recovery("all_legs", "shape", 0): 1.0,
               RunKey.recovery("all_legs", "shape", 1): 2.0, RunKey.recovery("all_legs", "shape", 2): 2.0,
               RunKey.recovery("all_legs", "control", 0): -1.0, RunKey.recovery("one_leg", "shape", 0): 0.5}
    for key, value in fitness.items():
        path = key.champion_path(tmp_path)
        path.parent.mkdir(parents=True)
        save_champion(path, champion_from_robot(_robot(), value, METADATA, physics=SHORT))
    unfinished = RunKey.recovery("one_leg", "shape", 1).champion_path(tmp_path).parent
    unfinished.mkdir(parents=True)
    (unfinished / "log.csv").write_text("generation\n")
    champions = campaign_champions(tmp_path)
    assert {key: champion.fitness for key, champion in champions.items()} == fitness
    best = best_of_each_group(champions)
    assert list(best) == [RunKey.pretrain(0), RunKey.recovery("all_legs", "control", 0),
                          RunKey.recovery("all_legs", "shape", 1), RunKey.recovery("one_leg", "shape", 0)]
    assert campaign_champions(tmp_path / "empty") == {}

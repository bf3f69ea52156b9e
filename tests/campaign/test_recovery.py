"""The three kinds of run: controllers paired and turned as in the original, frozen fields, champion files."""

from dataclasses import replace

import numpy as np
import pytest

from mjshift.campaign import SMOKE, RunSpec, load_champion, recover
from mjshift.records.champion import Champion, save_champion
from mjshift.records.champion import ChampionError
from mjshift.evolve import Encoding, express, load_checkpoint
from mjshift.evolve.genome import genome_from_json, genome_to_json
from mjshift.evolve.loop import CHECKPOINT_NAME
from mjshift.evolve.mutation import random_network
from mjshift.evolve import Genome
from mjshift.simulate.mujoco import evaluate
from mjshift.structure import QUADRUPED, damage, rotate_quarter_turns
from mjshift.units import CM


def champion(directory, path):
    return load_champion(directory / path / "champion.npz")


@pytest.mark.parametrize("path, option", [
    ("pretrain/run_0", "pretrain"),
    ("recovery/half_body/control/controller_0", "control"),
    ("recovery/all_legs/shape/controller_1", "shape"),
    ("recovery/one_leg/both/controller_1", "both"),
    ("size_effect/big/run_0", "big"),
])
def test_a_champion_file_reproduces_its_fitness(smoke, path, option):
    best = champion(smoke[0], path)
    (outcome,) = evaluate([best.robot()], SMOKE.physics(option))
    assert outcome.fitness == best.fitness
    assert best.metadata["physics"] == {"pretrain": "pretrain", "control": "control", "shape": "shape",
                                        "both": "shape", "big": "big"}[option]


def test_shape_recovery_keeps_the_predamage_controller_turned_by_the_controller_index(smoke):
    directory = smoke[0]
    predamage = champion(directory, "pretrain/run_0")
    for c in (0, 1):  # one pretraining run: controller c is turned c quarter-turns
        shaped = champion(directory, f"recovery/two_adjacent_legs/shape/controller_{c}")
        body = damage("two_adjacent_legs")
        turned = rotate_quarter_turns(predamage.phase, c)
        np.testing.assert_array_equal(body.from_grid(shaped.phase), body.from_grid(turned))
        assert shaped.metadata["pretrain_run"] == 0 and shaped.metadata["quarter_turns"] == c
        assert shaped.metadata["predamage_fitness"] == predamage.fitness
        sizes = body.from_grid(shaped.rest_size)
        assert sizes.min() >= 0.25 * CM and sizes.max() <= 2 * CM
        assert np.all(shaped.rest_size[~body.occupied] == 0) and np.all(shaped.phase[~body.occupied] == 0)
    assert not np.array_equal(rotate_quarter_turns(predamage.phase, 1), predamage.phase)


def test_control_recovery_is_at_one_centimetre_and_the_size_effect_at_two(smoke):
    directory = smoke[0]
    control = champion(directory, "recovery/quarter_body/control/controller_1")
    assert np.all(damage("quarter_body").from_grid(control.rest_size) == CM)
    assert genome_from_json(control.metadata["genome"]).fields == ("phase",)
    big = champion(directory, "size_effect/big/run_0")
    assert np.all(QUADRUPED.from_grid(big.rest_size) == 2 * CM)
    assert big.metadata["scenario"] == "intact" and big.metadata["experiment"] == "size_effect"


def test_pretrain_champion_genome_gives_its_phase_field(smoke):
    predamage = champion(smoke[0], "pretrain/run_0")
    field = express(genome_from_json(predamage.metadata["genome"]), Encoding("phase")).phase
    np.testing.assert_array_equal(QUADRUPED.from_grid(field), QUADRUPED.from_grid(predamage.phase))


@pytest.mark.parametrize("option, control_start", [("both", "random"), ("control", "predamage")])
def test_both_and_warm_control_start_every_random_individual_from_the_turned_predamage_cppn(
    smoke, tmp_path, option, control_start
):
    predamage = champion(smoke[0], "pretrain/run_0")
    preset = replace(SMOKE, control_start=control_start)
    spec = RunSpec("recovery", "half_leg", option, 3, generations=0, pretrain_run=0, quarter_turns=3)
    recover(spec, preset, tmp_path, predamage)
    state = load_checkpoint(tmp_path / CHECKPOINT_NAME).state
    body = damage("half_leg")
    for individual in state.population:
        assert individual.genome.phase == genome_from_json(predamage.metadata["genome"]).phase
        np.testing.assert_array_equal(body.from_grid(individual.phenotype.phase),
                                      body.from_grid(rotate_quarter_turns(predamage.phase, 3)))
    if option == "both":
        assert len({i.genome.rest_size for i in state.population}) == len(state.population)


def test_an_unknown_recovery_option_is_refused(smoke, tmp_path):
    predamage = champion(smoke[0], "pretrain/run_0")
    with pytest.raises(ValueError, match="unknown recovery option 'regrow'; choose one of control, shape, both"):
        recover(RunSpec("recovery", "half_leg", "regrow", 0, 0, 0, 0), SMOKE, tmp_path, predamage)


def test_genome_json_round_trips_exactly():
    rng = np.random.default_rng(2)
    genome = Genome(phase=random_network(rng), rest_size=random_network(rng))
    assert genome_from_json(genome_to_json(genome)) == genome


def test_damaged_champion_files_are_refused_with_clear_messages(smoke, tmp_path):
    good = champion(smoke[0], "pretrain/run_0")
    with pytest.raises(ChampionError, match="does not exist"):
        load_champion(tmp_path / "missing.npz")
    data = (smoke[0] / "pretrain/run_0/champion.npz").read_bytes()
    (tmp_path / "cut.npz").write_bytes(data[: len(data) // 2])
    with pytest.raises(ChampionError, match="cut.npz is not a readable champion file"):
        load_champion(tmp_path / "cut.npz")
    np.savez(tmp_path / "other.npz", occupied=good.occupied)
    with pytest.raises(ChampionError, match="other.npz is not a champion file: it has no array rest_size, phase, fitness, metadata_json"):
        load_champion(tmp_path / "other.npz")
    flat = Champion(good.occupied, good.rest_size[:, :, :2], good.phase[:, :, :2], 1.0, good.metadata)
    save_champion(tmp_path / "flat.npz", flat)
    with pytest.raises(ChampionError, match=r"rest_size must have the shape of occupied \(6, 6, 5\)"):
        load_champion(tmp_path / "flat.npz")
    legs = Champion(good.occupied[:, :, :2], good.rest_size[:, :, :2], good.phase[:, :, :2], 1.0, good.metadata)
    save_champion(tmp_path / "legs.npz", legs)
    with pytest.raises(ChampionError, match="falls apart into 4 pieces of 8, 8, 8, 8 voxels"):
        load_champion(tmp_path / "legs.npz")
    save_champion(tmp_path / "bare.npz", Champion(good.occupied, good.rest_size, good.phase, 1.0, {"seed": 1}))
    with pytest.raises(ChampionError, match="metadata lacks"):
        load_champion(tmp_path / "bare.npz")


def test_a_champion_records_its_runs_exact_physics(smoke):
    for path, option in (("pretrain/run_0", "pretrain"), ("recovery/one_leg/shape/controller_0", "shape"),
                         ("size_effect/big/run_0", "big")):
        found = champion(smoke[0], path)
        assert found.exact_physics and found.physics == SMOKE.physics(option)
        assert found.physics.duration == 0.6  # the smoke campaign's, not the preset's 4.4 s

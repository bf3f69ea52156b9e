"""The evaluation glue: phenotypes -> robots -> fitnesses, bad phenotypes, the fingerprint, pickling."""

import pickle
from dataclasses import replace

import numpy as np
import pytest

import mjshift.simulate.mujoco as mujoco_engine  # BodyFitness looks its evaluate up there at each call
from mjshift.campaign import BodyFitness
from mjshift.evolve import Phenotype
from mjshift.evolve.loop import describe_callable
from mjshift.fitness import WORST_FITNESS
from mjshift.physics import CONTROL_RECOVERY, PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate.mujoco import evaluate
from mjshift.simulate.outcome import Outcome
from mjshift.structure import damage
from mjshift.units import CM

BODY = damage("three_quarter_body")
SHORT = replace(PRETRAIN, duration=0.6)
RNG = np.random.default_rng(0)
WAVE = np.broadcast_to(np.arange(6)[:, None, None] / 6.0, (6, 6, 5)).copy()


def random_phases(n):
    return [Phenotype(phase=RNG.uniform(-1, 1, (6, 6, 5))) for _ in range(n)]


def test_fitness_is_the_displacement_of_the_robot_built_from_the_grids():
    fitness = BodyFitness(BODY, "phase", SHORT, "pretrain", nthread=2)
    phenotypes = random_phases(3)
    expected = [o.fitness for o in evaluate([Robot.from_grids(BODY, None, p.phase) for p in phenotypes], SHORT)]
    assert fitness(phenotypes).tolist() == expected


def test_frozen_fields_fill_in_what_does_not_evolve():
    sizes = Phenotype(rest_size=np.full((6, 6, 5), 1.5 * CM))
    fitness = BodyFitness(BODY, "rest_size", SHORT, "pretrain", phase=WAVE)
    robot = fitness.robot(sizes)
    assert np.all(robot.rest_size == 1.5 * CM) and np.array_equal(robot.phase, BODY.from_grid(WAVE))
    assert fitness([sizes])[0] == evaluate([robot], SHORT)[0].fitness


def test_bad_phenotypes_and_diverged_robots_get_the_worst_fitness_without_stopping_the_batch(monkeypatch):
    fitness = BodyFitness(BODY, "phase", SHORT, "pretrain")
    good = random_phases(1)[0]
    bad = [
        Phenotype(rest_size=np.full((6, 6, 5), CM)),  # carries the wrong field
        Phenotype(phase=np.zeros((4, 4, 4))),  # wrong grid
        Phenotype(phase=np.full((6, 6, 5), 3.0)),  # phase out of [-1, 1]
        Phenotype(phase=np.zeros((6, 6, 5)), rest_size=np.full((6, 6, 5), CM)),  # one field too many
        None,
    ]
    values = fitness([bad[0], good, *bad[1:]])
    assert values[1] == evaluate([fitness.robot(good)], SHORT)[0].fitness
    assert values[0] == WORST_FITNESS and np.all(values[2:] == WORST_FITNESS)
    monkeypatch.setattr(mujoco_engine, "evaluate",
                        lambda robots, physics, nthread: [Outcome.failed("blew up") for _ in robots])
    assert fitness([good]).tolist() == [WORST_FITNESS]


def test_the_fingerprint_is_stable_and_names_body_physics_and_frozen_fields():
    a = BodyFitness(BODY, "rest_size", SHORT, "pretrain", phase=WAVE, nthread=1)
    b = BodyFitness(damage("three_quarter_body"), "rest_size", replace(PRETRAIN, duration=0.6), "pretrain",
                    phase=WAVE.copy(), nthread=2)
    text = describe_callable(a)
    assert text == describe_callable(b) == repr(pickle.loads(pickle.dumps(a)))
    assert "three_quarter_body" in text and "'pretrain'" in text and "duration=0.6" in text
    assert "0x" not in text  # no memory addresses
    others = [
        BodyFitness(damage("half_body"), "rest_size", SHORT, "pretrain", phase=WAVE),
        BodyFitness(BODY, "rest_size", replace(CONTROL_RECOVERY, duration=0.6), "control", phase=WAVE),
        BodyFitness(BODY, "rest_size", replace(SHORT, duration=0.7), "pretrain", phase=WAVE),
        BodyFitness(BODY, "rest_size", SHORT, "pretrain", phase=-WAVE),
        BodyFitness(BODY, "both", SHORT, "pretrain"),
    ]
    assert len({text, *(describe_callable(o) for o in others)}) == 1 + len(others)


def test_a_pickled_fitness_gives_the_same_numbers():
    fitness = BodyFitness(BODY, "phase", SHORT, "pretrain", rest_size=np.full((6, 6, 5), 2 * CM))
    phenotypes = random_phases(2)
    assert pickle.loads(pickle.dumps(fitness))(phenotypes).tolist() == fitness(phenotypes).tolist()


def test_inconsistent_frozen_fields_are_refused_up_front():
    with pytest.raises(ValueError, match="frozen phase grid is required"):
        BodyFitness(BODY, "rest_size", SHORT, "pretrain")
    with pytest.raises(ValueError, match="phase evolves in this run"):
        BodyFitness(BODY, "phase", SHORT, "pretrain", phase=WAVE)
    with pytest.raises(ValueError, match="rest_size evolves in this run"):
        BodyFitness(BODY, "both", SHORT, "pretrain", rest_size=np.full((6, 6, 5), CM))
    with pytest.raises(ValueError, match=r"frozen phase must be a \(6, 6, 5\) grid"):
        BodyFitness(BODY, "rest_size", SHORT, "pretrain", phase=np.zeros((6, 6)))
    with pytest.raises(ValueError, match="evolve must be one of phase, rest_size, both"):
        BodyFitness(BODY, "shape", SHORT, "pretrain")
    with pytest.raises(ValueError, match="rest_size must lie in"):
        BodyFitness(BODY, "phase", SHORT, "pretrain", rest_size=np.full((6, 6, 5), 5 * CM))


def test_the_engine_is_named_in_the_fingerprint_unless_it_is_mujoco():
    base = BodyFitness(BODY, "phase", SHORT, "pretrain")
    names = {engine: repr(replace(base, engine=engine)) for engine in ("mujoco", "beam", "warp")}
    assert names["mujoco"] == repr(base) and "engine" not in names["mujoco"]
    assert names["warp"].endswith(", engine='warp')") and names["beam"].endswith(", engine='beam')")
    assert len(set(names.values())) == 3  # a run resumed in another engine is refused by its checkpoint


def test_the_warp_engine_gives_the_mujoco_fitnesses_to_float32_precision():
    """On Warp's CPU device where there is no GPU; 0.45 s (the growth ramp, settling, the drive's start at 0.4 s)
    on the 35-voxel body. Tolerance: tests/simulate/test_warp.py's 1e-3 of each displacement."""
    pytest.importorskip("mujoco_warp", reason='mujoco-warp is not installed (pip install -e ".[gpu]")')
    physics = replace(PRETRAIN, duration=0.45)
    phenotypes = [*random_phases(2), Phenotype(phase=np.full((6, 6, 5), 3.0))]  # the last is invalid
    in_c = BodyFitness(BODY, "phase", physics, "pretrain", nthread=1)(phenotypes)
    in_warp = BodyFitness(BODY, "phase", physics, "pretrain", engine="warp")(phenotypes)
    assert in_c[2] == in_warp[2] == WORST_FITNESS
    assert min(in_c[:2]) > 0.01 and abs(in_c[0] - in_c[1]) > 10 * 1e-3 * max(in_c[:2])  # distinct movers
    np.testing.assert_allclose(in_warp[:2], in_c[:2], rtol=1e-3, atol=0)

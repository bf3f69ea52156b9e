"""A short real evolution: AFPO on the quadruped's phase CPPN with the MuJoCo engine (issue 4's check)."""

from dataclasses import replace

import numpy as np

from mjshift.campaign.evaluation import BodyFitness
from mjshift.evolve import Afpo, AfpoConfig, Encoding, run
from mjshift.physics import PRETRAIN
from mjshift.structure import QUADRUPED


def test_ten_generations_of_twenty_never_lose_the_best(tmp_path):
    physics = replace(PRETRAIN, duration=0.7)  # 1.5 drive cycles keep the test short
    fitness = BodyFitness(QUADRUPED, "phase", physics, "pretrain-short")
    best = []
    result = run(Afpo(AfpoConfig(population=20), Encoding("phase")), fitness, 10, seed=3, run_dir=tmp_path,
                 hooks=[lambda status: best.append(status.champion.fitness)])
    assert len(best) == 11  # generation 0, the random start, and ten more
    assert np.all(np.diff(best) >= 0)
    assert best[-1] > best[0] and best[-1] == result.champion.fitness > 0

from dataclasses import replace
import csv
import math

import numpy as np
import pytest

from mjshift.crosscheck import CrossCheck, CrossCheckRow, crosscheck, random_controllers, random_shapes, write_csv
from mjshift.physics import PRETRAIN
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE
from mjshift.simulate.outcome import Outcome
from mjshift.structure import QUADRUPED, damage

SHORT = replace(PRETRAIN, duration=0.7)


def outcome(d):
    return Outcome(d, (0.0, 0.0, 0.0), (d * 0.01, 0.0, 0.0))


def test_statistics_on_hand_made_rows():
    rows = [CrossCheckRow(str(i), outcome(m), outcome(b)) for i, (m, b) in enumerate([(1, 2), (2, 3), (3, 5), (9, 4)])]
    check = CrossCheck(tuple(rows))
    assert check.spearman == pytest.approx(0.8)  # ranks (1,2,3,4) vs (1,2,4,3)
    assert check.median_transfer == pytest.approx(np.median([2, 1.5, 5 / 3, 4 / 9]))  # beam / MuJoCo
    assert check.median_ratio == pytest.approx(np.median([0.5, 2 / 3, 0.6, 2.25]))  # deprecated: MuJoCo / beam
    failed = CrossCheck(tuple(rows) + (CrossCheckRow("x", Outcome.failed("boom"), outcome(1)),))
    assert len(failed.valid) == 4 and failed.spearman == check.spearman
    assert math.isnan(failed.rows[-1].transfer) and math.isnan(failed.rows[-1].ratio)
    assert "1 diverged" in failed.summary()


def test_random_sets_are_seeded_and_in_range():
    a = random_controllers(QUADRUPED, 3, np.random.default_rng(1))
    b = random_controllers(QUADRUPED, 3, np.random.default_rng(1))
    assert a == b and len({r.key for r in a}) == 3
    body = damage("all_legs")
    shapes = random_shapes(body, 3, np.random.default_rng(2), phase=np.zeros(body.n_voxels))
    for robot in shapes:
        assert MIN_REST_SIZE <= robot.rest_size.min() and robot.rest_size.max() <= MAX_REST_SIZE
    assert len({r.key for r in shapes}) == 3


def test_crosscheck_runs_both_engines_and_writes_csv(tmp_path):
    body = damage("three_quarter_body")
    robots = random_controllers(body, 3, np.random.default_rng(0))
    check = crosscheck(robots, SHORT, nthread=1)
    assert [r.label for r in check.rows] == ["controller 0", "controller 1", "controller 2"]
    assert all(not r.mujoco.diverged and not r.beam.diverged for r in check.rows)
    again = crosscheck(robots, SHORT, nthread=1, beam_outcomes=[r.beam for r in check.rows])
    assert again == check
    path = write_csv(check, tmp_path / "check.csv")
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == 3 and float(rows[0]["beam_cm"]) == pytest.approx(check.rows[0].beam.displacement, rel=1e-5)
    assert float(rows[0]["transfer"]) == pytest.approx(float(rows[0]["beam_cm"]) / float(rows[0]["mujoco_cm"]), rel=1e-4)
    with pytest.raises(ValueError, match="labels"):
        crosscheck(robots, SHORT, labels=["a"])

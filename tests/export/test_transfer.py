from dataclasses import replace
import math

import numpy as np
import pytest

from mjshift.export.transfer import DEFAULT_THRESHOLD, TransferCheck, TransferRefused, require_transfer, transfer_check
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import beam, mujoco
from mjshift.simulate.outcome import Outcome
from mjshift.structure import QUADRUPED

SHORT = replace(PRETRAIN, duration=0.7)


def moved(d):
    return Outcome(d, (0.0, 0.0, 0.0), (d * 0.01, 0.0, 0.0))


def test_ratio_is_beam_over_mujoco_and_the_threshold_decides():
    check = TransferCheck(mujoco=moved(4.0), beam=moved(3.0))
    assert check.threshold == DEFAULT_THRESHOLD == 0.5
    assert check.transfer == 0.75 and check.passed
    assert not TransferCheck(moved(4.0), moved(1.9)).passed
    assert TransferCheck(moved(4.0), moved(2.0)).passed  # exactly at the threshold
    assert TransferCheck(moved(4.0), moved(3.0), threshold=0.8).passed is False


def test_failures_never_pass():
    assert math.isnan(TransferCheck(Outcome.failed("blew up"), moved(3.0)).transfer)
    assert not TransferCheck(moved(3.0), Outcome.failed("blew up"), threshold=0.0).passed
    assert not TransferCheck(moved(0.0), moved(0.0), threshold=0.0).passed
    assert math.isnan(TransferCheck(moved(0.0), moved(1.0)).transfer)  # no MuJoCo motion: no transfer to judge
    assert not TransferCheck(moved(0.0), moved(1.0), threshold=0.0).passed
    assert "diverged (blew up)" in TransferCheck(Outcome.failed("blew up"), moved(3.0)).summary()


def test_refusal_unless_forced():
    failing = TransferCheck(moved(4.0), moved(1.0))
    with pytest.raises(TransferRefused, match=r"export refused: transfer ratio beam/MuJoCo 0.250 .*FAILS"):
        require_transfer(failing)
    require_transfer(failing, force=True)
    require_transfer(TransferCheck(moved(4.0), moved(3.0)))


def test_check_runs_both_engines():
    robot = Robot(QUADRUPED, phase=QUADRUPED.coords[:, 0] / 6)
    check = transfer_check(robot, SHORT, threshold=0.1, nthread=1)
    (ours,) = mujoco.evaluate([robot], SHORT, nthread=1)
    (reference,) = beam.evaluate([robot], SHORT)
    assert check.mujoco == ours and check.beam == reference
    assert check.transfer == pytest.approx(reference.displacement / ours.displacement)
    assert replace(check, threshold=0.9 * check.transfer).passed
    assert not replace(check, threshold=1.1 * check.transfer).passed
    with pytest.raises(ValueError, match="threshold"):
        transfer_check(robot, SHORT, threshold=-1.0)
    assert np.isfinite(check.transfer)

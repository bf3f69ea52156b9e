"""Outcome helpers shared by the cross-check and the inlet-grouping cost."""

import math

from mjshift.simulate.outcome import Outcome, displacement_ratio


def moved(cm: float) -> Outcome:
    return Outcome(cm, (0.0, 0.0, 0.0), (cm / 100, 0.0, 0.0))


def test_displacement_ratio_is_nan_unless_both_ran_and_the_denominator_moved():
    assert displacement_ratio(moved(3.0), moved(2.0)) == 1.5
    assert math.isnan(displacement_ratio(Outcome.failed("blew up"), moved(2.0)))
    assert math.isnan(displacement_ratio(moved(3.0), Outcome.failed("blew up")))
    assert math.isnan(displacement_ratio(moved(3.0), moved(0.0)))

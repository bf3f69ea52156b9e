import numpy as np
import pytest

from mjshift.actuation import ScaleSchedule, drive_damping, growth_fraction
from mjshift.physics import PRETRAIN, SHAPE_RECOVERY
from mjshift.units import CM

A = PRETRAIN.actuation.amplitude


def run(schedule, times):
    return np.array([schedule(t).copy() for t in times])


def test_growth_is_a_linear_ramp_over_the_first_0_2_s():
    assert growth_fraction(0.0, 0.2) == 0
    assert growth_fraction(0.1, 0.2) == pytest.approx(0.5)
    assert growth_fraction(0.3, 0.2) == 1


def test_drive_damping_is_min_one_b_over_l():
    np.testing.assert_allclose(drive_damping(np.array([0.25, 0.5, 1.0, 2.0]) * CM, CM), [0.25, 0.5, 1, 1])


def test_scale_before_drive_is_the_grown_rest_size():
    s = ScaleSchedule(np.array([1.5 * CM, 0.5 * CM]), np.zeros(2), SHAPE_RECOVERY)
    np.testing.assert_allclose(s(0.1), [1.25 * CM, 0.75 * CM])
    np.testing.assert_allclose(s(0.39), [1.5 * CM, 0.5 * CM])


def test_drive_is_the_papers_sinusoid_after_0_4_s():
    phase = np.array([0.0, 0.25, -0.4])
    s = ScaleSchedule(np.full(3, CM), phase, PRETRAIN)
    times = np.arange(0.4, 0.8, 1e-3)
    scales = run(s, times)
    expected = CM + A * np.sin(2 * np.pi * (5.0 * times[:, None] + phase))
    np.testing.assert_allclose(scales, expected, atol=1e-15)


def test_drive_is_periodic_in_0_2_s():
    s = ScaleSchedule(np.full(4, CM), np.array([0.1, 0.3, -0.7, 0.9]), PRETRAIN)
    np.testing.assert_allclose(s.target(0.55), s.target(0.75), atol=1e-15)


def test_small_voxels_stop_at_min_scale_and_only_expand():
    s = ScaleSchedule(np.array([0.25 * CM]), np.zeros(1), SHAPE_RECOVERY)
    scales = run(s, np.arange(0.0, 1.0, 1e-4))[4000:, 0]  # t >= 0.4 s
    assert scales.min() >= 0.25 * CM - 1e-4 * 2 * np.pi * 5 * A  # at most one step past the floor
    assert scales.max() == pytest.approx(0.25 * CM + 0.25 * A, rel=1e-3)


def test_clamp_keeps_the_last_scale_when_shrinking_below_the_floor():
    s = ScaleSchedule(np.array([0.3 * CM]), np.array([0.25]), SHAPE_RECOVERY)
    last = s(0.3)[0]
    assert last == pytest.approx(0.3 * CM)
    # drive with phase 0.25 starts at the crest, then falls: below 0.25 cm it must hold
    scales = run(s, np.arange(0.4, 0.6, 1e-4))[:, 0]
    held = scales[scales < 0.2501 * CM]
    assert len(held) == 0 or np.ptp(held) < 1e-6


def test_schedule_batches_leading_dimensions():
    rest = np.full((2, 3), CM)
    phase = np.array([[0.0, 0.1, 0.2], [0.3, 0.4, 0.5]])
    s = ScaleSchedule(rest, phase, PRETRAIN)
    assert s(0.5).shape == (2, 3)
    with pytest.raises(ValueError, match="same shape"):
        ScaleSchedule(rest, phase[0], PRETRAIN)

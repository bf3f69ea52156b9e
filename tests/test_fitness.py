import pytest

from mjshift.fitness import displacement, measurement_window, steps_after


def test_measurement_window_counts_like_the_original():
    # dt = 4e-4: the first state after 0.4 s is step 1001, after 4.4 s step 11001
    assert measurement_window(0.4, 4.4, 4e-4) == (1001, 11001)
    assert steps_after(0.4, 0.3) == 2


def test_window_must_contain_a_step():
    with pytest.raises(ValueError, match="exceed"):
        measurement_window(0.4, 0.4, 1e-3)
    with pytest.raises(ValueError, match="positive"):
        steps_after(1.0, 0.0)


def test_displacement_is_3d_in_voxel_lengths():
    assert displacement([0, 0, 0], [0.03, 0.0, 0.04], 0.01) == pytest.approx(5.0)
    with pytest.raises(ValueError, match=r"\(3,\)"):
        displacement([0, 0], [1, 1], 0.01)

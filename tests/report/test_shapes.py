"""Shape pictures: visible cube faces, their sizes and drawing order."""

import numpy as np
import pytest

from mjshift.report.shapes import view_basis, visible_faces
from mjshift.units import CM


def test_view_basis_is_orthonormal_and_up_points_up():
    basis = view_basis()
    np.testing.assert_allclose(basis @ basis.T, np.eye(3), atol=1e-12)
    assert basis[2, 2] > 0  # the picture's up has a positive z component
    np.testing.assert_allclose(view_basis(0.0, 0.0), [[1, 0, 0], [0, 1, 0], [0, 0, 1]], atol=1e-12)


def test_one_cube_shows_three_faces_scaled_by_its_rest_size():
    occupied = np.zeros((2, 2, 2), dtype=bool)
    occupied[0, 0, 0] = True
    small, sizes, shade = visible_faces(occupied, np.where(occupied, 0.5 * CM, 0.0))
    large, _, _ = visible_faces(occupied, np.where(occupied, 2.0 * CM, 0.0))
    assert small.shape == (3, 4, 2)
    np.testing.assert_allclose(sizes, 0.5)
    assert np.all((0.55 <= shade) & (shade <= 1.0))
    _, right, up = view_basis()
    centre = np.array([0.5, 0.5, 0.5]) @ np.stack([right, up], axis=1)  # the cell's centre, projected
    np.testing.assert_allclose(large - centre, 4 * (small - centre), atol=1e-12)


def test_far_cubes_are_drawn_first():
    """Seen from +x (azimuth 0, elevation 0) each cube shows its +x face only; the small cube at x = 1 is nearer, so
    it is drawn after (over) the large one behind it."""
    occupied = np.ones((2, 1, 1), dtype=bool)
    polygons, sizes, _ = visible_faces(occupied, np.array([[[1.0]], [[0.5]]]) * CM, azimuth=0.0, elevation=0.0)
    assert polygons.shape == (2, 4, 2)
    np.testing.assert_allclose(sizes, [1.0, 0.5])
    np.testing.assert_allclose(np.ptp(polygons[1], axis=0), [0.5, 0.5])


def test_grid_shapes_must_match():
    with pytest.raises(ValueError, match="rest_size"):
        visible_faces(np.ones((2, 2, 2), dtype=bool), np.ones((2, 2, 3)))

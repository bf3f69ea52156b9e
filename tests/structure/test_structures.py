import numpy as np
import pytest

from mjshift.structure import DAMAGES, GRID_SHAPE, QUADRUPED, Structure, StructureError, damage, rotate_quarter_turns

EXPECTED_VOXELS = {
    "half_leg": 136, "one_leg": 132, "two_adjacent_legs": 124, "three_legs": 116, "all_legs": 108,
    "two_diagonal_legs": 124, "quarter_body": 105, "half_body": 70, "three_quarter_body": 35,
}


def test_quadruped_has_140_voxels_torso_and_four_legs():
    assert QUADRUPED.shape == GRID_SHAPE
    assert QUADRUPED.n_voxels == 140
    grid = QUADRUPED.occupied
    assert grid[:, :, 2:].all()  # 6 x 6 x 3 torso
    assert grid[:, :, :2].sum() == 32
    for x, y in [(4, 0), (0, 0), (4, 4), (0, 4)]:
        assert grid[x:x + 2, y:y + 2, :2].all()


@pytest.mark.parametrize("name, n_voxels", EXPECTED_VOXELS.items())
def test_damage_leaves_expected_voxels(name, n_voxels):
    assert damage(name).n_voxels == n_voxels
    assert damage(name).name == name
    assert damage(name).shape == GRID_SHAPE


def test_the_nine_scenarios_in_the_papers_order():
    assert list(DAMAGES) == list(EXPECTED_VOXELS)


def test_damage_only_removes_voxels():
    for structure in DAMAGES.values():
        assert not (structure.occupied & ~QUADRUPED.occupied).any()


def test_half_leg_and_one_leg_cut_different_legs():
    assert not damage("half_leg").occupied[4:6, 0:2, 0].any()
    assert damage("half_leg").occupied[4:6, 0:2, 1].all()
    assert not damage("one_leg").occupied[0:2, 0:2, :2].any()
    assert damage("one_leg").occupied[4:6, 0:2, :2].all()


def test_unknown_damage_lists_the_nine():
    with pytest.raises(KeyError, match="half_leg.*three_quarter_body"):
        damage("legs")


def test_empty_structure_is_rejected():
    with pytest.raises(StructureError, match="no voxels"):
        Structure(np.zeros((3, 3, 3), bool))


def test_disconnected_structure_is_rejected():
    grid = np.zeros((4, 1, 1), bool)
    grid[0] = grid[2] = True
    with pytest.raises(StructureError, match="2 pieces"):
        Structure(grid)


def test_edge_contact_is_not_face_connection():
    grid = np.zeros((2, 2, 1), bool)
    grid[0, 0] = grid[1, 1] = True
    with pytest.raises(StructureError, match="not face-connected"):
        Structure(grid)


def test_structure_must_be_3d_and_boolean():
    with pytest.raises(StructureError, match="3-D"):
        Structure(np.ones((3, 3), bool))
    with pytest.raises(StructureError, match="boolean"):
        Structure(np.full((2, 2, 2), 0.5))


def test_arbitrary_user_structure():
    grid = np.zeros((3, 2, 2), bool)
    grid[:, 0, 0] = True
    grid[0, :, :] = True
    s = Structure(grid.astype(int), name="chair")
    assert s.n_voxels == 6
    assert s.occupied.dtype == bool


def test_voxel_order_is_z_then_y_then_x():
    coords = QUADRUPED.coords
    keys = coords[:, 2] * 100 + coords[:, 1] * 10 + coords[:, 0]
    assert np.all(np.diff(keys) > 0)
    assert tuple(coords[0]) == (0, 0, 0) and tuple(coords[1]) == (1, 0, 0)


def test_grid_round_trip():
    values = np.arange(QUADRUPED.n_voxels, dtype=float)
    grid = QUADRUPED.to_grid(values, fill=-1)
    assert grid[2, 2, 0] == -1
    np.testing.assert_array_equal(QUADRUPED.from_grid(grid), values)
    with pytest.raises(ValueError, match=r"\(140,\)"):
        QUADRUPED.to_grid(values[:-1])


def test_quarter_turn_maps_cells_as_the_original():
    field = np.random.default_rng(0).normal(size=GRID_SHAPE)
    turned = rotate_quarter_turns(field, 1)
    for x in range(6):
        for y in range(6):
            np.testing.assert_array_equal(turned[x, y], field[y, 5 - x])
    np.testing.assert_array_equal(rotate_quarter_turns(field, 4), field)
    np.testing.assert_array_equal(rotate_quarter_turns(rotate_quarter_turns(field, 1), 3), field)


def test_rotating_the_controller_is_moving_the_damage():
    """A quarter-turned phase field on the one-leg body equals the original field on the body turned back."""
    field = np.random.default_rng(1).uniform(-1, 1, GRID_SHAPE)
    body = damage("one_leg").occupied
    turned_body = rotate_quarter_turns(body, -1)
    np.testing.assert_array_equal(
        np.sort(rotate_quarter_turns(field, 1)[body]), np.sort(field[turned_body]))


def test_structures_are_immutable_values():
    with pytest.raises(ValueError):
        QUADRUPED.occupied[0, 0, 0] = False
    assert Structure(QUADRUPED.occupied.copy()) == QUADRUPED
    assert hash(Structure(QUADRUPED.occupied.copy())) == hash(QUADRUPED)

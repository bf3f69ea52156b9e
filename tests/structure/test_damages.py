"""Damage as data: the nine named cuts, a box of cells and an .npz mask on any body, refused in one line when the
damaged body would be empty or in pieces (mjshift.structure.damage)."""

import numpy as np
import pytest

from mjshift.structure import BODIES, DAMAGES, QUADRUPED, BodyError, Structure, apply_damage
from mjshift.structure.damage import damage_from_record, damage_record

HEXAPOD = BODIES["hexapod"]


def test_the_named_cuts_of_the_quadruped_are_the_papers_bodies():
    for name, damaged in DAMAGES.items():
        assert apply_damage(QUADRUPED, name) is damaged
    solid = Structure(np.ones((6, 6, 5), bool), name="block")
    cut = apply_damage(solid, "one_leg")
    assert cut.name == "one_leg" and cut.n_voxels == 180 - 18 and not cut.occupied[0:3, 0:3, 0:2].any()
    with pytest.raises(BodyError, match="cut of the quadruped's 6 x 6 x 5 grid, and the body 'hexapod' has "
                                        "10 x 6 x 4: give a box"):
        apply_damage(HEXAPOD, "one_leg")


def test_a_box_removes_its_cells_and_names_the_scenario():
    damaged = apply_damage(HEXAPOD, "0:2,0:2,0:2")  # the leg at x 0-1, y 0-1
    assert damaged.name == "box_0_2_0_2_0_2" and damaged.n_voxels == HEXAPOD.n_voxels - 8
    assert damaged.shape == HEXAPOD.shape
    assert apply_damage(HEXAPOD, ":, :3, :2").name == "box_0_10_0_3_0_2"  # bounds left out: the grid's edges
    assert apply_damage(QUADRUPED, "0:3,0:3,0:2") == DAMAGES["one_leg"]


def test_an_npz_mask_removes_its_cells(tmp_path):
    remove = np.zeros(HEXAPOD.shape, bool)
    remove[8:10, 4:6, 0:2] = True
    np.savez(tmp_path / "lost-leg.npz", remove=remove)
    damaged = apply_damage(HEXAPOD, str(tmp_path / "lost-leg.npz"))
    assert damaged.name == "lost_leg" and damaged.n_voxels == HEXAPOD.n_voxels - 8
    np.testing.assert_array_equal(damaged.occupied, HEXAPOD.occupied & ~remove)


def _bad_damages(tmp_path):
    every = np.ones(HEXAPOD.shape, bool)
    np.savez(tmp_path / "every.npz", remove=every)
    np.savez(tmp_path / "small.npz", remove=np.ones((6, 6, 5), bool))
    np.savez(tmp_path / "floats.npz", remove=np.full(HEXAPOD.shape, np.nan))
    np.savez(tmp_path / "other.npz", cut=every)
    np.savez(tmp_path / "one_leg.npz", remove=every & False | (np.indices(HEXAPOD.shape)[0] == 0))
    np.savez(tmp_path / "intact.npz", remove=np.indices(HEXAPOD.shape)[0] == 0)
    return [
        ("0:10,0:6,0:4", "removes every voxel of the body 'hexapod' \\(168\\): nothing is left"),
        (str(tmp_path / "every.npz"), "removes every voxel"),
        (":,:,2:4", "leaves the body 'hexapod' in 6 pieces of 8, 8, 8, 8, 8, 8 voxels"),
        ("0:10,2:4,:", "leaves the body 'hexapod' in 2 pieces of 64, 64 voxels"),
        ("2:4,2:4,0:2", "removes no voxel of the body 'hexapod'"),
        ("0:11,0:2,0:2", "x 0:11 is not a range of cells within 0:10"),
        ("3:3,0:2,0:2", "x 3:3 is not a range"),
        (str(tmp_path / "small.npz"), "must be a boolean array of the body's grid shape \\(10, 6, 4\\), got bool "
                                      "\\(6, 6, 5\\)"),
        (str(tmp_path / "floats.npz"), "must be a boolean array .* got float64"),
        (str(tmp_path / "other.npz"), "holds no array 'remove' \\(it has cut\\)"),
        (str(tmp_path / "one_leg.npz"), "would be named 'one_leg', which names one of the paper damages: rename"),
        (str(tmp_path / "intact.npz"), "would be named 'intact', which names the undamaged body"),
        (str(tmp_path / "none.npz"), "damage file .*none.npz does not exist"),
        ("no_legs", "unknown damage 'no_legs': give one of half_leg, .*, a box x0:x1,y0:y1,z0:z1"),
    ]


def test_a_bad_damage_is_refused_in_one_line(tmp_path):
    for spec, message in _bad_damages(tmp_path):
        with pytest.raises(BodyError, match=message) as error:
            apply_damage(HEXAPOD, spec)
        assert "\n" not in str(error.value), spec


def test_a_recorded_damage_is_its_removed_cells_by_value():
    for body, spec in ((QUADRUPED, "three_quarter_body"), (HEXAPOD, "0:2,0:2,0:2")):
        damaged = apply_damage(body, spec)
        record = damage_record(body, damaged)
        back = damage_from_record(body, damaged.name, record, "campaign.json")
        assert back == damaged and back.name == damaged.name
    with pytest.raises(BodyError, match="letters, digits and underscores"):
        damage_from_record(HEXAPOD, "../up", record, "campaign.json")
    with pytest.raises(BodyError, match="removes every voxel"):
        damage_from_record(HEXAPOD, "all", {"removed": "0 240"}, "campaign.json")

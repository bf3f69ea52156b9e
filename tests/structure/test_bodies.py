"""Bodies as data: the built-in bodies walk, a user's body loads from .vxa, .npz and champion files, and a bad
body is refused in one line (mjshift.structure.bodies)."""

import io
import zipfile

import numpy as np
import pytest

from mjshift.physics import PRETRAIN
from mjshift.records.champion import champion_from_robot, load_champion, save_champion
from mjshift.robot import Robot
from mjshift.structure import BODIES, QUADRUPED, BodyError, load_body
from mjshift.structure.bodies import (
    MAX_VOXELS,
    body_from_record,
    body_record,
    grid_from_runs,
    grid_to_runs,
)


def slab(shape=(10, 4, 3)) -> np.ndarray:
    return np.ones(shape, dtype=bool)


def test_the_built_in_bodies_walk_under_the_travelling_wave():
    """Each built-in body, 1 cm voxels, phase = x / nx cycles, PRETRAIN physics (4.4 s) in MuJoCo, measured
    (mujoco 4.0.1): quadruped 1.998 cm, hexapod 2.557 cm, worm 3.940 cm; each must move more than 1 cm."""
    from mjshift.simulate.mujoco import evaluate

    assert list(BODIES) == ["quadruped", "hexapod", "worm"] and BODIES["quadruped"] is QUADRUPED
    assert (BODIES["hexapod"].shape, BODIES["hexapod"].n_voxels) == ((10, 6, 4), 168)
    assert (BODIES["worm"].shape, BODIES["worm"].n_voxels) == ((12, 2, 2), 48)
    robots = [Robot(body, phase=body.coords[:, 0] / body.shape[0]) for body in BODIES.values()]
    outcomes = evaluate(robots, PRETRAIN, nthread=2)
    moved = {name: outcome.displacement for name, outcome in zip(BODIES, outcomes)}
    assert all(distance > 1.0 for distance in moved.values()), moved
    assert moved["quadruped"] == pytest.approx(1.998, abs=0.01)


def test_a_body_loads_by_name_and_from_vxa_npz_and_champion_files(tmp_path, vxa_body):
    assert load_body("quadruped") is QUADRUPED and load_body("worm") is BODIES["worm"]
    grid = slab()
    grid[1:9, 1:3, 2] = False  # a tray: 10 x 4 x 3 with a hollow on top
    vxa_body(tmp_path / "tray.vxa", grid)
    from_vxa = load_body(str(tmp_path / "tray.vxa"))
    assert from_vxa.name == "tray" and from_vxa.shape == (10, 4, 3) and from_vxa.n_voxels == 120 - 16
    np.testing.assert_array_equal(from_vxa.occupied, grid)
    np.savez(tmp_path / "my-tray.npz", occupied=grid)
    from_npz = load_body(str(tmp_path / "my-tray.npz"))
    assert from_npz == from_vxa and from_npz.name == "my_tray"  # a safe name: letters, digits, underscore
    robot = Robot(from_vxa, phase=from_vxa.coords[:, 0] / 10)
    metadata = {"experiment": "pretrain", "scenario": "intact", "option": "pretrain", "controller": 0,
                "generation": 1, "physics": "pretrain", "seed": 0, "code_version": "test", "genome": {}}
    path = save_champion(tmp_path / "champion.npz", champion_from_robot(robot, 1.5, metadata, PRETRAIN))
    champion = load_champion(path)
    assert champion.occupied.shape == (10, 4, 3) and champion.robot() == robot
    assert load_body(str(path)) == from_vxa


def test_a_recorded_body_is_its_grid_by_value():
    for body in BODIES.values():
        record = body_record(body)
        assert set(record) == {"name", "shape", "occupied"} and record["name"] == body.name
        back = body_from_record(record, "campaign.json")
        assert back == body and back.name == body.name
    assert grid_to_runs(QUADRUPED.occupied).startswith("0 2 2 4 2 2 12 2 2 4 2 4 2 ")
    assert grid_to_runs(np.zeros((2, 2, 2), bool)) == "8"
    with pytest.raises(BodyError, match="count 7 cells, but the grid 2 x 2 x 2 has 8"):
        grid_from_runs("3 4", [2, 2, 2], "campaign.json")


def forged_npz(shape) -> bytes:
    """An .npz whose 'occupied' header declares ``shape`` (bool) with almost no data behind it."""
    header = io.BytesIO()
    np.lib.format.write_array_header_1_0(header, {"descr": "|b1", "fortran_order": False, "shape": shape})
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        archive.writestr("occupied.npy", header.getvalue() + b"\x01" * 16)
    return buffer.getvalue()


def _bad_bodies(tmp_path, vxa_body):
    two = np.zeros((6, 4, 3), bool)
    two[0:2] = two[3:6] = True
    nan = np.ones((4, 4, 3))
    nan[0, 0, 0] = np.nan
    grids = {"empty": (np.zeros((4, 4, 3), bool), "has no voxels"),
             "pieces": (two, "falls apart into 2 pieces of 36, 24 voxels"),
             "nan": (nan, "must be boolean .*, got float64 with nan"),
             "ints": (np.ones((4, 4, 3), int), "must be boolean"),
             "flat": (np.ones((4, 4, 1), bool), "2 to 64 cells along each axis, got 4 x 4 x 1"),
             "wide": (np.ones((65, 2, 2), bool), "2 to 64 cells along each axis, got 65 x 2 x 2"),
             "huge": (np.ones((30, 30, 30), bool), f"27000 voxels is more than a body may have \\({MAX_VOXELS}\\)"),
             "vector": (np.ones(8, bool), "a body is an \\(nx, ny, nz\\) grid")}
    cases = []
    for name, (grid, message) in grids.items():
        np.savez(tmp_path / f"{name}.npz", occupied=grid)
        cases.append((str(tmp_path / f"{name}.npz"), message))
    (tmp_path / "forged.npz").write_bytes(forged_npz((100000, 100000, 100000)))
    cases.append((str(tmp_path / "forged.npz"), "declare more than"))
    np.savez(tmp_path / "other.npz", cells=np.ones((2, 2, 2), bool))
    cases.append((str(tmp_path / "other.npz"), "holds no array 'occupied' \\(it has cells\\)"))
    text = vxa_body(tmp_path / "slab.vxa", slab()).read_text()
    (tmp_path / "nan.vxa").write_text(text.replace("<X_Voxels>10", "<X_Voxels>nan"))
    cases.append((str(tmp_path / "nan.vxa"), "X_Voxels.* must be finite, got 'nan'"))
    (tmp_path / "big.vxa").write_text(text.replace("<X_Voxels>10", "<X_Voxels>100000"))
    cases.append((str(tmp_path / "big.vxa"), "at most 64, got 100000"))
    vxa_body(tmp_path / "empty.vxa", np.zeros((3, 3, 3), bool))
    cases.append((str(tmp_path / "empty.vxa"), "has no voxels"))
    cases += [("octopus", "unknown body 'octopus': give one of quadruped, hexapod, worm"),
              (str(tmp_path / "none.vxa"), "body file .*none.vxa does not exist")]
    return cases


def test_a_bad_body_is_refused_in_one_line(tmp_path, vxa_body):
    for spec, message in _bad_bodies(tmp_path, vxa_body):
        with pytest.raises(BodyError, match=message) as error:
            load_body(spec)
        assert "\n" not in str(error.value), spec

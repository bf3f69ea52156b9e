"""simulate, render and export-mjcf on any body: --body FILE|NAME and --damage NAME|FILE|BOX (issue 29)."""

import xml.etree.ElementTree as ET

import numpy as np

from mjshift.cli import main


def tray_grid() -> np.ndarray:
    """(10, 4, 3) bool: a tray, hollow on top, 104 voxels."""
    grid = np.ones((10, 4, 3), dtype=bool)
    grid[1:9, 1:3, 2] = False
    return grid


def test_simulate_takes_a_body_file_and_a_damage(tmp_path, capsys, vxa_body):
    """Measured (mujoco 4.0.1): the tray 6.039 cm, the hexapod without its leg at x 0-1, y 0-1 1.720 cm."""
    body = str(vxa_body(tmp_path / "tray.vxa", tray_grid()))
    assert main(["simulate", "--body", body, "--nthread", "1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("tray (104 voxels), phases x-wave, rest size 1.0 cm, physics pretrain: displacement 6.0")
    assert main(["simulate", "--body", "hexapod", "--damage", "0:2,0:2,0:2", "--nthread", "1"]) == 0
    assert capsys.readouterr().out.startswith("box_0_2_0_2_0_2 (160 voxels), phases x-wave, rest size 1.0 cm, "
                                              "physics pretrain: displacement 1.7")


def test_export_mjcf_writes_a_damaged_users_body(tmp_path, capsys, vxa_body):
    out = tmp_path / "models"
    body = str(vxa_body(tmp_path / "tray.vxa", tray_grid()))
    assert main(["export-mjcf", "--body", body, "--damage", "0:2,:,:", "--out", str(out)]) == 0
    folder = out / "box_0_2_0_4_0_3"
    assert capsys.readouterr().out.split() == [str(folder / "box_0_2_0_4_0_3.xml"), str(folder / "scene.xml")]
    bodies = [b for b in ET.parse(folder / "box_0_2_0_4_0_3.xml").iter("body") if b.get("name", "").startswith("v")]
    assert len(bodies) == 104 - 22  # x = 0 and 1: 12 and 10 cells (the hollow)


def test_a_bad_body_or_damage_is_one_line_with_status_2_and_writes_nothing(tmp_path, capsys, refused, vxa_body):
    np.savez(tmp_path / "empty.npz", occupied=np.zeros((4, 4, 3), bool))
    body = str(vxa_body(tmp_path / "tray.vxa", tray_grid()))
    out = tmp_path / "out"
    cases = [
        (["simulate", "--body", str(tmp_path / "empty.npz")], "has no voxels"),
        (["simulate", "--body", "hexapod", "--damage", ":,:,2:4"], "leaves the body 'hexapod' in 6 pieces"),
        (["simulate", "--body", "worm", "--structure", "one_leg"], "--structure names one of the paper's bodies"),
        (["export-mjcf", "--body", body, "--damage", "0:10,0:4,0:3", "--out", str(out)], "removes every voxel"),
        (["export-mjcf", "--body", body, "--damage", "one_leg", "--out", str(out)], "cut of the quadruped's"),
        (["render", "--body", str(tmp_path / "none.vxa"), "--out", str(tmp_path / "x.gif")], "does not exist"),
    ]
    for argv, message in cases:
        line = refused(argv, capsys)
        assert message in line, (argv, line)
    assert not out.exists() and not (tmp_path / "x.gif").exists()

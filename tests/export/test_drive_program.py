"""mjshift.export.drive_program, the program that export-mjcf copies as drive.py: it runs on mujoco and numpy
alone, takes its values only from drive.json, and refuses a drive.json that does not fit in one line."""

import ast
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mjshift.export import drive_program
from mjshift.export.driven import write_drive_program, write_driven_scene
from mjshift.export.scene import write_scene
from mjshift.physics import SHAPE_RECOVERY
from mjshift.robot import Robot
from mjshift.structure import damage
from mjshift.units import CM

PROGRAM = Path(drive_program.__file__)


def test_the_program_imports_nothing_of_mjshift():
    imported = set()
    for node in ast.walk(ast.parse(PROGRAM.read_text())):
        if isinstance(node, ast.Import):
            imported |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            imported.add((node.module or "").split(".")[0])
    assert imported <= {"__future__", "json", "math", "pathlib", "time", "typing", "mujoco", "numpy"}, imported


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """A driven half body (random sizes and phases) at a made-up rest state: (folder, robot)."""
    out = tmp_path_factory.mktemp("driven")
    structure = damage("half_body")
    rng = np.random.default_rng(1)
    robot = Robot(structure, rng.uniform(0.6, 1.4, structure.n_voxels) * CM, rng.uniform(-1, 1, structure.n_voxels))
    n = structure.n_voxels
    rest = (0.4, rng.normal(0, 1e-4, 3 * n), np.zeros(3 * n))
    files = write_driven_scene(robot, SHAPE_RECOVERY, out, rest, "a label", name="half")
    assert (files.program, files.data) == (out / "drive.py", out / "drive.json")
    return out, robot


def test_the_driver_starts_at_the_keyframe_and_pulses_the_spheres(exported):
    out, robot = exported
    driver = drive_program.Driver(out / "scene.xml", out / "drive.json")
    assert driver.data.time == 0.4 and driver.hulls is not None
    driver.step(3)
    t = driver.data.time - driver.model.opt.timestep  # the controls of the last step
    control = np.sin(2 * np.pi * (SHAPE_RECOVERY.actuation.frequency * t + robot.phase))
    np.testing.assert_allclose(driver.data.ctrl, control, rtol=0, atol=1e-12)
    radius = driver.model.geom_size[driver.spheres, 0]
    np.testing.assert_allclose(radius, driver.rest_radius + 0.5 * driver.drive.amplitude * control, atol=1e-15)
    np.testing.assert_array_equal(driver.model.geom_size[driver.hulls, 0], 1.5 * radius)
    assert np.isfinite(driver.data.qpos).all()


def values(out: Path) -> dict:
    return json.loads((out / "drive.json").read_text())


@pytest.mark.parametrize("change, message", [
    (lambda v: v.pop("hull"), "missing members ['hull']"),
    (lambda v: v.update(extra=1), "unknown members ['extra']"),
    (lambda v: v.update(frequency=float("nan")), "frequency must be a finite number"),
    (lambda v: v.update(frequency=0), "frequency must be > 0"),
    (lambda v: v.update(start="0.4"), "start must be a finite number"),
    (lambda v: v.update(bound=True), "bound must be a finite number"),
    (lambda v: v["phase"].__setitem__(3, None), "phase[3] must be a finite number"),
    (lambda v: v.update(amplitude=1.0), "amplitude must be a list of numbers"),
    (lambda v: v["amplitude"].pop(), "phase has"),
    (lambda v: v.update(label=["x"]), "label must be text"),
])
def test_a_drive_json_that_does_not_fit_is_refused_in_one_line(exported, change, message):
    out, _ = exported
    data = values(out)
    change(data)
    with pytest.raises(drive_program.DriveDataError, match="drive.json") as refusal:
        drive_program.parse_data(data)
    assert message in str(refusal.value) and "\n" not in str(refusal.value)


@pytest.mark.parametrize("text, message", [
    ("{", "is not JSON"), ("[1, 2]", "must hold a JSON object"), ("[" * 100_000 + "]" * 100_000, "nested"),
    (None, "missing or not a regular file"),
])
def test_an_unreadable_drive_json_is_refused_in_one_line(tmp_path, text, message):
    path = tmp_path / "drive.json"
    if text is not None:
        path.write_text(text)
    with pytest.raises(drive_program.DriveDataError, match=message) as refusal:
        drive_program.read_data(path)
    assert "\n" not in str(refusal.value)


def test_values_that_do_not_fit_the_scene_are_refused(exported):
    out, robot = exported
    data = values(out)
    shorter = dict(data, phase=data["phase"][:-1], amplitude=data["amplitude"][:-1])
    for changed, message in ((shorter, f"has {robot.n_voxels} actuators"), (dict(data, key="other"), "no keyframe")):
        with pytest.raises(drive_program.DriveDataError, match=message):
            drive_program.Driver(out / "scene.xml", drive_program.parse_data(changed))


def test_the_exporter_refuses_values_the_program_would_refuse(tmp_path):
    for phase, frequency, message in ((np.array([0.0, np.inf]), 5.0, r"phase\[1\] must be a finite"),
                                      (np.zeros(2), float("nan"), "frequency must be a finite")):
        with pytest.raises(ValueError, match=message):
            write_drive_program(tmp_path, phase, np.ones(2), frequency, 0.4, "x", None)
    assert not list(tmp_path.iterdir())


def test_the_copied_program_stops_with_one_line_for_a_broken_drive_json(tmp_path):
    structure = damage("half_body")
    write_scene(structure, SHAPE_RECOVERY, tmp_path, name="half")
    (tmp_path / "drive.py").write_bytes(PROGRAM.read_bytes())
    (tmp_path / "drive.json").write_text('{"label": "x"}')
    done = subprocess.run([sys.executable, str(tmp_path / "drive.py")], cwd=tmp_path, capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 1 and done.stderr.startswith("drive.py: drive.json: missing members")
    assert done.stderr.count("\n") == 1

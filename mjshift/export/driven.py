"""A robot as a scene that plays its controller: ``scene.xml`` with a rest keyframe, ``drive.py`` and ``drive.json``.

``drive.py`` is :mod:`mjshift.export.drive_program` copied byte for byte (it imports only mujoco and numpy); the
robot's values go to ``drive.json`` beside it, which the program reads and checks. No value from the robot or
its label ever enters program text.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
import json
from pathlib import Path

import numpy as np

from mjshift.export import drive_program
from mjshift.export.scene import REST_KEY, SceneFiles, write_scene
from mjshift.structure.springs import COLLISION_DIAMETER
from mjshift.mjcf import drive_amplitudes, driven_voxels
from mjshift.physics import Physics
from mjshift.records.atomic import atomic_write, output_directory
from mjshift.robot import Robot

PROGRAM_FILE = "drive.py"
"""The exported program's name, beside scene.xml."""
DATA_FILE = drive_program.DATA_FILE
"""The robot's values, beside the program (drive.json)."""


@dataclass(frozen=True)
class DrivenFiles:
    """A driven export: ``robot`` (<name>.xml), ``scene`` (scene.xml), ``program`` (drive.py), ``data``
    (drive.json)."""

    robot: Path
    scene: Path
    program: Path
    data: Path


def program_source() -> bytes:
    """The text of mjshift.export.drive_program, as the export copies it."""
    return resources.files("mjshift.export").joinpath("drive_program.py").read_bytes()


def write_drive_program(out_dir: str | Path, phase: np.ndarray, amplitude: np.ndarray, frequency: float,
                        start: float, label: str, bound: float | None) -> tuple[Path, Path]:
    """Writes ``out_dir/drive.py`` (the program, verbatim) and ``out_dir/drive.json`` (the values it drives with),
    to open the scene.xml beside them (write_scene with the keyframe REST_KEY) and drive it in the viewer.

    Args:
      out_dir: the folder of scene.xml.
      phase: (nu,) phase offsets, cycles, one per actuator in the scene's actuator order.
      amplitude: (nu,) size change of each actuator's voxel at control 1, m (xi_i A).
      frequency: drive frequency, Hz.
      start: the keyframe's time, s.
      label: what the program drives; any text (JSON escapes it).
      bound: the floor spheres' bounding radius, m (None: each sphere's radius).

    Returns:
      (the program's path, the data file's path).

    Raises:
      DriveDataError (a ValueError): if a number is not finite, a frequency or bound is not > 0, or phase and
        amplitude differ in length: the program's own check (drive_program.parse_data), run before writing.
      FileRefused: if out_dir or a file in it is a symbolic link.
    """
    values = {"label": str(label), "key": REST_KEY, "start": float(start), "frequency": float(frequency),
              "phase": [float(p) for p in phase], "amplitude": [float(a) for a in amplitude],
              "bound": None if bound is None else float(bound), "hull": float(COLLISION_DIAMETER)}
    drive_program.parse_data(values)
    out_dir = output_directory(Path(out_dir))
    data = atomic_write(out_dir / DATA_FILE, json.dumps(values, indent=1, allow_nan=False) + "\n")
    return atomic_write(out_dir / PROGRAM_FILE, program_source()), data


def write_driven_scene(robot: Robot, physics: Physics, out_dir: str | Path, rest: tuple[float, np.ndarray, np.ndarray],
                       label: str, name: str | None = None) -> DrivenFiles:
    """Writes a robot at its rest sizes with write_scene (keyframe REST_KEY at ``rest``) and, beside it,
    ``drive.py`` and ``drive.json`` (write_drive_program), which drive it with the robot's phases at the physics'
    frequency.

    Args:
      robot: the robot, e.g. a champion's.
      physics: its physics.
      out_dir: folder for ``<name>.xml``, ``scene.xml``, ``drive.py`` and ``drive.json`` (created).
      rest: (time s, (3 n_voxels,) qpos m, qvel m/s) of the grown body, e.g. mjshift's state when the drive
        starts.
      label: what drive.json says the program drives.
      name: the robot file's stem; defaults to the structure's name.
    """
    structure = robot.structure
    files: SceneFiles = write_scene(structure, physics, out_dir, robot, rest, name)
    voxels = driven_voxels(structure, physics)
    # mjshift.simulate.mujoco compiles build_spec at nominal sizes and rewrites the sphere radii every step, and
    # their bounds only with floor_bounds (else they keep the nominal sphere's)
    bound = None if physics.mujoco.floor_bounds else 0.5 * physics.voxel_size
    amplitude = drive_amplitudes(structure, physics, robot)[voxels]
    program, data = write_drive_program(out_dir, robot.phase[voxels], amplitude, physics.actuation.frequency, rest[0],
                                        label, bound=bound)
    return DrivenFiles(files.robot, files.scene, program, data)

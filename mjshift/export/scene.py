"""A body as MuJoCo scenes in MuJoCo Menagerie's layout: ``<name>.xml`` (the robot) and ``scene.xml`` (floor, light,
camera, contacts), optionally with the keyframe REST_KEY; and the paper's ten bodies as ``models/``.

The physics is :func:`mjshift.mjcf.build_spec`'s, with :func:`mjshift.mjcf.add_voxel_drives` and
:func:`mjshift.mjcf.add_view`; this module only adds the keyframe, splits the MJCF in two and writes the files.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
import xml.etree.ElementTree as ET

import numpy as np

from mjshift.mjcf import FLOOR, add_view, add_voxel_drives, build_spec, voxel_drive_name
from mjshift.physics import Physics
from mjshift.records.atomic import atomic_write, output_directory
from mjshift.robot import Robot
from mjshift.structure import DAMAGES, QUADRUPED, Structure

REST_KEY = "rest"
"""Keyframe of an exported champion: its grown body as mjshift has it when the drive starts."""
SCENE_FILE = "scene.xml"
"""The scene's file name in its folder (mjshift.export.drive_program opens the one beside it)."""


@dataclass(frozen=True)
class SceneFiles:
    """An exported body: ``robot`` (``<name>.xml``: bodies, joints, tendons, actuators) and ``scene``
    (``scene.xml``: includes the robot, adds floor, light, camera and the floor contacts)."""

    robot: Path
    scene: Path


def is_scene_name(name: str) -> bool:
    """Whether ``name`` can name an exported robot file and model: 1-64 ASCII letters, digits and underscores
    (it becomes ``<name>.xml`` and appears in XML comments, which cannot escape anything)."""
    return 0 < len(name) <= 64 and name.isascii() and name.replace("_", "").isalnum()


SCENE_PARTS = {"statistic", "visual", "asset", "contact"}
"""Top-level MJCF sections that go to scene.xml; worldbody's light, floor and camera go there too."""


def write_scene(structure: Structure, physics: Physics, out_dir: str | Path, robot: Robot | None = None,
                rest: tuple[float, np.ndarray, np.ndarray] | None = None, name: str | None = None) -> SceneFiles:
    """Writes a body in MuJoCo Menagerie's layout: ``out_dir/<name>.xml`` and ``out_dir/scene.xml``.

    The physics is ``build_spec``'s, with voxel drives (``add_voxel_drives``) and a tracking camera
    (``add_view``); a voxel's sphere collides only through the scene's explicit floor pairs, so the robot alone
    falls through anything.

    Args:
      structure, physics, robot: as for build_spec (robot: its rest sizes; phases are not in the files).
      out_dir: folder for the two files (created).
      rest: optional (time s, (3 n_voxels,) qpos m, (3 n_voxels,) qvel m/s): the keyframe REST_KEY.
      name: the robot file's stem and model name (``is_scene_name``); defaults to structure.name.

    Raises:
      ValueError: for a name that ``is_scene_name`` refuses.
      FileRefused: if out_dir or a file in it is a symbolic link.
    """
    name = name or structure.name
    if not is_scene_name(name):
        raise ValueError(f"cannot name an exported robot {name!r}: use 1-64 ASCII letters, digits and underscores")
    out_dir = Path(out_dir)
    spec = build_spec(structure, physics, robot)
    add_voxel_drives(spec, structure, physics, robot)
    add_view(spec, structure, physics)
    spec.modelname = name
    if rest is not None:
        time, qpos, qvel = rest
        spec.add_key(name=REST_KEY, time=float(time), qpos=[float(q) for q in qpos], qvel=[float(v) for v in qvel])
    spec.compile()  # fails here, not in the user's viewer, if anything is inconsistent
    body = ET.fromstring(spec.to_xml())
    scene = ET.Element("mujoco", model=f"{name} scene")
    scene.append(ET.Comment(f" {name} on a floor; the robot is in {name}.xml. Written by mjshift export-mjcf. "))
    ET.SubElement(scene, "include", file=f"{name}.xml")
    moved = {part.tag: part for part in body if part.tag in SCENE_PARTS}
    for part in moved.values():
        body.remove(part)
    world = ET.Element("worldbody")
    robot_world = body.find("worldbody")
    for item in list(robot_world):
        if item.tag in ("light", "camera") or item.get("name") == FLOOR:
            robot_world.remove(item)
            world.append(item)
    moved["worldbody"] = world
    scene.extend(moved[tag] for tag in ("statistic", "visual", "asset", "worldbody", "contact") if tag in moved)
    body.insert(0, ET.Comment(f" {name}: one actuator per voxel, {voxel_drive_name(0)} etc., control -1..1 shrinks "
                              "or grows the voxel by the paper's drive amplitude. Written by mjshift export-mjcf. "))
    output_directory(out_dir)
    files = SceneFiles(out_dir / f"{name}.xml", out_dir / SCENE_FILE)
    for root, path in ((body, files.robot), (scene, files.scene)):
        ET.indent(root, space="  ")
        atomic_write(path, ET.tostring(root, encoding="unicode") + "\n")
    return files


def write_paper_models(out_dir: str | Path, physics: Physics) -> list[Path]:
    """Writes the intact quadruped and the nine damaged bodies, at nominal sizes, with write_scene.

    Layout: ``out_dir/<body>/<body>.xml`` and ``out_dir/<body>/scene.xml``, body ``quadruped`` or a damage
    scenario of ``mjshift.structure.DAMAGES``.
    """
    out_dir = Path(out_dir)
    paths = []
    for name, structure in {"quadruped": QUADRUPED, **DAMAGES}.items():
        files = write_scene(structure, physics, out_dir / name, name=name)
        paths += [files.robot, files.scene]
    return paths

"""A campaign's champion as a driven MuJoCo scene (``mjshift export-mjcf CHAMPION``): its body at its rest sizes,
started from mjshift's own state when the drive starts, with drive.py and drive.json (mjshift.export.driven)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mjshift.export.driven import DrivenFiles, write_driven_scene
from mjshift.export.output import ExportError
from mjshift.export.scene import is_scene_name
from mjshift.physics import Physics
from mjshift.robot import Robot

FALLBACK_NAME = "robot"
"""The robot file's stem when the champion's structure name cannot name a file (is_scene_name)."""


def drive_start_state(robot: Robot, physics: Physics) -> tuple[float, np.ndarray, np.ndarray]:
    """mjshift's own state of a robot when its drive starts (grown, still settling): (t s, (3 n,) qpos m,
    (3 n,) qvel m/s), t being the time whose drive moves the next step (mjshift's scales lag one step).

    Raises:
      ExportError: if the growth diverges.
    """
    from mjshift.fitness import steps_after
    from mjshift.simulate.mujoco import simulate

    dt = physics.mujoco.timestep
    start = steps_after(physics.actuation.start_time, dt)
    (outcome,), trajectory = simulate([robot], physics, nthread=1, record_every=1, duration=(start + 1) * dt)
    if outcome.diverged:
        raise ExportError(f"the robot's growth diverged in MuJoCo ({outcome.reason}); nothing written")
    before, at = trajectory.positions[0, start - 1:start + 1]
    qpos = at - (robot.structure.coords + 0.5) * physics.voxel_size
    qvel = (at - before) / dt  # exact for MuJoCo's Euler integrators, which move qpos by dt x the new qvel
    return (start - 1) * dt, qpos.ravel(), qvel.ravel()


@dataclass(frozen=True)
class ChampionExport:
    """What export_champion wrote: the files, and the label drive.json carries."""

    files: DrivenFiles
    label: str


def export_champion(path: str | Path, out_dir: str | Path) -> ChampionExport:
    """Writes the champion in ``path`` to ``out_dir`` as ``<body>.xml`` (FALLBACK_NAME when its structure's name
    cannot name a file), ``scene.xml`` (keyframe at drive_start_state), ``drive.py`` and ``drive.json``.

    Raises:
      ExportError: if the robot's growth diverges (nothing written).
      ChampionError: for a champion file that cannot be read or is not one (records.champion, one line).
    """
    from mjshift.records.champion import load_champion

    path = Path(path)
    champion = load_champion(path)
    robot, physics = champion.robot(), champion.physics
    structure = robot.structure
    name = structure.name if is_scene_name(structure.name) else FALLBACK_NAME
    label = f"the champion {path} ({structure.name!r}, {structure.n_voxels} voxels, {champion.fitness:.2f} cm)"
    files = write_driven_scene(robot, physics, out_dir, drive_start_state(robot, physics), label, name=name)
    return ChampionExport(files, label)

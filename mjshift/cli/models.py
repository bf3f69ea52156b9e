"""Commands that write files for other tools: export (pressures and .vxa for the inflatable robot) and
export-mjcf (the bodies, or one champion, as MuJoCo scenes)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

from mjshift.cli.options import DefaultsShown
from mjshift.errors import MjshiftError
from mjshift.physics import PRESETS


class ExportError(MjshiftError):
    """An export that cannot be done: an output folder that cannot be created or written, a champion whose
    growth diverges."""


def writable_folder(path: str | Path) -> Path:
    """The output folder ``path``, checked before any work: it is a folder or can be created as one, writably.

    Raises:
      ExportError: naming the path and what is in the way.
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ExportError(f"--out {path} is a file; give a folder")
    existing = path
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise ExportError(f"--out {path}: {existing} is a file, so the folder cannot be created")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ExportError(f"--out {path}: {existing} is not writable")
    return path


def cmd_export(args) -> int:
    from mjshift.export.command import DESIGN_FILES, GROUPED_FILES, cli_export

    out = writable_folder(args.out)
    design = Path(args.vxa)
    replaced = [out / name for name in DESIGN_FILES + GROUPED_FILES]
    if design.exists() and any(path.exists() and os.path.samefile(path, design) for path in replaced):
        raise ExportError(f"--out {out} would replace the design {design} itself; give another output folder")
    return cli_export(args)


def cmd_export_mjcf(args) -> int:
    from mjshift.cli.options import UsageError

    if args.champion is not None and (args.body is not None or args.damage is not None):
        raise UsageError(f"--body and --damage cannot be combined with the champion {args.champion}: its body comes "
                         "from there")
    structure = _body(args)  # a bad body or damage: one line, before the folder is made
    out = writable_folder(args.out)
    if structure is not None:
        from mjshift.mjcf import write_scene

        files = write_scene(structure, PRESETS[args.physics], out / structure.name, name=structure.name)
        print(files.robot)
        print(files.scene)
        return 0
    if args.champion is None:
        from mjshift.mjcf import write_paper_models

        for path in write_paper_models(out, PRESETS[args.physics]):
            print(path)
        return 0
    return _export_champion(Path(args.champion), out)


def _body(args):
    """The body --body names (default the quadruped) cut by --damage, or None when neither is given."""
    from mjshift.structure import apply_damage, load_body

    if args.body is None and args.damage is None:
        return None
    body = load_body(args.body or "quadruped")
    return body if args.damage is None else apply_damage(body, args.damage)


def drive_start_state(robot, physics) -> tuple[float, np.ndarray, np.ndarray]:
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


def _export_champion(path: Path, out: Path) -> int:
    from mjshift.mjcf import is_scene_name, write_driven_scene
    from mjshift.records.champion import load_champion

    champion = load_champion(path)
    robot, physics = champion.robot(), champion.physics
    name = robot.structure.name if is_scene_name(robot.structure.name) else "robot"
    label = (f"the champion {path} ({robot.structure.name!r}, {robot.structure.n_voxels} voxels, "
             f"{champion.fitness:.2f} cm)")
    files, script = write_driven_scene(robot, physics, out, drive_start_state(robot, physics), label, name=name)
    for written in (files.robot, files.scene, script):
        print(written)
    print(f"watch it walk: python3 {script}   (MuJoCo's viewer, driven by its controller)")
    print(f"or drive it by hand: python3 -m mujoco.viewer --mjcf {files.scene}   (Control panel: one slider per "
          "voxel, -1..1)")
    return 0


def add_commands(sub) -> None:
    """Adds export and export-mjcf to the subparsers ``sub``."""
    from mjshift.cli.robots import BODY_HELP, DAMAGE_HELP
    from mjshift.export.command import add_export_arguments

    hardware = sub.add_parser("export", formatter_class=DefaultsShown,
                              help="cross-check a design, then write pressures and .vxa files for the inflatable "
                                   "robot and for Voxelyze")
    add_export_arguments(hardware)
    hardware.set_defaults(func=cmd_export)

    export = sub.add_parser("export-mjcf", formatter_class=DefaultsShown,
                            help="write the quadruped and the nine damaged bodies, or one champion, as MuJoCo scenes",
                            description="Without CHAMPION: OUT/<body>/<body>.xml and OUT/<body>/scene.xml for the "
                                        "quadruped and the nine damaged bodies (models/README.md), or for --body "
                                        "(cut by --damage). With CHAMPION: "
                                        "OUT/<body>.xml, OUT/scene.xml and OUT/drive.py, which drives it in MuJoCo's "
                                        "viewer.")
    export.add_argument("champion", nargs="?", metavar="CHAMPION",
                        help="a campaign's champion.npz to export with its rest sizes, rest shape and controller "
                             "(default: the paper's bodies at nominal sizes)")
    export.add_argument("--out", required=True, help="output folder (created; files in it are overwritten)")
    export.add_argument("--body", metavar="FILE|NAME", help="instead of the paper's bodies, this one at nominal "
                        "sizes, as OUT/<body>/<body>.xml and OUT/<body>/scene.xml: " + BODY_HELP)
    export.add_argument("--damage", metavar="NAME|FILE|BOX", help="cut --body (default the quadruped) first, and "
                        "name the files after the damage: " + DAMAGE_HELP)
    export.add_argument("--physics", default="pretrain", choices=list(PRESETS),
                        help="physics preset of the paper's bodies (a champion has its own)")
    export.set_defaults(func=cmd_export_mjcf)

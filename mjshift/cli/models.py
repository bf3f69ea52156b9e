"""Commands that write files for other tools: export (pressures and .vxa for the inflatable robot) and
export-mjcf (the bodies, or one champion, as MuJoCo scenes). The work is mjshift.export's; this module parses and
prints."""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path
import sys
import time
from typing import Callable

from mjshift.cli.options import DefaultsShown
from mjshift.physics import PRESETS


def add_export_arguments(parser: argparse.ArgumentParser) -> None:
    """The arguments of ``mjshift export``."""
    from mjshift.export.inlets import PUNCTURED_SIZES
    from mjshift.export.pressure import MEMBRANES
    from mjshift.export.transfer import DEFAULT_THRESHOLD

    parser.add_argument("vxa", metavar="DESIGN",
                        help="the design: a .vxa file (robot and physics) or a campaign's champion.npz")
    parser.add_argument("--out", required=True, help="folder for the exported files")
    parser.add_argument("--membrane", default="purple", choices=list(MEMBRANES),
                        help="physical voxel wall: the paper's blue (one layer) or purple (two layers) robot")
    parser.add_argument("--max-pressure", type=float, help="maximum operating pressure, kPa (default: 20)")
    parser.add_argument("--inlets", type=int, default=1, help="air lines of the grouped version (0: no grouping)")
    parser.add_argument("--inlet-count", type=int,
                        help="instead: put this many largest voxels on one inlet (the paper used 44)")
    parser.add_argument("--punctured", default="nominal", choices=list(PUNCTURED_SIZES),
                        help="rest size, in the grouped design, of the voxels on no inlet (punctured: open to the "
                             "air): nominal 1 cm (atmospheric, what a punctured voxel does), or deflated: keep "
                             "designed sizes below 1 cm (to deflate, the paper's stand-in for contraction)")
    parser.add_argument("--threshold", type=float, default=DEFAULT_THRESHOLD,
                        help="refuse export below this beam/MuJoCo displacement ratio")
    parser.add_argument("--force", action="store_true", help="export even if the cross-check fails")
    parser.add_argument("--duration", type=float, help="simulated time, s (default: the file's StopConditionValue)")
    parser.add_argument("--nthread", type=int, default=0, help="MuJoCo threads (0: all CPUs)")


def stage_printer(stream=None) -> Callable[[str], None]:
    """A progress callback for export_design: prints "export [  12.3 s]: stage" lines (time since creation) to
    stream, by default stderr, at once."""
    started = time.perf_counter()

    def report(stage: str) -> None:
        print(f"export [{time.perf_counter() - started:6.1f} s]: {stage}", file=stream or sys.stderr, flush=True)

    return report


def cli_export(args: argparse.Namespace) -> int:
    """Runs export_design on the robot in args.vxa; prints the report. Returns 0, or 2 if export was refused."""
    from mjshift.export.command import export_design, load_design
    from mjshift.export.pressure import MEMBRANES
    from mjshift.export.transfer import TransferRefused

    robot, physics = load_design(args.vxa)
    physics = physics if args.duration is None else replace(physics, duration=args.duration)
    membrane = MEMBRANES[args.membrane]
    if args.max_pressure is not None:
        membrane = replace(membrane, max_pressure=args.max_pressure * 1e3)
    try:
        report = export_design(robot, physics, args.out, membrane=membrane, n_inlets=args.inlets,
                               inlet_count=args.inlet_count, punctured=args.punctured, threshold=args.threshold,
                               force=args.force, nthread=args.nthread, progress=stage_printer())
    except TransferRefused as refusal:
        print(refusal, file=sys.stderr)
        return 2
    print(report.summary())
    return 0


def cmd_export(args) -> int:
    from mjshift.export.command import design_output_folder

    design_output_folder(args.vxa, args.out)
    return cli_export(args)


def cmd_export_mjcf(args) -> int:
    from mjshift.cli.options import UsageError
    from mjshift.export.output import writable_folder

    if args.champion is not None and (args.body is not None or args.damage is not None):
        raise UsageError(f"--body and --damage cannot be combined with the champion {args.champion}: its body comes "
                         "from there")
    structure = _body(args)  # a bad body or damage: one line, before the folder is made
    out = writable_folder(args.out)
    if structure is not None:
        from mjshift.export.scene import write_scene

        files = write_scene(structure, PRESETS[args.physics], out / structure.name, name=structure.name)
        print(files.robot)
        print(files.scene)
        return 0
    if args.champion is None:
        from mjshift.export.scene import write_paper_models

        for path in write_paper_models(out, PRESETS[args.physics]):
            print(path)
        return 0
    from mjshift.export.champion import export_champion

    files = export_champion(Path(args.champion), out).files
    for written in (files.robot, files.scene, files.program, files.data):
        print(written)
    print(f"watch it walk: python3 {files.program}   (MuJoCo's viewer, driven by its controller)")
    print(f"or drive it by hand: python3 -m mujoco.viewer --mjcf {files.scene}   (Control panel: one slider per "
          "voxel, -1..1)")
    return 0


def _body(args):
    """The body --body names (default the quadruped) cut by --damage, or None when neither is given."""
    from mjshift.structure import apply_damage, load_body

    if args.body is None and args.damage is None:
        return None
    body = load_body(args.body or "quadruped")
    return body if args.damage is None else apply_damage(body, args.damage)


def add_commands(sub) -> None:
    """Adds export and export-mjcf to the subparsers ``sub``."""
    from mjshift.cli.robots import BODY_HELP, DAMAGE_HELP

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
                                        "OUT/<body>.xml, OUT/scene.xml, OUT/drive.py, which drives it in MuJoCo's "
                                        "viewer, and OUT/drive.json, the values it drives with.")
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

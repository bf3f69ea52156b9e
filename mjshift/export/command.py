"""The export pipeline behind ``mjshift export``: cross-check, group onto air lines, compute pressures, write files.

:func:`export_design` is the library call, :func:`load_design` reads its input and :func:`design_output_folder`
checks its output folder; the command line itself (arguments, printed report) is ``mjshift.cli.models``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
import os
from typing import Callable

from mjshift.export.inlets import GroupingCost, InletGrouping, cluster_inlets, grouping_costs, largest_on_one_inlet
from mjshift.export.output import ExportError, writable_folder
from mjshift.export.pressure import PURPLE, Membrane, PressurePlan, action_legend, plan_pressures, write_csv, write_json
from mjshift.export.transfer import DEFAULT_THRESHOLD, TransferCheck, require_transfer, transfer_check
from mjshift.export.vxa import read_vxa, write_vxa
from mjshift.physics import Physics
from mjshift.robot import Robot


DESIGN_FILES = ("design.vxa", "design_pressures.csv", "design_pressures.json")
"""The files export_design writes for the design, in its output folder."""
GROUPED_FILES = ("grouped.vxa", "grouped_pressures.csv", "grouped_pressures.json")
"""The files export_design writes for the grouped design."""


@dataclass(frozen=True)
class ExportReport:
    """Everything export_design computed and wrote.

    Attributes:
      check: the pre-export cross-check (beam model vs MuJoCo).
      plan: pressures of the design as simulated, one air line per inflated voxel.
      grouping: the design simplified to few air lines (None when n_inlets is 0).
      grouped_plan: pressures of the grouped design (None without grouping).
      cost: MuJoCo displacement of the design and of the grouped design (None without grouping).
      files: the files written, in order.
    """

    check: TransferCheck
    plan: PressurePlan
    grouping: InletGrouping | None
    grouped_plan: PressurePlan | None
    cost: GroupingCost | None
    files: tuple[Path, ...]

    def summary(self) -> str:
        """The cross-check, the voxels of each build action (inflate / atmospheric / deflate) in the design and the
        grouped design, what those actions mean, the cost of grouping and the files written."""
        lines = [self.check.summary(), "design: " + self.plan.summary()]
        if self.grouping is not None:
            lines += ["grouped: " + self.grouping.summary(), "grouped: " + self.grouped_plan.summary(),
                      "cost of grouping: " + self.cost.summary()]
        lines.append("actions: " + action_legend(self.plan.voxel_size))
        return "\n".join(lines + [f"written {path}" for path in self.files])


def export_design(robot: Robot, physics: Physics, out_dir: str | Path, membrane: Membrane = PURPLE,
                  n_inlets: int = 1, inlet_count: int | None = None, punctured: str = "nominal",
                  threshold: float = DEFAULT_THRESHOLD, force: bool = False, nthread: int = 0,
                  progress: Callable[[str], None] | None = None) -> ExportReport:
    """Cross-checks a design, then writes its pressures and .vxa files, and those of its grouped version.

    Files in out_dir: design.vxa, design_pressures.csv / .json and, with grouping, grouped.vxa,
    grouped_pressures.csv / .json.

    Args:
      robot: the design.
      physics: the physics it was evolved with (both engines and the .vxa files use it).
      out_dir: folder for the files (created).
      membrane: the physical voxel wall (pressure.MEMBRANES).
      n_inlets: air lines for the grouped version by k-means of rest sizes (inlets.cluster_inlets); 0: no grouping.
      inlet_count: if given, group instead by the paper's rule: this many largest voxels on one inlet.
      punctured: rest size of the punctured voxels (on no inlet) in the grouped version, one of
        inlets.PUNCTURED_SIZES: "nominal" (all atmospheric) or "deflated" (those designed below nominal kept so,
        to deflate).
      threshold: the smallest beam / MuJoCo displacement ratio that may be exported.
      force: export even if the cross-check fails (the report still says it failed).
      nthread: MuJoCo threads (0: all CPUs).
      progress: called with a line naming each stage as it starts (e.g. print); None: quiet.

    Raises:
      TransferRefused: if the cross-check fails and force is not set; nothing is written then.
      ValueError: for a bad grouping request (see inlets).
    """
    if n_inlets < 0:
        raise ValueError(f"n_inlets must be >= 0 (0: no grouping), got {n_inlets}")
    progress = progress or (lambda stage: None)
    progress(f"cross-check: {physics.duration:g} s in MuJoCo and in the reference beam model (the slow step)")
    check = transfer_check(robot, physics, threshold=threshold, nthread=nthread)
    require_transfer(check, force=force)
    out = Path(out_dir)
    progress(f"pressures and .vxa of the design in {out}")
    plan = plan_pressures(robot, membrane, voxel_size=physics.voxel_size)
    vxa_path, csv_path, json_path = (out / name for name in DESIGN_FILES)
    files = [write_vxa(robot, physics, vxa_path), write_csv(plan, csv_path), write_json(plan, json_path)]
    grouping = grouped_plan = cost = None
    if inlet_count is not None:
        grouping = largest_on_one_inlet(robot, inlet_count, voxel_size=physics.voxel_size, punctured=punctured)
    elif n_inlets > 0:
        grouping = cluster_inlets(robot, n_inlets, voxel_size=physics.voxel_size, punctured=punctured)
    if grouping is not None:
        progress(f"grouped onto {grouping.n_inlets} inlet(s): simulating it in MuJoCo, then its pressures and .vxa")
        (cost,) = grouping_costs([grouping], physics, nthread=nthread)
        grouped_plan = plan_pressures(grouping.robot, membrane, inlet=grouping.inlet, voxel_size=physics.voxel_size)
        vxa_path, csv_path, json_path = (out / name for name in GROUPED_FILES)
        files += [write_vxa(grouping.robot, physics, vxa_path), write_csv(grouped_plan, csv_path),
                  write_json(grouped_plan, json_path)]
    progress("done")
    return ExportReport(check, plan, grouping, grouped_plan, cost, tuple(files))


def load_design(path: str | Path, report=print) -> tuple[Robot, Physics]:
    """The robot and physics in a .vxa file, or in a campaign's champion.npz (with the physics its run recorded;
    a champion file too old to record it gets its physics preset, and ``report`` is told so)."""
    path = Path(path)
    if path.suffix == ".npz":
        from mjshift.records.champion import load_champion

        champion = load_champion(path)
        if not champion.exact_physics:
            report(f"note: {path} predates champions that record their physics; using the preset "
                   f"{champion.metadata['physics']!r} as mjshift 0.1 had it, on its MuJoCo settings 'soft_floor' (a campaign "
                   "variant of it, e.g. a shorter duration, is not recorded in this file)")
        return champion.robot(), champion.physics
    design = read_vxa(path)
    return design.robot, design.physics


def design_output_folder(design: str | Path, out_dir: str | Path) -> Path:
    """The output folder of export_design for the design file ``design``, checked before any work: a writable
    folder (output.writable_folder) in which no file export_design writes is the design itself.

    Raises:
      ExportError: naming the folder and what is wrong.
    """
    out = writable_folder(out_dir)
    design = Path(design)
    replaced = [out / name for name in DESIGN_FILES + GROUPED_FILES]
    if design.exists() and any(path.exists() and os.path.samefile(path, design) for path in replaced):
        raise ExportError(f"--out {out} would replace the design {design} itself; give another output folder")
    return out


_MOVED_TO_CLI = ("add_export_arguments", "cli_export", "stage_printer")


def __getattr__(name: str):
    """Deprecated: the command line of ``mjshift export`` (add_export_arguments, cli_export, stage_printer) lives
    in :mod:`mjshift.cli.models`; these names are re-exported from there when first asked for."""
    if name in _MOVED_TO_CLI:
        from mjshift.cli import models

        return getattr(models, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

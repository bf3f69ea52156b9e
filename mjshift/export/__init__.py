"""Export to hardware and to other simulators: resting pressures, air-inlet grouping, pre-export cross-check, .vxa,
MuJoCo scenes (scene: bodies and the paper's models; driven and champion: a robot with the program that drives it).
"""

from mjshift.export.champion import ChampionExport, drive_start_state, export_champion
from mjshift.export.driven import DrivenFiles, write_drive_program, write_driven_scene
from mjshift.export.inlets import (GroupingCost, InletGrouping, cluster_inlets, grouping_costs, kmeans_1d,
                                   largest_on_one_inlet)
from mjshift.export.output import ExportError, writable_folder
from mjshift.export.pressure import BLUE, MEMBRANES, PURPLE, Membrane, PressurePlan, plan_pressures, vessel_pressure
from mjshift.export.scene import SceneFiles, write_paper_models, write_scene
from mjshift.export.transfer import DEFAULT_THRESHOLD, TransferCheck, TransferRefused, require_transfer, transfer_check
from mjshift.export.vxa import VxaDesign, VxaError, parse_vxa, read_vxa, vxa_text, write_vxa

__all__ = [
    "BLUE", "ChampionExport", "DEFAULT_THRESHOLD", "DrivenFiles", "ExportError", "GroupingCost", "InletGrouping",
    "MEMBRANES", "Membrane", "PURPLE", "PressurePlan", "SceneFiles", "TransferCheck", "TransferRefused", "VxaDesign",
    "VxaError", "cluster_inlets", "drive_start_state", "export_champion", "grouping_costs", "kmeans_1d",
    "largest_on_one_inlet", "parse_vxa", "plan_pressures", "read_vxa", "require_transfer", "transfer_check",
    "vessel_pressure", "vxa_text", "writable_folder", "write_drive_program", "write_driven_scene",
    "write_paper_models", "write_scene", "write_vxa",
]

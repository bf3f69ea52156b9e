"""Export to hardware and to other simulators: resting pressures, air-inlet grouping, pre-export cross-check, .vxa,
MuJoCo scenes (scene: bodies and the paper's models; driven and champion: a robot with the program that drives it).

The names below are imported from their modules when first asked for, so that reading a .vxa file
(``mjshift.export.vxa``) does not load the simulation engines that grouping and the cross-check need.
"""

from importlib import import_module

_MODULES = {
    "champion": ["ChampionExport", "drive_start_state", "export_champion"],
    "driven": ["DrivenFiles", "write_drive_program", "write_driven_scene"],
    "inlets": ["GroupingCost", "InletGrouping", "cluster_inlets", "grouping_costs", "kmeans_1d",
               "largest_on_one_inlet"],
    "output": ["ExportError", "writable_folder"],
    "pressure": ["BLUE", "MEMBRANES", "PURPLE", "Membrane", "PressurePlan", "plan_pressures", "vessel_pressure"],
    "scene": ["SceneFiles", "write_paper_models", "write_scene"],
    "transfer": ["DEFAULT_THRESHOLD", "TransferCheck", "TransferRefused", "require_transfer", "transfer_check"],
    "vxa": ["VxaDesign", "VxaError", "parse_vxa", "read_vxa", "vxa_text", "write_vxa"],
}
_HOME = {name: module for module, names in _MODULES.items() for name in names}

__all__ = sorted(_HOME)


def __getattr__(name: str):
    """mjshift.export.NAME for a name of __all__: the object from its module (_MODULES)."""
    if name in _HOME:
        return getattr(import_module(f"mjshift.export.{_HOME[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))

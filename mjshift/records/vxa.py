"""Deprecated: the .vxa format lives in :mod:`mjshift.export.vxa`; this re-export keeps old imports working."""

from mjshift.export.vxa import (CTE, MAX_CELLS, ROBOT_MATERIAL, TEMP_BASE, VOXELYZE_MAX_SCALE, VxaDesign, VxaError,
                                parse_vxa, py2_str, read_vxa, read_vxa_cells, vxa_text, write_vxa)

__all__ = ["CTE", "MAX_CELLS", "ROBOT_MATERIAL", "TEMP_BASE", "VOXELYZE_MAX_SCALE", "VxaDesign", "VxaError",
           "parse_vxa", "py2_str", "read_vxa", "read_vxa_cells", "vxa_text", "write_vxa"]

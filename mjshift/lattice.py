"""Deprecated module: the spring network is :mod:`mjshift.structure.springs`; these old names keep working."""

from mjshift.structure.springs import (
    AXIAL,
    BODY_DIAGONAL,
    BRACINGS,
    COLLISION_DIAMETER,
    FACE_DIAGONAL,
    Springs,
    self_collision_pairs,
    springs,
)

__all__ = ["AXIAL", "BODY_DIAGONAL", "BRACINGS", "COLLISION_DIAMETER", "FACE_DIAGONAL", "Springs",
           "self_collision_pairs", "springs"]

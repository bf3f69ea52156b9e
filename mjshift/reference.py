"""The original simulator's measured displacements (mjshift/data/voxelyze_reference.json) as runnable cases.

The file holds eleven cases measured with the original Voxelyze binary of the paper's code (its description
says how); it ships with the package so that every checkout and installation checks against them. Each case
becomes a Robot and a Physics: the same body, phases, rest sizes, MinTempFact and timestep (DtFrac x the stable
step, for either engine) that the original binary was run with.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import json
from pathlib import Path

import numpy as np

from mjshift.physics import PRETRAIN, Physics
from mjshift.robot import Robot
from mjshift.structure import QUADRUPED, damage
from mjshift.units import CM

DEFAULT_PATH = Path(__file__).resolve().parent / "data" / "voxelyze_reference.json"
"""The reference cases shipped with the package."""


@dataclass(frozen=True)
class ReferenceCase:
    """One measured case of the original simulator."""

    name: str  # e.g. "quadruped, phases x/6, DtFrac 0.9"
    robot: Robot
    physics: Physics  # beam.dt_frac and mujoco.timestep both set to the case's DtFrac
    displacement: float  # normAbsoluteDisplacement, cm


def _phase(pattern: str, coords: np.ndarray) -> np.ndarray:
    patterns = {"zeros": np.zeros(len(coords)), "x/6": coords[:, 0] / 6.0, "y/6": coords[:, 1] / 6.0}
    if pattern not in patterns:
        raise ValueError(f"unknown reference phase pattern {pattern!r}")
    return patterns[pattern]


def _rest_size(description: str | None, coords: np.ndarray) -> np.ndarray:
    if description is None:
        return np.full(len(coords), CM)
    if description.startswith("top layer (z=4) s=1.0"):
        return np.where(coords[:, 2] == 4, 2.0 * CM, CM)
    raise ValueError(f"unknown reference init_size {description!r}")


def load_reference(path: str | Path = DEFAULT_PATH) -> list[ReferenceCase]:
    """The cases of the reference file, in file order."""
    data = json.loads(Path(path).read_text())
    cases = []
    for entry in data["cases"]:
        structure = QUADRUPED if entry["robot"] == "quadruped" else damage(entry["robot"])
        robot = Robot(structure, _rest_size(entry.get("init_size"), structure.coords),
                      _phase(entry["phase"], structure.coords))
        physics = replace(PRETRAIN, beam=replace(PRETRAIN.beam, dt_frac=entry["dt_frac"]),
                          actuation=replace(PRETRAIN.actuation, min_scale=entry.get("min_temp_fact", 0.1)))
        physics = replace(physics, mujoco=replace(physics.mujoco, timestep=physics.beam_timestep))
        grown = ", top layer 2 cm" if "init_size" in entry else ""
        name = f"{entry['robot']}{grown}, phases {entry['phase']}, DtFrac {entry['dt_frac']}"
        cases.append(ReferenceCase(name, robot, physics, entry["normAbsoluteDisplacement"]))
    return cases

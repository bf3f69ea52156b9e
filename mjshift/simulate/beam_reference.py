"""Displacements measured with the original Voxelyze binary, as runnable cases for the beam model.

The values are those of /work/shared/voxelyze-reference.json (reference-spec section 11): the paper's physics,
4.4 s with 0.4 s init, normAbsoluteDisplacement = |CM(end) - CM(first state after 0.4 s)| / 1 cm.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from mjshift.physics import PRETRAIN, Physics
from mjshift.robot import Robot
from mjshift.structure import QUADRUPED, Structure, damage
from mjshift.units import CM

MOVING = 1.0
"""cm: cases whose reference displacement exceeds this are walking gaits; the others barely move."""


@dataclass(frozen=True)
class ReferenceCase:
    """One measured run of the original simulator.

    Attributes:
      body: "quadruped" or a damage scenario name ("all_legs").
      phase: "zeros", "x/6" or "y/6": phi = cell index / 6 along that axis, cycles.
      dt_frac: DtFrac of the run.
      displacement: the original's normAbsoluteDisplacement, cm.
      grown_top: the top layer (z = 4) rests at 2 cm (InitialVoxelSize 1, GrowthAmplitude 1, MinTempFact 0.25).
    """

    body: str
    phase: str
    dt_frac: float
    displacement: float
    grown_top: bool = False

    @property
    def structure(self) -> Structure:
        return QUADRUPED if self.body == "quadruped" else damage(self.body)

    @property
    def label(self) -> str:
        top = ", top 2 cm" if self.grown_top else ""
        return f"{self.body} phi={self.phase}{top} DtFrac {self.dt_frac}"

    def robot(self) -> Robot:
        """The robot of this case."""
        cells = self.structure.coords
        phase = np.zeros(len(cells)) if self.phase == "zeros" else cells[:, "xyz".index(self.phase[0])] / 6.0
        rest = np.where(cells[:, 2] == 4, 2.0 * CM, CM) if self.grown_top else None
        return Robot(self.structure, rest_size=rest, phase=phase, label=self.label)

    def physics(self) -> Physics:
        """The physics of this case: PRETRAIN at this DtFrac (MinTempFact 0.25 for the grown slab)."""
        physics = replace(PRETRAIN, beam=replace(PRETRAIN.beam, dt_frac=self.dt_frac))
        if self.grown_top:
            physics = replace(physics, actuation=replace(physics.actuation, min_scale=0.25))
        return physics


VOXELYZE_REFERENCE = (
    ReferenceCase("quadruped", "zeros", 0.9, 0.0931721),
    ReferenceCase("quadruped", "zeros", 0.3, 0.100849),
    ReferenceCase("quadruped", "x/6", 0.9, 4.8659),
    ReferenceCase("quadruped", "x/6", 0.3, 3.38777),
    ReferenceCase("quadruped", "y/6", 0.9, 4.8659),
    ReferenceCase("all_legs", "zeros", 0.9, 0.0458),
    ReferenceCase("all_legs", "x/6", 0.9, 7.991),
    ReferenceCase("all_legs", "x/6", 0.3, 8.055),
    ReferenceCase("all_legs", "zeros", 0.9, 0.0308, grown_top=True),
    ReferenceCase("all_legs", "x/6", 0.9, 0.1715, grown_top=True),
    ReferenceCase("all_legs", "x/6", 0.3, 0.1256, grown_top=True),
)
"""The measured cases, in the order of voxelyze-reference.json."""

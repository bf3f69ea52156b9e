"""How far bodies settle under their own weight, in the reference beam model and in MuJoCo lattice variants.

    python experiments/static_stance.py
    python experiments/static_stance.py --variants default default:axial_stiffness=0.6 default:diagonal_stiffness=0.35

A static check of the lattice's stiffness, independent of any gait: the quadruped and the legless body (1 cm
voxels, no drive) stand on the floor for --duration seconds, and each engine's settled shape is measured:

* leg compression: rest height of a leg (1 cm per layer) minus the height from the bottom layer to the legs' top
  layer, mm (quadruped; axial compression of a 2 x 2 column under the torso's weight);
* torso compression: the same over the torso's layers, mm (quadruped) or over the whole body (legless);
* sag: corner minus centre height of the top layer, mm (quadruped: the torso bends between its four legs);
* spread: growth of the bottom layer's x extent, mm (Voxelyze's beams do not couple the axes, its volume effects
  being off; a lattice of central springs with face diagonals spreads as it is compressed).

The reference is the beam model at the paper's physics; no lattice choice changes it.
"""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np

from mjshift.errors import ConfigurationError
from mjshift.physics import MUJOCO_PRESETS, PRETRAIN, Physics
from mjshift.settings import mujoco_variant
from mjshift.robot import Robot
from mjshift.simulate import beam, mujoco
from mjshift.structure import QUADRUPED, Structure, damage

MEASURES = ("leg compression", "torso compression", "sag", "spread")


def settled(structure: Structure, physics: Physics, engine) -> np.ndarray:
    """(n_voxels, 3) voxel positions, m, at the end of a run with 1 cm voxels and no drive."""
    n = structure.n_voxels
    robot = Robot(structure, np.full(n, physics.voxel_size), np.zeros(n))
    if engine is beam:
        return beam.simulate([robot], physics, record_every=1000).positions[0][-1]
    (_,), record = mujoco.simulate([robot], physics, nthread=1, record_every=1000)
    return record.positions[0][-1]


def shape_measures(structure: Structure, positions: np.ndarray, voxel_size: float) -> dict[str, float]:
    """The measures of MEASURES (mm; NaN where the body has no legs) of a settled body."""
    cells, z = structure.coords, positions[:, 2] * 1e3
    layer = cells[:, 2]
    size_mm = voxel_size * 1e3

    def height(low: int, high: int) -> float:  # rest minus settled distance between two layers' mean heights
        return (high - low) * size_mm - (z[layer == high].mean() - z[layer == low].mean())

    counts = np.bincount(layer)
    torso = int(np.argmax(counts == counts.max()))  # the lowest of the widest layers
    top = layer.max()
    on_top = layer == top
    x, y = cells[:, 0], cells[:, 1]
    middle_x, middle_y = (x.min() + x.max()) / 2, (y.min() + y.max()) / 2
    centre = on_top & (np.abs(x - middle_x) < 1) & (np.abs(y - middle_y) < 1)
    corner = on_top & np.isin(x, [x.min(), x.max()]) & np.isin(y, [y.min(), y.max()])
    bottom = layer == layer.min()
    extent = np.ptp(positions[bottom, 0]) * 1e3 - np.ptp(cells[bottom, 0]) * size_mm
    has_legs = torso > layer.min()
    return {"leg compression": height(layer.min(), torso - 1) if has_legs else np.nan,
            "torso compression": height(torso, top),
            "sag": z[corner].mean() - z[centre].mean() if has_legs else np.nan,
            "spread": extent}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", nargs="+", default=["default"],
                        help=f"NAME[:field=value,...], NAME one of {', '.join(MUJOCO_PRESETS)}")
    parser.add_argument("--duration", type=float, default=1.0, help="settling time, s")
    args = parser.parse_args()
    try:
        lattices = {variant: mujoco_variant(variant) for variant in args.variants}
    except ConfigurationError as error:
        parser.error(str(error))
    physics = replace(PRETRAIN, duration=args.duration, actuation=replace(PRETRAIN.actuation, amplitude=0.0))
    bodies = {"quadruped": QUADRUPED, "legless": damage("all_legs")}
    print(f"{'body':>10} {'engine':>44} " + " ".join(f"{name + ' mm':>20}" for name in MEASURES))
    for body, structure in bodies.items():
        rows = {"reference": shape_measures(structure, settled(structure, physics, beam), physics.voxel_size)}
        for variant, lattice in lattices.items():
            varied = replace(physics, mujoco=lattice)
            rows[variant] = shape_measures(structure, settled(structure, varied, mujoco), physics.voxel_size)
        for engine, values in rows.items():
            print(f"{body:>10} {engine:>44} " + " ".join(f"{values[name]:20.4f}" for name in MEASURES), flush=True)


if __name__ == "__main__":
    main()

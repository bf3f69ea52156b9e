"""How far the exported scenes (models/<body>/scene.xml) walk in plain MuJoCo, against mjshift's engine.

For the quadruped, the legless body and half a body, driven by the x-wave phi = x / 6 for 2 s after the drive
starts at 0.4 s (pretraining physics), it prints the centre-of-mass displacement:
  engine:            mjshift.simulate.mujoco.evaluate;
  actuators only:    scene.xml stepped with ctrl_i = sin(2 pi (5 t + phi_i)) from 0.4 s (the viewer's sliders);
  + geoms:           also each floor sphere's radius (half the voxel's size), its bounding radius, and the
                     collision hulls (1.5 x the sphere's radius) rewritten every step, as the engine does.
The numbers go into models/README.md.

  python experiments/scene_vs_engine.py
"""

from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np

from mjshift.fitness import displacement
from mjshift.structure.springs import COLLISION_DIAMETER
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate.mujoco import evaluate
from mjshift.structure import QUADRUPED, damage

MODELS = Path(__file__).resolve().parent.parent / "models"
DURATION = 2.4  # s: 2 s of drive


def scene_displacement(body: str, phase_of_cell, geoms: bool) -> float:
    """CM displacement, cm, of models/<body>/scene.xml driven from 0.4 s to DURATION."""
    model = mujoco.MjModel.from_xml_path(str(MODELS / body / "scene.xml"))
    data = mujoco.MjData(model)
    names = [model.actuator(a).name.removesuffix("_size") for a in range(model.nu)]
    spheres = np.array([model.geom(name + "_sphere").id for name in names])
    hulls = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name + "_hull") for name in names])
    bodies = np.array([model.body(name).id for name in names])
    rest = model.geom_size[spheres, 0].copy()
    amplitude = PRETRAIN.actuation.amplitude  # xi = 1 for 1 cm voxels
    phase = np.array([phase_of_cell(model.body_pos[b]) for b in bodies])
    start = None
    while data.time < DURATION - 1e-9:
        on = data.time >= PRETRAIN.actuation.start_time - 1e-9
        if on and start is None:
            start = data.xpos[bodies].mean(axis=0).copy()
        data.ctrl[:] = np.sin(2 * np.pi * (PRETRAIN.actuation.frequency * data.time + phase)) if on else 0.0
        if geoms:
            model.geom_size[spheres, 0] = rest + 0.5 * amplitude * data.ctrl
            model.geom_rbound[spheres] = model.geom_size[spheres, 0]
            if hulls.min() >= 0:
                model.geom_size[hulls, 0] = COLLISION_DIAMETER * model.geom_size[spheres, 0]
                model.geom_rbound[hulls] = model.geom_size[hulls, 0]
        mujoco.mj_step(model, data)
    mujoco.mj_forward(model, data)
    return displacement(start, data.xpos[bodies].mean(axis=0), PRETRAIN.voxel_size)


def main() -> None:
    physics = replace(PRETRAIN, duration=DURATION)
    print("| body | `mjshift.simulate.mujoco.evaluate` | scene.xml, actuators only (the sliders) | "
          "scene.xml, actuators + sphere radii, bounds and hulls |")
    print("|---|---|---|---|")
    for structure in (QUADRUPED, damage("all_legs"), damage("half_body")):
        (outcome,) = evaluate([Robot(structure, phase=structure.coords[:, 0] / 6)], physics, nthread=1)
        cell = lambda pos: np.floor(pos[0] / PRETRAIN.voxel_size) / 6  # noqa: E731  body_pos is the cell's centre
        sliders = scene_displacement(structure.name, cell, geoms=False)
        full = scene_displacement(structure.name, cell, geoms=True)
        print(f"| {structure.name} | {outcome.displacement:.3f} cm | {sliders:.3f} cm "
              f"({sliders / outcome.displacement:.2f}) | {full:.3f} cm ({full / outcome.displacement:.3f}) |")


if __name__ == "__main__":
    main()

"""What oriented voxels would cost per MuJoCo step: a price for beam-like bonds.

    python experiments/oriented_voxel_cost.py
    python experiments/oriented_voxel_cost.py --steps 1000 --repeats 5 --offsets 0.5 0.25

The default lattice joins point particles (three slide joints each) by central tendon springs. Central springs with
face diagonals resist shear only by coupling compression along one axis to expansion along the others (a Poisson
effect that Voxelyze's beams, Poisson's ratio 0, lack): experiments/static_stance.py measures the lattice 30-40 %
too stiff in compression, and softening it to match breaks agreement on gaits (README's physics section). Bonds that
resist bending as beams do need each voxel to carry an orientation.

This prototype prices that; it is not calibrated and evolves nothing. Each voxel becomes a rigid body with a free
joint (6 degrees of freedom instead of 3, a solid cube's inertia), and each face bond's central spring becomes four
parallel springs between points --offsets voxel edges off the bond's axis on either voxel (together E L axially;
they resist relative rotation as a beam's bending does, but not a transverse shift), damped along their length with
the bond damping; face diagonals, floor and voxel contacts as in the default lattice. For the 140-voxel quadruped
standing at nominal sizes with no drive, it prints each model's CPU time per step (the calling thread's, median of
interleaved repeats after --settle steps, as benchmarks/step_cost.py measures it), whether it stood, and its leg
compression (the reference beam model's is 0.761 mm: experiments/results/static_stance.txt).
"""

from __future__ import annotations

import argparse
import statistics
import time

import mujoco
import numpy as np

from mjshift.lattice import AXIAL, springs
from mjshift.mjcf import build_spec, spring_stiffness, voxel_body_name
from mjshift.physics import PRETRAIN, Physics
from mjshift.structure import QUADRUPED, Structure

CORNERS = ((1, 1), (1, -1), (-1, 1), (-1, -1))


def oriented_spec(structure: Structure, physics: Physics, offset: float) -> mujoco.MjSpec:
    """The default lattice's spec with free-jointed voxels and four off-axis springs per face bond, each ``offset``
    voxel edges from the bond's axis along both transverse axes."""
    spec = build_spec(structure, physics)
    L = physics.voxel_size
    lattice = springs(structure, physics.mujoco.bracing, physics.mujoco.body_diagonals)
    for tendon in list(spec.tendons):  # the central axial springs, and the relative dampers on the slide joints
        axial = tendon.name.startswith("s") and lattice.kind[int(tendon.name[1:])] == AXIAL
        if axial or tendon.name.startswith("d"):
            spec.delete(tendon)
    for i in range(structure.n_voxels):
        body = spec.body(voxel_body_name(i))
        for joint in list(body.joints):
            spec.delete(joint)
        body.add_freejoint()
        body.explicitinertial = True
        body.mass = physics.voxel_mass
        body.inertia = [physics.voxel_mass * L * L / 6.0] * 3  # a solid cube
        body.ipos = [0.0, 0.0, 0.0]  # at the voxel's centre (unset, the spec puts it at the body's position again)
        for axis in range(3):
            for corner, (u, v) in enumerate(CORNERS):
                position = np.zeros(3)
                position[(axis + 1) % 3], position[(axis + 2) % 3] = u * offset * L, v * offset * L
                body.add_site(name=f"{voxel_body_name(i)}_a{axis}c{corner}", pos=list(position))
    k = spring_stiffness(lattice, physics)
    for n in np.flatnonzero(lattice.kind == AXIAL):
        i, j = lattice.pairs[n]
        axis = int(np.flatnonzero(structure.coords[j] != structure.coords[i])[0])
        for corner in range(len(CORNERS)):
            tendon = spec.add_tendon(name=f"b{n}c{corner}", stiffness=float(k[n]) / 4,
                                     damping=physics.bond_damping / 4, springlength=[L, L])
            tendon.wrap_site(f"{voxel_body_name(i)}_a{axis}c{corner}")
            tendon.wrap_site(f"{voxel_body_name(j)}_a{axis}c{corner}")
    return spec


def stands(model: mujoco.MjModel, data: mujoco.MjData, steps: int) -> str:
    """Steps ``data`` from rest ``steps`` times; "stands" or "diverged at step N" (MuJoCo warned of a bad
    acceleration, or a speed passed 100 m/s or rad/s)."""
    for step in range(steps):
        mujoco.mj_step(model, data)
        if data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number or not np.abs(data.qvel).max() < 100.0:
            return f"diverged at step {step}"
    return "stands"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000, help="steps per timed repeat")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--offsets", type=float, nargs="+", default=[0.5, 0.25],
                        help="off-axis distances of a bond's springs, voxel edges (one model each)")
    parser.add_argument("--settle", type=int, default=2000, help="steps standing before the timing")
    args = parser.parse_args()
    specs = {"default (particles, central springs)": build_spec(QUADRUPED, PRETRAIN)}
    for offset in args.offsets:
        specs[f"oriented voxels, bond springs at {offset:g} L"] = oriented_spec(QUADRUPED, PRETRAIN, offset)
    print(f"mujoco {mujoco.__version__}; quadruped, {QUADRUPED.n_voxels} voxels standing, nominal sizes, no drive; "
          f"timestep {PRETRAIN.mujoco.timestep} s; CPU us per step, median of {args.repeats} x {args.steps} steps, "
          "interleaved")
    sims = {}
    for name, spec in specs.items():
        model = spec.compile()
        data = mujoco.MjData(model)
        sims[name] = (model, data, stands(model, data, args.settle))
    cost = {name: [] for name in sims}
    for _ in range(args.repeats):
        for name, (model, data, _) in sims.items():
            started = time.thread_time()
            for _ in range(args.steps):
                mujoco.mj_step(model, data)
            cost[name].append((time.thread_time() - started) / args.steps * 1e6)
    first = statistics.median(next(iter(cost.values())))
    for name, (model, data, settled) in sims.items():
        median = statistics.median(cost[name])
        z = data.xpos[1:, 2]
        cells = QUADRUPED.coords[:, 2]
        legs = 10.0 - (z[cells == 1].mean() - z[cells == 0].mean()) * 1e3
        print(f"  {name:40s} {median:6.1f} us/step ({median / first:4.2f}x); {model.nv} dof, {model.ntendon} "
              f"tendons, {data.nefc} constraint rows; {settled}; leg compression {legs:.3f} mm")


if __name__ == "__main__":
    main()

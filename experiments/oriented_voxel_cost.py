"""What oriented voxels would cost per MuJoCo step: a price for beam-like bonds, and why it is not one yet.

    python experiments/oriented_voxel_cost.py
    python experiments/oriented_voxel_cost.py --steps 1000 --repeats 5 --offset 0.5

The default lattice joins point particles (three slide joints each) by central tendon springs. Central springs with
face diagonals resist shear only by coupling compression along one axis to expansion along the others (a Poisson
effect that Voxelyze's beams, Poisson's ratio 0, lack): experiments/static_stance.py measures the lattice 30-40 %
too stiff in compression, and softening it to match breaks agreement on gaits (README's physics section). Bonds that
resist bending as beams do need each voxel to carry an orientation.

This prototype prices that; it is not calibrated and evolves nothing. Each voxel becomes a rigid body with a free
joint (6 degrees of freedom instead of 3, a solid cube's inertia), and each face bond's central spring becomes four
parallel springs between points --offset voxel edges off the bond's axis on either voxel (together E L axially; they
resist relative rotation as a beam's bending does), damped along their length with the bond damping; face
diagonals, floor and voxel contacts as in the default lattice. It prints, for the 140-voxel quadruped at nominal
sizes with no drive:

* stability: how many steps each model runs standing on the floor before MuJoCo flags a bad acceleration or a
  speed passes 100 (m/s or rad/s);
* cost: CPU time per step (the calling thread's, median of interleaved repeats, as benchmarks/step_cost.py
  measures it) with contact and gravity switched off and small random velocities, so that both models run: the
  price of the lattice itself, without the floor's share.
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


def steps_before_divergence(model: mujoco.MjModel, limit: int) -> int:
    """Steps from rest until MuJoCo warns of a bad acceleration or a speed passes 100; ``limit`` if neither."""
    data = mujoco.MjData(model)
    for step in range(limit):
        mujoco.mj_step(model, data)
        if data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number or not np.abs(data.qvel).max() < 100.0:
            return step
    return limit


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000, help="steps per timed repeat")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--offset", type=float, default=0.5, help="off-axis distance of a bond's springs, voxel edges")
    parser.add_argument("--standing", type=int, default=2000, help="steps of the stability run")
    args = parser.parse_args()
    specs = {"default (particles, central springs)": lambda: build_spec(QUADRUPED, PRETRAIN),
             f"oriented voxels, 4 springs per bond at {args.offset:g} L": lambda: oriented_spec(QUADRUPED, PRETRAIN,
                                                                                              args.offset)}
    print(f"mujoco {mujoco.__version__}; quadruped, {QUADRUPED.n_voxels} voxels, timestep {PRETRAIN.mujoco.timestep} s")
    sims = {}
    for name, build in specs.items():
        standing = steps_before_divergence(build().compile(), args.standing)
        model = build().compile()
        model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT | mujoco.mjtDisableBit.mjDSBL_GRAVITY
        data = mujoco.MjData(model)
        data.qvel[:] = np.random.default_rng(0).normal(0.0, 1e-2, model.nv)
        sims[name] = (model, data, standing)
    cost = {name: [] for name in sims}
    for _ in range(args.repeats):
        for name, (model, data, _) in sims.items():
            started = time.thread_time()
            for _ in range(args.steps):
                mujoco.mj_step(model, data)
            cost[name].append((time.thread_time() - started) / args.steps * 1e6)
    first = statistics.median(next(iter(cost.values())))
    for name, (model, data, standing) in sims.items():
        median = statistics.median(cost[name])
        verdict = f"stands {standing} steps" if standing == args.standing else f"diverges at step {standing}"
        print(f"  {name:44s} on the floor: {verdict}; without contact and gravity {median:6.1f} us/step "
              f"({median / first:4.2f}x), {model.nv} dof, {model.ntendon} tendons, finite {np.isfinite(data.qvel).all()}")


if __name__ == "__main__":
    main()

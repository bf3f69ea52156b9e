"""Oriented voxels: what beam-like bonds would cost per MuJoCo step, and how they stand against the reference.

    python experiments/oriented_voxels.py
    python experiments/oriented_voxels.py --steps 1000 --repeats 5 --settle 2000
    python experiments/oriented_voxels.py --gaits 30 --seed 1 --variants spheres boxes

The default lattice joins point particles (three slide joints each) by central tendon springs. Central springs with
face diagonals resist shear only by coupling compression along one axis to expansion along the others, which
Voxelyze's beams do not do (its volume effects are off): experiments/static_stance.py measures the lattice 30-40 %
too stiff in compression, and softening it to match breaks agreement on gaits (README's physics section). Bonds
that act as beams need each voxel to carry an orientation, as Voxelyze's voxels do.

This prototype builds such lattices from the default one (uncalibrated; it evolves nothing). Each voxel
becomes a rigid body with a free joint (6 degrees of freedom instead of 3, Voxelyze's inertia m L^2 / 6, its global
damping on every degree), and each face bond's central spring is replaced:

* "4 parallel": four springs along the bond, a quarter voxel off its axis on both transverse axes (together E L;
  they resist relative rotation, not a transverse shift), face diagonals kept;
* "beam bundle": sixteen springs between body-fixed points of the two voxels (four parallel, four crossing through
  the axis, eight skewed a quarter turn either way) whose placement and stiffnesses are solved (``bundle_fit``) so
  that their linearised stiffness matrix equals the 12 x 12 matrix of Voxelyze's beam (axial E A / L, torsion
  G J / L, shear 12 E I / L^3, coupling 6 E I / L^2, bending 4 and 2 E I / L; mjshift.simulate.beam's
  BeamConstants) at rest; no face diagonals. Each spring is damped in proportion to its stiffness, at a quarter
  of the axial bond damping's ratio (at the full ratio the bundle's rotational modes, damped explicitly by Euler,
  diverge within 400 steps);
* "beam bundle, centre contact": the same bundle, but each voxel keeps its slide-jointed particle (mass, floor
  sphere, hull, relative dampers) and its springs attach to a child body on a ball joint that carries the rotation:
  contact pushes a voxel's centre and never turns it, as Voxelyze's floor and collisions do; the springs are
  damped at a tenth of the bond damping's ratio (the relative dampers damp translation).

The oriented lattices step with Euler at the default timestep, as the default lattice does.

For the 140-voxel quadruped at nominal sizes with no drive it prints, per model: CPU time per step standing on the
floor (the calling thread's, median of interleaved repeats after --settle steps, as benchmarks/step_cost.py
measures it), the degrees of freedom and tendons, whether it stood, and the static measures of
experiments/static_stance.py beside the reference beam model's.

With --gaits N it first walks the first N random quadruped controllers of experiments/transfer_study.py's sets
(--seed; seed 1 is the held-out one) in the default lattice and in each bundle variant (BUNDLE_VARIANTS: floor
contact through spheres, which a rotating voxel rolls on, or cubes; and cubes with the full bond damping, made
stable by the implicitfast integrator), driven as the engines drive them (``BundleWriter``: the bundle springs'
rest lengths follow the voxel sizes, their points stay fixed in their voxels), and prints each one's Spearman rank
correlation and median ratio against the reference beam model (its displacements through transfer_study's cache).
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
from dataclasses import replace

import mujoco
import numpy as np
from scipy.optimize import least_squares

from scipy import stats

from mjshift.actuation import ScaleSchedule
from mjshift.fitness import displacement, measurement_window
from mjshift.structure.springs import AXIAL, COLLISION_DIAMETER, springs
from mjshift.mjcf import build_spec, spring_stiffness, voxel_body_name, voxel_geoms
from mjshift.physics import PRETRAIN, Physics
from mjshift.robot import Robot
from mjshift.simulate import beam, mujoco as mujoco_engine
from mjshift.simulate.beam import BeamConstants
from mjshift.structure import QUADRUPED, Structure

from static_stance import MEASURES, settled, shape_measures
from transfer_study import RESULTS, random_sets, reference

CORNERS = ((1, 1), (1, -1), (-1, 1), (-1, -1))


def beam_matrix(constants: BeamConstants) -> np.ndarray:
    """(12, 12) stiffness of Voxelyze's beam along +x between voxel 1 at the origin and voxel 2 at (L, 0, 0):
    rows and columns (u1, theta1, u2, theta2), each (x, y, z); N/m, N, N m/rad."""
    a1, a2, b1, b2, b3 = constants.axial_stress, constants.a2, constants.b1, constants.b2, constants.b3
    matrix = np.zeros((12, 12))
    blocks = (([0, 6], [[a1, -a1], [-a1, a1]]),
              ([3, 9], [[a2, -a2], [-a2, a2]]),
              ([1, 5, 7, 11], [[b1, b2, -b1, b2], [b2, 2 * b3, -b2, b3], [-b1, -b2, b1, -b2], [b2, b3, -b2, 2 * b3]]),
              ([2, 4, 8, 10], [[b1, -b2, -b1, -b2], [-b2, 2 * b3, b2, b3], [-b1, b2, b1, b2], [-b2, b3, b2, 2 * b3]]))
    for index, block in blocks:
        matrix[np.ix_(index, index)] += np.array(block)
    return matrix


def bundle_springs(params: np.ndarray, size: float) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """The sixteen springs of a bond along +x: (point on voxel 1, point on voxel 2, stiffness), points relative to
    each voxel's centre, m. params: (axial inset c, transverse offset a, both in voxel edges; stiffness of the
    parallel, crossing and skewed springs, N/m)."""
    inset, offset, parallel, crossing, skewed = params
    found = []
    for u, v in CORNERS:
        here = np.array([inset, u * offset, v * offset]) * size
        for (y, z), k in (((u, v), parallel), ((-u, -v), crossing), ((v, -u), skewed), ((-v, u), skewed)):
            found.append((here, np.array([-inset, y * offset, z * offset]) * size, k))
    return found


def spring_bundle_matrix(found, size: float) -> np.ndarray:
    """(12, 12) linearised stiffness at rest of springs between two rigid bodies, voxel 2 at (L, 0, 0)."""
    matrix = np.zeros((12, 12))
    for here, there, k in found:
        direction = np.array([size, 0.0, 0.0]) + there - here
        n = direction / np.linalg.norm(direction)
        row = np.concatenate([-n, -np.cross(here, n), n, np.cross(there, n)])
        matrix += k * np.outer(row, row)
    return matrix


def bundle_fit(constants: BeamConstants) -> tuple[np.ndarray, float]:
    """(params of ``bundle_springs``, largest residual relative to the diagonal) that make the bundle's stiffness
    matrix equal the beam's."""
    size = constants.voxel_size
    target = beam_matrix(constants)
    scale = np.sqrt(np.outer(np.diag(target), np.diag(target)))
    k = constants.axial_stress

    def residual(params):
        return ((spring_bundle_matrix(bundle_springs(params, size), size) - target) / scale).ravel()

    best = None
    for inset in (0.0, 0.2, 0.4):
        for offset in (0.1, 0.3, 0.5):
            fit = least_squares(residual, [inset, offset, k / 4, k / 8, k / 16],
                                bounds=([0.0, 0.01, 0.0, 0.0, 0.0], [0.49, 1.0, 100 * k, 100 * k, 100 * k]),
                                x_scale=[0.1, 0.1, k / 10, k / 10, k / 10])
            if best is None or fit.cost < best.cost:
                best = fit
    return best.x, float(np.abs(residual(best.x)).max())


FRAME = "_frame"
"""Suffix of a voxel's orientation body (``_orient`` with ``ball=True``)."""


def _orient(spec: mujoco.MjSpec, structure: Structure, physics: Physics, lattice, keep_diagonals: bool,
            ball: bool = False) -> None:
    """Gives the voxels of a default spec an orientation and removes its axial springs and, unless kept, its face
    diagonals. Free joints (and no relative dampers: they act on the slide joints); or, with ``ball``, each voxel
    keeps its slide-jointed particle, which carries its mass, floor sphere and hull, and its bond springs attach to
    a child body on a ball joint that carries its rotational inertia (1 g of mass): floor and voxel contact then
    push the voxel's centre and never turn it, as Voxelyze's do, and the relative dampers stay."""
    inertia = [physics.voxel_mass * physics.voxel_size ** 2 / 6.0] * 3  # Voxelyze's m L^2 / 6
    for tendon in list(spec.tendons):
        spring = tendon.name.startswith("s")
        if (tendon.name.startswith("d") and not ball) or (spring and (lattice.kind[int(tendon.name[1:])] == AXIAL
                                                                      or not keep_diagonals)):
            spec.delete(tendon)
    for i in range(structure.n_voxels):
        if ball:
            frame = spec.body(voxel_body_name(i)).add_body(name=voxel_body_name(i) + FRAME)
            frame.add_joint(type=mujoco.mjtJoint.mjJNT_BALL)
            frame.explicitinertial = True
            frame.mass = 1e-3
            frame.inertia = inertia
            frame.ipos = [0.0, 0.0, 0.0]
            continue
        body = spec.body(voxel_body_name(i))
        for joint in list(body.joints):
            spec.delete(joint)
        body.add_joint(type=mujoco.mjtJoint.mjJNT_FREE, damping=physics.global_damping)  # rotations: compile()
        body.explicitinertial = True
        body.mass = physics.voxel_mass
        body.inertia = inertia
        body.ipos = [0.0, 0.0, 0.0]  # at the voxel's centre (unset, the spec puts it at the body's position again)


def _add_bond_springs(spec, structure: Structure, physics: Physics, lattice, bond, damping_share: float) -> None:
    """Adds the springs ``bond`` = [(point on i, point on j, stiffness)] (bond frame: +x from i to j) for every face
    bond, each damped at ``damping_share`` of the axial bond damping per unit stiffness, named b<bond>p<spring>
    (``BundleWriter`` relies on this order)."""
    damping_per_stiffness = damping_share * physics.bond_damping / physics.spring_stiffness
    for n in np.flatnonzero(lattice.kind == AXIAL):
        i, j = lattice.pairs[n]
        axis = int(np.flatnonzero(structure.coords[j] != structure.coords[i])[0])
        if structure.coords[j][axis] < structure.coords[i][axis]:
            i, j = j, i
        turn = np.roll(np.eye(3), axis, axis=0)  # bond frame -> world: x to the bond's axis, keeping handedness
        for m, (here, there, k) in enumerate(bond):
            names = []
            for body, point in ((i, here), (j, there)):
                name = f"{voxel_body_name(body)}_b{n}p{m}"
                owner = spec.body(voxel_body_name(body) + FRAME) or spec.body(voxel_body_name(body))
                owner.add_site(name=name, pos=list(turn @ point))
                names.append(name)
            length = float(np.linalg.norm(np.array([physics.voxel_size, 0, 0]) + there - here))
            tendon = spec.add_tendon(name=f"b{n}p{m}", stiffness=float(k), damping=float(k) * damping_per_stiffness,
                                     springlength=[length, length])
            tendon.wrap_site(names[0])
            tendon.wrap_site(names[1])


def parallel_spec(structure: Structure, physics: Physics) -> mujoco.MjSpec:
    """Free-jointed voxels, four parallel springs per face bond a quarter voxel off its axis, face diagonals kept."""
    spec = build_spec(structure, physics)
    lattice = springs(structure, physics.mujoco.bracing, physics.mujoco.body_diagonals)
    _orient(spec, structure, physics, lattice, keep_diagonals=True)
    k = spring_stiffness(lattice, physics)[lattice.kind == AXIAL][0] / 4
    quarter = 0.25 * physics.voxel_size
    bond = [(np.array([0.0, u * quarter, v * quarter]), np.array([0.0, u * quarter, v * quarter]), k)
            for u, v in CORNERS]
    _add_bond_springs(spec, structure, physics, lattice, bond, damping_share=1.0)
    return spec


def bundle_spec(structure: Structure, physics: Physics, params: np.ndarray, feet: str = "sphere",
                damping_share: float = 0.25) -> mujoco.MjSpec:
    """Oriented voxels, the sixteen-spring beam bundle per face bond, no face diagonals. ``feet``: "sphere"
    (free-jointed voxels touching the floor through their spheres, radius 0.5 s, as the default lattice), "box" (a
    cube of edge s, which a voxel cannot roll on), or "centre" (``_orient``'s ball frames: contact pushes the
    voxel's centre and never turns it, as in Voxelyze; the relative dampers stay)."""
    spec = build_spec(structure, physics)
    lattice = springs(structure, physics.mujoco.bracing, physics.mujoco.body_diagonals)
    _orient(spec, structure, physics, lattice, keep_diagonals=False, ball=feet == "centre")
    _add_bond_springs(spec, structure, physics, lattice, bundle_springs(params, physics.voxel_size), damping_share)
    if feet == "box":
        for i in range(structure.n_voxels):
            geom = spec.geom(f"{voxel_body_name(i)}_sphere")
            geom.type = mujoco.mjtGeom.mjGEOM_BOX
            geom.size = [0.5 * physics.voxel_size] * 3
    return spec


def compile_oriented(spec: mujoco.MjSpec, constants: BeamConstants) -> mujoco.MjModel:
    """Compiles an oriented spec and gives its rotational degrees of freedom Voxelyze's angular damping,
    (1 - angular_decay) I / dt, N m s/rad (a free joint's damping is one value for all six)."""
    model = spec.compile()
    angular = (1.0 - constants.angular_decay) * constants.inertia / constants.dt
    for joint in range(model.njnt):
        start = model.jnt_dofadr[joint]
        if model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_FREE:
            model.dof_damping[start + 3:start + 6] = angular
        elif model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_BALL:
            model.dof_damping[start:start + 3] = angular
    return model


class BundleWriter:
    """Writes voxel scales into a bundle model before each step, as the default lattice's ScaleWriter does: each
    bond spring rests at |((s_i + s_j) / 2 + dx) e_x + t| (its points stay where they are in their voxels: dx and t
    are its axial and transverse point offsets), floor spheres at radius and bound 0.5 s, hulls at 0.75 s."""

    def __init__(self, model: mujoco.MjModel, structure: Structure, physics: Physics, params: np.ndarray):
        lattice = springs(structure, physics.mujoco.bracing, physics.mujoco.body_diagonals)
        bond = bundle_springs(params, physics.voxel_size)
        bonds = lattice.pairs[lattice.kind == AXIAL]
        self._pairs = np.repeat(bonds, len(bond), axis=0)  # (n_tendons, 2), tendon order of _add_bond_springs
        self._dx = np.tile([there[0] - here[0] for here, there, _ in bond], len(bonds))
        self._t2 = np.tile([float(np.sum((there - here)[1:] ** 2)) for here, there, _ in bond], len(bonds))
        self._springs = slice(model.ntendon - len(self._pairs), None)  # after the relative dampers, if kept
        self._model = model
        self._spheres, self._hulls = voxel_geoms(physics)
        box = model.geom_type[self._spheres][0] == mujoco.mjtGeom.mjGEOM_BOX
        self._bound = 0.5 * math.sqrt(3.0) if box else 0.5

    def write(self, scale: np.ndarray) -> None:
        """Writes (n_voxels,) scales, m."""
        model = self._model
        separation = 0.5 * (scale[self._pairs[:, 0]] + scale[self._pairs[:, 1]])
        rest = np.sqrt((separation + self._dx) ** 2 + self._t2)
        model.tendon_lengthspring[self._springs, 0] = rest
        model.tendon_lengthspring[self._springs, 1] = rest
        model.geom_size[self._spheres] = 0.5 * scale[:, None]  # a sphere reads the first, a box all three
        model.geom_rbound[self._spheres] = self._bound * scale
        if self._hulls is not None:
            model.geom_size[self._hulls, 0] = 0.5 * COLLISION_DIAMETER * scale
            model.geom_rbound[self._hulls] = 0.5 * COLLISION_DIAMETER * scale


def voxel_positions(model: mujoco.MjModel, data: mujoco.MjData, structure: Structure) -> np.ndarray:
    """(n_voxels, 3) the voxel bodies' positions, m (not their frames')."""
    return data.xpos[[model.body(voxel_body_name(i)).id for i in range(structure.n_voxels)]].copy()


def bundle_displacement(robot: Robot, physics: Physics, params: np.ndarray, **variant) -> float:
    """The robot's displacement, voxel lengths (cm for 1 cm voxels), in the bundle lattice, measured as the engines
    measure it (ScaleSchedule's scales, the centre of mass from the drive's start to the end); NaN if MuJoCo warns
    or the state is not finite. ``variant``: bundle_spec's feet and damping_share, and the integrator."""
    variant = dict(variant)
    if "integrator" in variant:
        physics = replace(physics, mujoco=replace(physics.mujoco, integrator=variant.pop("integrator")))
    constants = BeamConstants.from_physics(physics)
    model = compile_oriented(bundle_spec(robot.structure, physics, params, **variant), constants)
    data = mujoco.MjData(model)
    writer = BundleWriter(model, robot.structure, physics, params)
    schedule = ScaleSchedule(robot.rest_size, robot.phase, physics)
    start_step, end_step = measurement_window(physics.actuation.start_time, physics.duration, model.opt.timestep)
    scale, start = schedule.last, None
    for k in range(end_step):
        writer.write(scale)
        mujoco.mj_step(model, data)
        scale = schedule(k * model.opt.timestep)
        if data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number or not np.isfinite(data.qpos).all():
            return math.nan
        if k + 1 == start_step:
            start = voxel_positions(model, data, robot.structure).mean(axis=0)
    return displacement(start, voxel_positions(model, data, robot.structure).mean(axis=0), physics.voxel_size)


def _one_gait(job) -> float:
    robot, physics, params, variant = job
    return bundle_displacement(robot, physics, params, **variant)


BUNDLE_VARIANTS = {"spheres": dict(feet="sphere", damping_share=0.25), "boxes": dict(feet="box", damping_share=0.25),
                   "boxes, damped, implicit": dict(feet="box", damping_share=1.0, integrator="implicitfast"),
                   "centre contact": dict(feet="centre", damping_share=0.1)}
"""The bundle lattices --gaits runs: floor contact through spheres or cubes; cubes with the full bond damping, made
stable by integrating it implicitly; and contact at the voxels' centres (particles with ball-jointed frames,
translation damped by the relative dampers, the springs at a tenth of the bond damping)."""


def gait_agreement(n: int, seed: int, processes: int, variants: list[str]) -> None:
    """Prints rank correlation and median ratio against the reference for the first n random quadruped
    controllers of transfer_study's sets (seed), in the default lattice and in the bundle variants."""
    from multiprocessing import Pool

    items = random_sets(max(n, 1), seed)["controllers quadruped"][:n]
    ref = np.array(reference(items, RESULTS / "transfer_reference_cache.json"))
    default = np.array([o.displacement if not o.diverged else math.nan
                        for o in mujoco_engine.evaluate([robot for _, robot, _ in items], PRETRAIN)])
    params, _ = bundle_fit(BeamConstants.from_physics(PRETRAIN))
    results = {"default": default}
    for name in variants:
        started = time.perf_counter()
        with Pool(processes) as pool:
            results[f"bundle, {name}"] = np.array(pool.map(_one_gait, [(robot, physics, params, BUNDLE_VARIANTS[name])
                                                                     for _, robot, physics in items]))
        print(f"  (bundle, {name}: {time.perf_counter() - started:.0f} s on {processes} processes)", flush=True)
    print(f"random quadruped controllers, seed {seed}, n = {n}:")
    for name, ours in results.items():
        ok = np.isfinite(ours) & np.isfinite(ref) & (ref > 0)
        rho = stats.spearmanr(ours[ok], ref[ok]).statistic
        print(f"  {name:12s} rho {rho:5.2f}, median ratio {np.median(ours[ok] / ref[ok]):5.2f}, "
              f"{(~ok).sum()} failed")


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
    parser.add_argument("--settle", type=int, default=2000, help="steps standing before the timing (1 s at 2000)")
    parser.add_argument("--gaits", type=int, default=0, help="also run this many random quadruped controllers of "
                        "transfer_study's sets in the bundle and the default lattice against the reference")
    parser.add_argument("--seed", type=int, default=1, help="the random sets' seed for --gaits")
    parser.add_argument("--processes", type=int, default=2, help="processes for --gaits")
    parser.add_argument("--variants", nargs="+", default=list(BUNDLE_VARIANTS), choices=list(BUNDLE_VARIANTS),
                        help="bundle lattices for --gaits")
    args = parser.parse_args()
    if args.gaits:
        gait_agreement(args.gaits, args.seed, args.processes, args.variants)
    physics = replace(PRETRAIN, actuation=replace(PRETRAIN.actuation, amplitude=0.0))
    constants = BeamConstants.from_physics(physics)
    params, worst = bundle_fit(constants)
    print(f"beam bundle: inset {params[0]:.4f} L, offset {params[1]:.4f} L, stiffness parallel {params[2]:.1f}, "
          f"crossing {params[3]:.1f}, skewed {params[4]:.1f} N/m; largest residual of its stiffness matrix "
          f"{worst:.1e} of the beam's diagonal")
    models = {"default (particles, central springs)": build_spec(QUADRUPED, physics).compile(),
              "4 parallel (oriented)": compile_oriented(parallel_spec(QUADRUPED, physics), constants)}
    for label, variant in (("beam bundle (oriented)", "spheres"), ("beam bundle, centre contact", "centre contact")):
        spec = bundle_spec(QUADRUPED, physics, params, **BUNDLE_VARIANTS[variant])
        models[label] = compile_oriented(spec, constants)
    sims = {}
    for name, model in models.items():
        data = mujoco.MjData(model)
        sims[name] = (model, data, stands(model, data, args.settle))
    cost = {name: [] for name in sims}
    for _ in range(args.repeats):
        for name, (model, data, _) in sims.items():
            started = time.thread_time()
            for _ in range(args.steps):
                mujoco.mj_step(model, data)
            cost[name].append((time.thread_time() - started) / args.steps * 1e6)
    still = replace(physics, duration=args.settle * physics.mujoco.timestep)
    reference = shape_measures(QUADRUPED, settled(QUADRUPED, still, beam), physics.voxel_size)
    print(f"mujoco {mujoco.__version__}; quadruped, {QUADRUPED.n_voxels} voxels standing, nominal sizes, no drive; CPU "
          f"us per step, median of {args.repeats} x {args.steps} steps, interleaved; static measures in mm")
    print(f"  {'model':38s} {'us/step':>8s} {'ratio':>6s} {'dof':>5s} {'tendons':>8s}  {'':22s}" +
          "".join(f"{name:>19s}" for name in MEASURES[:3]))
    print(f"  {'reference beam model':38s} {'':8s} {'':6s} {'':5s} {'':8s}  {'':22s}" +
          "".join(f"{reference[name]:19.4f}" for name in MEASURES[:3]))
    first = statistics.median(next(iter(cost.values())))
    for name, (model, data, verdict) in sims.items():
        median = statistics.median(cost[name])
        values = shape_measures(QUADRUPED, voxel_positions(model, data, QUADRUPED), physics.voxel_size)
        print(f"  {name:38s} {median:8.1f} {median / first:5.2f}x {model.nv:5d} {model.ntendon:8d}  {verdict:22s}" +
              "".join(f"{values[name]:19.4f}" for name in MEASURES[:3]), flush=True)


if __name__ == "__main__":
    main()

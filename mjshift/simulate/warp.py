"""The GPU engine, first slice: the CPU engine's robots stepped as the worlds of one MuJoCo Warp model.

Same contract as :func:`mjshift.simulate.mujoco.evaluate`: robots in, one :class:`Outcome` each out, in input
order. Robots are grouped by structure; each group is one Warp model (from the same compiled MuJoCo model,
``mjshift.simulate.mujoco.compiled``) and one Warp data with ``nworld`` = the group's size, so world w is robot w of
the group.

Every step, before the physics step, the voxel scales of ``mjshift.actuation.ScaleSchedule`` (the schedule object
the CPU engine uses, on the host, in float64; the forces of step k use the scales computed at the end of step
k - 1) are copied to the device as a (nworld, n_voxels) float32 array, and a Warp kernel writes from them what
``mjshift.simulate.mujoco.ScaleWriter`` writes, with the same formulas: the spring rest lengths
(``tendon_lengthspring``, (s_i + s_j) x 0.5 length factor, both columns), the floor sphere radii 0.5 s
(``geom_size[:, 0]``) and, with ``floor_bounds``, their ``geom_rbound``; with ``self_collision`` the hull radii
0.75 s and their bounds; with ``friction_dynamic`` each floor pair's friction coefficient by its voxel's lateral
speed. Only the scales cross to the device (4 n_voxels bytes per world per step), not the rest lengths.

Checked in mujoco-warp 4.0.0 (``types.py``, ``io.put_model``, ``collision_driver.py``):

- ``tendon_lengthspring``, ``geom_size``, ``geom_rbound`` and ``pair_friction`` are batched model fields (their
  array spec starts with ``*``), so ``put_model(..., batch_sizes={name: nworld})`` gives each world its own row.
- The Euler and implicitfast integrators, Newton's solver, pyramidal and elliptic cones (with ``impratio``),
  ``pair_solreffriction``, spatial and fixed tendons with springs and damping, slide joints, and explicit
  sphere-plane and sphere-sphere ``<pair>``s are supported. No physics of ``mjshift.physics.MujocoLattice`` is
  refused for lack of support.
- Explicit pairs go through Warp's broadphase filter, whose default (plane | sphere | OBB) tests the OBB against
  ``geom_aabb``: the box compiled at the nominal size, which nothing here rewrites. MuJoCo C tests explicit pairs
  against the bounding spheres only (``mj_collideGeoms``: ``mj_filterSphere``), so a hull grown past its nominal
  radius would lose contacts in Warp that C finds. This engine sets ``opt.broadphase_filter`` to plane | sphere,
  C's test for pairs.
- Warp's Data and Model are float32 on every device, the CPU device included (``float`` in its kernels); MuJoCo C
  is float64. Trajectories drift apart slowly, so the engines agree on displacements to a float32 tolerance, not
  bit for bit (tests/simulate/test_warp.py states it).
- ``opt.tolerance`` is raised by ``put_model`` to at least 1e-6 (C: 1e-8 here) for float32. Setting it back to
  1e-8 changed nothing measurable (3 x 2 x 2 block, 0.45 s).
- The Newton solver needs more iterations in float32 on the default lattice (``FLOAT32_SOLVER_ITERATIONS``).
  Measured on Warp's CPU device, 0.45 s of PRETRAIN: positions agree with C to about 4e-8 m until a floor contact
  starts; on that step the elliptic cone with ``impratio`` 1e6 (friction rows a million times stiffer than the
  normal) is solved in float32 with all 4 iterations where C converges after 1, and the states move about
  2e-6 m apart. With C's cap of 4 the displacements of two random quadruped controllers differed from C's by
  0.8 % and 3.4 % (a 3 x 2 x 2 block of random rest sizes: 0.4 %); with a cap of 8: 3e-6 and 7e-5, 12: 5e-7
  and 5e-6, 16: 5e-7 and 1.8e-6 (relative). With ``impratio`` 1 (elliptic) or the SOFT_FLOOR lattice
  (pyramidal) the cap of 4 already agrees to 1e-6. The cap only bounds the loop: a world stops iterating when
  it converges (C's solves on the block took 0-2 iterations), so only unconverged worlds spend the extra
  iterations; what that costs on a GPU is for benchmarks/gpu_speed.py --iterations 16 4 to measure.
- Over the paper's whole 4.4 s (PRETRAIN, cap 16, Warp's CPU device), four quadrupeds (two random controllers,
  a random rest-size shape and a uniform one with the x-wave phi = x/6; 0.23-2.0 cm) matched the CPU engine's
  displacements to at most 6.3e-4 relative (3.1e-4 cm), with the same (no) divergence verdicts. Warp's CPU
  device took 232 s for them, the CPU engine 13 s on one thread (about 18x).
- ``implicitfast`` is accepted by ``put_model`` but has not been compared with C here.

Contacts: each explicit pair makes at most one contact (sphere-plane and sphere-sphere give one), so ``nconmax`` is
the number of pairs and ``njmax`` the sum of their constraint rows (condim 1: 1; condim 3: 3 elliptic, 4
pyramidal): no contact or row can be dropped. That is checked, not assumed: after the run, any world whose
``Data.overflow`` capacity flags are set (dropped contacts or rows; not the solver's iteration cap), or a
contact count above the capacity, raises :class:`ContactCapacityError` (a world reset after diverging has its
flags cleared).

Divergence, as the CPU engine: every ``CHECK_EVERY`` steps and at the measurement window's two ends, a robot with
a non-finite position or a spring strained beyond ``divergence_strain`` gets ``Outcome.failed``; its world is then
reset (so it stays finite) and ignored. MuJoCo C's warnings have no Warp counterpart.

What this slice does not do yet (issue 16): the schedule and the divergence test run on the host, so each step
makes one small host-to-device copy and each check reads the positions back; no CUDA graph capture; the batch
size is the group size, not chosen from free memory.
"""

from __future__ import annotations

from collections import defaultdict
import functools
from typing import Sequence

import numpy as np

from mjshift.actuation import ScaleSchedule
from mjshift.errors import ConfigurationError, MjshiftError
from mjshift.fitness import measurement_window
from mjshift.lattice import COLLISION_DIAMETER
from mjshift.mjcf import voxel_geoms
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate.mujoco import CHECK_EVERY, compiled
from mjshift.simulate.outcome import Outcome, batch_outcomes
from mjshift.structure import Structure

try:  # the optional extra: pip install -e ".[gpu]"
    import mujoco_warp as mjw
    import warp as wp
except ImportError as error:  # pragma: no cover - exercised by the missing-extra test
    mjw = wp = None
    _IMPORT_ERROR: ImportError | None = error
else:
    _IMPORT_ERROR = None
    # command output is ours: no start-up banner and no per-module load lines on stdout. warp-lang 1.20 prints
    # them at log level INFO (its config has no "quiet"); releases before it read config.quiet
    wp.config.quiet = True
    wp.config.log_level = max(getattr(wp.config, "log_level", 0), getattr(wp, "LOG_WARNING", 30))

INSTALL_HINT = 'pip install -e ".[gpu]"'

FLOAT32_SOLVER_ITERATIONS = 16
"""The least cap on Warp's Newton iterations (the physics' ``solver_iterations`` if larger): in float32 the
default lattice's stiff friction rows need more iterations than C's float64 solve to converge to the same
accelerations (module docstring: 4 gave 0.8-3.4 % displacement differences on the quadruped in 0.45 s, 16 gave
2e-6)."""


class ContactCapacityError(MjshiftError, RuntimeError):
    """Warp dropped contacts or constraint rows: its capacity was too small (should not occur; see the module
    docstring for how it is sized)."""


def available() -> bool:
    """Whether mujoco-warp and warp-lang can be imported."""
    return _IMPORT_ERROR is None


def require() -> None:
    """Raises a one-line MjshiftError naming the extra to install if mujoco-warp is missing."""
    if _IMPORT_ERROR is not None:
        raise MjshiftError(f"the warp engine needs mujoco-warp and warp-lang ({_IMPORT_ERROR}); install them with "
                           f"{INSTALL_HINT}")


@functools.lru_cache(maxsize=1)
def _kernels():
    """The Warp kernels of the per-step writes (defined on first use: warp may be absent)."""

    @wp.kernel
    def write_springs(scale: wp.array2d(dtype=wp.float32), first: wp.array(dtype=wp.int32),
                      second: wp.array(dtype=wp.int32), half_factor: wp.array(dtype=wp.float32),
                      lengthspring: wp.array2d(dtype=wp.vec2)):
        """lengthspring[w, n] = (s_i + s_j) 0.5 g_n in both columns; dim (nworld, n_springs)."""
        w, n = wp.tid()
        rest = (scale[w, first[n]] + scale[w, second[n]]) * half_factor[n]
        lengthspring[w, n] = wp.vec2(rest, rest)

    @wp.kernel
    def write_voxels(scale: wp.array2d(dtype=wp.float32), spheres: wp.array(dtype=wp.int32),
                     hulls: wp.array(dtype=wp.int32), floor_bounds: int, hull_factor: float,
                     geom_size: wp.array2d(dtype=wp.vec3), geom_rbound: wp.array2d(dtype=float)):
        """Floor sphere radius 0.5 s (and its bound with floor_bounds); hull radius hull_factor s and its bound
        (hulls[v] >= 0 only with self-collision); dim (nworld, n_voxels)."""
        w, v = wp.tid()
        s = scale[w, v]
        g = spheres[v]
        size = geom_size[w, g]
        radius = s * 0.5
        geom_size[w, g] = wp.vec3(radius, size[1], size[2])
        if floor_bounds != 0:
            geom_rbound[w, g] = radius
        h = hulls[v]
        if h >= 0:
            hull_size = geom_size[w, h]
            hull_radius = s * hull_factor
            geom_size[w, h] = wp.vec3(hull_radius, hull_size[1], hull_size[2])
            geom_rbound[w, h] = hull_radius

    @wp.kernel
    def write_friction(qvel: wp.array2d(dtype=float), stick2: float, mu_static: float, mu_dynamic: float,
                       pair_friction: wp.array2d(dtype=wp.types.vector(length=5, dtype=wp.float32))):
        """Floor pair v's sliding coefficients: mu_dynamic if voxel v's lateral speed^2 > stick2, else mu_static;
        dim (nworld, n_voxels)."""
        w, v = wp.tid()
        vx = qvel[w, 3 * v]
        vy = qvel[w, 3 * v + 1]
        mu = mu_static
        if vx * vx + vy * vy > stick2:
            mu = mu_dynamic
        f = pair_friction[w, v]
        f[0] = mu
        f[1] = mu
        pair_friction[w, v] = f

    return write_springs, write_voxels, write_friction


def _capacity_flags():
    """Warp's overflow bits that mean dropped contacts or constraint rows (not the solver's iteration limit)."""
    kinds = mjw.OverflowType
    return kinds.NEFC | kinds.NJMAX_NNZ | kinds.BROADPHASE | kinds.NARROWPHASE | kinds.CCD


def constraint_capacity(model) -> tuple[int, int]:
    """(nconmax, njmax) that no step of a model of ``build_spec`` can exceed: one contact per explicit pair (its
    only contacts: sphere-plane and sphere-sphere pairs make one each), and each contact's rows (condim 1: 1;
    else condim rows with elliptic cones, 2 (condim - 1) with pyramidal ones)."""
    import mujoco

    if model.ngeom and (np.asarray(model.geom_contype) | np.asarray(model.geom_conaffinity)).any():
        raise ConfigurationError("the warp engine sizes contacts for explicit pairs only; this model has geoms with "
                                 "contype/conaffinity set")
    dims = np.asarray(model.pair_dim)
    if model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC:
        rows = dims
    else:
        rows = np.where(dims == 1, 1, 2 * (dims - 1))
    return max(1, int(model.npair)), max(1, int(rows.sum()))


class WarpBatch:
    """One structure's robots as the worlds of one Warp model, with the per-step writes.

    Args:
      structure: the robots' structure.
      physics: the physics (compiled with ``mjshift.simulate.mujoco.compiled``).
      nworld: number of worlds (robots).
      device: a Warp device or its name ("cpu", "cuda:0"); None: Warp's default device.
      solver: None (the physics' Newton solver) or "newton" / "cg" (for benchmarks).
      iterations: the solver's iteration cap; None: max(physics' solver_iterations, FLOAT32_SOLVER_ITERATIONS).
    """

    def __init__(self, structure: Structure, physics: Physics, nworld: int, device=None, solver: str | None = None,
                 iterations: int | None = None):
        require()
        self.physics = physics
        self.model, self.lattice = compiled(structure, physics)
        if solver is not None:  # benchmarks only: another constraint solver than the physics' Newton
            import copy

            import mujoco

            solvers = {"newton": mujoco.mjtSolver.mjSOL_NEWTON, "cg": mujoco.mjtSolver.mjSOL_CG}
            if solver not in solvers:
                raise ConfigurationError(f"solver must be one of {tuple(solvers)}, got {solver!r}")
            self.model = copy.copy(self.model)
            self.model.opt.solver = solvers[solver]
        self.nworld = nworld
        self.device = wp.get_device(device)
        self.n_voxels = structure.n_voxels
        self.n_springs = len(self.lattice)
        self.nconmax, self.njmax = constraint_capacity(self.model)
        settings = physics.mujoco
        batched = {"tendon_lengthspring": nworld, "geom_size": nworld, "geom_rbound": nworld}
        if settings.friction_dynamic:
            batched["pair_friction"] = nworld
        with wp.ScopedDevice(self.device):
            self.m = mjw.put_model(self.model, batch_sizes=batched)
            # MuJoCo C filters explicit pairs by bounding spheres (and the plane test) only; see the docstring
            self.m.opt.broadphase_filter = mjw.BroadphaseFilter.PLANE | mjw.BroadphaseFilter.SPHERE
            # the iteration cap may be reached (as in C): warn of dropped contacts and rows only
            self.m.opt.warn_overflow = int(_capacity_flags())
            if iterations is None:
                iterations = max(settings.solver_iterations, FLOAT32_SOLVER_ITERATIONS)
            self.m.opt.iterations = int(iterations)
            self.d = mjw.make_data(self.model, nworld=nworld, nconmax=self.nconmax, njmax=self.njmax)
            spheres, hulls = voxel_geoms(physics)
            geom_ids = np.arange(self.model.ngeom)
            hull_ids = geom_ids[hulls] if hulls is not None else np.full(self.n_voxels, -1)
            self._spheres = wp.array(geom_ids[spheres].astype(np.int32))
            self._hulls = wp.array(hull_ids.astype(np.int32))
            self._first = wp.array(self.lattice.pairs[:, 0].astype(np.int32))
            self._second = wp.array(self.lattice.pairs[:, 1].astype(np.int32))
            self._half_factor = wp.array((0.5 * self.lattice.length_factor).astype(np.float32))
            self._scale = wp.zeros((nworld, self.n_voxels), dtype=wp.float32)
            self._staging = wp.zeros((nworld, self.n_voxels), dtype=wp.float32, device="cpu",
                                     pinned=self.device.is_cuda)
        self._floor_bounds = int(settings.floor_bounds)
        self._hull_factor = 0.5 * COLLISION_DIAMETER
        self._friction = (settings.stick_speed ** 2, physics.material.friction_static,
                          physics.material.friction_dynamic) if settings.friction_dynamic else None

    def write(self, scale: np.ndarray) -> None:
        """Writes (nworld, n_voxels) scales, m, into the worlds' model fields (ScaleWriter's writes)."""
        if self.device.is_cuda:  # the previous step's copy out of the pinned staging buffer may still be queued
            wp.synchronize_device(self.device)
        self._staging.numpy()[:] = scale
        wp.copy(self._scale, self._staging)
        springs, voxels, friction = _kernels()
        with wp.ScopedDevice(self.device):
            if self.n_springs:
                wp.launch(springs, dim=(self.nworld, self.n_springs),
                          inputs=[self._scale, self._first, self._second, self._half_factor],
                          outputs=[self.m.tendon_lengthspring])
            wp.launch(voxels, dim=(self.nworld, self.n_voxels),
                      inputs=[self._scale, self._spheres, self._hulls, self._floor_bounds, self._hull_factor],
                      outputs=[self.m.geom_size, self.m.geom_rbound])
            if self._friction is not None:
                wp.launch(friction, dim=(self.nworld, self.n_voxels), inputs=[self.d.qvel, *self._friction],
                          outputs=[self.m.pair_friction])

    def step(self) -> None:
        """One physics step of every world."""
        with wp.ScopedDevice(self.device):
            mjw.step(self.m, self.d)

    def positions(self) -> np.ndarray:
        """(nworld, n_voxels, 3) voxel centres, m (float64 from Warp's float32 state)."""
        qpos = self.d.qpos.numpy().astype(np.float64)
        return self.model.body_pos[1:] + qpos.reshape(self.nworld, -1, 3)

    def reset(self, worlds: np.ndarray) -> None:
        """Resets the given worlds' state to the initial one (used for diverged worlds)."""
        mask = np.zeros(self.nworld, dtype=bool)
        mask[worlds] = True
        with wp.ScopedDevice(self.device):
            mjw.reset_data(self.m, self.d, reset=wp.array(mask, dtype=bool))

    def check_capacity(self) -> None:
        """Raises ContactCapacityError if any world overflowed its contact or constraint capacity."""
        overflow = self.d.overflow.numpy() & int(_capacity_flags())
        nacon = int(self.d.nacon.numpy()[0])
        if overflow.any() or nacon > self.d.naconmax:
            worlds = np.flatnonzero(overflow)
            raise ContactCapacityError(
                f"warp dropped contacts or constraints (overflow flags {sorted(set(overflow[worlds].tolist()))} in "
                f"{len(worlds)} worlds, {nacon} contacts for {self.d.naconmax} slots; nconmax {self.nconmax}, "
                f"njmax {self.njmax} per world): this is a bug in mjshift.simulate.warp's sizing")


def health(lattice, pos: np.ndarray, scale: np.ndarray, chunk: int = 512) -> tuple[np.ndarray, np.ndarray]:
    """The divergence test's two numbers per world, as the CPU engine computes them.

    Args:
      lattice: the springs (``Springs``).
      pos: (nworld, n_voxels, 3) voxel centres, m.
      scale: (nworld, n_voxels) the scales the last step's rest lengths came from, m.
      chunk: worlds per pass (bounds the temporaries at large nworld).

    Returns:
      (finite, strain): (nworld,) bool, all positions finite; (nworld,) the largest |length / rest - 1| of any
      spring (0 without springs, nan where a position is not finite).
    """
    first, second = lattice.pairs.T
    finite = np.isfinite(pos).all(axis=(1, 2))
    strain = np.zeros(len(pos))
    for lo in range(0, len(pos), chunk):
        part = slice(lo, lo + chunk)
        rest = lattice.rest_lengths(scale[part])  # (chunk, n_springs) m
        with np.errstate(invalid="ignore"):
            length = np.linalg.norm(pos[part, second] - pos[part, first], axis=-1)
            strain[part] = np.abs(length / rest - 1.0).max(axis=1, initial=0.0)
    return finite, strain


def evaluate(robots: Sequence[Robot], physics: Physics, nthread: int = 0, device=None) -> list[Outcome]:
    """Simulates robots on MuJoCo Warp and returns one Outcome each, in input order.

    Args:
      robots: any mix of structures; each structure's robots are the worlds of one Warp model.
      physics: the physics configuration (e.g. mjshift.physics.PRETRAIN).
      nthread: ignored (the CPU engine's thread count; kept for the same signature).
      device: Warp device or its name ("cpu", "cuda:0"); None: Warp's default (a GPU if there is one).
    """
    del nthread
    require()
    groups: dict[Structure, list[int]] = defaultdict(list)
    for index, robot in enumerate(robots):
        if not isinstance(robot, Robot):
            raise TypeError(f"robots[{index}] must be a Robot, got {type(robot).__name__}")
        groups[robot.structure].append(index)
    outcomes: list[Outcome | None] = [None] * len(robots)
    for indices in groups.values():
        for i, outcome in zip(indices, simulate([robots[i] for i in indices], physics, device)):
            outcomes[i] = outcome
    return outcomes


def simulate(robots: Sequence[Robot], physics: Physics, device=None, duration: float | None = None,
             batch: WarpBatch | None = None) -> list[Outcome]:
    """Simulates (nworld,) robots of one structure, one world each; returns their Outcomes.

    Args:
      robots: robots of one structure.
      physics: the physics configuration.
      device: Warp device or name; None: Warp's default.
      duration: simulated time, s; defaults to physics.duration.
      batch: a WarpBatch of this structure, physics and len(robots) worlds to reuse (its state is reset first);
        None builds one.
    """
    if not robots:
        return []
    structure = robots[0].structure
    if any(r.structure != structure for r in robots):
        raise ValueError("simulate() needs robots of one structure; use evaluate() for a mix")
    duration = physics.duration if duration is None else duration
    nworld = len(robots)
    if batch is None:
        batch = WarpBatch(structure, physics, nworld, device)
    else:
        if batch.nworld != nworld or batch.physics != physics or batch.n_voxels != structure.n_voxels:
            raise ValueError("batch was built for another structure, physics or number of robots")
        batch.reset(np.arange(nworld))
    model, lattice = batch.model, batch.lattice
    dt = model.opt.timestep
    start_step, end_step = measurement_window(physics.actuation.start_time, duration, dt)
    strain_limit = physics.mujoco.divergence_strain

    schedule = ScaleSchedule(np.stack([r.rest_size for r in robots]), np.stack([r.phase for r in robots]), physics)
    scale = schedule.last
    alive = np.ones(nworld, dtype=bool)
    reasons = [""] * nworld
    com_start = np.full((nworld, 3), np.nan)
    com_end = np.full((nworld, 3), np.nan)

    def check(pos: np.ndarray, used: np.ndarray) -> None:
        finite, strain = health(lattice, pos, used)
        dead = []
        for world in np.flatnonzero(alive):
            if not finite[world]:
                reasons[world] = "non-finite state"
            elif strain[world] > strain_limit:
                reasons[world] = f"spring strain above {strain_limit}"
            else:
                continue
            alive[world] = False
            dead.append(world)
        if dead:
            batch.reset(np.array(dead))

    for k in range(end_step):
        used = scale
        batch.write(used)
        batch.step()
        scale = schedule(k * dt)  # drives step k + 1
        if (k + 1) % CHECK_EVERY == 0 or k + 1 in (start_step, end_step):
            pos = batch.positions()
            check(pos, used)
            if k + 1 == start_step:
                com_start = pos.mean(axis=1)
            if k + 1 == end_step:
                com_end = pos.mean(axis=1)
            if not alive.any():
                break
    batch.check_capacity()

    outcomes = batch_outcomes(alive, reasons, com_start, com_end, physics.voxel_size)
    return outcomes

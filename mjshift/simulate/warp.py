"""The GPU engine: the CPU engine's robots stepped as the worlds of MuJoCo Warp models, the drive, the divergence
test and the centres of mass computed on the device.

Same contract as :func:`mjshift.simulate.mujoco.evaluate`: robots in, one :class:`Outcome` each out, in input
order. Robots are grouped by structure; a group runs in batches of at most ``batch_limit`` worlds, all of one size
(``batch_plan``: the fewest batches, the last padded with copies of its last robot), each batch one Warp Data on
one Warp Model of the structure built from the same compiled MuJoCo model (``mjshift.simulate.mujoco.compiled``);
world w of a batch is its robot w.

On the device, per world: the actuation schedule's state (the scales last computed, in float64, as
``ScaleSchedule.last``, and its per-voxel rest sizes and drive amplitudes, uploaded once per batch), the model
fields the scales drive, the physics state, a live flag and failure reason, the latest spring strain tested and
the centres of mass at the measurement window's two ends; and one step counter k. Each step is one fixed
sequence of launches (``WarpBatch._sequence``), in the CPU engine's order (the forces of step k use the scales
computed at the end of step k - 1):

1. the writes of ``mjshift.simulate.mujoco.ScaleWriter.write``, same formulas (float64 arithmetic, stored in
   Warp's float32 fields): spring rest lengths (``tendon_lengthspring``, (s_i + s_j) x 0.5 length factor, both
   columns), floor sphere radii 0.5 s (``geom_size[:, 0]``) and, with ``floor_bounds``, their ``geom_rbound``;
   with ``self_collision`` the hull radii 0.75 s and bounds; with ``friction_dynamic`` each floor pair's
   friction coefficient by its voxel's lateral speed;
2. ``mjw.step``;
3. the check kernel: at the CPU engine's check states (``mjshift.simulate.divergence.check_states``: every
   ``CHECK_EVERY`` steps and the window's two ends) the state test of ``mjshift.simulate.divergence`` on each live
   world, in float64 (a non-finite position; a spring strained beyond ``divergence_strain``, with the rest lengths
   of the scales the step used), recording divergence's reason codes, and at the window's ends the centre of mass
   (``divergence.centre_of_mass``: the plain mean of the voxel centres);
4. the schedule kernel: ``ScaleSchedule.__call__`` at t = k dt, operation for operation in float64 (the growth
   ramp, the drive from ``start_time``, the amplitude factor and both stateful clamps); measured on Warp's CPU
   device, equal to ScaleSchedule's scales bit for bit at every step (4 quadrupeds, 4.4 s, both clamps binding);
5. the counter to k + 1.

The sequence is captured once per batch in a graph (``wp.ScopedCapture``: a CUDA graph on a GPU; warp-lang 1.20
also captures on its CPU device, as its APIC operation stream replayed in C++) and replayed every step; the
batch's first step runs uncaptured, which loads the kernels' modules. ``graph=False`` launches the sequence from
Python instead: on Warp's CPU device both give the same outcomes bit for bit (tests/simulate/test_warp_device.py).

What crosses between host and device: per step, nothing. At each check state the live flags come back (4 bytes
a world); if a world has failed since the last check, every failed world is reset to the initial state
(``mjw.reset_data`` with a device-side mask; a failed world is not tested again). Once per batch: its rest sizes,
phases and drive amplitudes go up, and the flags, reasons and centres of mass come back with the overflow flags.

Cached per process (``_CACHE``; one lock, as a batch is stateful): the device Model per structure, physics and
device (``DeviceModel``; the ``MODEL_CACHE_SIZE`` most recent), and the most recent batch (its Data, arrays and
graph). Warp reads a batched model field at row ``world % rows``, so a model built for C worlds serves any batch
of up to C worlds on its first rows (every row a batch uses is rewritten before its first step); it is rebuilt
only for a larger batch. The cached batch is reused for the next batch of the same size, structure and physics:
reset by ``mjw.reset_data`` and its arrays refilled in place, so its graph stays valid. Cached batches, new batches
on a cached model and fresh ones give the same outcomes bit for bit (tests/simulate/test_warp_device.py).
Compiling the kernels (about 90 s the first time) is per process, and Warp caches it on disk.

Batch size (``batch_limit``): on a GPU, ``MEMORY_FRACTION`` of its free memory (plus what the cached batch, which
a new one replaces, holds) over ``per_world_bytes``: the growth from 1 world to 2 of a Data, of the Newton
solver's workspace that each ``mjw.step`` allocates (the dense Hessian and its factor: more than the Data) and of
the collision workspace, plus the world's rows of the batched model fields and the engine's own arrays; 1.41 MiB
for the quadruped (Data 0.62, solver 0.75), summed from the arrays Warp allocates. On Warp's CPU device a fixed
``CPU_MAX_WORLDS``; a ``max_worlds`` argument overrides both.

Checked in mujoco-warp 4.0.0 and 4.1.0 (``types.py``, ``io.put_model``, ``collision_driver.py``):

- ``tendon_lengthspring``, ``geom_size``, ``geom_rbound`` and ``pair_friction`` are batched model fields (their
  array spec starts with ``*``), so ``put_model(..., batch_sizes={name: rows})`` gives each world its own row;
  kernels read row ``world % rows``.
- The Euler and implicitfast integrators, Newton's solver, pyramidal and elliptic cones (with ``impratio``),
  ``pair_solreffriction``, spatial and fixed tendons with springs and damping, slide joints, and explicit
  sphere-plane and sphere-sphere ``<pair>``s are supported. No physics of ``mjshift.physics.MujocoPhysics`` is
  refused for lack of support.
- Explicit pairs go through Warp's broadphase filter, whose default (plane | sphere | OBB) tests the OBB against
  ``geom_aabb``: the box compiled at the nominal size, which nothing here rewrites. MuJoCo C tests explicit pairs
  against the bounding spheres only (``mj_collideGeoms``: ``mj_filterSphere``), so a hull grown past its nominal
  radius would lose contacts in Warp that C finds. This engine sets ``opt.broadphase_filter`` to plane | sphere,
  C's test for pairs.
- Warp's Data and Model are float32 on every device, the CPU device included (``float`` in its kernels); MuJoCo C
  is float64. Trajectories drift apart slowly, so the engines agree on displacements to a float32 tolerance, not
  bit for bit (tests/simulate/test_warp.py states it). This engine's own kernels (schedule, writes, checks,
  centres of mass) compute in float64 from the float32 state.
- ``opt.tolerance`` is raised by ``put_model`` to at least 1e-6 (C: 1e-8 here) for float32. Setting it back to
  1e-8 changed nothing measurable (3 x 2 x 2 block, 0.45 s).
- The Newton solver needs more iterations in float32 on the default lattice (``FLOAT32_SOLVER_ITERATIONS``).
- ``implicitfast`` is accepted by ``put_model`` but has not been compared with C here.

Contacts: each explicit pair makes at most one contact (sphere-plane and sphere-sphere give one), so ``nconmax`` is
the number of pairs and ``njmax`` the sum of their constraint rows (condim 1: 1; condim 3: 3 elliptic, 4
pyramidal): no contact or row can be dropped. That is checked, not assumed: after the run, any live world whose
``Data.overflow`` capacity flags are set (dropped contacts or rows; not the solver's iteration cap), or a
contact count above the capacity, raises :class:`ContactCapacityError`.

Divergence, as the CPU engine: at its check states a robot with a non-finite position or a spring strained beyond
``divergence_strain`` gets ``Outcome.failed`` with the CPU engine's reason (the text of its code in
``divergence.REASONS``); its world is then reset (so it stays finite) and never tested again. A batch whose robots
have all failed stops at that check. MuJoCo C's warnings have no Warp counterpart.

Warp's global configuration is the user's: importing this module changes nothing in ``wp.config``. While this
module's functions run Warp (``quiet``), its start-up banner and per-module load lines are off (they would land in
every command's output); the user's log level is restored when the outermost of them returns.

Measurements and open work: docs/gpu.md.
"""

from __future__ import annotations

from collections import OrderedDict, defaultdict
import dataclasses
import functools
import math
import threading
from typing import ContextManager, Sequence

import numpy as np

from mjshift.actuation import drive_damping
from mjshift.errors import ConfigurationError, MjshiftError
from mjshift.fitness import measurement_window
from mjshift.mjcf import voxel_geoms
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate import divergence
from mjshift.simulate.divergence import CHECK_EVERY, REASONS  # noqa: F401 - REASONS: its old home was here
from mjshift.simulate.mujoco import compiled
from mjshift.simulate.outcome import Outcome, batch_outcomes
from mjshift.simulate.shared_setting import SharedSetting
from mjshift.structure import Structure
from mjshift.structure.springs import COLLISION_DIAMETER

try:  # the optional extra: pip install -e ".[gpu]"
    import mujoco_warp as mjw
    import warp as wp
except ImportError as error:  # pragma: no cover - exercised by the missing-extra test
    mjw = wp = None
    _IMPORT_ERROR: ImportError | None = error
else:
    _IMPORT_ERROR = None

INSTALL_HINT = 'pip install -e ".[gpu]"'

FLOAT32_SOLVER_ITERATIONS = 16
"""The least cap on Warp's Newton iterations (the physics' ``solver_iterations`` if larger): in float32 the
default lattice's stiff friction rows need more iterations than C's float64 solve to converge to the same
accelerations (docs/gpu.md: 4 gave 0.8-3.4 % displacement differences on the quadruped in 0.45 s, 16 gave
2e-6)."""

CPU_MAX_WORLDS = 256
"""Worlds per batch on Warp's CPU device: a fixed cap, not derived from memory (per_world_bytes: 1.4 MiB a
quadruped world); what limits the CPU device is its speed, 28 ms a step for 8 quadrupeds on this 2-core host."""

MEMORY_FRACTION = 0.8
"""The share of a GPU's free memory (``Device.free_memory``, plus what this engine's cached batch holds) that one
batch's worlds may take; the rest is left for Warp's temporaries, the CUDA graph and other users of the GPU."""

MODEL_CACHE_SIZE = 4
"""Device models (one per structure, physics and device) kept between calls; only the most recent batch (a
model's Data and per-world arrays) is kept."""



class ContactCapacityError(MjshiftError, RuntimeError):
    """Warp dropped contacts or constraint rows: its capacity was too small (should not occur; see the module
    docstring for how it is sized)."""


def _raise_log_level() -> dict:
    """Sets wp.config's log level to at least WARNING (and ``quiet`` where a release has it); returns the values
    it replaced, by name ({} without the extra)."""
    saved = {}
    if wp is not None:
        if hasattr(wp.config, "log_level"):
            saved["log_level"] = wp.config.log_level
            wp.config.log_level = max(wp.config.log_level, getattr(wp, "LOG_WARNING", 30))
        if hasattr(wp.config, "quiet"):
            saved["quiet"] = wp.config.quiet
            wp.config.quiet = True
    return saved


def _restore_config(saved: dict) -> None:
    for name, value in saved.items():
        setattr(wp.config, name, value)


_QUIET = SharedSetting(_raise_log_level, _restore_config)


def quiet() -> ContextManager[None]:
    """Warp's start-up banner and per-module load lines off while the block runs: ``wp.config.log_level`` at least
    WARNING (warp-lang 1.20 prints them at INFO) and, in releases before it that have it, ``wp.config.quiet``
    True. The settings are the process's: they are set when the first block (of any thread) enters and the user's
    values restored when the last one leaves (a SharedSetting). Without the extra, nothing is set."""
    return _QUIET.held()


def _quietly(function):
    """``function`` run inside ``quiet()``."""
    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        with quiet():
            return function(*args, **kwargs)
    return wrapper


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
    """The engine's Warp kernels (defined on first use: warp may be absent), as a namespace."""
    f64 = wp.float64
    non_finite, over_strained = divergence.NON_FINITE, divergence.STRAIN  # the check kernel's reason codes

    @wp.kernel
    def write_springs(scale: wp.array2d(dtype=wp.float64), first: wp.array(dtype=wp.int32),
                      second: wp.array(dtype=wp.int32), half_factor: wp.array(dtype=wp.float64),
                      lengthspring: wp.array2d(dtype=wp.vec2)):
        """ScaleWriter.write's rest lengths (Springs.rest_lengths): (s_i + s_j) (0.5 g_n) in float64, stored in
        float32 in both columns; dim (nworld, n_springs)."""
        w, n = wp.tid()
        rest = wp.float32((scale[w, first[n]] + scale[w, second[n]]) * half_factor[n])
        lengthspring[w, n] = wp.vec2(rest, rest)

    @wp.kernel
    def write_voxels(scale: wp.array2d(dtype=wp.float64), spheres: wp.array(dtype=wp.int32),
                     hulls: wp.array(dtype=wp.int32), floor_bounds: int, hull_factor: wp.float64,
                     geom_size: wp.array2d(dtype=wp.vec3), geom_rbound: wp.array2d(dtype=float)):
        """ScaleWriter.write's radii: floor sphere 0.5 s (and its bound with floor_bounds); hull radius
        hull_factor s and its bound (hulls[v] >= 0 only with self-collision); dim (nworld, n_voxels)."""
        w, v = wp.tid()
        s = scale[w, v]
        g = spheres[v]
        size = geom_size[w, g]
        radius = wp.float32(s * f64(0.5))
        geom_size[w, g] = wp.vec3(radius, size[1], size[2])
        if floor_bounds != 0:
            geom_rbound[w, g] = radius
        h = hulls[v]
        if h >= 0:
            hull_size = geom_size[w, h]
            hull_radius = wp.float32(s * hull_factor)
            geom_size[w, h] = wp.vec3(hull_radius, hull_size[1], hull_size[2])
            geom_rbound[w, h] = hull_radius

    @wp.kernel
    def write_friction(qvel: wp.array2d(dtype=float), stick2: float, mu_static: float, mu_dynamic: float,
                       pair_friction: wp.array2d(dtype=wp.types.vector(length=5, dtype=wp.float32))):
        """ScaleWriter.write's friction switching: floor pair v's sliding coefficients mu_dynamic if voxel v's
        lateral speed^2 > stick2, else mu_static; dim (nworld, n_voxels)."""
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

    @wp.kernel
    def schedule(step: wp.array(dtype=wp.int32), dt: wp.float64, size: wp.float64, growth_time: wp.float64,
                 start_time: wp.float64, two_pi_f: wp.float64, low: wp.float64, high: wp.float64,
                 rest: wp.array2d(dtype=wp.float64), amp_cos: wp.array2d(dtype=wp.float64),
                 amp_sin: wp.array2d(dtype=wp.float64), last: wp.array2d(dtype=wp.float64)):
        """ScaleSchedule.__call__(t) at t = step[0] dt, in float64, operation for operation: the target of
        ScaleSchedule.target (growth_fraction's ramp, drive_on's start, the angle-sum drive), then the stateful
        clamps (a shrinking voxel below low or a growing one above high keeps its last scale); dim
        (nworld, n_voxels)."""
        w, v = wp.tid()
        t = f64(step[0]) * dt
        c = f64(1.0)
        if growth_time > f64(0.0):
            c = wp.min(f64(1.0), t / growth_time)
        new = size + c * (rest[w, v] - size)
        if t >= start_time:
            angle = two_pi_f * t
            new = new + amp_cos[w, v] * wp.sin(angle) + amp_sin[w, v] * wp.cos(angle)
        old = last[w, v]
        keep = (new < old and new < low) or (new > old and new > high)
        if not keep:
            last[w, v] = new

    @wp.kernel
    def check(step: wp.array(dtype=wp.int32), window: wp.array(dtype=wp.int32), strain_limit: wp.float64,
              qpos: wp.array2d(dtype=float), origin: wp.array(dtype=wp.vec3d), first: wp.array(dtype=wp.int32),
              second: wp.array(dtype=wp.int32), half_factor: wp.array(dtype=wp.float64),
              scale: wp.array2d(dtype=wp.float64), alive: wp.array(dtype=wp.int32),
              reason: wp.array(dtype=wp.int32), strain: wp.array(dtype=wp.float64),
              com_start: wp.array(dtype=wp.vec3d), com_end: wp.array(dtype=wp.vec3d)):
        """After step step[0] (state step[0] + 1), if that is a check state (a multiple of window[0], or the
        measurement window's ends window[1], window[2]): divergence.state_reasons on each live world (a non-finite
        position: reason divergence.NON_FINITE; the largest spring strain |length / rest - 1|, rest from the scales
        this step used, above strain_limit: divergence.STRAIN), then divergence.centre_of_mass at the window's
        ends; dim (nworld,)."""
        w = wp.tid()
        state = step[0] + 1
        if state % window[0] != 0 and state != window[1] and state != window[2]:
            return
        n_voxels = origin.shape[0]
        if alive[w] != 0:
            finite = int(1)
            for q in range(3 * n_voxels):
                if not wp.isfinite(qpos[w, q]):
                    finite = int(0)
            if finite == 0:
                alive[w] = 0
                reason[w] = wp.static(non_finite)
            else:
                worst = f64(0.0)
                for n in range(first.shape[0]):
                    i = first[n]
                    j = second[n]
                    a = origin[i] + wp.vec3d(f64(qpos[w, 3 * i]), f64(qpos[w, 3 * i + 1]), f64(qpos[w, 3 * i + 2]))
                    b = origin[j] + wp.vec3d(f64(qpos[w, 3 * j]), f64(qpos[w, 3 * j + 1]), f64(qpos[w, 3 * j + 2]))
                    rest = (scale[w, i] + scale[w, j]) * half_factor[n]
                    worst = wp.max(worst, wp.abs(wp.length(b - a) / rest - f64(1.0)))
                strain[w] = worst
                if worst > strain_limit:
                    alive[w] = 0
                    reason[w] = wp.static(over_strained)
        if state == window[1] or state == window[2]:
            total = wp.vec3d(f64(0.0), f64(0.0), f64(0.0))
            for v in range(n_voxels):
                total += origin[v] + wp.vec3d(f64(qpos[w, 3 * v]), f64(qpos[w, 3 * v + 1]), f64(qpos[w, 3 * v + 2]))
            com = total / f64(n_voxels)
            if state == window[1]:
                com_start[w] = com
            if state == window[2]:
                com_end[w] = com

    @wp.kernel
    def advance(step: wp.array(dtype=wp.int32)):
        """step[0] += 1; dim 1."""
        step[0] = step[0] + 1

    @wp.kernel
    def dead_mask(alive: wp.array(dtype=wp.int32), dead: wp.array(dtype=bool)):
        """dead[w] = not alive[w]; dim (nworld,)."""
        w = wp.tid()
        dead[w] = alive[w] == 0

    return dataclasses.make_dataclass("Kernels", [
        "write_springs", "write_voxels", "write_friction", "schedule", "check", "advance", "dead_mask"])(
        write_springs, write_voxels, write_friction, schedule, check, advance, dead_mask)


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


def _batched_fields(physics: Physics) -> tuple[str, ...]:
    """The Model fields with one row per world: those the per-step kernels write."""
    names = ("tendon_lengthspring", "geom_size", "geom_rbound")
    return names + ("pair_friction",) if physics.mujoco.friction_dynamic else names


def _host_model(structure: Structure, physics: Physics, solver: str | None):
    """The compiled MuJoCo model (a copy with another constraint solver for benchmarks) and its springs."""
    model, lattice = compiled(structure, physics)
    if solver is not None:  # benchmarks only: another constraint solver than the physics' Newton
        import copy

        import mujoco

        solvers = {"newton": mujoco.mjtSolver.mjSOL_NEWTON, "cg": mujoco.mjtSolver.mjSOL_CG}
        if solver not in solvers:
            raise ConfigurationError(f"solver must be one of {tuple(solvers)}, got {solver!r}")
        model = copy.copy(model)
        model.opt.solver = solvers[solver]
    return model, lattice


class DeviceModel:
    """One structure's MuJoCo Warp Model on a device, for batches of up to ``capacity`` worlds, and the constant
    arrays of the per-step kernels.

    The batched fields (``_batched_fields``) have ``capacity`` rows. Warp reads a batched field's row
    ``world % rows``, so a Data of nworld <= capacity worlds uses the first nworld rows and the rest lie idle: one
    model serves batches of any size up to its capacity (every row a batch uses is rewritten before its first step).

    Args:
      structure, physics: what to build (compiled with ``mjshift.simulate.mujoco.compiled``).
      capacity: rows of the batched fields, >= the largest batch.
      device: a Warp device or its name; None: Warp's default.
      solver: None (the physics' Newton solver) or "newton" / "cg" (for benchmarks).
      iterations: the solver's iteration cap; None: max(physics' solver_iterations, FLOAT32_SOLVER_ITERATIONS).
    """

    @_quietly
    def __init__(self, structure: Structure, physics: Physics, capacity: int, device=None,
                 solver: str | None = None, iterations: int | None = None):
        require()
        if capacity < 1:
            raise ValueError(f"capacity must be at least 1, got {capacity}")
        self.structure, self.physics, self.capacity, self.solver = structure, physics, int(capacity), solver
        self.model, self.lattice = _host_model(structure, physics, solver)
        self.device = wp.get_device(device)
        self.n_voxels = structure.n_voxels
        self.n_springs = len(self.lattice)
        self.nconmax, self.njmax = constraint_capacity(self.model)
        settings = physics.mujoco
        if iterations is None:
            iterations = max(settings.solver_iterations, FLOAT32_SOLVER_ITERATIONS)
        self.iterations = int(iterations)
        with wp.ScopedDevice(self.device):
            self.m = mjw.put_model(self.model, batch_sizes={name: self.capacity for name in _batched_fields(physics)})
            # MuJoCo C filters explicit pairs by bounding spheres (and the plane test) only; see the docstring
            self.m.opt.broadphase_filter = mjw.BroadphaseFilter.PLANE | mjw.BroadphaseFilter.SPHERE
            # the iteration cap may be reached (as in C): warn of dropped contacts and rows only
            self.m.opt.warn_overflow = int(_capacity_flags())
            self.m.opt.iterations = self.iterations
            spheres, hulls = voxel_geoms(physics)
            geom_ids = np.arange(self.model.ngeom)
            hull_ids = geom_ids[hulls] if hulls is not None else np.full(self.n_voxels, -1)
            self.spheres = wp.array(geom_ids[spheres].astype(np.int32))
            self.hulls = wp.array(hull_ids.astype(np.int32))
            self.first = wp.array(self.lattice.pairs[:, 0].astype(np.int32))
            self.second = wp.array(self.lattice.pairs[:, 1].astype(np.int32))
            self.half_factor = wp.array(0.5 * self.lattice.length_factor, dtype=wp.float64)
            self.origin = wp.array(self.model.body_pos[1:], dtype=wp.vec3d)  # nominal voxel centres, m
        self.floor_bounds = int(settings.floor_bounds)
        self.hull_factor = 0.5 * COLLISION_DIAMETER
        self.friction = (settings.stick_speed ** 2, physics.material.friction_static,
                         physics.material.friction_dynamic) if settings.friction_dynamic else None


def _nbytes(value, seen=None) -> int:
    """Bytes of the Warp arrays in a (nested) dataclass of mujoco-warp."""
    seen = set() if seen is None else seen
    if isinstance(value, wp.array):
        if id(value) in seen:
            return 0
        seen.add(id(value))
        return int(value.capacity or 0)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return sum(_nbytes(getattr(value, f.name), seen) for f in dataclasses.fields(value))
    return 0


ENGINE_ARRAYS_PER_WORLD = 4
"""The engine's own (nworld, n_voxels) float64 arrays: scales, rest sizes and the drive's two amplitudes."""


@functools.lru_cache(maxsize=16)
@_quietly
def per_world_bytes(structure: Structure, physics: Physics, device_name: str) -> int:
    """Device bytes one more world of this structure takes, each part the growth from 1 world to 2, allocated
    once here: its Data; the constraint solver's workspace, which ``mjw.step`` allocates afresh each step (in a
    graph: once, at capture), the largest of the step's temporaries (Newton's dense Hessian and its factor);
    the collision workspace; its rows of the batched model fields and the engine's per-world arrays. The step's
    other temporaries (nv-sized arrays of the integrator) are left to MEMORY_FRACTION's margin."""
    require()
    from mujoco_warp._src import collision_core, solver  # the step's own workspace factories

    # mujoco-warp 4.1 names it create_solver_context, 4.0 _create_solver_context (same arguments)
    solver_context = getattr(solver, "create_solver_context", None) or solver._create_solver_context

    model, _ = compiled(structure, physics)
    nconmax, njmax = constraint_capacity(model)
    grown = []
    with wp.ScopedDevice(wp.get_device(device_name)):
        m = mjw.put_model(model)
        for nworld in (1, 2):
            d = mjw.make_data(model, nworld=nworld, nconmax=nconmax, njmax=njmax)
            grown.append(_nbytes(d) + _nbytes(solver_context(m, d, inplace_cholesky=True))
                         + _nbytes(collision_core.create_collision_context(d.naconmax)))
    rows = {"tendon_lengthspring": 8 * model.ntendon, "geom_size": 12 * model.ngeom, "geom_rbound": 4 * model.ngeom,
            "pair_friction": 20 * model.npair}
    fields = sum(rows[name] for name in _batched_fields(physics))
    return (grown[1] - grown[0]) + fields + 8 * ENGINE_ARRAYS_PER_WORLD * structure.n_voxels + 64


@_quietly
def batch_limit(structure: Structure, physics: Physics, device=None, max_worlds: int | None = None) -> int:
    """The most worlds one batch of this structure may have on a device.

    ``max_worlds`` if given; on the CPU device CPU_MAX_WORLDS; on a GPU, MEMORY_FRACTION of its free memory (plus
    what this engine's cached batch holds, which a new batch replaces) over ``per_world_bytes``. Memory that
    Warp's pool keeps below its release threshold is not counted as free, so the estimate errs small.
    """
    if max_worlds is not None:
        if int(max_worlds) < 1:
            raise ValueError(f"max_worlds must be at least 1, got {max_worlds}")
        return int(max_worlds)
    require()
    device = wp.get_device(device)
    if not device.is_cuda:
        return CPU_MAX_WORLDS
    wp.synchronize_device(device)
    held = _CACHE.held_bytes(device)
    per_world = per_world_bytes(structure, physics, device.alias)
    return max(1, int(MEMORY_FRACTION * (device.free_memory + held) // per_world))


def batch_plan(n: int, limit: int) -> tuple[int, int]:
    """(batches, worlds per batch) for n robots with at most limit worlds per batch: the fewest batches, all of
    one size (the last padded), so one Data serves them all."""
    if n < 1 or limit < 1:
        raise ValueError(f"need n >= 1 and limit >= 1, got {n} and {limit}")
    batches = -(-n // limit)
    return batches, -(-n // batches)


_check_states = divergence.check_states
"""(end_step + 1,) bool: the states after which the check kernel tests divergence (as the CPU engine)."""


class WarpBatch:
    """One structure's robots as the worlds of one Warp model: the per-step kernels and the device state.

    On the device per world: the schedule's state (scales, rest sizes, the drive's amplitudes), the live flag and
    failure reason, the last strain tested and the centres of mass at the window's ends; one step counter.
    ``advance`` runs one step's sequence (write kernels, ``mjw.step``, check kernel, schedule kernel, counter):
    with ``graph`` (the default) it is captured once in a graph and replayed.

    Args:
      structure: the robots' structure.
      physics: the physics (compiled with ``mjshift.simulate.mujoco.compiled``).
      nworld: number of worlds (robots).
      device: a Warp device or its name ("cpu", "cuda:0"); None: Warp's default device (ignored with model).
      solver, iterations: as DeviceModel's (ignored with model).
      model: a DeviceModel of this structure and physics with capacity >= nworld to share; None builds one.
      graph: capture the step in a graph and replay it (default); False launches each step's kernels from
        Python. Both give the same results bit for bit on Warp's CPU device (tests/simulate/test_warp.py); Warp
        1.20 replays a CPU capture in C++, 1.5x (quadruped) to 20x (small bodies) faster there.
    """

    @_quietly
    def __init__(self, structure: Structure, physics: Physics, nworld: int, device=None, solver: str | None = None,
                 iterations: int | None = None, model: DeviceModel | None = None, graph: bool = True):
        require()
        if model is None:
            model = DeviceModel(structure, physics, nworld, device, solver, iterations)
        elif model.structure != structure or model.physics != physics or model.capacity < nworld:
            raise ValueError("model was built for another structure or physics, or for fewer worlds")
        self.device_model = model
        self.structure, self.physics, self.nworld = structure, physics, int(nworld)
        self.model, self.lattice, self.m, self.device = model.model, model.lattice, model.m, model.device
        self.n_voxels, self.n_springs = model.n_voxels, model.n_springs
        self.graph_enabled = bool(graph)
        self._graph = None
        self._eager_steps = 0
        shape = (self.nworld, self.n_voxels)
        with wp.ScopedDevice(self.device):
            self.d = mjw.make_data(self.model, nworld=self.nworld, nconmax=model.nconmax, njmax=model.njmax)
            self.scale = wp.full(shape, physics.voxel_size, dtype=wp.float64)
            """(nworld, n_voxels) the scales the next step's writes use (ScaleSchedule.last), m."""
            self._rest = wp.full(shape, physics.voxel_size, dtype=wp.float64)
            self._amp_cos = wp.zeros(shape, dtype=wp.float64)
            self._amp_sin = wp.zeros(shape, dtype=wp.float64)
            self.alive = wp.ones(self.nworld, dtype=wp.int32)
            self.reason = wp.zeros(self.nworld, dtype=wp.int32)
            self.strain = wp.zeros(self.nworld, dtype=wp.float64)
            """(nworld,) the largest spring strain at the latest check of each live world."""
            self.com_start = wp.zeros(self.nworld, dtype=wp.vec3d)
            self.com_end = wp.zeros(self.nworld, dtype=wp.vec3d)
            self.step_index = wp.zeros(1, dtype=wp.int32)
            """(1,) the steps taken since load: the schedule's time is step_index dt."""
            self._window = wp.array(np.array([CHECK_EVERY, 0, 0], dtype=np.int32))
            self._dead = wp.zeros(self.nworld, dtype=bool)
        self.window = (0, 0)
        """(start_step, end_step) of the latest load."""

    @property
    def graph_used(self) -> bool:
        """Whether the step has been captured in a graph (and later steps replay it)."""
        return self._graph is not None

    @_quietly
    def load(self, rest_size: np.ndarray, phase: np.ndarray, duration: float | None = None) -> None:
        """Resets every world to the initial state and the schedule to t = 0 for new robots.

        Args:
          rest_size, phase: (nworld, n_voxels) each world's rest sizes, m, and phases, cycles.
          duration: the simulated time, s, whose measurement window the check kernel uses; None:
            physics.duration.
        """
        physics = self.physics
        rest_size = np.asarray(rest_size, dtype=float)
        phase = np.asarray(phase, dtype=float)
        if rest_size.shape != (self.nworld, self.n_voxels) or phase.shape != rest_size.shape:
            raise ValueError(f"rest_size and phase must be ({self.nworld}, {self.n_voxels}), got {rest_size.shape} "
                             f"and {phase.shape}")
        duration = physics.duration if duration is None else duration
        self.window = measurement_window(physics.actuation.start_time, duration, self.model.opt.timestep)
        # ScaleSchedule.__init__'s per-voxel constants, the same numpy operations
        amplitude = drive_damping(rest_size, physics.voxel_size) * physics.actuation.amplitude
        angle = 2.0 * math.pi * phase
        with wp.ScopedDevice(self.device):
            mjw.reset_data(self.m, self.d)
            self._rest.assign(rest_size)
            self._amp_cos.assign(amplitude * np.cos(angle))
            self._amp_sin.assign(amplitude * np.sin(angle))
            self.scale.fill_(physics.voxel_size)  # ScaleSchedule.reset: every voxel at L
            self.alive.fill_(1)
            self.reason.zero_()
            self.strain.zero_()
            self.com_start.fill_(wp.vec3d(np.nan, np.nan, np.nan))
            self.com_end.fill_(wp.vec3d(np.nan, np.nan, np.nan))
            self.step_index.zero_()
            self._window.assign(np.array([CHECK_EVERY, *self.window], dtype=np.int32))

    @_quietly
    def write(self) -> None:
        """Writes the current scales into the worlds' model fields (ScaleWriter.write's writes)."""
        kernels, model = _kernels(), self.device_model
        if self.n_springs:
            wp.launch(kernels.write_springs, dim=(self.nworld, self.n_springs),
                      inputs=[self.scale, model.first, model.second, model.half_factor],
                      outputs=[self.m.tendon_lengthspring], device=self.device)
        wp.launch(kernels.write_voxels, dim=(self.nworld, self.n_voxels),
                  inputs=[self.scale, model.spheres, model.hulls, model.floor_bounds, model.hull_factor],
                  outputs=[self.m.geom_size, self.m.geom_rbound], device=self.device)
        if model.friction is not None:
            wp.launch(kernels.write_friction, dim=(self.nworld, self.n_voxels), inputs=[self.d.qvel, *model.friction],
                      outputs=[self.m.pair_friction], device=self.device)

    @_quietly
    def schedule(self) -> None:
        """Advances the scales to t = step_index dt (ScaleSchedule.__call__), on the device."""
        act, size = self.physics.actuation, self.physics.voxel_size
        wp.launch(_kernels().schedule, dim=(self.nworld, self.n_voxels),
                  inputs=[self.step_index, float(self.model.opt.timestep), size, act.growth_time, act.start_time,
                          2.0 * math.pi * act.frequency, act.min_scale * size, act.max_scale * size, self._rest,
                          self._amp_cos, self._amp_sin],
                  outputs=[self.scale], device=self.device)

    def _sequence(self) -> None:
        """One step k of every world, as mjshift.simulate.mujoco.simulate orders it: the writes of the scales
        computed after step k - 1, the physics step, the check of state k + 1 (with the scales the step used),
        the scales at t = k dt for step k + 1, and the counter to k + 1."""
        kernels, model = _kernels(), self.device_model
        self.write()
        with wp.ScopedDevice(self.device):
            mjw.step(self.m, self.d)
        wp.launch(kernels.check, dim=self.nworld,
                  inputs=[self.step_index, self._window, float(self.physics.mujoco.divergence_strain), self.d.qpos,
                          model.origin, model.first, model.second, model.half_factor, self.scale],
                  outputs=[self.alive, self.reason, self.strain, self.com_start, self.com_end], device=self.device)
        self.schedule()
        wp.launch(kernels.advance, dim=1, inputs=[self.step_index], device=self.device)

    def advance(self) -> None:
        """One step of every world (``_sequence``). With graphs, the first step of the batch's life runs eagerly
        (it loads the kernels' modules), the second is captured and later ones replay the capture."""
        if self._graph is not None:
            wp.capture_launch(self._graph)
            return
        with quiet():  # the first steps load modules
            if not self.graph_enabled or self._eager_steps == 0:
                self._sequence()
                self._eager_steps += 1
            else:
                with wp.ScopedCapture(device=self.device) as capture:
                    self._sequence()
                self._graph = capture.graph
                wp.capture_launch(self._graph)  # a capture records without running (CUDA and Warp's CPU device)

    def advance_checked(self, check: bool, alive: np.ndarray) -> np.ndarray:
        """One step (``advance``); at a check state (``check``) the (nworld,) live flags are read back and worlds that
        failed since ``alive`` are reset. Returns the live flags: the new ones at a check state, else ``alive``."""
        self.advance()
        if not check:
            return alive
        now = self.live()
        if (alive & ~now).any():
            self.reset_dead()
        return now

    def live(self) -> np.ndarray:
        """(nworld,) bool: the worlds no check has failed (copied back: nworld int32)."""
        return self.alive.numpy() != 0

    @_quietly
    def reset_dead(self) -> None:
        """Resets every failed world's state to the initial one, so it stays finite (its outcome is decided)."""
        wp.launch(_kernels().dead_mask, dim=self.nworld, inputs=[self.alive], outputs=[self._dead],
                  device=self.device)
        with wp.ScopedDevice(self.device):
            mjw.reset_data(self.m, self.d, reset=self._dead)

    def positions(self) -> np.ndarray:
        """(nworld, n_voxels, 3) voxel centres, m (float64 from Warp's float32 state; for tests and diagnosis:
        the engine itself reads no positions back)."""
        qpos = self.d.qpos.numpy().astype(np.float64)
        return self.model.body_pos[1:] + qpos.reshape(self.nworld, -1, 3)

    def outcomes(self, nrobot: int | None = None) -> list[Outcome]:
        """The first nrobot worlds' (default: all) Outcomes from the device's verdicts and centres of mass."""
        nrobot = self.nworld if nrobot is None else nrobot
        alive = self.live()[:nrobot]
        limit = self.physics.mujoco.divergence_strain
        reasons = [divergence.reason(code, limit=limit) for code in self.reason.numpy()[:nrobot]]
        com_start, com_end = self.com_start.numpy()[:nrobot], self.com_end.numpy()[:nrobot]
        return batch_outcomes(alive, reasons, com_start, com_end, self.physics.voxel_size)

    def check_capacity(self) -> None:
        """Raises ContactCapacityError if any live world overflowed its contact or constraint capacity (a failed
        world's contacts decide nothing)."""
        overflow = self.d.overflow.numpy() & int(_capacity_flags())
        overflow[~self.live()] = 0
        nacon = int(self.d.nacon.numpy()[0])
        if overflow.any() or nacon > self.d.naconmax:
            worlds = np.flatnonzero(overflow)
            raise ContactCapacityError(
                f"warp dropped contacts or constraints (overflow flags {sorted(set(overflow[worlds].tolist()))} in "
                f"{len(worlds)} worlds, {nacon} contacts for {self.d.naconmax} slots; nconmax "
                f"{self.device_model.nconmax}, njmax {self.device_model.njmax} per world): this is a bug in "
                f"mjshift.simulate.warp's sizing")

    def run(self, robots: Sequence[Robot], duration: float | None = None) -> list[Outcome]:
        """Simulates up to nworld robots of this structure (the spare worlds repeat the last robot) and returns
        their Outcomes. Crossing per step: nothing; at each check state, the live flags (nworld int32)."""
        if not 0 < len(robots) <= self.nworld:
            raise ValueError(f"need 1 to {self.nworld} robots, got {len(robots)}")
        if any(r.structure != self.structure for r in robots):
            raise ValueError("the robots' structure is not the batch's")
        rest_size = np.stack([r.rest_size for r in robots])
        phase = np.stack([r.phase for r in robots])
        spare = self.nworld - len(robots)
        rest_size = np.concatenate([rest_size, np.repeat(rest_size[-1:], spare, axis=0)])
        phase = np.concatenate([phase, np.repeat(phase[-1:], spare, axis=0)])
        self.load(rest_size, phase, duration)
        start_step, end_step = self.window
        due = divergence.check_states(start_step, end_step)
        alive = np.ones(self.nworld, dtype=bool)
        for k in range(end_step):
            alive = self.advance_checked(due[k + 1], alive)
            if due[k + 1] and not alive[:len(robots)].any():
                break
        self.check_capacity()
        return self.outcomes(len(robots))


class _Cache:
    """The device models (MODEL_CACHE_SIZE, least recently used dropped) and the most recent batch, per process;
    one lock, as a batch is stateful."""

    def __init__(self):
        self.lock = threading.RLock()
        self.models: OrderedDict = OrderedDict()
        self.batch: WarpBatch | None = None

    def held_bytes(self, device) -> int:
        """Device bytes of the cached batch's worlds on this device (0 if none)."""
        batch = self.batch
        if batch is None or batch.device != device:
            return 0
        return batch.nworld * per_world_bytes(batch.structure, batch.physics, device.alias)

    def batch_for(self, structure: Structure, physics: Physics, nworld: int, device, graph: bool) -> WarpBatch:
        """A batch of nworld worlds: the cached one if it matches, else a new one on the cached model (rebuilt
        with capacity nworld if it has fewer rows)."""
        key = (structure, physics, device.alias)
        batch = self.batch
        if (batch is not None and (batch.structure, batch.physics, batch.device.alias) == key
                and batch.nworld == nworld and batch.graph_enabled == graph):
            return batch
        self.batch = batch = None  # its memory goes before the new batch's is allocated
        model = self.models.pop(key, None)
        if model is None or model.capacity < nworld:
            model = DeviceModel(structure, physics, nworld, device)
        self.models[key] = model
        while len(self.models) > MODEL_CACHE_SIZE:
            self.models.popitem(last=False)
        self.batch = WarpBatch(structure, physics, nworld, model=model, graph=graph)
        return self.batch

    def clear(self) -> None:
        with self.lock:
            self.models.clear()
            self.batch = None


_CACHE = _Cache()


def clear_cache() -> None:
    """Drops the cached device models and batch (their device memory is freed with them)."""
    _CACHE.clear()


def evaluate(robots: Sequence[Robot], physics: Physics, nthread: int = 0, device=None,
             max_worlds: int | None = None, graph: bool = True) -> list[Outcome]:
    """Simulates robots on MuJoCo Warp and returns one Outcome each, in input order.

    Args:
      robots: any mix of structures; each structure's robots are the worlds of one Warp model, in batches of at
        most ``batch_limit`` worlds.
      physics: the physics configuration (e.g. mjshift.physics.PRETRAIN).
      nthread: ignored (the CPU engine's thread count; kept for the same signature).
      device: Warp device or its name ("cpu", "cuda:0"); None: Warp's default (a GPU if there is one).
      max_worlds: the most worlds per batch; None: from free GPU memory, or CPU_MAX_WORLDS on the CPU device.
      graph: capture each step in a graph and replay it (default; WarpBatch's argument).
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
        group = simulate([robots[i] for i in indices], physics, device, max_worlds=max_worlds, graph=graph)
        for i, outcome in zip(indices, group):
            outcomes[i] = outcome
    return outcomes


@_quietly
def simulate(robots: Sequence[Robot], physics: Physics, device=None, duration: float | None = None,
             batch: WarpBatch | None = None, max_worlds: int | None = None,
             graph: bool = True) -> list[Outcome]:
    """Simulates robots of one structure, one world each; returns their Outcomes.

    Args:
      robots: robots of one structure.
      physics: the physics configuration.
      device: Warp device or name; None: Warp's default.
      duration: simulated time, s; defaults to physics.duration.
      batch: a WarpBatch of this structure and physics with at least len(robots) worlds to run them on (reset
        first); None: the process's cached batch and model, rebuilt where they do not fit, in batches of at most
        ``batch_limit(..., max_worlds)`` worlds, all of one size.
      max_worlds, graph: as ``evaluate``'s (ignored with batch).
    """
    if not robots:
        return []
    structure = robots[0].structure
    if any(r.structure != structure for r in robots):
        raise ValueError("simulate() needs robots of one structure; use evaluate() for a mix")
    if batch is not None:
        if batch.physics != physics or batch.structure != structure:
            raise ValueError("batch was built for another structure or physics")
        return batch.run(robots, duration)
    require()
    device = wp.get_device(device)
    outcomes = []
    with _CACHE.lock:
        _, size = batch_plan(len(robots), batch_limit(structure, physics, device, max_worlds))
        for lo in range(0, len(robots), size):
            cached = _CACHE.batch_for(structure, physics, size, device, graph)
            outcomes += cached.run(robots[lo:lo + size], duration)
    return outcomes

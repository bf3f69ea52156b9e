"""The main engine: many robots stepped together by MuJoCo's multithreaded batch (``mujoco.batch.Batch``).

Robots are grouped by structure; each group shares one compiled model, and its robots differ only in the
per-simulation tendon rest lengths and sphere radii that the actuation schedule writes before every step.
The step order follows the original simulator: the forces of step k use the voxel scales computed at the end of
step k - 1 from that step's (pre-increment) time; the scales start at L.

A robot whose simulation diverges (MuJoCo error or warning, non-finite state, a spring stretched past
``MujocoPhysics.divergence_strain``: the rule of mjshift.simulate.divergence, tested at its ``check_states``) stops
there and gets a failed Outcome; the rest of its batch runs on unaffected. Results are bit-identical for the same
input at any thread count.

MuJoCo's own warnings (e.g. "Nan, Inf or huge value in QACC", once per diverging simulation) are counted, not
printed: while a simulation runs (``quiet_warnings``) MuJoCo's default handler, which prints each to stderr and
appends it to MUJOCO_LOG.TXT in the working directory, is replaced by one that counts them by kind
(``warning_counts``). The divergence they signal is already in each robot's Outcome (``reason``); a campaign says
how many there were once per run (mjshift.campaign.runner).

Until the drive starts (Actuation.start_time, 9 % of the paper's 4.4 s) a robot's motion depends on its shape
alone, so robots of one shape (all of a controller-evolution batch) share those steps: one of them is simulated
and its state copied to the rest. The outcome is bit-identical to simulating each on its own.
"""

from __future__ import annotations

from collections import Counter, defaultdict
import functools
import re
import threading
from typing import ContextManager, Sequence

import mujoco
from mujoco import batch as mj_batch
import numpy as np

from mjshift.actuation import ScaleSchedule, drive_on
from mjshift.fitness import measurement_window
from mjshift.mjcf import build_spec, voxel_geoms
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate import divergence
from mjshift.simulate.divergence import CHECK_EVERY  # noqa: F401 - its old home; mjshift.simulate.divergence owns it
from mjshift.simulate.outcome import Outcome, Trajectory, batch_outcomes
from mjshift.simulate.shared_setting import SharedSetting
from mjshift.structure import Structure
from mjshift.structure.springs import COLLISION_DIAMETER, Springs, springs

STATE_FIELDS = ("time", "qpos", "qvel", "act", "qacc_warmstart")
"""The MjData fields that carry a simulation from one step to the next (MuJoCo's integration state here: the
models have no plugins, mocap bodies or delays)."""


_TALLY_LOCK = threading.Lock()
_TALLY: Counter = Counter()


def _warning_kind(message: str) -> str:
    """A MuJoCo warning's kind: its first sentence without the DOF or object number, e.g. "Nan, Inf or huge value
    in QACC" of "Nan, Inf or huge value in QACC at DOF 2. The simulation is unstable. Time = 0.0035."."""
    kind = re.split(r" at DOF \d+|\. ", str(message).strip(), maxsplit=1)[0].rstrip(".")
    return kind[:80] or "(empty warning)"


def _count_warning(message) -> None:
    """The handler ``quiet_warnings`` installs: counts the warning by kind (called from the batch's threads)."""
    try:
        kind = _warning_kind(message)
    except Exception:  # noqa: BLE001 - a handler must not raise into MuJoCo
        kind = "(unreadable warning)"
    with _TALLY_LOCK:
        _TALLY[kind] += 1


def _install_counter():
    """Installs ``_count_warning`` as MuJoCo's warning handler; returns the previous handler."""
    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(_count_warning)
    return previous


_WARNINGS_COUNTED = SharedSetting(_install_counter, mujoco.set_mju_user_warning)


def quiet_warnings() -> ContextManager[None]:
    """MuJoCo's warnings counted (``warning_counts``) instead of printed, while the block runs.

    MuJoCo's handler is process-wide (a SharedSetting): this one is installed when the first block (of any thread)
    enters and the previous handler restored when the last one leaves. Warnings still set MjData's counters
    (data.warning), which the divergence checks read, so no result changes.
    """
    return _WARNINGS_COUNTED.held()


def warning_counts() -> dict[str, int]:
    """{kind: times} of the MuJoCo warnings counted in this process so far (cumulative: a caller that wants the
    warnings of one stretch of work takes the difference of two calls)."""
    with _TALLY_LOCK:
        return dict(_TALLY)


def warnings_between(before: dict[str, int], after: dict[str, int]) -> dict[str, int]:
    """The warnings counted between two ``warning_counts``, by kind (kinds with none left out)."""
    return {kind: after[kind] - before.get(kind, 0) for kind in after if after[kind] > before.get(kind, 0)}


def describe_warnings(counts: dict[str, int]) -> str:
    """e.g. "MuJoCo warned 1,287 times (Nan, Inf or huge value in QACC)"; "" for none."""
    total = sum(counts.values())
    if not total:
        return ""
    kinds = sorted(counts, key=lambda kind: (-counts[kind], kind))
    shown = ", ".join(kinds[:2]) + (f" and {len(kinds) - 2} other kinds" if len(kinds) > 2 else "")
    return f"MuJoCo warned {total:,} time{'s' * (total != 1)} ({shown})"


def warning_reason(counts: np.ndarray) -> str:
    """The divergence reason of a simulation from its (mjNWARNING,) MuJoCo warning counters (MjData.warning.number),
    e.g. "MuJoCo warning mjWARN_BADQACC": the names of the kinds counted (``divergence.warning_reason``)."""
    return divergence.warning_reason(mujoco.mjtWarning(w).name for w in np.flatnonzero(counts))


def shape_leaders(rest_size: np.ndarray) -> np.ndarray:
    """(nsim,) for each robot the index of the first robot with exactly its rest sizes, from (nsim, n_voxels)."""
    _, first, inverse = np.unique(rest_size, axis=0, return_index=True, return_inverse=True)
    return first[inverse.reshape(-1)]


@functools.lru_cache(maxsize=64)
def compiled(structure: Structure, physics: Physics) -> tuple[mujoco.MjModel, Springs]:
    """The compiled model of a structure at nominal sizes, and its spring lattice (cached)."""
    model = build_spec(structure, physics).compile()
    return model, springs(structure, physics.mujoco.bracing, physics.mujoco.body_diagonals)


class ScaleWriter:
    """Writes voxel scales into a model's per-step fields before a physics step: the spring rest lengths, the floor
    sphere radii 0.5 scale (and, with ``floor_bounds``, their bounding radii), the collision hulls' radii and bounds
    (``self_collision``), and, with ``friction_dynamic``, each floor pair's friction coefficient by its voxel's slip.

    One implementation for the batch evaluator (``simulate``) and the control task (one model: ``for_model``):
    every field is a view with a leading simulation axis, and the arithmetic is the same operation for operation
    (so the same bits) into preallocated buffers.

    Args:
      lattice: the springs (the first ``len(lattice)`` tendons).
      physics: the physics the model was compiled with (``build_spec``).
      rest_lengths: (nsim, n_springs, 2) views of tendon_lengthspring, m.
      geom_size: (nsim, ngeom, 3) views of geom_size, m.
      geom_rbound: (nsim, ngeom) views of geom_rbound, m.
      pair_friction: (nsim, npair, 5) views of pair_friction; needed with ``friction_dynamic`` only.
    """

    def __init__(self, lattice: Springs, physics: Physics, rest_lengths: np.ndarray, geom_size: np.ndarray,
                 geom_rbound: np.ndarray, pair_friction: np.ndarray | None = None):
        settings = physics.mujoco
        self.lattice = lattice
        self._rest_lengths = rest_lengths
        spheres, hulls = voxel_geoms(physics)  # slices: the fields below are views
        self._radii = geom_size[:, spheres, 0]  # (nsim, n_voxels) floor sphere radii, m
        nsim, n_voxels = self._radii.shape
        self._sphere_bounds = geom_rbound[:, spheres] if settings.floor_bounds else None
        self._hull_radii = self._hull_bounds = None
        if hulls is not None:
            self._hull_radii, self._hull_bounds = geom_size[:, hulls, 0], geom_rbound[:, hulls]
        self._friction = pair_friction[:, :n_voxels, :2] if settings.friction_dynamic else None
        self._mu = (physics.material.friction_static, physics.material.friction_dynamic)
        self._stick2 = settings.stick_speed ** 2
        self._pair_index = np.ascontiguousarray(lattice.pairs.T)  # (2, n_springs)
        self._half_factor = 0.5 * lattice.length_factor
        self.rest = np.empty((nsim, len(lattice)))
        """(nsim, n_springs) the spring rest lengths last written, m (a buffer the next write overwrites)."""
        self._ends = np.empty((nsim, 2, len(lattice)))
        self._speed2, self._other_speed2 = np.empty((nsim, n_voxels)), np.empty((nsim, n_voxels))
        self._slipping = np.empty((nsim, n_voxels), dtype=bool)

    @classmethod
    def for_model(cls, model: mujoco.MjModel, lattice: Springs, physics: Physics) -> "ScaleWriter":
        """The writer of one model (nsim 1): its fields' views with a leading axis of 1."""
        return cls(lattice, physics, model.tendon_lengthspring[None, :len(lattice)], model.geom_size[None],
                   model.geom_rbound[None], model.pair_friction[None])

    def write(self, scale: np.ndarray, qvel: np.ndarray) -> None:
        """Writes (nsim, n_voxels) scales, m, given the (nsim, 3 n_voxels) velocities, m/s (read for friction
        switching only)."""
        rest, ends = self.rest, self._ends
        np.take(scale, self._pair_index, axis=1, out=ends)  # (nsim, 2, n_springs): each spring's voxel scales
        np.add(ends[:, 0], ends[:, 1], out=rest)
        np.multiply(rest, self._half_factor, out=rest)  # Springs.rest_lengths: (s_i + s_j) (0.5 length_factor)
        self._rest_lengths[:, :, 0] = rest  # two plain copies are 4x faster than one broadcast into both columns
        self._rest_lengths[:, :, 1] = rest
        np.multiply(scale, 0.5, out=self._radii)
        if self._sphere_bounds is not None:
            np.copyto(self._sphere_bounds, self._radii)
        if self._hull_radii is not None:
            np.multiply(scale, 0.5 * COLLISION_DIAMETER, out=self._hull_radii)
            np.copyto(self._hull_bounds, self._hull_radii)
        if self._friction is not None:
            velocity = qvel.reshape(len(scale), -1, 3)
            speed2, other = self._speed2, self._other_speed2
            np.square(velocity[:, :, 0], out=speed2)
            np.square(velocity[:, :, 1], out=other)
            np.add(speed2, other, out=speed2)
            np.greater(speed2, self._stick2, out=self._slipping)
            self._friction[:] = np.where(self._slipping, self._mu[1], self._mu[0])[:, :, None]


def evaluate(robots: Sequence[Robot], physics: Physics, nthread: int = 0) -> list[Outcome]:
    """Simulates robots and returns one Outcome each, in input order.

    Args:
      robots: any mix of structures; each structure's robots are simulated as one batch.
      physics: the physics configuration (e.g. mjshift.physics.PRETRAIN).
      nthread: worker threads for the batch; 0 uses every CPU.
    """
    groups: dict[Structure, list[int]] = defaultdict(list)
    for index, robot in enumerate(robots):
        if not isinstance(robot, Robot):
            raise TypeError(f"robots[{index}] must be a Robot, got {type(robot).__name__}")
        groups[robot.structure].append(index)
    outcomes: list[Outcome | None] = [None] * len(robots)
    for indices in groups.values():
        group_outcomes, _ = simulate([robots[i] for i in indices], physics, nthread)
        for i, outcome in zip(indices, group_outcomes):
            outcomes[i] = outcome
    return outcomes


def simulate(
    robots: Sequence[Robot], physics: Physics, nthread: int = 0, record_every: int | None = None,
    duration: float | None = None,
) -> tuple[list[Outcome], Trajectory | None]:
    """Simulates robots that share one structure.

    Args:
      robots: (nsim,) robots, all of the same structure.
      physics: the physics configuration.
      nthread: batch threads; 0 uses every CPU.
      record_every: if given, also record every record_every-th state (the initial state first).
      duration: simulated time, s; defaults to physics.duration.

    Returns:
      (outcomes, trajectory): one Outcome per robot; the Trajectory if record_every was given, else None.
    """
    if not robots:
        return [], None
    structure = robots[0].structure
    if any(r.structure != structure for r in robots):
        raise ValueError("simulate() needs robots of one structure; use evaluate() for a mix")
    duration = physics.duration if duration is None else duration
    model, lattice = compiled(structure, physics)
    dt = model.opt.timestep
    start_step, end_step = measurement_window(physics.actuation.start_time, duration, dt)

    nsim = len(robots)
    batch = mj_batch.Batch(model, nsim, nthread)
    writer = ScaleWriter(lattice, physics, batch.expand("tendon_lengthspring")[:, :len(lattice)],  # springs first
                         batch.expand("geom_size"), batch.expand("geom_rbound"),
                         batch.expand("pair_friction") if physics.mujoco.friction_dynamic else None)
    qpos = batch.bind("qpos")  # (nsim, 3 n_voxels) slide displacements from the nominal centres, m
    qvel = batch.bind("qvel")  # (nsim, 3 n_voxels) m/s
    origin = model.body_pos[1:]  # (n_voxels, 3) nominal voxel centres, m
    strain_limit = physics.mujoco.divergence_strain
    due = divergence.check_states(start_step, end_step)

    rest_size = np.stack([r.rest_size for r in robots])
    schedule = ScaleSchedule(rest_size, np.stack([r.phase for r in robots]), physics)
    scale = schedule.last
    alive = np.ones(nsim, dtype=bool)
    reasons = [""] * nsim
    com_start = np.full((nsim, 3), np.nan)
    frames_t, frames_pos, frames_scale = [], [], []

    # Robots of one shape move alike until the drive starts: only the first of each shape (its leader) is stepped,
    # and its state is copied to the others just before their phases first matter. Not while recording.
    leader = np.arange(nsim) if record_every else shape_leaders(rest_size)
    stepping = leader == np.arange(nsim)
    state = [batch.bind(name) for name in STATE_FIELDS]

    def positions() -> np.ndarray:
        return origin + qpos.reshape(nsim, -1, 3)

    def record(t: float) -> None:
        frames_t.append(t)
        frames_pos.append(positions().copy())
        frames_scale.append(np.array(scale))

    def kill(sims, reason: str) -> None:
        for sim in np.atleast_1d(sims):
            group = [sim] if stepping.all() else np.flatnonzero(leader == sim)  # a leader's failure is its followers'
            for member in group:
                if alive[member]:
                    alive[member] = False
                    reasons[member] = reason

    def check(rest: np.ndarray) -> None:  # divergence's order: non-finite state, MuJoCo warning, spring strain
        active = alive & stepping
        codes = divergence.state_reasons(positions(), lattice.pairs, rest, strain_limit)
        kill(np.flatnonzero(active & (codes == divergence.NON_FINITE)), divergence.reason(divergence.NON_FINITE))
        warned = batch.warning[:, :, 0].sum(axis=1) > 0
        for sim in np.flatnonzero(active & warned):
            kill(sim, warning_reason(batch.warning[sim, :, 0]))
        kill(np.flatnonzero(active & (codes == divergence.STRAIN)), divergence.reason(divergence.STRAIN,
                                                                                        limit=strain_limit))

    if record_every:
        record(0.0)
    with quiet_warnings():  # MuJoCo's warnings counted, not printed: check() turns one into a failed Outcome
        for k in range(end_step):
            writer.write(scale, qvel)
            rest = writer.rest
            running = alive & stepping
            if not running.any():
                break
            try:
                batch.step(ids=None if running.all() else np.flatnonzero(running))
            except mj_batch.SimulationError as error:
                for sim in error.ids:
                    kill(int(sim), divergence.error_reason(batch.error(int(sim))))
            t = k * dt
            scale = schedule(t)  # drives step k + 1
            if not stepping.all() and (drive_on(t, physics.actuation.start_time) or k + 1 >= start_step):
                followers = np.flatnonzero(alive & ~stepping)
                for field in state:
                    field[followers] = field[leader[followers]]
                stepping[:] = True
            if due[k + 1]:
                check(rest)
            if k + 1 == start_step:
                com_start = divergence.centre_of_mass(positions())
            if record_every and (k + 1) % record_every == 0:
                record((k + 1) * dt)

    com_end = divergence.centre_of_mass(positions())
    outcomes = batch_outcomes(alive, reasons, com_start, com_end, physics.voxel_size)
    trajectory = None
    if record_every:
        trajectory = Trajectory(np.array(frames_t), np.stack(frames_pos, axis=1), np.stack(frames_scale, axis=1))
    return outcomes, trajectory

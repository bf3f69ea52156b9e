"""The reference beam model compiled with numba: the algorithm of :mod:`mjshift.simulate.beam`, step for step.

:func:`run` simulates a batch of robots of one structure like ``beam._run`` and returns the same
:class:`~mjshift.simulate.beam.BeamTrajectory`: the same flat robot-major layout (``beam._Batch``), constants
(``BeamConstants.from_physics``), bond frames and modes with both quirks of the original (a bond whose mode flips
skips damping and keeps its damping memory; the inert turn criterion), contact-list rule, floor, drag, integrator,
divergence rule and fixed voxels. The whole step loop runs in one compiled call, in scalar arithmetic over bonds,
contact pairs and voxels, with the numpy model's operation order wherever rounding depends on it: the per-voxel sums
of bond and contact loads add their terms in the order ``np.bincount`` does, and the voxel scales follow a compiled
copy of :class:`mjshift.actuation.ScaleSchedule` built from the schedule's own coefficients. atan2 is numpy's own
routine where numpy's arctan2 runs Intel SVML (CPUs with AVX-512; the C library's atan2 differs from it in the last
bit for about one argument in fifty, and near the stable timestep such a bit grows into a different gait), else the
C library's, which numpy runs elsewhere (:func:`_numpy_atan2`). With these the compiled model reproduces the numpy
model bit for bit (tests/simulate/test_beam_fast.py).

Energy is not recorded here: ``beam.simulate(..., energy=True)`` runs the numpy model.

numba is imported by this module; :data:`AVAILABLE` says whether it could be, and :func:`run` needs it.
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import astuple, fields

import numpy as np

from mjshift.actuation import ScaleSchedule
from mjshift.physics import Physics
from mjshift.simulate import beam
from mjshift.simulate.beam_quat import ANTIPARALLEL
from mjshift.structure import Structure

try:
    import llvmlite.binding
    from llvmlite import ir
    from numba import njit, types
    from numba.core import cgutils
    from numba.extending import intrinsic, overload
except ImportError:  # beam.evaluate and beam.simulate fall back to the numpy model; nothing here runs
    AVAILABLE = False

    def _jit(function):
        return function

else:
    AVAILABLE = True
    _jit = njit(cache=True, error_model="numpy")  # x / 0 gives inf or nan, as in numpy; no fastmath

_Constants = namedtuple(
    "_Constants",
    [f.name for f in fields(beam.BeamConstants)]
    + [
        "small_w",  # quaternion w above which a bond may enter small-angle mode
        "smallish_w",  # ... below which it leaves it
        "small_turn",  # turn below which a bond may enter small-angle mode
        "turn_leave",  # ... above which it leaves it
        "small_extension",  # dx / rest below which a bond may enter small-angle mode
        "extension_leave",  # ... above which it leaves it
        "antiparallel",  # align_to_x: half-way quaternion length below which a vector counts as along -x
        "rebuild_travel",  # voxel lengths a robot's fastest voxel travels before its contact list is rebuilt
        "horizon",  # CONTACT_HORIZON: a listed pair is closer than horizon times the first voxel's scale
        "range2",  # ... and closer than this squared distance, m^2
        "reach_factor",  # contact sphere radius per unit scale
        "gravity_force",  # z force of gravity on a voxel, N
        "dt_over_mass",  # s/kg
        "half_dt",  # s
        "schedule_size",  # L, m: the schedule's nominal size
        "growth_time",  # s
        "start_time",  # s
        "drive_rate",  # 2 pi f, rad/s
        "low",  # scale clamps min_scale L, max_scale L, m
        "high",
    ],
)
"""Every scalar of one simulation, as numba takes them (a named tuple of floats): BeamConstants's fields, then the
beam module's thresholds and the scale schedule's settings, each computed as the numpy model computes it."""

_Layout = namedtuple(
    "_Layout",
    "n_robots n_voxels n_bonds v1 v2 gather1 gather2 gather_q1 gather_q2 sign pair_i pair_j "
    "term_start term_bond term_force term_moment term_sign term_force_sign",
)
"""The index arrays of a batch (see beam._Batch): gather* index the raveled (3, N) / (4, N) state; pair_i, pair_j:
(n_pairs,) the bond graph's contact candidates, per-robot voxel indices; term_*: the per-voxel sums of bond loads
(:func:`_sum_terms`)."""

_State = namedtuple(
    "_State",
    "position momentum orientation angular_momentum scale small last_pos2 last_angle1 last_angle2 "
    "moved n_listed listed max_speed worst diverged_at",
)
"""The mutable state of a batch, all arrays updated in place: the BeamState arrays raveled ((3 N,), (4 N,), (N,),
(M,), (3 M,)), then the contact lists: moved (B,) voxel lengths travelled since each robot's last rebuild, n_listed
(B,) int and listed (B, n_pairs) int (indices into pair_i / pair_j); max_speed (B,) m/s of the last step; worst (B,)
the bond strain of the step each robot diverged at, diverged_at (B,) int that step (-1: not diverged)."""




class _SvmlConstants(_Constants):
    """_Constants of a run whose atan2 is numpy's own (see :func:`_atan2_all`): a distinct type to numba, so that
    each atan2 gets its own compiled (and cached) kernels."""

    __slots__ = ()


SVML_ATAN2 = "__svml_atan28_ha"
"""The routine numpy's arctan2 runs on float64 arrays on CPUs with AVX-512 (Intel SVML, 8 lanes, high accuracy),
exported by numpy's _multiarray_umath."""


def _numpy_atan2_symbol() -> bool:
    """Whether numpy exports SVML_ATAN2 and the CPU has AVX-512 (numpy's condition for running it in arctan2); if
    so, registers its address for compiled code to call. :func:`_numpy_atan2` then checks that it is numpy's."""
    try:
        import ctypes

        try:
            from numpy._core import _multiarray_umath as umath
        except ImportError:  # numpy 1
            from numpy.core import _multiarray_umath as umath
        if not umath.__cpu_features__.get("AVX512_SKX", False):
            return False
        address = ctypes.cast(getattr(ctypes.CDLL(umath.__file__), SVML_ATAN2), ctypes.c_void_p).value
    except (ImportError, AttributeError, OSError):
        return False
    llvmlite.binding.add_symbol(SVML_ATAN2, address)
    return True


def _probe_arguments() -> tuple[np.ndarray, np.ndarray]:
    """(y, x) (n,): atan2 arguments like the model's (|vector part|, w of unit quaternions), and special values."""
    rng = np.random.default_rng(0)
    s = 10.0 ** rng.uniform(-9.0, 0.0, 4000)
    w = np.sqrt(1.0 - s * s) * rng.choice([1.0, -1.0], s.size)
    y = np.concatenate((s, rng.normal(size=1000), [0.0, -0.0, 1.0, np.inf, np.nan, 1e-310]))
    x = np.concatenate((w, rng.normal(size=1000), [1.0, -1.0, 0.0, 1.0, 1.0, 1.0]))
    return y, x


def _sum_terms(batch: beam._Batch) -> tuple[np.ndarray, ...]:
    """The terms of the per-voxel sums of bond loads, in the order np.bincount adds them in _Batch.sum_at_voxels.

    Returns (start (3 N + 1,), bond, force_row, moment_row (6 M,) int, sign, force_sign (6 M,)): sum i of the raveled
    (3, N) force (or moment) adds, from 0, the terms start[i]:start[i + 1]; term t is row force_row[t] (moment_row[t])
    of the bond-local loads (Force1; Moment1; Moment2: the rows of _bond_loads' local) of bond[t] times force_sign[t]
    (sign[t]). The force at voxel 2 is -Force1, so force_sign holds the minus: (-a) s = a (-s) exactly for s = +-1.
    """
    m = len(batch.v1)
    flat = batch.scatter.ravel()  # (3, 2 M): component k of every bond's load at voxel 1, then at voxel 2
    order = np.argsort(flat, kind="stable")
    k, column = np.divmod(order, 2 * m)
    at_v2 = column >= m
    bond = np.where(at_v2, column - m, column)
    start = np.searchsorted(flat[order], np.arange(3 * batch.n_voxels + 1))
    force_sign = batch.sign[k, bond] * np.where(at_v2, -1.0, 1.0)
    return start, bond, k, np.where(at_v2, 6 + k, 3 + k), batch.sign[k, bond], force_sign


def _constants(c: beam.BeamConstants, schedule: ScaleSchedule, physics: Physics) -> _Constants:
    """The scalars of a run; every derived value is formed with the numpy model's expression."""
    _, _, _, low, high = schedule.coefficients
    act = physics.actuation
    return (_SvmlConstants if _numpy_atan2() else _Constants)(
        *astuple(c),
        small_w=beam._SMALL_W,
        smallish_w=beam._SMALLISH_W,
        small_turn=beam.SMALL_TURN,
        turn_leave=beam.HYSTERESIS * beam.SMALL_TURN,
        small_extension=beam.SMALL_EXTENSION,
        extension_leave=beam.HYSTERESIS * beam.SMALL_EXTENSION,
        antiparallel=ANTIPARALLEL,
        rebuild_travel=0.5 * (beam.CONTACT_HORIZON - 1.0),
        horizon=beam.CONTACT_HORIZON,
        range2=beam._contact_range2(c.voxel_size),
        reach_factor=0.5 * beam.CONTACT_DIAMETER,
        gravity_force=-c.mass * c.gravity,
        dt_over_mass=c.dt / c.mass,
        half_dt=0.5 * c.dt,
        schedule_size=physics.voxel_size,
        growth_time=act.growth_time,
        start_time=act.start_time,
        drive_rate=2.0 * math.pi * act.frequency,
        low=low,
        high=high,
    )


@_jit
def _mul(aw, ax, ay, az, bw, bx, by, bz):
    """The Hamilton product a b of two quaternions (beam_quat.mul)."""
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


@_jit
def _rotate(qw, qx, qy, qz, vx, vy, vz):
    """q v q*, the vector v turned by the unit quaternion q (beam_quat.rotate)."""
    tx = 2.0 * (qy * vz - qz * vy)
    ty = 2.0 * (qz * vx - qx * vz)
    tz = 2.0 * (qx * vy - qy * vx)
    return (
        vx + qw * tx + (qy * tz - qz * ty),
        vy + qw * ty + (qz * tx - qx * tz),
        vz + qw * tz + (qx * ty - qy * tx),
    )


LANES = 8
"""SVML_ATAN2 takes 8 arguments at once; atan2 argument buffers are padded to a multiple of this."""


def _atan2_all(y, x, out, count, c):
    """out[:count] = atan2(y[:count], x[:count]) as np.arctan2 computes it: by numpy's SVML routine for
    _SvmlConstants c, else by the C library's atan2. y, x, out: (n,) with n >= count rounded up to LANES."""
    out[:count] = np.arctan2(y[:count], x[:count])


if AVAILABLE:

    @intrinsic
    def _svml_atan2_lanes(typingctx, y, x, out, first):
        """out[first:first + LANES] = SVML_ATAN2(y[first:first + LANES], x[...]) for contiguous (n,) float64 arrays
        (unchecked bounds)."""
        if not all(isinstance(a, types.Array) and a.dtype == types.float64 and a.ndim == 1 and a.layout == "C"
                   for a in (y, x, out)):
            return None

        def codegen(context, builder, signature, args):
            lanes = ir.VectorType(ir.DoubleType(), LANES)
            routine = cgutils.get_or_insert_function(
                builder.module, ir.FunctionType(lanes, [lanes, lanes]), SVML_ATAN2
            )
            pointers = []
            for array_type, array in zip(signature.args[:3], args[:3]):
                data = context.make_array(array_type)(context, builder, array).data
                pointers.append(builder.bitcast(builder.gep(data, [args[3]]), lanes.as_pointer()))
            result = builder.call(routine, [builder.load(pointers[0], align=8), builder.load(pointers[1], align=8)])
            builder.store(result, pointers[2], align=8)
            return context.get_dummy_value()

        return types.void(y, x, out, first), codegen

    @overload(_atan2_all)
    def _atan2_all_overload(y, x, out, count, c):
        if getattr(c, "instance_class", None) is _SvmlConstants:

            def svml(y, x, out, count, c):
                for first in range(0, count, LANES):
                    _svml_atan2_lanes(y, x, out, first)

            return svml

        def libm(y, x, out, count, c):
            for i in range(count):
                out[i] = np.arctan2(y[i], x[i])

        return libm


@_jit
def _atan2_many(y, x, c):
    """(n,) _atan2_all of (n,) arguments."""
    padded = (len(y) + LANES - 1) // LANES * LANES
    ys, xs, out = np.zeros(padded), np.ones(padded), np.empty(padded)
    ys[: len(y)], xs[: len(x)] = y, x
    _atan2_all(ys, xs, out, len(y), c)
    return out[: len(y)]


_numpy_atan2_result = None


def _numpy_atan2() -> bool:
    """Whether the compiled model takes atan2 from numpy's SVML routine: where np.arctan2 runs it and compiled calls
    reproduce np.arctan2 bit for bit on _probe_arguments (else the C library's atan2, which numpy runs elsewhere; on
    a machine where neither matches, the two models agree only to rounding). Decided once per process."""
    global _numpy_atan2_result
    if _numpy_atan2_result is None:
        y, x = _probe_arguments()
        _numpy_atan2_result = False
        if _numpy_atan2_symbol():
            probe = _SvmlConstants(*([0.0] * len(_Constants._fields)))
            _numpy_atan2_result = bool(np.array_equal(_atan2_many(y, x, probe), np.arctan2(y, x), equal_nan=True))
    return _numpy_atan2_result


@_jit
def _align_to_x(vx, vy, vz, antiparallel):
    """The shortest rotation turning v onto +x (beam_quat.align_to_x)."""
    length_v = np.sqrt(vx * vx + vy * vy + vz * vz)
    nx, ny, nz = vx / length_v, vy / length_v, vz / length_v
    w = 1.0 + nx
    length = np.sqrt(w * w + ny * ny + nz * nz)
    if length < antiparallel:
        return 0.0, 0.0, 1.0, 0.0
    return w / length, 0.0 / length, nz / length, -ny / length


@_jit
def _nan_max(values, first, stop):
    """values[first:stop].max() with numpy's NaN propagation (stop > first)."""
    worst = values[first]
    for i in range(first + 1, stop):
        if np.isnan(worst):
            break
        if values[i] > worst or np.isnan(values[i]):
            worst = values[i]
    return worst


@_jit
def _update_contacts(c, lay, s):
    """beam._Contacts.update: adds the last step's travel and rebuilds the lists that are due."""
    n, big = lay.n_voxels, lay.n_robots * lay.n_voxels
    x, y, z = s.position[:big], s.position[big : 2 * big], s.position[2 * big :]
    for r in range(lay.n_robots):
        s.moved[r] += s.max_speed[r] * c.dt / c.voxel_size
        if not s.moved[r] > c.rebuild_travel:
            continue
        count = 0
        for p in range(len(lay.pair_i)):
            i, j = r * n + lay.pair_i[p], r * n + lay.pair_j[p]
            gx, gy, gz = x[j] - x[i], y[j] - y[i], z[j] - z[i]
            distance2 = gx * gx + gy * gy + gz * gz
            reach = c.horizon * s.scale[i]
            if distance2 < c.range2 and distance2 < reach * reach:
                s.listed[r, count] = p
                count += 1
        s.n_listed[r] = count
        s.moved[r] = 0.0


@_jit
def _contact_forces(c, lay, s, out, on_j):
    """beam._Contacts.forces into out (3 N,) N, which it zeroes first; on_j: (3, n_pairs) scratch."""
    n, big = lay.n_voxels, lay.n_robots * lay.n_voxels
    x, y, z = s.position[:big], s.position[big : 2 * big], s.position[2 * big :]
    out[:] = 0.0
    for r in range(lay.n_robots):
        count = s.n_listed[r]
        for q in range(count):
            p = s.listed[r, q]
            i, j = r * n + lay.pair_i[p], r * n + lay.pair_j[p]
            gx, gy, gz = x[j] - x[i], y[j] - y[i], z[j] - z[i]
            distance = np.sqrt(gx * gx + gy * gy + gz * gz)
            overlap = c.reach_factor * (s.scale[i] + s.scale[j]) - distance
            factor = c.contact_stiffness * overlap / distance if overlap > 0.0 else 0.0
            on_j[0, q], on_j[1, q], on_j[2, q] = gx * factor, gy * factor, gz * factor
        for k in range(3):  # np.bincount's order: every listed pair's voxel i, then every pair's voxel j
            for q in range(count):
                out[k * big + r * n + lay.pair_i[s.listed[r, q]]] += -on_j[k, q]
            for q in range(count):
                out[k * big + r * n + lay.pair_j[s.listed[r, q]]] += on_j[k, q]


@_jit
def _bond_loads(c, lay, s, step, force, moment, scratch):
    """beam._bond_loads and beam._check_divergence at state index step.

    Advances the bond modes and damping memory, marks robots whose worst bond strain is above the limit (or
    non-finite), and writes the bonds' per-voxel sums into force and moment ((3 N,), N and N m).
    scratch: _bond_scratch(M). Three passes over the bonds: their frames and modes; every nonzero rotation's
    atan2, LANES at a time; the loads.
    """
    m = len(lay.v1)
    pos, o, sign = s.position, s.orientation, lay.sign
    frames, which, atan_y, atan_x, atan, local = scratch
    count = 0
    for b in range(m):
        rest = 0.5 * (s.scale[lay.v1[b]] + s.scale[lay.v2[b]])
        dx = (pos[lay.gather2[0, b]] - pos[lay.gather1[0, b]]) * sign[0, b]
        dy = (pos[lay.gather2[1, b]] - pos[lay.gather1[1, b]]) * sign[1, b]
        dz = (pos[lay.gather2[2, b]] - pos[lay.gather1[2, b]]) * sign[2, b]
        q1w, q2w = o[lay.gather_q1[0, b]], o[lay.gather_q2[0, b]]
        q1x, q2x = o[lay.gather_q1[1, b]] * sign[0, b], o[lay.gather_q2[1, b]] * sign[0, b]
        q1y, q2y = o[lay.gather_q1[2, b]] * sign[1, b], o[lay.gather_q2[2, b]] * sign[1, b]
        q1z, q2z = o[lay.gather_q1[3, b]] * sign[2, b], o[lay.gather_q2[3, b]] * sign[2, b]
        iw, ix, iy, iz = q1w, -q1x, -q1y, -q1z  # voxel 1's inverse
        px, py, pz = _rotate(iw, ix, iy, iz, dx, dy, dz)  # voxel 2's offset in voxel 1's frame
        rw, rx, ry, rz = _mul(iw, ix, iy, iz, q2w, q2x, q2y, q2z)  # voxel 2's orientation in voxel 1's frame

        turn = (np.abs(np.trunc(py)) + np.abs(np.trunc(pz))) / px  # the original's inert turn (beam._turn)
        extension = px / rest
        was_small = s.small[b]
        enter = (not was_small) and rw > c.small_w and turn < c.small_turn and extension < c.small_extension
        leave = was_small and ((not rw > c.smallish_w) or turn > c.turn_leave or extension > c.extension_leave)
        small = (was_small or enter) and not leave
        s.small[b] = small
        which[b, 2] = 0 if enter or leave else 1  # damped

        if small:
            aw, ax, ay, az = 1.0, 0.0, 0.0, 0.0
            x, y, z = px - rest, py - 0.0, pz - 0.0
        else:
            aw, ax, ay, az = _align_to_x(px, py, pz, c.antiparallel)
            x, y, z = np.sqrt(px * px + py * py + pz * pz) - rest, 0.0, 0.0
        fw, fx, fy, fz = _mul(aw, ax, ay, az, iw, ix, iy, iz)  # the bond frame
        tw, tx, ty, tz = _mul(aw, ax, ay, az, rw, rx, ry, rz)  # voxel 2 in the bond frame
        s1 = np.sqrt(ax * ax + ay * ay + az * az)
        s2 = np.sqrt(tx * tx + ty * ty + tz * tz)
        which[b, 0], which[b, 1] = -1, -1
        if s1 > 0.0:  # beam_quat.rotation_vector's atan2 arguments, queued
            atan_y[count], atan_x[count], which[b, 0] = s1, aw, count
            count += 1
        if s2 > 0.0:
            atan_y[count], atan_x[count], which[b, 1] = s2, tw, count
            count += 1
        frames[b, 0], frames[b, 1], frames[b, 2] = x, y, z
        frames[b, 3], frames[b, 4], frames[b, 5], frames[b, 6] = fw, fx, fy, fz
        frames[b, 7], frames[b, 8], frames[b, 9], frames[b, 10] = ax, ay, az, s1
        frames[b, 11], frames[b, 12], frames[b, 13], frames[b, 14] = tx, ty, tz, s2
    for i in range(count, (count + LANES - 1) // LANES * LANES):
        atan_y[i], atan_x[i] = 0.0, 1.0
    _atan2_all(atan_y, atan_x, atan, count, c)

    for b in range(m):
        x, y, z = frames[b, 0], frames[b, 1], frames[b, 2]
        fw, fx, fy, fz = frames[b, 3], frames[b, 4], frames[b, 5], frames[b, 6]
        ax, ay, az, s1 = frames[b, 7], frames[b, 8], frames[b, 9], frames[b, 10]
        tx, ty, tz, s2 = frames[b, 11], frames[b, 12], frames[b, 13], frames[b, 14]
        factor = 2.0 * atan[which[b, 0]] / s1 if s1 > 0.0 else 2.0  # beam_quat.rotation_vector
        a1x, a1y, a1z = ax * factor, ay * factor, az * factor
        factor = 2.0 * atan[which[b, 1]] / s2 if s2 > 0.0 else 2.0
        a2x, a2y, a2z = tx * factor, ty * factor, tz * factor

        f1x = c.axial_stress * x
        f1y = c.b1 * y - c.b2 * (a1z + a2z)
        f1z = c.b1 * z + c.b2 * (a1y + a2y)
        m1x = c.a2 * (a1x - a2x)
        m1y = c.b2 * z + c.b3 * (2 * a1y + a2y)
        m1z = -c.b2 * y + c.b3 * (2 * a1z + a2z)
        m2x = c.a2 * (a2x - a1x)
        m2y = c.b2 * z + c.b3 * (a1y + 2 * a2y)
        m2z = -c.b2 * y + c.b3 * (a1z + 2 * a2z)
        if which[b, 2]:
            vx = (x - s.last_pos2[b]) / c.dt
            vy = (y - s.last_pos2[m + b]) / c.dt
            vz = (z - s.last_pos2[2 * m + b]) / c.dt
            w1x = (a1x - s.last_angle1[b]) / c.dt
            w1y = (a1y - s.last_angle1[m + b]) / c.dt
            w1z = (a1z - s.last_angle1[2 * m + b]) / c.dt
            w2x = (a2x - s.last_angle2[b]) / c.dt
            w2y = (a2y - s.last_angle2[m + b]) / c.dt
            w2z = (a2z - s.last_angle2[2 * m + b]) / c.dt
            f1x += c.damp_axial * vx
            f1y += c.damp_shear * vy - c.damp_coupling * (w1z + w2z)
            f1z += c.damp_shear * vz + c.damp_coupling * (w1y + w2y)
            m1x += -c.damp_torsion * (w2x - w1x)
            m1y += 0.5 * c.damp_coupling * vz + c.damp_bending * (2 * w1y + w2y)
            m1z += -0.5 * c.damp_coupling * vy + c.damp_bending * (2 * w1z + w2z)
            m2x += c.damp_torsion * (w2x - w1x)
            m2y += 0.5 * c.damp_coupling * vz + c.damp_bending * (w1y + 2 * w2y)
            m2z += -0.5 * c.damp_coupling * vy + c.damp_bending * (w1z + 2 * w2z)
            s.last_pos2[b], s.last_pos2[m + b], s.last_pos2[2 * m + b] = x, y, z
            s.last_angle1[b], s.last_angle1[m + b], s.last_angle1[2 * m + b] = a1x, a1y, a1z
            s.last_angle2[b], s.last_angle2[m + b], s.last_angle2[2 * m + b] = a2x, a2y, a2z
        else:  # the numpy model adds a zero damping load
            f1x, f1y, f1z = f1x + 0.0, f1y + 0.0, f1z + 0.0
            m1x, m1y, m1z = m1x + 0.0, m1y + 0.0, m1z + 0.0
            m2x, m2y, m2z = m2x + 0.0, m2y + 0.0, m2z + 0.0

        local[0, b], local[1, b], local[2, b] = _rotate(fw, -fx, -fy, -fz, f1x, f1y, f1z)
        local[3, b], local[4, b], local[5, b] = _rotate(fw, -fx, -fy, -fz, m1x, m1y, m1z)
        local[6, b], local[7, b], local[8, b] = _rotate(fw, -fx, -fy, -fz, m2x, m2y, m2z)
        local[9, b] = x / c.voxel_size

    if lay.n_bonds > 0:
        for r in range(lay.n_robots):
            worst = _nan_max(local[9], r * lay.n_bonds, (r + 1) * lay.n_bonds)
            if not worst <= c.divergence_strain and s.diverged_at[r] < 0:
                s.diverged_at[r] = step
                s.worst[r] = worst

    for i in range(len(force)):  # _Batch.sum_at_voxels, term by term in np.bincount's order
        total_force, total_moment = 0.0, 0.0
        for t in range(lay.term_start[i], lay.term_start[i + 1]):
            b = lay.term_bond[t]
            total_force += local[lay.term_force[t], b] * lay.term_force_sign[t]
            total_moment += local[lay.term_moment[t], b] * lay.term_sign[t]
        force[i], moment[i] = total_force, -total_moment


@_jit
def _bond_scratch(m):
    """Work arrays of _bond_loads for m bonds: (frames (m, 15), which (m, 3) int, atan_y, atan_x, atan (2 m + LANES,),
    local (10, m)): each bond's deformation and frames; its two queued atan2 indices (-1: none) and whether it is
    damped; the queued atan2 arguments and results; its bond-local Force1, Moment1, Moment2 and strain."""
    n = 2 * m + LANES
    return np.empty((m, 15)), np.empty((m, 3), dtype=np.int64), np.empty(n), np.empty(n), np.empty(n), np.empty((10, m))


@_jit
def _move_voxels(c, lay, s, force, moment, contact, held, nominal, has_held):
    """The total force, then beam._add_floor, beam._integrate and beam._hold_fixed, voxel by voxel.

    force, moment, contact: (3 N,) bond forces and moments and contact forces; held: (N,) bool; nominal: (3 N,) m.
    """
    big = lay.n_robots * lay.n_voxels
    pos, mom, am, o = s.position, s.momentum, s.angular_momentum, s.orientation
    for i in range(big):
        ix, iy, iz = i, big + i, 2 * big + i
        fx = force[ix] + contact[ix] - c.drag * mom[ix] / c.mass + 0.0
        fy = force[iy] + contact[iy] - c.drag * mom[iy] / c.mass + 0.0
        fz = force[iz] + contact[iz] - c.drag * mom[iz] / c.mass + c.gravity_force

        vx, vy, vz = mom[ix] / c.mass, mom[iy] / c.mass, mom[iz] / c.mass
        penetration = 0.5 * s.scale[i] - pos[iz]
        if penetration > 0.0:  # touching the floor (beam._add_floor)
            normal = c.floor_stiffness * penetration
            at_rest = vx == 0.0 and vy == 0.0
            stuck = at_rest and np.hypot(fx, fy) < c.friction_static * normal
            lateral_speed = np.hypot(vx, vy)
            slows = not at_rest and c.friction_dynamic * normal * c.dt < c.mass * lateral_speed
            stops = not at_rest and not slows
            friction = c.friction_dynamic * normal / lateral_speed if slows else 0.0
            fz += normal - c.floor_damping * vz
            fx -= friction * vx
            fy -= friction * vy
            if stuck or stops:
                fx, fy = 0.0, 0.0
            if stops:
                mom[ix], mom[iy] = 0.0, 0.0
        else:  # the numpy model adds zero normal and friction forces
            fz += 0.0
            fx -= 0.0 * vx
            fy -= 0.0 * vy

        mom[ix] += fx * c.dt
        mom[iy] += fy * c.dt
        mom[iz] += fz * c.dt
        pos[ix] += mom[ix] * c.dt_over_mass
        pos[iy] += mom[iy] * c.dt_over_mass
        pos[iz] += mom[iz] * c.dt_over_mass
        am[ix] = (am[ix] + moment[ix] * c.dt) * c.angular_decay
        am[iy] = (am[iy] + moment[iy] * c.dt) * c.angular_decay
        am[iz] = (am[iz] + moment[iz] * c.dt) * c.angular_decay
        sx, sy, sz = am[ix] / c.inertia, am[iy] / c.inertia, am[iz] / c.inertia
        qw, qx, qy, qz = o[i], o[big + i], o[2 * big + i], o[3 * big + i]
        dw, dx, dy, dz = _mul(0.0, sx, sy, sz, qw, qx, qy, qz)
        qw, qx, qy, qz = qw + c.half_dt * dw, qx + c.half_dt * dx, qy + c.half_dt * dy, qz + c.half_dt * dz
        length = np.sqrt(qw * qw + qx * qx + qy * qy + qz * qz)
        qw, qx, qy, qz = qw / length, qx / length, qy / length, qz / length
        if qw >= 1.0:
            qw, qx, qy, qz = 1.0, 0.0, 0.0, 0.0
        if has_held and held[i]:
            pos[ix], pos[iy], pos[iz] = nominal[ix], nominal[iy], nominal[iz]
            mom[ix], mom[iy], mom[iz] = 0.0, 0.0, 0.0
            am[ix], am[iy], am[iz] = 0.0, 0.0, 0.0
            qw, qx, qy, qz = 1.0, 0.0, 0.0, 0.0
        o[i], o[big + i], o[2 * big + i], o[3 * big + i] = qw, qx, qy, qz


@_jit
def _schedule(c, t, scale, rest, amp_cos, amp_sin):
    """ScaleSchedule.__call__(t) for t in s: the clamped scales (N,) m, written over their last values in scale."""
    grown_fraction = 1.0 if c.growth_time <= 0 else min(1.0, t / c.growth_time)
    drive = t >= c.start_time
    sin_t, cos_t = 0.0, 0.0
    if drive:
        angle = c.drive_rate * t
        sin_t, cos_t = np.sin(angle), np.cos(angle)
    for i in range(len(scale)):
        new = c.schedule_size + grown_fraction * (rest[i] - c.schedule_size)
        if drive:
            new = new + amp_cos[i] * sin_t + amp_sin[i] * cos_t
        last = scale[i]
        if not ((new < last and new < c.low) or (new > last and new > c.high)):
            scale[i] = new


@_jit
def _max_speeds(c, lay, s):
    """The fastest voxel speed of each robot, m/s (numpy's max: NaN if any is NaN), into s.max_speed."""
    n, big = lay.n_voxels, lay.n_robots * lay.n_voxels
    x, y, z = s.momentum[:big], s.momentum[big : 2 * big], s.momentum[2 * big :]
    for r in range(lay.n_robots):
        worst = 0.0
        for v in range(r * n, (r + 1) * n):
            speed2 = x[v] * x[v] + y[v] * y[v] + z[v] * z[v]
            if v == r * n or speed2 > worst or np.isnan(speed2):
                worst = speed2
            if np.isnan(worst):
                break
        s.max_speed[r] = np.sqrt(worst) / c.mass


@_jit
def _advance(c, lay, s, k, record_steps, rec_position, rec_scale, held, nominal, rest, amp_cos, amp_sin):
    """Steps a batch from state k to state record_steps[-1], copying the listed states' positions and scales.

    Args:
      c: _Constants; lay: _Layout; s: _State, advanced in place.
      record_steps: (T,) increasing state indices >= k; rec_position (T, 3 N) m and rec_scale (T, N) m receive them.
      held: (N,) bool voxels held at their nominal pose nominal (3 N,) m.
      rest, amp_cos, amp_sin: (N,) the scale schedule's coefficients, m (ScaleSchedule.coefficients).
    """
    big = lay.n_robots * lay.n_voxels
    force, moment, contact = np.empty(3 * big), np.empty(3 * big), np.empty(3 * big)
    scratch = _bond_scratch(len(lay.v1))
    on_j = np.empty((3, max(1, len(lay.pair_i))))
    has_held = held.any()
    row = 0
    while True:
        while row < len(record_steps) and record_steps[row] == k:
            rec_position[row] = s.position
            rec_scale[row] = s.scale
            row += 1
        if row == len(record_steps):
            return
        _update_contacts(c, lay, s)
        _bond_loads(c, lay, s, k, force, moment, scratch)
        _contact_forces(c, lay, s, contact, on_j)
        _move_voxels(c, lay, s, force, moment, contact, held, nominal, has_held)
        _schedule(c, k * c.dt, s.scale, rest, amp_cos, amp_sin)
        _max_speeds(c, lay, s)
        k += 1


class Simulation:
    """B robots of one structure in the compiled beam model, at state ``step`` (0: at rest), advanced in place.

    Args:
      structure: the robots' shared structure.
      rest_size, phase: (B, n_voxels) resting sizes (m) and phase offsets (cycles).
      physics: the configuration (its beam.dt_frac sets the timestep).
      fixed: (n_voxels,) bool, voxels held at their nominal pose (all six degrees of freedom), or None.

    Attributes:
      constants: the run's BeamConstants; batch: its beam._Batch.
      state: a beam.BeamState whose arrays the compiled loop updates in place.
      step: the index k of the current state (time k * dt).
    """

    def __init__(
        self,
        structure: Structure,
        rest_size: np.ndarray,
        phase: np.ndarray,
        physics: Physics,
        fixed: np.ndarray | None = None,
    ):
        if not AVAILABLE:
            raise ImportError("numba is not installed: the compiled beam model cannot run")
        c = beam.BeamConstants.from_physics(physics)
        n_robots = len(rest_size)
        batch = beam._Batch.build(structure, n_robots, c.voxel_size)
        self.constants, self.batch, self.step = c, batch, 0
        self.state = state = beam.BeamState.at_rest(batch, c.voxel_size)
        schedule = ScaleSchedule(np.ravel(rest_size), np.ravel(phase), physics)
        self._rest, self._amp_cos, self._amp_sin, _, _ = schedule.coefficients
        self._c = _constants(c, schedule, physics)
        lat = batch.bonds
        self._layout = _Layout(
            n_robots,
            lat.n_voxels,
            len(lat.bond_v1),
            batch.v1,
            batch.v2,
            batch.gather1,
            batch.gather2,
            batch.gather_q1,
            batch.gather_q2,
            batch.sign,
            np.ascontiguousarray(lat.pair_i, dtype=np.int64),
            np.ascontiguousarray(lat.pair_j, dtype=np.int64),
            *_sum_terms(batch),
        )
        self._state = _State(
            state.position.reshape(-1),
            state.momentum.reshape(-1),
            state.orientation.reshape(-1),
            state.angular_momentum.reshape(-1),
            state.scale,
            state.small,
            state.last_pos2.reshape(-1),
            state.last_angle1.reshape(-1),
            state.last_angle2.reshape(-1),
            np.full(n_robots, np.inf),  # forces a contact-list build on the first step
            np.zeros(n_robots, dtype=np.int64),
            np.zeros((n_robots, len(lat.pair_i)), dtype=np.int64),
            np.zeros(n_robots),
            np.full(n_robots, np.nan),
            np.full(n_robots, -1, dtype=np.int64),
        )
        held = np.zeros(lat.n_voxels, dtype=bool) if fixed is None else np.asarray(fixed, dtype=bool)
        self._held = np.tile(held, n_robots)
        self._nominal = batch.nominal.reshape(-1)

    def advance(self, record_steps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Steps to state record_steps[-1]; returns the listed states' (T, 3, N) positions, m, and (T, N) scales, m.

        Args:
          record_steps: (T,) increasing state indices, none before the current one.
        """
        record_steps = np.asarray(record_steps, dtype=np.int64)
        if len(record_steps) == 0 or record_steps[0] < self.step or np.any(np.diff(record_steps) <= 0):
            raise ValueError(f"record_steps must increase from state {self.step} on, got {record_steps}")
        n = self.batch.n_voxels
        positions, scales = np.empty((len(record_steps), 3 * n)), np.empty((len(record_steps), n))
        _advance(self._c, self._layout, self._state, self.step, record_steps, positions, scales, self._held,
                 self._nominal, self._rest, self._amp_cos, self._amp_sin)
        self.step = int(record_steps[-1])
        return positions.reshape(-1, 3, n), scales

    def reasons(self) -> list[str]:
        """(B,) why each robot's bonds diverged so far ("" where they did not), as the numpy model words it."""
        c, s = self.constants, self._state
        return [
            "" if k < 0 else beam.divergence_reason(s.worst[r], k * c.dt, c.divergence_strain)
            for r, k in enumerate(s.diverged_at.tolist())
        ]


def run(
    structure: Structure,
    rest_size: np.ndarray,
    phase: np.ndarray,
    physics: Physics,
    record_steps: np.ndarray,
    *,
    fixed: np.ndarray | None = None,
    positions: bool = False,
    energy: bool = False,
) -> beam.BeamTrajectory:
    """beam._run in the compiled model: simulates B robots up to state record_steps[-1], recording the listed states.

    Args:
      rest_size, phase: (B, n_voxels) resting sizes (m) and phase offsets (cycles).
      record_steps: (T,) increasing state indices to record.
      fixed: (n_voxels,) bool, voxels held at their nominal pose, or None.
      positions: also record voxel positions and scales.
      energy: must be False (the numpy model records energy).

    Raises:
      ValueError: for energy=True.
    """
    if energy:
        raise ValueError("the compiled beam model does not record energy; use the numpy model (beam._run)")
    simulation = Simulation(structure, rest_size, phase, physics, fixed)
    frames, scales = simulation.advance(record_steps)
    per_robot = simulation.batch.per_robot
    com = [per_robot(frame.T).mean(axis=1) for frame in frames]  # the numpy model's expression, summation order
    voxels = [per_robot(frame.T).copy() for frame in frames] if positions else None
    return beam._trajectory(record_steps, simulation.constants.dt, com, voxels, [per_robot(s) for s in scales], None,
                            simulation.reasons())

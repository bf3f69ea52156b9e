"""Fitness: the straight-line distance the centre of mass travels once the drive is on (reference-spec section 5).

Both engines count steps the same way: the state after k steps is at time k * dt. The start point is the first
state after ``start_time`` (the original's "first step with t > 0.4 s"), the end point the first state after
``duration`` (its loop runs while t <= 4.4 s).
"""

import math

import numpy as np

WORST_FITNESS = -1e7
"""The fitness of a robot whose simulation diverged or could not be run (the original code's value)."""

MAX_COORDINATE = 1e10
"""MuJoCo's mjMAXVAL, m: a position coordinate beyond it is a divergence (mjWARN_BADQPOS), so no robot that MuJoCo
scores has moved further than 2 MAX_COORDINATE along any axis."""

_EPS = 1e-9  # steps: absorbs floating-point error in duration / dt


def max_displacement(voxel_size: float) -> float:
    """The largest displacement, in voxel lengths, that a robot can be scored with: the diagonal of the cube of side
    2 MAX_COORDINATE, sqrt(3) 2e10 m (a bound for telling a forged fitness, e.g. 1e300, from a simulated one; an
    honest run stays below it by ten orders of magnitude)."""
    return 2 * math.sqrt(3) * MAX_COORDINATE / voxel_size


def steps_after(t: float, timestep: float) -> int:
    """Index k of the first state with k * timestep > t (t >= 0, s)."""
    if timestep <= 0 or not math.isfinite(timestep):
        raise ValueError(f"timestep must be positive and finite, got {timestep}")
    return int(math.floor(t / timestep + _EPS)) + 1


def measurement_window(start_time: float, duration: float, timestep: float) -> tuple[int, int]:
    """(start_step, end_step): the states whose centres of mass the displacement compares."""
    start, end = steps_after(start_time, timestep), steps_after(duration, timestep)
    if not start < end:
        raise ValueError(f"duration {duration} s must exceed the drive start {start_time} s by at least one step")
    return start, end


def displacement(com_start: np.ndarray, com_end: np.ndarray, voxel_size: float) -> float:
    """|com_end - com_start| in voxel lengths (cm for 1 cm voxels); the 3-D norm, vertical motion included.

    Args:
      com_start, com_end: (3,) centre-of-mass positions, m.
      voxel_size: nominal voxel edge L, m.
    """
    delta = np.asarray(com_end, dtype=float) - np.asarray(com_start, dtype=float)
    if delta.shape != (3,):
        raise ValueError(f"centres of mass must be (3,) vectors, got shape {delta.shape}")
    return float(np.linalg.norm(delta) / voxel_size)

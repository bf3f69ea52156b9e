"""Fitness: the straight-line distance the centre of mass travels once the drive is on (reference-spec section 5).

Both engines count steps the same way: the state after k steps is at time k * dt. The start point is the first
state after ``start_time`` (the original's "first step with t > 0.4 s"), the end point the first state after
``duration`` (its loop runs while t <= 4.4 s).
"""

import math

import numpy as np

WORST_FITNESS = -1e7
"""The fitness of a robot whose simulation diverged or could not be run (the original code's value)."""

_EPS = 1e-9  # steps: absorbs floating-point error in duration / dt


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

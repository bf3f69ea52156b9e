"""The actuation schedule, shared by both engines (reference-spec section 4).

Each voxel's instantaneous edge length ("scale") at time t is

    scale_i(t) = b_i(t) + xi_i * u_i(t),
    b_i(t)     = L + c(t) (b_i - L),           c(t) = min(1, t / growth_time)   (shape grows first)
    u_i(t)     = A sin(2 pi (f t + phi_i))     for t >= start_time, else 0      (then the drive)
    xi_i       = min(1, b_i / L)                                                (small voxels move less)

clamped as the original simulator does: a shrinking voxel keeps its last scale rather than go below
min_scale * L, a growing one rather than go above max_scale * L. The clamps make the schedule stateful, so it is
an object stepped forward in time. The drive is periodic: with the angle-sum identity only sin(2 pi f t) and
cos(2 pi f t), two scalars, are computed per step, against per-voxel constants computed once.
"""

from __future__ import annotations

import math

import numpy as np

from mjshift.physics import Physics


def growth_fraction(t: float, growth_time: float) -> float:
    """c(t): the fraction of the way from nominal to rest size at time t, s."""
    return 1.0 if growth_time <= 0 else min(1.0, t / growth_time)


def drive_on(t: float, start_time: float) -> bool:
    """Whether the drive acts at time t, s. Before it does, a voxel's scale depends on its rest size alone, so
    robots of equal shape have equal scales whatever their phases."""
    return t >= start_time


def drive_damping(rest_size: np.ndarray, voxel_size: float) -> np.ndarray:
    """xi(b) = min(1, b / L): the drive amplitude factor of each voxel (the original code's form)."""
    return np.minimum(1.0, np.asarray(rest_size) / voxel_size)


class ScaleSchedule:
    """Steps the voxel scales of a batch of robots forward in time.

    Args:
      rest_size: (..., n_voxels) resting sizes b_i, m.
      phase: (..., n_voxels) phase offsets phi_i, cycles.
      physics: supplies L and the Actuation settings.
    """

    def __init__(self, rest_size: np.ndarray, phase: np.ndarray, physics: Physics):
        rest_size = np.asarray(rest_size, dtype=float)
        phase = np.asarray(phase, dtype=float)
        if rest_size.shape != phase.shape:
            raise ValueError(f"rest_size and phase must have the same shape, got {rest_size.shape} and {phase.shape}")
        self._act = physics.actuation
        self._size = physics.voxel_size
        self._rest = rest_size
        amplitude = drive_damping(rest_size, physics.voxel_size) * self._act.amplitude
        angle = 2.0 * math.pi * phase
        self._amp_cos = amplitude * np.cos(angle)  # multiplies sin(2 pi f t)
        self._amp_sin = amplitude * np.sin(angle)  # multiplies cos(2 pi f t)
        self._low = self._act.min_scale * physics.voxel_size
        self._high = self._act.max_scale * physics.voxel_size
        self.reset()

    def reset(self) -> None:
        """Back to t = 0: every voxel at the nominal size L."""
        self._last = np.full(self._rest.shape, self._size)

    @property
    def last(self) -> np.ndarray:
        """(..., n_voxels) the scales returned by the latest call (L after reset), m; read-only view."""
        view = self._last.view()
        view.flags.writeable = False
        return view

    @property
    def coefficients(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
        """(rest_size, amp_cos, amp_sin, low, high): what target() and the clamps use, for a compiled copy.

        rest_size, amp_cos, amp_sin: (..., n_voxels) b_i, m, and xi_i A cos(2 pi phi_i), xi_i A sin(2 pi phi_i), m
        (the factors of sin(2 pi f t) and cos(2 pi f t)); low, high: the clamps min_scale L and max_scale L, m.
        """
        return self._rest, self._amp_cos, self._amp_sin, self._low, self._high

    def target(self, t: float) -> np.ndarray:
        """(..., n_voxels) unclamped scale b_i(t) + xi_i u_i(t) at time t, m."""
        grown = self._size + growth_fraction(t, self._act.growth_time) * (self._rest - self._size)
        if not drive_on(t, self._act.start_time):
            return grown
        angle = 2.0 * math.pi * self._act.frequency * t
        return grown + self._amp_cos * math.sin(angle) + self._amp_sin * math.cos(angle)

    def __call__(self, t: float) -> np.ndarray:
        """Advances to time t, s, and returns the clamped (..., n_voxels) scales, m."""
        new = self.target(t)
        last = self._last
        keep = ((new < last) & (new < self._low)) | ((new > last) & (new > self._high))
        self._last = np.where(keep, last, new)
        return self._last

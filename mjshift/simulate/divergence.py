"""The divergence rule of the MuJoCo lattice's engines and the centre of mass they measure, in one place: the MuJoCo
engine (mjshift.simulate.mujoco) and the control task (mjshift.control) call these functions; the Warp engine's
check kernel (mjshift.simulate.warp) runs the same rule on the device and takes its reason codes and texts from
``REASONS``.

A simulation has diverged when MuJoCo C raised an error or warned, or when, at a check state (``check_states``),
a voxel's position is not finite or a spring is strained beyond the physics' ``divergence_strain``: a spring's
strain is |length / rest - 1|, its rest length that of the scales the step into that state used. Its Outcome then
records the reason, a text of ``REASONS``, and the first reason found stands. The MuJoCo engine tests a check state
in the order non-finite state, MuJoCo warning, spring strain; the control task reads MuJoCo's warnings after every
physics step and the finiteness of the positions and velocities after every control step.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Iterable

import numpy as np

CHECK_EVERY = 50
"""Steps between divergence checks."""

NON_FINITE = 1
"""Reason code: a voxel's position (or, in the control task, velocity) is nan or infinite."""
STRAIN = 2
"""Reason code: a spring's strain |length / rest - 1| is above the limit."""
MUJOCO_WARNING = 3
"""Reason code: MuJoCo C warned (e.g. of a bad acceleration); Warp has no counterpart."""
MUJOCO_ERROR = 4
"""Reason code: MuJoCo C raised an error; Warp has no counterpart."""

REASONS = MappingProxyType({
    NON_FINITE: "non-finite state",
    STRAIN: "spring strain above {limit}",
    MUJOCO_WARNING: "MuJoCo warning {kinds}",
    MUJOCO_ERROR: "MuJoCo error: {message}",
})
"""{code: the Outcome.reason it stands for}, as a format string of its fields: ``limit`` the strain limit (the
physics' ``divergence_strain``), ``kinds`` MuJoCo's warning names (mjtWarning, e.g. "mjWARN_BADQACC") joined by
", ", ``message`` MuJoCo's error message. Code 0 means alive (reason "")."""


def reason(code: int, **fields) -> str:
    """The Outcome.reason of a reason code: "" for 0, else ``REASONS[code]`` with its fields filled in, e.g.
    ``reason(STRAIN, limit=0.5)`` is "spring strain above 0.5" (each field formatted as an f-string does: str()).

    Raises:
      KeyError: for a code outside REASONS, or a field the code's text needs and ``fields`` lacks.
    """
    code = int(code)
    return REASONS[code].format(**fields) if code else ""


def warning_reason(kinds: Iterable[str]) -> str:
    """The reason of a simulation MuJoCo warned in, e.g. "MuJoCo warning mjWARN_BADQACC" (kinds: mjtWarning
    names)."""
    return reason(MUJOCO_WARNING, kinds=", ".join(kinds))


def error_reason(message) -> str:
    """The reason of a simulation in which MuJoCo raised an error: "MuJoCo error: " and the message."""
    return reason(MUJOCO_ERROR, message=message)


def finite(state: np.ndarray) -> np.ndarray:
    """(nsim,) bool: whether every entry of each simulation's state is finite.

    Args:
      state: (nsim, ...) floats, e.g. (nsim, n_voxels, 3) voxel positions, m.
    """
    state = np.asarray(state)
    return np.isfinite(state).reshape(len(state), -1).all(axis=1)


def spring_strain(positions: np.ndarray, pairs: np.ndarray, rest: np.ndarray) -> np.ndarray:
    """(nsim,) each simulation's largest spring strain max |length / rest - 1|, dimensionless (0 for a body
    without springs; nan where a position it reads is not finite).

    Args:
      positions: (nsim, n_voxels, 3) voxel centres, m.
      pairs: (n_springs, 2) the voxel indices of each spring's ends (``Springs.pairs``).
      rest: (nsim, n_springs) the rest lengths, m, of the scales the step into this state used
        (``Springs.rest_lengths``, as ``ScaleWriter.rest`` holds them).
    """
    first, second = np.asarray(pairs).T
    with np.errstate(invalid="ignore"):
        length = np.linalg.norm(positions[:, second] - positions[:, first], axis=-1)
        return np.abs(length / rest - 1.0).max(axis=1, initial=0.0)


def state_reasons(positions: np.ndarray, pairs: np.ndarray, rest: np.ndarray, limit: float) -> np.ndarray:
    """(nsim,) int reason codes of the state test at a check state: NON_FINITE where a position is not finite,
    else STRAIN where ``spring_strain`` is above ``limit``, else 0 (MuJoCo's warnings and errors are the engine's
    to add). Arguments as ``spring_strain``'s; limit: the physics' ``divergence_strain``, dimensionless."""
    strain = spring_strain(positions, pairs, rest)
    return np.where(~finite(positions), NON_FINITE, np.where(strain > limit, STRAIN, 0))


def check_states(start_step: int, end_step: int) -> np.ndarray:
    """(end_step + 1,) bool, True at the states (steps taken) at which the state test runs: every CHECK_EVERY-th,
    and the measurement window's start_step and end_step (fitness.measurement_window); never the initial state."""
    states = np.arange(end_step + 1)
    due = states % CHECK_EVERY == 0
    due[[start_step, end_step]] = True
    due[0] = False
    return due


def check_due(last: int, state: int, start_step: int, end_step: int) -> bool:
    """Whether the steps from state ``last`` to state ``state`` (last < state) reached a check state of
    ``check_states(start_step, end_step)``; a state at or past end_step counts as reaching it."""
    return state // CHECK_EVERY > last // CHECK_EVERY or last < start_step <= state or state >= end_step


def centre_of_mass(positions: np.ndarray) -> np.ndarray:
    """(..., 3) the centre of mass of (..., n_voxels, 3) voxel positions, m: their plain mean, every voxel weighing
    the same, summed voxel by voxel (``np.add.reduce`` over the voxel axis, then / n_voxels: numpy's ``mean``, so
    the same bits for a batch (nsim, n_voxels, 3) and for each of its simulations alone)."""
    positions = np.asarray(positions)
    return np.add.reduce(positions, axis=-2) / positions.shape[-2]

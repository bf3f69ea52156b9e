"""The simulation engines, by name: the one place that lists them and picks one.

Every engine has the same contract, ``evaluate(robots, physics, nthread=0)``: a sequence of
:class:`mjshift.robot.Robot` (any mix of structures) and one :class:`mjshift.physics.Physics` in, one
:class:`mjshift.simulate.outcome.Outcome` per robot out, in input order (displacement in voxel lengths, cm;
centres of mass in m; a diverged robot gets ``Outcome.failed``).

  mujoco  mjshift.simulate.mujoco: MuJoCo C's threaded batch, float64; what evolution runs on by default
  beam    mjshift.simulate.beam: the reference beam model (Voxelyze's algorithm), one thread; compiled with numba
          (mjshift.simulate.beam_fast, the same numbers as its numpy form), in numpy where numba is missing
  warp    mjshift.simulate.warp: MuJoCo Warp, float32, the same MJCF as "mujoco"; needs the gpu extra
          (pip install -e ".[gpu]") and runs on a GPU if there is one, else on Warp's CPU device

    from mjshift.simulate import evaluator
    outcomes = evaluator("warp")(robots, PRETRAIN)

The engine modules are imported only when an engine is used, so importing mjshift (or this package) needs neither
MuJoCo nor mujoco-warp. Each call looks the engine's ``evaluate`` up in its module at that moment.
"""

from __future__ import annotations

import importlib
from types import MappingProxyType
from typing import Callable, Sequence

from mjshift.errors import ConfigurationError

ENGINES = ("mujoco", "beam", "warp")
"""Every engine's name, as ``--engine`` and ``BodyFitness(engine=...)`` take it."""
REFERENCE = "beam"
"""The trusted reference engine, which transfer, cross-checks and transfer-aware confirmations compare with."""
MUJOCO_ENGINES = ("mujoco", "warp")
"""The engines of the MuJoCo lattice, which a campaign can evolve on and the reference checks."""
LABELS = MappingProxyType({"mujoco": "MuJoCo", "beam": "beam model", "warp": "MuJoCo Warp"})
"""Each engine's name in printed text."""

Evaluate = Callable[..., list]
"""``evaluate(robots, physics, nthread=0) -> list[Outcome]``."""


def check(name: str, among: Sequence[str] = ENGINES) -> str:
    """``name`` if it is one of ``among`` (default: every engine).

    Raises:
      ConfigurationError: naming the choices, for any other name.
    """
    if name not in among:
        raise ConfigurationError(f"engine must be one of {', '.join(among)}, got {name!r}")
    return name


def require(name: str) -> None:
    """Checks that the engine can run here: for "warp", that mujoco-warp and warp-lang import.

    Raises:
      ConfigurationError: for an unknown engine name.
      MjshiftError: one line naming what is missing and the extra that installs it (``mjshift.simulate.warp``).
    """
    check(name)
    if name == "warp":
        importlib.import_module("mjshift.simulate.warp").require()


def evaluator(name: str) -> Evaluate:
    """The named engine's ``evaluate(robots, physics, nthread=0) -> list[Outcome]``.

    ``nthread`` is MuJoCo's thread count (0: all CPUs); the beam model runs on one thread and Warp ignores it.
    Without the gpu extra, calling the "warp" evaluator raises the one-line MjshiftError of ``require``.

    Raises:
      ConfigurationError: for an unknown engine name.
    """
    check(name)
    module_name = f"mjshift.simulate.{name}"

    def evaluate(robots, physics, nthread: int = 0) -> list:
        module = importlib.import_module(module_name)
        if name == "beam":
            return module.evaluate(robots, physics)  # one thread: no thread count
        return module.evaluate(robots, physics, nthread=nthread)

    evaluate.__name__ = evaluate.__qualname__ = f"evaluate_{name}"
    evaluate.__doc__ = f"{module_name}.evaluate(robots, physics{'' if name == 'beam' else ', nthread=nthread'})"
    return evaluate

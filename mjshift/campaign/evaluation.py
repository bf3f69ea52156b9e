"""The glue between evolution and the simulator: phenotypes (per-cell grids) -> robots on one body -> fitnesses.

A :class:`BodyFitness` is the evaluation function of one run. It is a picklable module-level value (so the Dask
backend can ship it), and its ``repr`` is the text the run's checkpoint fingerprints (``describe_callable``
falls back to it): the body, the physics preset with every value, what evolves and digests of the frozen
fields. A run resumed with another body, physics or frozen field is therefore refused.

The engine is one of mjshift.simulate.ENGINES: "mujoco" (MuJoCo C, the default), "warp" (MuJoCo Warp on a GPU or
Warp's CPU device; the gpu extra) or "beam" (the reference beam model, single-threaded numpy, no MuJoCo), e.g. as
the reference of a transfer-aware run (mjshift.evolve.Confirmation).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from mjshift.evolve import EVOLVE, Phenotype
from mjshift.fitness import WORST_FITNESS, max_displacement
from mjshift.physics import Physics
from mjshift.robot import Robot
from mjshift.simulate import ENGINES, check, evaluator
from mjshift.structure import Structure


def _digest(array: np.ndarray | None) -> str:
    if array is None:
        return "None"
    array = np.ascontiguousarray(array, dtype=float)
    return hashlib.sha256(f"{array.shape}".encode() + array.tobytes()).hexdigest()[:16]


def _frozen_grid(name: str, grid, shape: tuple[int, int, int]) -> np.ndarray | None:
    if grid is None:
        return None
    array = np.array(grid, dtype=float)
    if array.shape != shape:
        raise ValueError(f"frozen {name} must be a {shape} grid like the structure, got shape {array.shape}")
    array.flags.writeable = False
    return array


@dataclass(frozen=True, eq=False)
class BodyFitness:
    """Fitness (displacement, cm) of phenotypes on one body, with the fields that do not evolve held fixed.

    Attributes:
      structure: the body every phenotype is built on.
      evolve: what the phenotypes carry: "phase", "rest_size" or "both" (mjshift.evolve.EVOLVE).
      physics: the simulation settings.
      physics_name: the physics preset's name, for the fingerprint and the files ("pretrain", "shape", ...).
      rest_size: (nx, ny, nz) frozen rest sizes, m, read at the structure's voxels; None gives 1 cm. Must be None
        when the rest size evolves.
      phase: (nx, ny, nz) frozen phase offsets, cycles; required when the phase does not evolve, else None.
      nthread: MuJoCo simulation threads (0: all CPUs); it changes speed, not results, so it is not
        fingerprinted. The beam model runs on one thread; Warp ignores it.
      engine: "mujoco", "warp" or "beam" (mjshift.simulate.ENGINES); the fingerprint names it only when it is not
        "mujoco", so runs made before the field existed resume and a run resumed in another engine is refused.
        Constructing one with "warp" does not need the gpu extra; evaluating does.

    Calling it with a list of Phenotype returns a (n,) float array of fitnesses. A phenotype that does not carry
    exactly the evolved fields, or whose values make an invalid robot, and a robot whose simulation diverges,
    get WORST_FITNESS; a call never raises for a bad phenotype.
    """

    structure: Structure
    evolve: str
    physics: Physics
    physics_name: str
    rest_size: np.ndarray | None = None
    phase: np.ndarray | None = None
    nthread: int = field(default=0, compare=False)
    engine: str = "mujoco"

    def __post_init__(self):
        check(self.engine, ENGINES)
        if not isinstance(self.structure, Structure):
            raise TypeError(f"structure must be a Structure, got {type(self.structure).__name__}")
        if self.evolve not in EVOLVE:
            raise ValueError(f"evolve must be one of {', '.join(EVOLVE)}, got {self.evolve!r}")
        evolved = EVOLVE[self.evolve]
        if "rest_size" in evolved and self.rest_size is not None:
            raise ValueError("rest_size evolves in this run, so no frozen rest_size may be given")
        if "phase" in evolved and self.phase is not None:
            raise ValueError("phase evolves in this run, so no frozen phase may be given")
        if "phase" not in evolved and self.phase is None:
            raise ValueError("phase does not evolve in this run, so a frozen phase grid is required")
        object.__setattr__(self, "rest_size", _frozen_grid("rest_size", self.rest_size, self.structure.shape))
        object.__setattr__(self, "phase", _frozen_grid("phase", self.phase, self.structure.shape))
        # a robot with the frozen fields alone must be valid, so a bad frozen field fails here, not per phenotype
        Robot.from_grids(self.structure, self.rest_size, self.phase)

    def __repr__(self) -> str:
        return (
            f"BodyFitness(structure={self.structure.name!r} {_digest(self.structure.occupied)}, "
            f"evolve={self.evolve!r}, physics={self.physics_name!r} {self.physics!r}, "
            f"rest_size={_digest(self.rest_size)}, phase={_digest(self.phase)}"
            + ("" if self.engine == "mujoco" else f", engine={self.engine!r}") + ")"
        )

    @property
    def fitness_bounds(self) -> tuple[float, float]:
        """(lowest, highest) fitness a call can return, cm: WORST_FITNESS, and the largest displacement MuJoCo can
        score (mjshift.fitness.max_displacement). A resumed run checks its checkpoint against these
        (mjshift.evolve.loop.check_against_log)."""
        return WORST_FITNESS, max_displacement(self.physics.voxel_size)

    def robot(self, phenotype: Phenotype) -> Robot:
        """The robot of one phenotype: its evolved grids plus the frozen ones.

        Raises:
          ValueError: if the phenotype does not carry exactly the evolved fields, or makes an invalid robot.
        """
        carried = tuple(name for name in ("phase", "rest_size") if getattr(phenotype, name, None) is not None)
        if carried != EVOLVE[self.evolve]:
            raise ValueError(f"phenotype carries {carried}, but this run evolves {EVOLVE[self.evolve]}")
        rest = phenotype.rest_size if phenotype.rest_size is not None else self.rest_size
        phase = phenotype.phase if phenotype.phase is not None else self.phase
        return Robot.from_grids(self.structure, rest, phase)

    def __call__(self, phenotypes: Sequence[Phenotype]) -> np.ndarray:
        fitness = np.full(len(phenotypes), WORST_FITNESS)
        robots, where = [], []
        for index, phenotype in enumerate(phenotypes):
            try:
                robots.append(self.robot(phenotype))
            except (ValueError, TypeError, AttributeError):
                continue
            where.append(index)
        outcomes = evaluator(self.engine)(robots, self.physics, nthread=self.nthread) if robots else []
        for index, outcome in zip(where, outcomes):
            fitness[index] = outcome.fitness
        return fitness

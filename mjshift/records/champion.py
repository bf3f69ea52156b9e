"""Champion files: the best robot of a finished run, as a plain ``.npz`` that later steps and other tools load.

Arrays (numpy ``.npz``, readable with ``np.load(path)``, no pickles):
  occupied       (nx, ny, nz) bool: the body, indexed [x, y, z], z up; the body's own grid, (6, 6, 5) for the
                 paper's quadruped, up to mjshift.structure.bodies.MAX_SIDE cells per axis.
  rest_size      (nx, ny, nz) float: resting voxel edge lengths, m; 0 where empty.
  phase          (nx, ny, nz) float: phase offsets, cycles (the drive is sin(2 pi (f t + phase))); 0 where empty.
  fitness        () float: the champion's displacement in its run, cm.
  metadata_json  () str: a JSON object with at least experiment ("pretrain", "recovery" or "size_effect"),
                 scenario, option, controller, generation, physics (the physics preset's name), seed,
                 code_version and genome (the evolved CPPNs in mjshift.evolve.genome's JSON form, see
                 ``genome_to_json`` there); and, in files of this release on, physics_values: the exact physics
                 of the run as ``dataclasses.asdict(physics)`` (mjshift.records.compat.physics_from_dict reads it);
                 engine ("warp") where the run evolved in another engine than MuJoCo C (absent: "mujoco").

This module is the one reader and writer of champion files: the campaign writes them, transfer, export, the
report and the experiments read them with ``load_champion``, which checks every array and key.
"""

from __future__ import annotations

import dataclasses
import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mjshift.physics import Physics
from mjshift.records.atomic import atomic_write
from mjshift.records.compat import LEGACY_PRESETS, physics_from_dict
from mjshift.records.npz import load_npz
from mjshift.records.layout import CHAMPION_FILE, RunKey, runs_on_disk
from mjshift.robot import Robot
from mjshift.structure import Structure, StructureError
from mjshift.structure.bodies import MAX_SIDE
from mjshift.errors import MjshiftError

CHAMPION_NAME = CHAMPION_FILE
MAX_CHAMPION_BYTES = 64 << 20
"""Largest champion file read, and most bytes its arrays may declare (one is a few kB and its genome)."""
ARRAYS = ("occupied", "rest_size", "phase", "fitness", "metadata_json")
"""The arrays of a champion file."""
METADATA_KEYS = ("experiment", "scenario", "option", "controller", "generation", "physics", "seed", "code_version",
                 "genome")
"""Keys every champion's metadata has."""


class ChampionError(MjshiftError, RuntimeError):
    """A champion file that is missing, unreadable or malformed."""


@dataclass(frozen=True, eq=False)
class Champion:
    """The contents of a champion file.

    Attributes:
      occupied: (nx, ny, nz) bool body.
      rest_size: (nx, ny, nz) rest sizes, m, 0 where empty.
      phase: (nx, ny, nz) phase offsets, cycles, 0 where empty.
      fitness: displacement in its run, cm.
      metadata: the decoded metadata JSON (see the module docstring).
    """

    occupied: np.ndarray
    rest_size: np.ndarray
    phase: np.ndarray
    fitness: float
    metadata: dict

    @property
    def physics(self) -> Physics:
        """The physics its run evolved with: the recorded physics_values, or, in files written before champions
        recorded them, the named physics preset as mjshift 0.1 had it (mjshift.records.compat.LEGACY_PRESETS; ``exact_physics``
        says which)."""
        values = self.metadata.get("physics_values")
        if values is not None:
            return physics_from_dict(values)
        return LEGACY_PRESETS[self.metadata["physics"]]

    @property
    def exact_physics(self) -> bool:
        """Whether the file records its run's physics values (else only the preset's name, which a campaign
        variant, e.g. a shorter duration, may not match)."""
        return self.metadata.get("physics_values") is not None

    @property
    def confirmed(self) -> bool:
        """Whether ``fitness`` was confirmed in the reference beam model (its run was transfer-aware,
        mjshift.evolve.confirm): then it is min(m, r) - penalty * max(0, m - r) for MuJoCo's displacement m and
        the reference's r, so it can be below the displacement MuJoCo re-simulates. Else it is MuJoCo's m."""
        aware = self.metadata.get("transfer_aware", 0)
        return isinstance(aware, int) and not isinstance(aware, bool) and aware > 0

    def robot(self) -> Robot:
        """The champion as a simulatable robot."""
        structure = Structure(self.occupied, name=str(self.metadata["scenario"]))
        return Robot.from_grids(structure, self.rest_size, self.phase)


def champion_from_robot(robot: Robot, fitness: float, metadata: dict, physics: Physics | None = None) -> Champion:
    """A Champion of a robot on its body's grid, with empty cells 0 in both fields.

    Args:
      robot: the champion robot.
      fitness: its displacement in its run, cm.
      metadata: every key of METADATA_KEYS (and any others).
      physics: the run's exact physics, recorded as metadata["physics_values"]; None records none.

    Raises:
      ValueError: if the metadata lacks a key of METADATA_KEYS.
    """
    missing = [key for key in METADATA_KEYS if key not in metadata]
    if missing:
        raise ValueError(f"champion metadata lacks {missing}")
    metadata = dict(metadata)
    if physics is not None:
        metadata["physics_values"] = dataclasses.asdict(physics)
    structure = robot.structure
    return Champion(structure.occupied.copy(), structure.to_grid(robot.rest_size), structure.to_grid(robot.phase),
                    float(fitness), metadata)


def save_champion(path: Path, champion: Champion) -> Path:
    """Writes a champion file atomically (records.atomic_write) and returns its path."""
    buffer = io.BytesIO()
    np.savez(buffer, occupied=np.asarray(champion.occupied, dtype=bool),
             rest_size=np.asarray(champion.rest_size, dtype=float), phase=np.asarray(champion.phase, dtype=float),
             fitness=np.float64(champion.fitness), metadata_json=np.str_(json.dumps(champion.metadata, sort_keys=True)))
    return atomic_write(Path(path), buffer.getvalue())


def load_champion(path: Path) -> Champion:
    """Reads and checks a champion file (no pickles: ``allow_pickle=False``).

    Raises:
      ChampionError: one line saying what to do, if the file is missing, not an npz, lacks an array or a
        metadata key, or has wrong shapes, types or non-finite values, a body that is empty or in pieces, or
        physics_values that do not make a Physics.
    """
    path = Path(path)
    hint = "delete it and run the campaign again to recompute that run"
    data = load_npz(path, MAX_CHAMPION_BYTES, "champion", ChampionError, hint)
    missing = [name for name in ARRAYS if name not in data]
    if missing:
        raise ChampionError(f"{path} is not a champion file: it has no array {', '.join(missing)}; {hint}")
    arrays = {name: data[name] for name in ARRAYS}
    shape = arrays["occupied"].shape
    if len(shape) != 3 or not all(1 <= n <= MAX_SIDE for n in shape):
        raise ChampionError(f"{path}: occupied must be an (nx, ny, nz) grid of 1 to {MAX_SIDE} cells per axis, got "
                            f"shape {shape}; {hint}")
    for name in ("rest_size", "phase"):
        if arrays[name].shape != shape:
            raise ChampionError(f"{path}: {name} must have the shape of occupied {shape}, got {arrays[name].shape}; "
                                f"{hint}")
    if arrays["occupied"].dtype != bool or arrays["fitness"].shape != ():
        raise ChampionError(f"{path}: occupied must be bool and fitness a scalar; {hint}")
    for name in ("rest_size", "phase", "fitness"):
        if arrays[name].dtype.kind != "f" or not np.all(np.isfinite(arrays[name])):
            raise ChampionError(f"{path}: {name} must hold finite floats; {hint}")
    if arrays["metadata_json"].dtype.kind != "U" or arrays["metadata_json"].shape != ():
        raise ChampionError(f"{path}: metadata_json must be one string; {hint}")
    try:
        metadata = json.loads(str(arrays["metadata_json"]))
    except json.JSONDecodeError as error:
        raise ChampionError(f"{path}: metadata_json is not JSON ({error}); {hint}") from None
    except RecursionError:
        raise ChampionError(f"{path}: metadata_json is nested too deeply to read; {hint}") from None
    if not isinstance(metadata, dict):
        raise ChampionError(f"{path}: metadata_json must be a JSON object; {hint}")
    missing = [key for key in METADATA_KEYS if key not in metadata]
    if missing:
        raise ChampionError(f"{path}: metadata lacks {missing}; {hint}")
    champion = Champion(arrays["occupied"], arrays["rest_size"].astype(float), arrays["phase"].astype(float),
                        float(arrays["fitness"]), metadata)
    try:
        Structure(champion.occupied)
    except StructureError as error:
        raise ChampionError(f"{path}: its body cannot be simulated ({error}); {hint}") from None
    try:
        champion.physics
    except (ValueError, KeyError, TypeError, OverflowError, ZeroDivisionError, RecursionError) as error:
        raise ChampionError(f"{path}: its physics cannot be read ({(str(error).splitlines() or [type(error).__name__])[0]}); {hint}") from None
    return champion


def campaign_champions(campaign_dir: Path) -> dict[RunKey, Champion]:
    """{RunKey: Champion} of the finished runs (those with a champion file) in a campaign directory, in path order.

    Raises:
      ChampionError: for a champion file that cannot be read (``load_champion``).
    """
    keys = [key for key in runs_on_disk(campaign_dir) if key.champion_path(campaign_dir).is_file()]
    return {key: load_champion(key.champion_path(campaign_dir)) for key in keys}


def best_of_each_group(champions: dict[RunKey, Champion]) -> dict[RunKey, Champion]:
    """The champion of highest recorded fitness of each (scenario, option) group, in the order given; of equal
    fitness the first wins."""
    winners: dict[tuple[str, str], RunKey] = {}
    for key, champion in champions.items():
        group = (key.scenario, key.option)
        if group not in winners or champion.fitness > champions[winners[group]].fitness:
            winners[group] = key
    chosen = set(winners.values())
    return {key: champion for key, champion in champions.items() if key in chosen}

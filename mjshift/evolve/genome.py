"""Genomes (one CPPN per evolved field), phenotypes (the mapped per-cell grids) and the map between them.

A run evolves the controller ("phase"), the shape ("rest_size"), or both. Whatever is not evolved stays frozen
and is not part of the genome: the campaign layer combines a phenotype with the frozen parts into a Robot.

Maps (reference-spec sections 4 and 6), with s the CPPN output in (-1, 1) at a cell:
  phase:      phi = s cycles, the whole grid then turned by ``Encoding.phase_quarter_turns`` quarter-turns about z
              (0 by default; a pretrained controller turned to face another way, reference-spec section 2);
  rest_size:  b = clip(max(min_rest_size, (1 + s) * 1 cm), max = MAX_REST_SIZE) m, i.e. 0.25 cm to 2 cm.

Genome JSON (``genome_to_json``; champion files and run checkpoints store genomes this way):
{"phase": NETWORK or null, "rest_size": NETWORK or null}, NETWORK =
{"hidden": [[node id, activation name], ...], "edges": [[source, target, weight], ...]}; node ids 0-4 are the
inputs x, y, z, d, bias and 5 is the output (mjshift.evolve.cppn). Weights are JSON floats, which round-trip
exactly.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace
from types import MappingProxyType

import numpy as np

from mjshift.evolve.cppn import CppnError, Network
from mjshift.evolve.mutation import OPERATORS, mutate, random_network
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE
from mjshift.structure import GRID_SHAPE, rotate_quarter_turns
from mjshift.units import CM
from mjshift.errors import MjshiftError

FIELDS = ("phase", "rest_size")
"""The fields a CPPN can encode: phase offsets (cycles) and resting voxel sizes (m)."""
EVOLVE = MappingProxyType({"phase": ("phase",), "rest_size": ("rest_size",), "both": FIELDS})
"""What a run evolves, by name -> the fields that get a CPPN."""
_OPERATOR_NAMES = tuple(OPERATORS)


class GenomeError(MjshiftError, ValueError):
    """A genome that does not fit its encoding."""


@dataclass(frozen=True)
class Encoding:
    """Static settings of the genome -> phenotype map.

    Attributes:
      evolve: "phase", "rest_size" or "both" (see EVOLVE).
      grid_shape: (nx, ny, nz) cells the CPPNs are evaluated on.
      min_rest_size: lower clamp of the rest size, m (the original's MinTempFact * 1 cm = 0.25 cm).
      phase_quarter_turns: the phase field is the phase CPPN's output turned by this many quarter-turns about z
        (``rotate_quarter_turns``), stored modulo 4; an odd number of turns needs a square grid (nx == ny), a half
        turn fits any grid.
    """

    evolve: str = "phase"
    grid_shape: tuple[int, int, int] = GRID_SHAPE
    min_rest_size: float = MIN_REST_SIZE
    phase_quarter_turns: int = 0

    def __post_init__(self):
        if self.evolve not in EVOLVE:
            raise ValueError(f"evolve must be one of {', '.join(EVOLVE)}, got {self.evolve!r}")
        if len(self.grid_shape) != 3 or min(self.grid_shape) < 2:
            raise ValueError(f"grid_shape must be (nx, ny, nz) with every size >= 2, got {self.grid_shape}")
        if not 0 < self.min_rest_size <= MAX_REST_SIZE:
            raise ValueError(f"min_rest_size must lie in (0, {MAX_REST_SIZE}] m, got {self.min_rest_size}")
        object.__setattr__(self, "grid_shape", tuple(int(n) for n in self.grid_shape))
        object.__setattr__(self, "phase_quarter_turns", int(self.phase_quarter_turns) % 4)
        if self.phase_quarter_turns % 2 and self.grid_shape[0] != self.grid_shape[1]:
            raise ValueError(f"an odd phase_quarter_turns needs a square grid (nx == ny), got grid_shape "
                             f"{self.grid_shape}")

    @property
    def fields(self) -> tuple[str, ...]:
        """The evolved fields, in FIELDS order."""
        return EVOLVE[self.evolve]


@dataclass(frozen=True)
class Genome:
    """One CPPN per evolved field; a field that is not evolved is None.

    Attributes:
      phase: network whose output is the phase offset field, or None.
      rest_size: network whose output gives the rest size field, or None.
    """

    phase: Network | None = None
    rest_size: Network | None = None

    def __post_init__(self):
        for name in FIELDS:
            value = getattr(self, name)
            if value is not None and not isinstance(value, Network):
                raise GenomeError(f"genome field {name!r} must be a Network or None, got {type(value).__name__}")
        if not self.fields:
            raise GenomeError("a genome needs at least one network (phase, rest_size or both)")

    @property
    def fields(self) -> tuple[str, ...]:
        """The fields that have a network, in FIELDS order."""
        return tuple(name for name in FIELDS if getattr(self, name) is not None)


@dataclass(frozen=True, eq=False)
class Phenotype:
    """The evolved per-cell grids handed to an evaluator; None for a field that is frozen in this run.

    Attributes:
      phase: (nx, ny, nz) phase offsets, cycles, in [-1, 1]; read-only; or None.
      rest_size: (nx, ny, nz) resting voxel edge lengths, m, in [min_rest_size, MAX_REST_SIZE]; read-only; or None.
      key: hex digest of the fields' names, shapes and bytes; equal keys mean equal phenotypes (and ==).
    """

    phase: np.ndarray | None = None
    rest_size: np.ndarray | None = None
    key: str = field(init=False)

    def __post_init__(self):
        digest = hashlib.sha256()
        for name in FIELDS:
            value = getattr(self, name)
            if value is None:
                continue
            array = np.array(value, dtype=float)
            if array.ndim != 3:
                raise GenomeError(f"phenotype field {name!r} must be an (nx, ny, nz) grid, got shape {array.shape}")
            array.flags.writeable = False
            object.__setattr__(self, name, array)
            digest.update(f"{name}{array.shape}".encode())
            digest.update(array.tobytes())
        object.__setattr__(self, "key", digest.hexdigest())

    def __eq__(self, other) -> bool:
        return isinstance(other, Phenotype) and self.key == other.key

    def __hash__(self) -> int:
        return hash(self.key)


def network_to_json(network: Network) -> dict:
    """{"hidden": [[node, activation], ...], "edges": [[source, target, weight], ...]} (module docstring)."""
    return {"hidden": [[node, name] for node, name in network.hidden],
            "edges": [[source, target, weight] for source, target, weight in network.edges]}


def genome_to_json(genome: Genome) -> dict:
    """{"phase": ..., "rest_size": ...}: each evolved network as hidden nodes and weighted edges, else None."""
    return {name: None if getattr(genome, name) is None else network_to_json(getattr(genome, name))
            for name in FIELDS}


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _network_from_json(name: str, value) -> Network:
    if not isinstance(value, dict) or set(value) != {"hidden", "edges"}:
        keys = sorted(value) if isinstance(value, dict) else type(value).__name__
        raise GenomeError(f"genome field {name!r} must be an object with keys 'edges' and 'hidden', got {keys}")
    hidden, edges = value["hidden"], value["edges"]
    if not isinstance(hidden, list) or not all(
        isinstance(node, list) and len(node) == 2 and _is_int(node[0]) and isinstance(node[1], str) for node in hidden
    ):
        raise GenomeError(f"genome field {name!r}: hidden must be a list of [node id, activation name] pairs")
    if not isinstance(edges, list) or not all(
        isinstance(edge, list) and len(edge) == 3 and _is_int(edge[0]) and _is_int(edge[1])
        and (_is_int(edge[2]) or isinstance(edge[2], float)) for edge in edges
    ):
        raise GenomeError(f"genome field {name!r}: edges must be a list of [source, target, weight] triples")
    try:
        return Network(tuple((n, a) for n, a in hidden), tuple((s, t, float(w)) for s, t, w in edges))
    except (CppnError, OverflowError) as error:
        raise GenomeError(f"genome field {name!r} is not a valid CPPN: {error}") from None


def genome_from_json(data) -> Genome:
    """The genome written by ``genome_to_json`` (weights round-trip exactly); a missing field is None.

    Raises:
      GenomeError: if ``data`` is not that JSON form (not an object, an unknown field, a malformed network, an
        invalid CPPN, or no network at all); the message is one line.
    """
    if not isinstance(data, dict):
        raise GenomeError(f"a genome must be a JSON object with keys {', '.join(FIELDS)}, got {type(data).__name__}")
    unknown = sorted(repr(key) for key in data if key not in FIELDS)
    if unknown:
        raise GenomeError(f"a genome has only the fields {', '.join(FIELDS)}, got {', '.join(unknown)}")
    networks = {name: _network_from_json(name, data[name]) for name in FIELDS if data.get(name) is not None}
    return Genome(**networks)


def rest_size_from_output(s: np.ndarray, min_rest_size: float = MIN_REST_SIZE) -> np.ndarray:
    """Rest sizes b = clip(max(min_rest_size, (1 + s) cm), max = MAX_REST_SIZE), m, from CPPN outputs s in (-1, 1)."""
    return np.minimum(np.maximum(min_rest_size, (1.0 + np.asarray(s, dtype=float)) * CM), MAX_REST_SIZE)


def _outputs(genome: Genome, encoding: Encoding) -> dict[str, np.ndarray]:
    if genome.fields != encoding.fields:
        raise GenomeError(f"genome has networks for {genome.fields}, but the encoding evolves {encoding.fields}")
    return {name: getattr(genome, name).field(encoding.grid_shape) for name in genome.fields}


def _phenotype(outputs: dict[str, np.ndarray], encoding: Encoding) -> Phenotype:
    grids = dict(outputs)
    if "phase" in grids and encoding.phase_quarter_turns:
        grids["phase"] = rotate_quarter_turns(grids["phase"], encoding.phase_quarter_turns)
    if "rest_size" in grids:
        grids["rest_size"] = rest_size_from_output(grids["rest_size"], encoding.min_rest_size)
    return Phenotype(**grids)


def express(genome: Genome, encoding: Encoding) -> Phenotype:
    """The phenotype of a genome: every CPPN evaluated on the grid and mapped to its field.

    Raises:
      GenomeError: if the genome's networks do not match ``encoding.fields``, or an output is nan.
    """
    outputs = _outputs(genome, encoding)
    for name, values in outputs.items():
        if np.isnan(values).any():
            raise GenomeError(f"the {name} network gives nan at {int(np.isnan(values).sum())} cells")
    return _phenotype(outputs, encoding)


def check_start(start: Genome | None, encoding: Encoding) -> None:
    """Checks that start networks (see ``random_genome``) belong to evolved fields and give no nan.

    Raises:
      GenomeError: if ``start`` has a network for a field the encoding does not evolve, or one that gives nan.
    """
    if start is None:
        return
    for name in start.fields:
        if name not in encoding.fields:
            raise GenomeError(f"start has a {name} network, but the encoding evolves only {encoding.fields}")
        if np.isnan(getattr(start, name).field(encoding.grid_shape)).any():
            raise GenomeError(f"the start {name} network gives nan on the grid")


def random_genome(
    encoding: Encoding, rng: np.random.Generator, start: Genome | None = None
) -> tuple[Genome, Phenotype]:
    """A genome with a fresh random CPPN per evolved field (redrawn while its output has a nan), and its phenotype.

    Args:
      start: networks to use as they are instead of random ones, for the fields it has (see ``check_start``);
        None draws every field at random. The random draws of the other fields do not depend on ``start``.
    """
    networks = {}
    for name in encoding.fields:
        if start is not None and getattr(start, name) is not None:
            networks[name] = getattr(start, name)
            continue
        network = random_network(rng)
        while np.isnan(network.field(encoding.grid_shape)).any():
            network = random_network(rng)
        networks[name] = network
    genome = Genome(**networks)
    return genome, express(genome, encoding)


def mutate_genome(
    genome: Genome, encoding: Encoding, rng: np.random.Generator, max_tries: int
) -> tuple[Genome, Phenotype, str]:
    """One child of a genome (reference-spec section 6).

    Each attempt starts again from the parent: it picks one of the genome's networks and one of the six operators,
    uniformly, applies the operator and prunes. The attempt is kept as soon as the network's output on the grid
    differs from the parent's at some cell and has no nan. As in the original, the test is on the CPPN output,
    before the rest-size clamp, so a change inside the clamped range still counts as a change (the fitness cache
    makes re-evaluating the equal phenotype free).

    Args:
      max_tries: attempts before giving up; the original used 1500.

    Returns:
      (child genome, its phenotype, variation), variation being "<field>.<operator>", e.g. "phase.add_node", or
      "clone" when no attempt changed the output (the child is then an unchanged copy).
    """
    parent = _outputs(genome, encoding)
    for _ in range(max_tries):
        name = genome.fields[rng.integers(len(genome.fields))]
        operator = _OPERATOR_NAMES[rng.integers(len(_OPERATOR_NAMES))]
        network = mutate(getattr(genome, name), operator, rng)
        output = network.field(encoding.grid_shape)
        if not np.isnan(output).any() and not np.array_equal(output, parent[name]):
            child = replace(genome, **{name: network})
            return child, _phenotype({**parent, name: output}, encoding), f"{name}.{operator}"
    return genome, _phenotype(parent, encoding), "clone"

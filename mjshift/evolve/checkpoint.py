"""Run checkpoints: one file holding everything needed to continue a run exactly, written atomically.

A checkpoint is a numpy ``.npz`` (a zip of ``.npy`` arrays, stored uncompressed), read only with
``np.load(..., allow_pickle=False)``: loading one parses JSON and plain arrays and cannot run code. Arrays:

  state_json    () str: one JSON object, below.
  cache_keys    (n,) str: the fitness cache's phenotype keys, in insertion order.
  cache_values  (n,) float64: their fitnesses, bit for bit (nan and inf included: the cache keeps what the
                evaluator returned).
  phase         (k, nx, ny, nz) float64: the phase grids (cycles) of the state's phenotypes, one row each.
  rest_size     (m, nx, ny, nz) float64: their rest-size grids (m). A field no phenotype has is (0, 0, 0, 0).
  sha256        () str: hex digest of the other five (names, dtypes, shapes, bytes), against accidental damage.

state_json: {"format": "mjshift-checkpoint 2", "fingerprint", "configuration", "rng_state" (numpy's PCG64 state;
its 128-bit integers are JSON integers), "log_bytes", "evaluations", "reference_evaluations", "state":
{"generation", "next_id", "champion_id", "population": [id, ...], "ranked": [id, ...], "individuals": [{"id",
"age", "parent_id", "variation", "fitness" (float or null), "level", "genome" (mjshift.evolve.genome's JSON),
"phenotype": {"key", "phase": row or null, "rest_size": row or null}}, ...]}}. Each distinct individual is stored
once (population and ranked share most of theirs) and named by id; floats are written with repr, so they
round-trip exactly.

Loading checks every field's type and range, rebuilds each phenotype from its rows and requires the key it gives
to be the stored one, and refuses anything else with a CheckpointError that says what to do: a pickle (the
``checkpoint.pkl`` of mjshift releases before this format, or anything else), a truncated or damaged file, a file
of another format. mjshift.evolve.loop also refuses a checkpoint of a run with another configuration.
"""

from __future__ import annotations

import hashlib
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mjshift.evolve.afpo import AfpoState, Individual
from mjshift.evolve.genome import FIELDS, GenomeError, Phenotype, genome_from_json, genome_to_json
from mjshift.records import atomic_write
from mjshift.records.atomic import FileRefused, read_file
from mjshift.records.npz import check_declared
from mjshift.errors import MjshiftError

FORMAT = "mjshift-checkpoint 2"
"""The format name and version in every checkpoint's state_json."""
LEGACY_MAGIC = b"mjshift-checkpoint 1\n"
"""The first line of the pickled checkpoints (``checkpoint.pkl``) of older releases, which are never loaded."""
ARRAYS = ("state_json", "cache_keys", "cache_values", "phase", "rest_size", "sha256")
"""The arrays of a checkpoint file."""
MAX_BYTES = 1 << 32
"""Largest total size of a checkpoint's arrays, bytes, accepted on load (a paper-sized run needs tens of MB)."""
RESTART = "delete it and the run's log.csv to restart the run from scratch"
"""What a refusal tells the user to do when a checkpoint cannot be used."""
_ZIP_MAGIC = b"PK\x03\x04"
_PCG64_MAX = (1 << 128) - 1


class CheckpointError(MjshiftError, RuntimeError):
    """A checkpoint that cannot be used: corrupt, unreadable, or from a run with another configuration."""


@dataclass(frozen=True)
class Checkpoint:
    """The state of a run after a generation.

    Attributes:
      fingerprint: sha256 of ``configuration``.
      configuration: text describing everything that determines the run's results (see loop.describe_run).
      state: the AFPO state after the generation (state.generation is the generation).
      rng_state: the numpy PCG64 bit generator's state after the generation.
      cache: phenotype key -> fitness, every phenotype evaluated so far.
      log_bytes: length of the CSV log, bytes, once this generation's rows were written.
      evaluations: fitness evaluations run so far (cache hits excluded).
      reference_evaluations: evaluations of the confirming reference model so far (loop.run's ``confirm``); 0
        without one (the class default).
    """

    fingerprint: str
    configuration: str
    state: AfpoState
    rng_state: dict
    cache: dict[str, float]
    log_bytes: int
    evaluations: int
    reference_evaluations: int = 0

    @property
    def generation(self) -> int:
        return self.state.generation


def fingerprint(configuration: str) -> str:
    """The sha256 hex digest of a run's configuration text."""
    return hashlib.sha256(configuration.encode()).hexdigest()


class _Invalid(Exception):
    """A field of a checkpoint that is not what this format writes (the message says which and why)."""


def _kind(value) -> str:
    text = repr(value)
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"


def _object(value, keys: tuple[str, ...], where: str) -> dict:
    if not isinstance(value, dict):
        raise _Invalid(f"{where} must be a JSON object, got {_kind(value)}")
    missing = [key for key in keys if key not in value]
    if missing:
        raise _Invalid(f"{where} lacks {', '.join(missing)}")
    unknown = sorted(repr(key) for key in value if key not in keys)
    if unknown:
        raise _Invalid(f"{where} has unknown keys {', '.join(unknown)}")
    return value


def _int(value, where: str, low: int | None = None, high: int | None = None) -> int:
    if not isinstance(value, int) or isinstance(value, bool):
        raise _Invalid(f"{where} must be an integer, got {_kind(value)}")
    if (low is not None and value < low) or (high is not None and value > high):
        bounds = f">= {low}" if high is None else f"in [{low}, {high}]"
        raise _Invalid(f"{where} must be {bounds}, got {value}")
    return value


def _str(value, where: str) -> str:
    if not isinstance(value, str):
        raise _Invalid(f"{where} must be a string, got {_kind(value)}")
    return value


def _list(value, where: str) -> list:
    if not isinstance(value, list):
        raise _Invalid(f"{where} must be a JSON array, got {_kind(value)}")
    return value


def _rng_state(value, where: str = "rng_state") -> dict:
    """The PCG64 state dict numpy's ``bit_generator.state`` gives, checked field by field and by numpy itself."""
    _object(value, ("bit_generator", "state", "has_uint32", "uinteger"), where)
    if value["bit_generator"] != "PCG64":
        raise _Invalid(f"{where}.bit_generator must be 'PCG64', got {_kind(value['bit_generator'])}")
    inner = _object(value["state"], ("state", "inc"), f"{where}.state")
    state = {
        "bit_generator": "PCG64",
        "state": {"state": _int(inner["state"], f"{where}.state.state", 0, _PCG64_MAX),
                  "inc": _int(inner["inc"], f"{where}.state.inc", 0, _PCG64_MAX)},
        "has_uint32": _int(value["has_uint32"], f"{where}.has_uint32", 0, 1),
        "uinteger": _int(value["uinteger"], f"{where}.uinteger", 0, (1 << 32) - 1),
    }
    try:
        np.random.PCG64().state = state
    except Exception as error:  # numpy's own check, whatever it raises
        raise _Invalid(f"{where} is not a state numpy's PCG64 accepts: {error}") from None
    return state


def _digest(arrays: dict[str, np.ndarray]) -> str:
    digest = hashlib.sha256(FORMAT.encode())
    for name in ARRAYS[:-1]:
        array = np.ascontiguousarray(arrays[name])
        digest.update(f"\n{name} {array.dtype.str} {array.shape}\n".encode())
        digest.update(array.tobytes())
    return digest.hexdigest()


def _grids(rows: list[np.ndarray], name: str) -> np.ndarray:
    if not rows:
        return np.zeros((0, 0, 0, 0))
    shapes = {row.shape for row in rows}
    if len(shapes) > 1:
        raise ValueError(f"the {name} grids of a checkpoint's phenotypes must share one shape, got {sorted(shapes)}")
    return np.stack(rows).astype(np.float64, copy=False)


def _encode(checkpoint: Checkpoint) -> dict[str, np.ndarray]:
    """The arrays of a checkpoint file (module docstring)."""
    state = checkpoint.state
    individuals: dict[int, Individual] = {}
    for individual in (*state.population, *state.ranked):
        seen = individuals.setdefault(int(individual.id), individual)
        if seen is not individual and seen != individual:
            raise ValueError(f"two different individuals of the state have id {individual.id}")
    rows = {name: [] for name in FIELDS}
    row_of: dict[str, dict] = {}
    encoded = []
    for individual in individuals.values():
        phenotype = individual.phenotype
        if phenotype.key not in row_of:
            row_of[phenotype.key] = {"key": phenotype.key}
            for name in FIELDS:
                grid = getattr(phenotype, name)
                row_of[phenotype.key][name] = None if grid is None else len(rows[name])
                if grid is not None:
                    rows[name].append(np.asarray(grid, dtype=np.float64))
        fitness = individual.fitness
        if fitness is not None and not math.isfinite(fitness):
            raise ValueError(f"individual {individual.id} has fitness {fitness}; a state holds cleaned, finite ones")
        encoded.append({
            "id": int(individual.id), "age": int(individual.age), "parent_id": int(individual.parent_id),
            "variation": str(individual.variation), "fitness": None if fitness is None else float(fitness),
            "level": int(individual.level), "genome": genome_to_json(individual.genome),
            "phenotype": row_of[phenotype.key],
        })
    try:
        rng_state = _rng_state(checkpoint.rng_state)
    except _Invalid as error:
        raise ValueError(f"a checkpoint needs numpy's PCG64 state: {error}") from None
    document = {
        "format": FORMAT,
        "fingerprint": str(checkpoint.fingerprint),
        "configuration": str(checkpoint.configuration),
        "rng_state": rng_state,
        "log_bytes": int(checkpoint.log_bytes),
        "evaluations": int(checkpoint.evaluations),
        "reference_evaluations": int(checkpoint.reference_evaluations),
        "state": {
            "generation": int(state.generation), "next_id": int(state.next_id), "champion_id": int(state.champion_id),
            "population": [int(i.id) for i in state.population], "ranked": [int(i.id) for i in state.ranked],
            "individuals": encoded,
        },
    }
    keys = [str(key) for key in checkpoint.cache]
    if any(key.endswith("\0") for key in keys):
        raise ValueError("cache keys must not end in a NUL character (numpy strings drop them)")
    arrays = {
        "state_json": np.array(json.dumps(document, allow_nan=False)),
        "cache_keys": np.array(keys, dtype=str),
        "cache_values": np.array([float(value) for value in checkpoint.cache.values()], dtype=np.float64),
        "phase": _grids(rows["phase"], "phase"),
        "rest_size": _grids(rows["rest_size"], "rest_size"),
    }
    arrays["sha256"] = np.array(_digest(arrays))
    return arrays


def save_checkpoint(path: Path, checkpoint: Checkpoint) -> None:
    """Writes a checkpoint atomically (mjshift.records.atomic_write): a crash leaves the old file or the new one.

    Raises:
      ValueError: if the checkpoint cannot be written in this format (an rng state other than PCG64's, a
        non-finite individual fitness, two different individuals with one id).
    """
    buffer = io.BytesIO()
    np.savez(buffer, **_encode(checkpoint))
    atomic_write(Path(path), buffer.getvalue())


def _finite_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise _Invalid(f"a number {text[:40]} is out of the float range")
    return value


def _no_constant(text: str):
    raise _Invalid(f"{text} is not a number this format writes")


def _phenotype(value, grids: dict[str, np.ndarray], where: str) -> Phenotype:
    _object(value, ("key", "phase", "rest_size"), where)
    key = _str(value["key"], f"{where}.key")
    fields = {}
    for name in FIELDS:
        if value[name] is not None:
            fields[name] = grids[name][_int(value[name], f"{where}.{name}", 0, len(grids[name]) - 1)]
    if not fields:
        raise _Invalid(f"{where} has no grid")
    phenotype = Phenotype(**fields)
    if phenotype.key != key:
        raise _Invalid(f"{where}: its grids do not give its stored key (damaged or edited)")
    return phenotype


def _individual(value, grids: dict[str, np.ndarray], where: str) -> Individual:
    _object(value, ("id", "age", "parent_id", "variation", "fitness", "level", "genome", "phenotype"), where)
    fitness = value["fitness"]
    if fitness is not None and not isinstance(fitness, float):
        raise _Invalid(f"{where}.fitness must be a float or null, got {_kind(fitness)}")
    try:
        genome = genome_from_json(value["genome"])
    except GenomeError as error:
        raise _Invalid(f"{where}.genome: {error}") from None
    phenotype = _phenotype(value["phenotype"], grids, f"{where}.phenotype")
    if tuple(name for name in FIELDS if getattr(phenotype, name) is not None) != genome.fields:
        raise _Invalid(f"{where}: its phenotype's fields are not its genome's {genome.fields}")
    return Individual(
        _int(value["id"], f"{where}.id", 0), genome, phenotype, _int(value["age"], f"{where}.age", 0),
        _int(value["parent_id"], f"{where}.parent_id", -1), _str(value["variation"], f"{where}.variation"),
        fitness, _int(value["level"], f"{where}.level", 0),
    )


def _state(value, grids: dict[str, np.ndarray]) -> AfpoState:
    _object(value, ("generation", "next_id", "champion_id", "population", "ranked", "individuals"), "state")
    generation = _int(value["generation"], "state.generation", -1)
    next_id = _int(value["next_id"], "state.next_id", 0)
    champion_id = _int(value["champion_id"], "state.champion_id", -1)
    individuals: dict[int, Individual] = {}
    for k, item in enumerate(_list(value["individuals"], "state.individuals")):
        individual = _individual(item, grids, f"state.individuals[{k}]")
        if individual.id in individuals:
            raise _Invalid(f"state.individuals holds id {individual.id} twice")
        if individual.id >= next_id:
            raise _Invalid(f"state.individuals[{k}] has id {individual.id}, not below next_id {next_id}")
        individuals[individual.id] = individual

    def members(name: str) -> tuple[Individual, ...]:
        ids = [_int(i, f"state.{name}[{k}]", 0) for k, i in enumerate(_list(value[name], f"state.{name}"))]
        if len(set(ids)) != len(ids):
            raise _Invalid(f"state.{name} names an individual twice")
        unknown = [i for i in ids if i not in individuals]
        if unknown:
            raise _Invalid(f"state.{name} names individuals {unknown[:5]} that state.individuals lacks")
        return tuple(individuals[i] for i in ids)

    population, ranked = members("population"), members("ranked")
    if set(individuals) != {i.id for i in population + ranked}:
        raise _Invalid("state.individuals holds individuals in neither population nor ranked")
    if generation < 0:
        if population or ranked or champion_id != -1:
            raise _Invalid("state before generation 0 must have no individuals and champion_id -1")
    else:
        if not population or champion_id not in {i.id for i in population}:
            raise _Invalid(f"state.champion_id {champion_id} is not in a non-empty population")
        unevaluated = [i.id for i in population + ranked if i.fitness is None]
        if unevaluated:
            raise _Invalid(f"state of generation {generation} has individuals without fitness: {unevaluated[:5]}")
    return AfpoState(generation, population, ranked, next_id, champion_id)


def _read_arrays(data: bytes, path: Path) -> dict[str, np.ndarray]:
    """The arrays of a checkpoint file, read without pickles; refuses anything that is not one."""
    if not data:
        raise CheckpointError(f"{path} is not an mjshift checkpoint: the file is empty; {RESTART}")
    if data.startswith(LEGACY_MAGIC):
        raise CheckpointError(
            f"{path} is a checkpoint of an older mjshift release (a pickle, a format that can run code when "
            f"loaded) and is no longer read; finish its run with the release that wrote it, or {RESTART}"
        )
    if data[:1] == b"\x80":
        raise CheckpointError(
            f"{path} is not an mjshift checkpoint: it holds a pickle, which is never loaded because loading one "
            f"can run code; {RESTART}"
        )
    if not data.startswith(_ZIP_MAGIC):
        raise CheckpointError(f"{path} is not an mjshift checkpoint (not an npz archive); {RESTART}")
    try:
        check_declared(data, MAX_BYTES)  # before np.load allocates what a forged header declares
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
            names = set(npz.files)
            if names != set(ARRAYS):
                missing, extra = sorted(set(ARRAYS) - names), sorted(names - set(ARRAYS))
                raise CheckpointError(
                    f"{path} is not an mjshift checkpoint: its arrays lack {missing or 'nothing'} and add "
                    f"{extra or 'nothing'}; {RESTART}"
                )
            size = sum(info.file_size for info in npz.zip.infolist())
            if size > MAX_BYTES:
                raise CheckpointError(f"{path} is not an mjshift checkpoint: it unpacks to {size} bytes; {RESTART}")
            return {name: npz[name] for name in ARRAYS}
    except CheckpointError:
        raise
    except Exception as error:  # whatever the zip and npy readers raise on a damaged or hostile file
        detail = " ".join(str(error).split())[:200]
        raise CheckpointError(
            f"{path} is damaged (truncated or corrupt) or not an mjshift checkpoint: {type(error).__name__}: "
            f"{detail}; {RESTART}"
        ) from None


def _check_arrays(arrays: dict[str, np.ndarray]) -> None:
    for name in ("state_json", "sha256"):
        if arrays[name].dtype.kind != "U" or arrays[name].shape != ():
            raise _Invalid(f"{name} must be a 0-d string array, got {arrays[name].dtype} {arrays[name].shape}")
    keys, values = arrays["cache_keys"], arrays["cache_values"]
    if keys.dtype.kind != "U" or keys.ndim != 1:
        raise _Invalid(f"cache_keys must be a 1-d string array, got {keys.dtype} {keys.shape}")
    if values.dtype != np.float64 or values.shape != keys.shape:
        raise _Invalid(f"cache_values must be float64 of cache_keys' shape {keys.shape}, got {values.dtype} "
                       f"{values.shape}")
    for name in FIELDS:
        grids = arrays[name]
        if grids.dtype != np.float64 or grids.ndim != 4:
            raise _Invalid(f"{name} must be a (k, nx, ny, nz) float64 array, got {grids.dtype} {grids.shape}")
        if not np.isfinite(grids).all():
            raise _Invalid(f"{name} holds non-finite values")


def load_checkpoint(path: Path) -> Checkpoint:
    """Reads and verifies a checkpoint (module docstring); never unpickles anything.

    Raises:
      CheckpointError: if the file cannot be read, is not a checkpoint of this format (a pickle, an older or
        newer format, another file), is truncated or damaged, or any field has the wrong type, shape or range;
        the message names the file and what to do.
    """
    path = Path(path)
    try:
        data = read_file(path, MAX_BYTES)
    except FileRefused as error:
        raise CheckpointError(str(error)) from None
    except OSError as error:
        raise CheckpointError(f"cannot read checkpoint {path}: {error}") from None
    arrays = _read_arrays(data, path)
    try:
        _check_arrays(arrays)
        if str(arrays["sha256"]) != _digest(arrays):
            raise CheckpointError(f"{path} is damaged: its contents do not match their sha256 digest; {RESTART}")
        try:
            document = json.loads(str(arrays["state_json"]), parse_float=_finite_float, parse_constant=_no_constant)
        except (ValueError, RecursionError) as error:
            raise _Invalid(f"state_json is not JSON ({str(error)[:100]})") from None
        found = document.get("format") if isinstance(document, dict) else None
        if isinstance(document, dict) and found != FORMAT:
            if isinstance(found, str) and found.startswith("mjshift-checkpoint "):
                raise CheckpointError(
                    f"{path} is a checkpoint of another mjshift release ({found!r}; this one reads {FORMAT!r}); "
                    f"finish its run with the release that wrote it, or {RESTART}"
                )
            raise _Invalid(f"format must be {FORMAT!r}, got {_kind(found)}")
        _object(document, ("format", "fingerprint", "configuration", "rng_state", "log_bytes", "evaluations",
                           "reference_evaluations", "state"), "state_json")
        configuration = _str(document["configuration"], "configuration")
        if document["fingerprint"] != fingerprint(configuration):
            raise _Invalid("fingerprint is not the sha256 of configuration")
        grids = {name: arrays[name] for name in FIELDS}
        state = _state(document["state"], grids)
        keys = arrays["cache_keys"].tolist()
        if len(set(keys)) != len(keys):
            raise _Invalid("cache_keys holds a key twice")
        return Checkpoint(
            document["fingerprint"], configuration, state, _rng_state(document["rng_state"]),
            dict(zip(keys, arrays["cache_values"].tolist())), _int(document["log_bytes"], "log_bytes", 0),
            _int(document["evaluations"], "evaluations", 0),
            _int(document["reference_evaluations"], "reference_evaluations", 0),
        )
    except _Invalid as error:
        raise CheckpointError(f"{path} is not a valid mjshift checkpoint: {error}; {RESTART}") from None

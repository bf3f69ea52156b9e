"""Run checkpoints: one file holding everything needed to continue a run exactly, written atomically.

File layout: the line ``mjshift-checkpoint 1``, then a line ``<payload length> <sha256 of payload>``, then the
payload, a pickled :class:`Checkpoint`. A file that is truncated, not a checkpoint, or fails the checksum is
refused with a CheckpointError, and so is one written by a run with another configuration.
"""

from __future__ import annotations

import hashlib
import os
import pickle
from dataclasses import dataclass
from pathlib import Path

from mjshift.evolve.afpo import AfpoState

MAGIC = b"mjshift-checkpoint 1\n"


class CheckpointError(RuntimeError):
    """A checkpoint that cannot be used: corrupt, unreadable, or from a run with another configuration."""


@dataclass(frozen=True)
class Checkpoint:
    """The state of a run after a generation.

    Attributes:
      fingerprint: sha256 of ``configuration``.
      configuration: text describing everything that determines the run's results (see loop.describe_run).
      state: the AFPO state after the generation (state.generation is the generation).
      rng_state: the numpy bit generator's state after the generation.
      cache: phenotype key -> fitness, every phenotype evaluated so far.
      log_bytes: length of the CSV log, bytes, once this generation's rows were written.
      evaluations: fitness evaluations run so far (cache hits excluded).
      reference_evaluations: evaluations of the confirming reference model so far (loop.run's ``confirm``); 0
        without one, and for checkpoints written before it existed (the class default).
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


def save_checkpoint(path: Path, checkpoint: Checkpoint) -> None:
    """Writes a checkpoint atomically: a temporary file beside ``path``, fsync, then os.replace over ``path``.

    A crash at any moment leaves either the old checkpoint or the new one, never a mixture.
    """
    path = Path(path)
    payload = pickle.dumps(checkpoint, protocol=pickle.HIGHEST_PROTOCOL)
    header = MAGIC + f"{len(payload)} {hashlib.sha256(payload).hexdigest()}\n".encode()
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as file:
        file.write(header + payload)
        file.flush()
        os.fsync(file.fileno())
    os.replace(tmp, path)
    directory = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(directory)
    finally:
        os.close(directory)


def load_checkpoint(path: Path) -> Checkpoint:
    """Reads and verifies a checkpoint.

    Raises:
      CheckpointError: if the file is not a checkpoint, is truncated, or fails its checksum.
    """
    path = Path(path)
    data = path.read_bytes()
    if not data.startswith(MAGIC):
        raise CheckpointError(f"{path} is not an mjshift checkpoint (it does not start with {MAGIC!r})")
    end = data.find(b"\n", len(MAGIC))
    try:
        length_text, digest = data[len(MAGIC) : end].decode().split()
        length = int(length_text)
    except ValueError:
        raise CheckpointError(f"{path} is corrupt: unreadable header {data[len(MAGIC) : end][:80]!r}") from None
    payload = data[end + 1 :]
    if len(payload) != length:
        raise CheckpointError(f"{path} is corrupt: truncated or padded, payload is {len(payload)} bytes, expected {length}")
    if hashlib.sha256(payload).hexdigest() != digest:
        raise CheckpointError(f"{path} is corrupt: checksum mismatch")
    try:
        checkpoint = pickle.loads(payload)
    except Exception as error:  # a checkpoint of an incompatible mjshift version
        raise CheckpointError(f"{path} cannot be read by this version of mjshift: {error!r}") from None
    if not isinstance(checkpoint, Checkpoint):
        raise CheckpointError(f"{path} holds a {type(checkpoint).__name__}, not a Checkpoint")
    return checkpoint

"""Checkpoint files: round trip, atomic replacement, and refusal of files that are not ours."""

import hashlib
import pickle

import numpy as np
import pytest

from mjshift.evolve import Checkpoint, CheckpointError, load_checkpoint, save_checkpoint
from mjshift.evolve.afpo import AfpoState
from mjshift.evolve.checkpoint import MAGIC, fingerprint


def example():
    rng = np.random.default_rng(5)
    return Checkpoint(fingerprint("config"), "config", AfpoState(), rng.bit_generator.state, {"ab": 1.5}, 123, 7)


def framed(payload: bytes) -> bytes:
    """A file with a valid header and checksum around an arbitrary payload."""
    return MAGIC + f"{len(payload)} {hashlib.sha256(payload).hexdigest()}\n".encode() + payload


def test_round_trip_and_replacement(tmp_path):
    path = tmp_path / "checkpoint.pkl"
    save_checkpoint(path, example())
    assert load_checkpoint(path) == example() and load_checkpoint(path).generation == -1
    newer = Checkpoint(**{**example().__dict__, "log_bytes": 456})
    save_checkpoint(path, newer)
    assert load_checkpoint(path).log_bytes == 456
    assert sorted(p.name for p in tmp_path.iterdir()) == ["checkpoint.pkl"]  # no temporary file left


def test_a_checksummed_payload_that_is_not_a_checkpoint_is_refused(tmp_path):
    path = tmp_path / "checkpoint.pkl"
    path.write_bytes(framed(pickle.dumps({"generation": 3})))
    with pytest.raises(CheckpointError, match="holds a dict, not a Checkpoint"):
        load_checkpoint(path)
    path.write_bytes(framed(b"\x80\x05not a pickle"))
    with pytest.raises(CheckpointError, match="cannot be read by this version"):
        load_checkpoint(path)


def test_an_empty_file_is_refused(tmp_path):
    path = tmp_path / "checkpoint.pkl"
    path.write_bytes(b"")
    with pytest.raises(CheckpointError, match="not an mjshift checkpoint"):
        load_checkpoint(path)

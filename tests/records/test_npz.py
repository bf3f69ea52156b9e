"""records.npz: the one reader of npz files from elsewhere, and its one-line errors."""

import io
import os

import numpy as np
import pytest

from mjshift.errors import MjshiftError
from mjshift.records.npz import NpzError, load_npz, read_npz


class Refused(MjshiftError):
    """A caller's one-line error."""


def npz_bytes(**arrays) -> bytes:
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return buffer.getvalue()


def test_read_npz_returns_the_arrays_and_refuses_what_is_not_an_archive():
    arrays = read_npz(npz_bytes(a=np.arange(3), b=np.ones((2, 2), dtype=bool)), limit=1000)
    assert sorted(arrays) == ["a", "b"] and arrays["a"].tolist() == [0, 1, 2] and arrays["b"].all()
    with pytest.raises(NpzError, match="single .npy array"):
        buffer = io.BytesIO()
        np.save(buffer, np.arange(3))
        read_npz(buffer.getvalue(), limit=1000)
    with pytest.raises(NpzError, match="no zip header"):
        read_npz(b"not an archive", limit=1000)
    with pytest.raises(NpzError, match="more than the 16 bytes"):
        read_npz(npz_bytes(a=np.arange(3)), limit=16)
    with pytest.raises(NpzError, match="Object arrays"):
        read_npz(npz_bytes(a=np.array([{}], dtype=object)), limit=10**6)


def test_load_npz_gives_every_failure_as_one_line_of_the_callers_error(tmp_path):
    good = tmp_path / "good.npz"
    good.write_bytes(npz_bytes(remove=np.zeros(2, dtype=bool)))
    assert load_npz(good, 10**6, "damage", Refused)["remove"].tolist() == [False, False]
    with pytest.raises(Refused, match=r"^damage file .*missing.npz does not exist$"):
        load_npz(tmp_path / "missing.npz", 10**6, "damage", Refused)
    text = tmp_path / "text.npz"
    text.write_text("hello")
    with pytest.raises(Refused, match=r"text.npz is not a readable body file \(it is not an .npz archive "
                                      r"\(no zip header\)\); run it again$"):
        load_npz(text, 10**6, "body", Refused, hint="run it again")
    with pytest.raises(Refused, match=r"too large|more than"):
        load_npz(good, 16, "body", Refused)
    with pytest.raises(Refused, match="it is a directory"):
        load_npz(tmp_path, 10**6, "body", Refused)
    fifo = tmp_path / "fifo.npz"
    os.mkfifo(fifo)
    with pytest.raises(Refused):  # refused, not read: a FIFO would hang
        load_npz(fifo, 10**6, "body", Refused)

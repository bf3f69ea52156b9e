"""Reading numpy ``.npz`` files from elsewhere: no pickles, and no array larger than its caller allows.

    arrays = read_npz(data, limit=MAX_CHAMPION_BYTES)    # {name: array}; NpzError says why not
    arrays = load_npz(path, MAX_MASK_BYTES, "damage", BodyError)    # a file: one line of the caller's error

``np.load`` allocates an array of the shape its header declares before reading the data, so a forged header of
shape (10**12,) costs a MemoryError (or terabytes of address space) however small the file. ``read_npz`` reads
every member's header first and refuses the file when a declared array, or all of them together, would exceed
``limit`` bytes, when a member is not a ``.npy`` array, or when its dtype holds Python objects; only then does it
load the arrays (``allow_pickle=False``).
"""

from __future__ import annotations

import io
import math
from pathlib import Path
import zipfile

import numpy as np

from mjshift.records.atomic import FileRefused, read_file

ZIP_MAGIC = b"PK\x03\x04"


class NpzError(ValueError):
    """Bytes that are not an npz archive this package reads; the message says why, in a few words."""


def _declared_bytes(archive: zipfile.ZipFile, info: zipfile.ZipInfo) -> int:
    """The bytes the array in one member declares (shape x itemsize), read from its header alone."""
    with archive.open(info) as member:
        version = np.lib.format.read_magic(member)
        if version == (1, 0):
            shape, _, dtype = np.lib.format.read_array_header_1_0(member)
        elif version in ((2, 0), (3, 0)):
            shape, _, dtype = np.lib.format.read_array_header_2_0(member)
        else:
            raise NpzError(f"array {info.filename} has an unknown .npy version {version}")
    if dtype.hasobject:
        raise NpzError(f"array {info.filename}: Object arrays (pickles) are never loaded")
    return math.prod(shape) * dtype.itemsize


def read_npz(data: bytes, limit: int) -> dict[str, np.ndarray]:
    """The arrays of an npz archive's bytes, by name (without ".npy").

    Args:
      data: the file's bytes (``records.atomic.read_file`` caps how many are read).
      limit: most bytes the arrays may declare, together.

    Raises:
      NpzError: if data is not a zip of .npy arrays (a plain .npy, a pickle, text), an array holds objects, or the
        arrays declare more than ``limit`` bytes; nothing large is allocated before that is known.
    """
    if data[:6] == b"\x93NUMPY":
        raise NpzError("it is a single .npy array, not an .npz archive of named arrays")
    if not data.startswith(ZIP_MAGIC):
        raise NpzError("it is not an .npz archive (no zip header)")
    try:
        check_declared(data, limit)
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
            return {name: npz[name] for name in npz.files}
    except NpzError:
        raise
    except Exception as error:  # whatever the zip and npy readers raise on a damaged or hostile file
        detail = " ".join(str(error).split())[:160]
        raise NpzError(f"it is damaged ({type(error).__name__}: {detail})") from None


def check_declared(data: bytes, limit: int) -> None:
    """Refuses a zip whose members are not one .npy array per name, hold Python objects, or declare more than
    ``limit`` bytes in all, from their headers alone.

    Raises:
      NpzError: for those; zipfile's and numpy's own errors for a damaged archive.
    """
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        members = archive.infolist()
        names = [info.filename for info in members]
        if any(not name.endswith(".npy") for name in names) or len(set(names)) != len(names):
            raise NpzError("it holds other members than one .npy array per name")
        total = 0
        for info in members:
            total += _declared_bytes(archive, info)
            if total > limit:
                raise NpzError(f"its arrays declare more than the {limit} bytes such a file can hold")


def load_npz(path: Path, limit: int, what: str, error: type[Exception], hint: str = "") -> dict[str, np.ndarray]:
    """The arrays of the npz file at ``path`` (``read_file`` then ``read_npz``), every failure as one line.

    Args:
      path: the file; limit: most bytes the file, and its arrays together, may hold.
      what: what the file is to the user ("champion", "body", "damage"), for the messages.
      error: the caller's one-line error class, raised with the message alone.
      hint: what to do, appended to the message of a file that is not a readable archive.

    Raises:
      error: "<what> file PATH does not exist"; a refused path (a link, a special file, too large:
        records.atomic.FileRefused's message); "cannot read <what> file PATH (why)"; or "PATH is not a readable
        <what> file (why)[; hint]".
    """
    try:
        return read_npz(read_file(path, limit), limit)
    except FileNotFoundError:
        raise error(f"{what} file {path} does not exist") from None
    except FileRefused as refused:
        raise error(str(refused)) from None
    except OSError as failure:
        raise error(f"cannot read {what} file {path} ({failure.strerror or failure})") from None
    except NpzError as damaged:
        raise error(f"{path} is not a readable {what} file ({damaged})" + (f"; {hint}" if hint else "")) from None

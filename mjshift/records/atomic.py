"""Safe file access: every file mjshift writes or reads from a directory goes through this module.

    atomic_write(run_dir / "champion.npz", payload)      # bytes
    atomic_write(directory / "campaign.json", text)      # str, written as UTF-8
    data = read_file(path, limit=MAX_RECORD_BYTES)       # bytes of a regular file, at most limit
    with open_log(path) as file: ...                     # append to a log, never through a symbolic link
    folder = output_directory(out)                        # created; refused if it is a symbolic link

Writing. ``atomic_write`` opens the target's directory once (one descriptor; every step below is relative to
it), refuses a target that is a symbolic link or not a regular file, writes a new temporary file beside it
(``O_CREAT | O_EXCL | O_NOFOLLOW``, so nothing planted under that name is followed), flushes and fsyncs it, renames
it over the target (``os.replace``: a reader or a crash sees the old file or the new one, never a mixture) and
fsyncs the directory so that the rename survives a power cut. A failure before the rename (a full disk, say)
removes the temporary file, leaves the old target as it was, and names the target in the error. Logs that grow
by appending (a run's log.csv) are opened by ``open_log`` with ``O_NOFOLLOW`` and must be regular files.

Reading. ``read_file`` opens without blocking (a FIFO cannot hang it), refuses anything but a regular file (a
FIFO, /dev/zero, a directory) and a file larger than the caller's limit, before reading it.

Directories. ``output_directory`` creates a folder to write in and refuses one that is a symbolic link, and
``inner_directory`` does so for each folder between a campaign directory and a run's folder, so that a folder
from elsewhere cannot send files outside itself.

Every refusal is a FileRefused (one line naming the path and what to do).
"""

from __future__ import annotations

import contextlib
import os
import stat
from pathlib import Path, PurePosixPath
from typing import BinaryIO, Iterator

from mjshift.errors import MjshiftError

MAX_RECORD_BYTES = 64 << 20
"""Largest JSON, CSV or XML record that mjshift reads (campaign.json, curves.csv, transfer.csv, .vxa, a lock
file), bytes; the largest a paper-sized campaign writes is a few MB."""


class FileRefused(MjshiftError, OSError):
    """A path mjshift will not write or read: a symbolic link, a special file (FIFO, device), a file too large."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else "file refused"


class ShortFile(ValueError):
    """A file shorter than the size it was to be cut back to (``truncate_file``); ``size``: its size, bytes."""

    def __init__(self, size: int):
        super().__init__(f"the file holds only {size} bytes")
        self.size = size


def _kind(mode: int) -> str:
    if stat.S_ISLNK(mode):
        return "a symbolic link"
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def fsync_directory(directory: Path | int) -> None:
    """Flushes a directory's entries (a rename or a new file in it) to disk; a no-op where directories cannot be
    opened (some platforms). ``directory``: a path, or a descriptor open on it."""
    if isinstance(directory, int):
        try:
            os.fsync(directory)
        except OSError:
            pass
        return
    try:
        descriptor = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(descriptor)
    except OSError:
        pass
    finally:
        os.close(descriptor)


def _refuse_unless_regular(path: Path, mode: int, verb: str) -> None:
    if not stat.S_ISREG(mode):
        hint = "not a regular file" if verb == "read" else "remove it or use another directory"
        raise FileRefused(f"refusing to {verb} {path}: it is {_kind(mode)}; {hint}")


def writable_file(path: Path) -> Path:
    """``path`` checked as a file to be written by another library (ffmpeg, say): absent or a regular file, not a
    symbolic link; returns it.

    Raises:
      FileRefused: otherwise.
    """
    path = Path(path)
    try:
        mode = path.lstat().st_mode
    except FileNotFoundError:
        return path
    _refuse_unless_regular(path, mode, "write")
    return path


def atomic_write(path: Path, data: bytes | str) -> Path:
    """Replaces ``path`` with ``data`` atomically and durably (see the module docstring); returns ``path``.

    Args:
      path: the file to write; its directory must exist. A symbolic link or a special file there is refused.
      data: bytes, or a str written as UTF-8.

    Raises:
      FileRefused: if ``path`` is a symbolic link, a directory or a special file (nothing written).
      OSError: if the data cannot be written (the old file, if any, is left untouched); its filename is ``path``.
    """
    path = Path(path)
    payload = data.encode() if isinstance(data, str) else bytes(data)
    directory = os.open(path.parent, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        try:
            mode = os.stat(path.name, dir_fd=directory, follow_symlinks=False).st_mode
        except FileNotFoundError:
            mode = None
        if mode is not None:
            _refuse_unless_regular(path, mode, "write")
        tmp = f".{path.name}.{os.getpid()}.tmp"
        try:
            os.unlink(tmp, dir_fd=directory)  # a leftover of this pid (a crash); never followed
        except FileNotFoundError:
            pass
        flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0)
        try:
            descriptor = os.open(tmp, flags, 0o644, dir_fd=directory)
            with open(descriptor, "wb") as file:
                file.write(payload)
                file.flush()
                os.fsync(file.fileno())
            os.replace(tmp, path.name, src_dir_fd=directory, dst_dir_fd=directory)
        except BaseException as error:
            with contextlib.suppress(OSError):
                os.unlink(tmp, dir_fd=directory)
            if isinstance(error, OSError) and not isinstance(error, FileRefused) and error.filename is None:
                raise OSError(error.errno, error.strerror, str(path)) from None
            raise
        fsync_directory(directory)
    finally:
        os.close(directory)
    return path


@contextlib.contextmanager
def open_log(path: Path) -> Iterator[BinaryIO]:
    """``path`` opened for appending bytes (created if missing), never through a symbolic link.

    Raises:
      FileRefused: if ``path`` is a symbolic link or not a regular file.
    """
    path = Path(path)
    try:
        descriptor = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_NOFOLLOW | os.O_NONBLOCK, 0o644)
    except OSError as error:
        if path.is_symlink():
            raise FileRefused(f"refusing to write {path}: it is a symbolic link; remove it or use another "
                              "directory") from None
        raise OSError(error.errno, error.strerror, str(path)) from None
    file = open(descriptor, "ab")
    try:
        _refuse_unless_regular(path, os.fstat(descriptor).st_mode, "write")
        yield file
    finally:
        file.close()


def truncate_file(path: Path, size: int) -> None:
    """Cuts a regular file back to ``size`` bytes and fsyncs it, never through a symbolic link.

    Raises:
      FileRefused: if ``path`` is a symbolic link or not a regular file (nothing changed).
      ShortFile (a ValueError): if it holds fewer than ``size`` bytes (nothing changed); ``.size`` is its size.
      OSError: if it cannot be opened (missing) or truncated.
    """
    path = Path(path)
    try:
        descriptor = os.open(path, os.O_RDWR | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError as error:
        if path.is_symlink():
            raise FileRefused(f"refusing to truncate {path}: it is a symbolic link; remove it or use another "
                              "directory") from None
        raise OSError(error.errno, error.strerror, str(path)) from None
    try:
        info = os.fstat(descriptor)
        _refuse_unless_regular(path, info.st_mode, "truncate")
        if info.st_size < size:
            raise ShortFile(info.st_size)
        os.ftruncate(descriptor, size)
        os.fsync(descriptor)
    finally:
        os.close(descriptor)


def read_file(path: Path, limit: int = MAX_RECORD_BYTES) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes (a symbolic link to one is followed).

    Raises:
      FileRefused: for a FIFO, a device, a directory or another special file (opened without blocking, not
        read), or a file larger than ``limit`` (not read).
      OSError: if it cannot be opened or read (a missing file: FileNotFoundError naming it).
    """
    path = Path(path)
    descriptor = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        info = os.fstat(descriptor)
        _refuse_unless_regular(path, info.st_mode, "read")
        if info.st_size > limit:
            raise FileRefused(f"refusing to read {path}: it holds {info.st_size} bytes, more than the {limit} "
                              "bytes such a file can have")
        chunks, total = [], 0
        while chunk := os.read(descriptor, min(1 << 20, limit + 1 - total)):
            chunks.append(chunk)
            total += len(chunk)
            if total > limit:
                raise FileRefused(f"refusing to read {path}: it grew past the {limit} bytes such a file can have")
        return b"".join(chunks)
    finally:
        os.close(descriptor)


def output_directory(path: Path) -> Path:
    """``path`` as a folder to write files in: created with its parents if missing; returns ``path``.

    Raises:
      FileRefused: if ``path`` is a symbolic link (to anywhere) or exists and is not a directory.
    """
    path = Path(path)
    if path.is_symlink():
        raise FileRefused(f"refusing to write in {path}: it is a symbolic link (to {os.readlink(path)}); give the "
                          "folder itself")
    if path.exists() and not path.is_dir():
        raise FileRefused(f"refusing to write in {path}: it is {_kind(path.lstat().st_mode)}, not a folder")
    path.mkdir(parents=True, exist_ok=True)
    return path


def inner_directory(root: Path, relative: str | PurePosixPath) -> Path:
    """``root / relative`` as a folder to write in, each folder below ``root`` created if missing and refused if
    it is a symbolic link or not a directory: a run folder of a campaign directory cannot lead outside it.

    Raises:
      FileRefused: naming the first folder in the way.
    """
    path = Path(root)
    for part in PurePosixPath(relative).parts:
        if part in ("..", "/", ""):
            raise FileRefused(f"refusing to write in {Path(root) / relative}: {part!r} leaves {root}")
        path = output_directory(path / part)
    return path

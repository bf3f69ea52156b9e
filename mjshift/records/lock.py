"""One writer per directory: a campaign, a transfer or a run refuses a directory another process is writing.

    with DirectoryLock(directory):      # LockError at once if another process holds it
        ...                             # campaign.json, run folders, transfer.csv

The lock is ``fcntl.flock(LOCK_EX | LOCK_NB)`` on ``DIR/.mjshift.lock``. The kernel drops a flock when the last
descriptor of its open file goes, so a holder that dies (Ctrl-C, an exception, kill -9, a crash) frees the lock
with it: a stale lock is a lock file whose flock is free, and the next holder simply takes it. The file then
names the holder, as one JSON object written after the flock is taken (truncate, write, fsync on the locked
descriptor)::

    {"pid": 4242, "host": "node7", "started": "2025-05-01T09:30:12+00:00", "command": "mjshift campaign c"}

so a refused process can say who is in the way. The lock file is opened with ``O_NOFOLLOW`` and written only when
it is this module's: a regular file with one link that is empty or holds such a record. A symbolic link, a
hard link, a FIFO or any other file under that name is refused (LockError), never truncated. Releasing unlocks and closes the descriptor and leaves the file:
deleting it would race with a new holder that has just opened it (and deleting it by hand while it is held lets
a second holder in on a fresh file).

Limits:
  * Advisory: it keeps out other DirectoryLocks (every mjshift writer of a campaign or run directory takes one),
    not a process that writes the files without asking.
  * Local file systems. On NFS, flock may lock only within one host (or fail with ENOLCK), depending on the
    kernel and the mount; two hosts writing one directory on a network file system are not reliably kept apart.
  * Unix only: where Python has no ``fcntl`` (Windows), acquiring raises LockError rather than running unlocked.
  * Per open file, not per process: a second DirectoryLock on the same directory in the same process is refused
    too; the same DirectoryLock cannot be entered twice (no reentrancy). Descriptors are not inherited across
    exec, but a child made by a bare fork shares the lock and keeps it held while it lives.
"""

from __future__ import annotations

import datetime
import errno
import json
import os
import socket
import stat
import sys
from pathlib import Path

from mjshift.errors import MjshiftError
from mjshift.records.atomic import read_file

try:
    import fcntl
except ImportError:  # not Unix
    fcntl = None

LOCK_NAME = ".mjshift.lock"


class LockError(MjshiftError, RuntimeError):
    """A directory that cannot be locked: another process holds it, or its lock file cannot be made."""


MAX_LOCK_BYTES = 64 << 10
"""Largest lock file read or reused, bytes (a record is about 150)."""


def _record(data: bytes) -> dict | None:
    """The holder record in a lock file's bytes; None if they are not one."""
    try:
        record = json.loads(data.decode())
    except (UnicodeDecodeError, ValueError, RecursionError):
        return None
    return record if isinstance(record, dict) and "pid" in record else None


def _holder(path: Path) -> str:
    """Who holds the lock, as the lock file says; "another process" while it says nothing readable."""
    try:
        record = _record(read_file(path, MAX_LOCK_BYTES)) or {}
        pid = int(record["pid"])
    except (OSError, ValueError, KeyError, TypeError):
        return "another process"
    host = f" on {record['host']}" if record.get("host") else ""
    started = f", started {record['started']}" if record.get("started") else ""
    command = " ".join(str(record.get("command") or "").split())
    return f"process {pid}{host}{started}" + (f" ({command})" if command else "")


class DirectoryLock:
    """An exclusive, non-blocking lock on a directory, held as a context manager (see the module docstring).

    Args:
      directory: the directory to lock; it must exist. The lock file is ``directory / LOCK_NAME``.

    Raises (on entering, or ``acquire``):
      LockError: if another process (or another DirectoryLock in this one) holds the directory, in one line naming
        the directory and the holder's PID, host and start time; or if the lock file cannot be opened or locked
        (no fcntl on this platform, a read-only directory, a file system without flock).
    """

    def __init__(self, directory: Path):
        self.directory = Path(directory)
        self.path = self.directory / LOCK_NAME
        self._fd: int | None = None

    @property
    def held(self) -> bool:
        return self._fd is not None

    def acquire(self) -> DirectoryLock:
        """Takes the lock at once or raises LockError; writes this process into the lock file. Returns self."""
        if self._fd is not None:
            raise RuntimeError(f"the lock on {self.directory} is already held by this DirectoryLock")
        if fcntl is None:
            raise LockError(f"cannot lock {self.directory}: directory locks need fcntl (Unix), which this "
                            "platform lacks")
        fd = self._open()
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as error:
            os.close(fd)
            if error.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise LockError(f"{self.directory} is in use by {_holder(self.path)}; wait for it to finish or "
                                "stop it, then run the command again") from None
            raise LockError(f"cannot lock {self.directory}: flock on {self.path} failed ({error.strerror}); "
                            "is it on a file system without locks?") from None
        try:
            record = {"pid": os.getpid(), "host": socket.gethostname(),
                      "started": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                      "command": " ".join(sys.argv)}
            data = (json.dumps(record) + "\n").encode()
            os.ftruncate(fd, 0)
            os.pwrite(fd, data, 0)
            os.fsync(fd)
        except BaseException:
            os.close(fd)  # closing the last descriptor drops the flock
            raise
        self._fd = fd
        return self

    def _open(self) -> int:
        """A descriptor on the lock file: a new one made here, or an existing one of this module's (see the module
        docstring); anything else under that name is refused with LockError, untouched."""
        flags = os.O_RDWR | os.O_NOFOLLOW | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0)
        refuse = (f"cannot lock {self.directory}: {self.path} is not an mjshift lock file "
                  "({}); it is left as it is: remove it if nothing else needs it")
        try:
            return os.open(self.path, flags | os.O_CREAT | os.O_EXCL, 0o644)
        except FileExistsError:
            pass
        except OSError as error:
            raise LockError(f"cannot lock {self.directory}: cannot open {self.path} ({error.strerror})") from None
        if self.path.is_symlink():
            raise LockError(refuse.format("a symbolic link")) from None
        try:
            fd = os.open(self.path, flags)
        except OSError as error:
            raise LockError(f"cannot lock {self.directory}: cannot open {self.path} ({error.strerror})") from None
        info = os.fstat(fd)
        problem = ("not a regular file" if not stat.S_ISREG(info.st_mode) else
                   f"it has {info.st_nlink} hard links" if info.st_nlink != 1 else
                   f"{info.st_size} bytes" if info.st_size > MAX_LOCK_BYTES else None)
        if problem is None:
            data = os.pread(fd, MAX_LOCK_BYTES, 0)
            problem = None if not data.strip() or _record(data) is not None else "it holds other data"
        if problem is not None:
            os.close(fd)
            raise LockError(refuse.format(problem))
        return fd

    def release(self) -> None:
        """Unlocks and closes the lock file (which stays); a no-op when not held."""
        fd, self._fd = self._fd, None
        if fd is None:
            return
        try:
            fcntl.flock(fd, fcntl.LOCK_UN)
        finally:
            os.close(fd)

    def __enter__(self) -> DirectoryLock:
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()

    def __repr__(self) -> str:
        return f"DirectoryLock({str(self.directory)!r}, held={self.held})"

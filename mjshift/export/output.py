"""The output folder of an export, checked before any work, and the error of an export that cannot be done."""

from __future__ import annotations

import os
from pathlib import Path

from mjshift.errors import MjshiftError


class ExportError(MjshiftError):
    """An export that cannot be done: an output folder that cannot be created or written, a champion whose
    growth diverges."""


def writable_folder(path: str | Path) -> Path:
    """The output folder ``path``, checked before any work: it is a folder or can be created as one, writably.

    Raises:
      ExportError: naming the path (as ``--out PATH``) and what is in the way.
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ExportError(f"--out {path} is a file; give a folder")
    existing = path
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise ExportError(f"--out {path}: {existing} is a file, so the folder cannot be created")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ExportError(f"--out {path}: {existing} is not writable")
    return path

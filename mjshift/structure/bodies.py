"""Bodies as data: the built-in bodies, a user's body from a file, and a body written into a record by value.

A body is a :class:`~mjshift.structure.grid.Structure`: a named (nx, ny, nz) bool grid indexed [x, y, z], z up,
of 1 cm cells (the physics' voxel size). ``load_body(spec)`` takes

  a built-in name   "quadruped" (the paper's), "hexapod" or "worm" (BODIES);
  a .vxa file       VoxCAD / Voxelyze: its <VXC><Structure> alone, a voxel wherever the material id is not 0
                    (a VoxCAD .vxc file too); its physics is not read (a campaign has its own);
  an .npz file      a boolean array ``occupied`` of shape (nx, ny, nz), indexed [x, y, z], z up; or a campaign's
                    champion file (records.champion), whose body is taken.

A body must be one face-connected piece, 2 to MAX_SIDE cells along each axis (the CPPNs need two cells per axis:
pad a one-layer body with an empty layer), with at most MAX_VOXELS voxels; anything else is refused with a
BodyError (one line) before anything is read in full or written.

Records (campaign.json) hold a body by value (``body_record``): {"name": ..., "shape": [nx, ny, nz],
"occupied": RUNS}, RUNS being run-length text (``grid_to_runs``): the counts of alternately empty and occupied
cells, in voxel order (x fastest, then y, then z), the first count that of empty cells (0 when the first cell
is occupied), e.g. the quadruped's starts "0 2 2 4 2 2 12 ..." (legs of 2 cells, 2 empty between).
"""

from __future__ import annotations

import re
from pathlib import Path
from types import MappingProxyType

import numpy as np

from mjshift.structure.grid import Structure, StructureError
from mjshift.structure.quadruped import QUADRUPED

MAX_SIDE = 64
"""Most cells along one axis of a body (as many as a .vxa file may declare)."""
MIN_SIDE = 2
"""Fewest cells along one axis of a body: the CPPN inputs rescale each axis to [-1, 1] over at least two cells."""
MAX_VOXELS = 20_000
"""Most voxels of a body (the quadruped has 140); a simulation's memory and time grow with the voxels."""
MAX_BODY_FILE_BYTES = 16 << 20
"""Largest .npz body file read, and most bytes its arrays may declare (a 64^3 bool grid is 262 kB)."""
BODY_SUFFIXES = (".vxa", ".vxc", ".npz")
"""The file types ``load_body`` reads."""
SAFE_NAME = re.compile(r"[A-Za-z0-9_]+")
"""What a body's or a damage's name may hold: it names files and run folders (letters, digits, underscore)."""


class BodyError(StructureError):
    """A body or a damage that cannot be used: unknown, unreadable, empty, in pieces, too large, not boolean."""


MAX_NAME = 40
"""Most characters of a body's or a damage's name (a file's name made safe is cut there)."""


def safe_name(text: str, default: str) -> str:
    """``text`` with every character but letters, digits and "_" made "_", at most MAX_NAME of them (``default`` if
    nothing is left)."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", text.strip())[:MAX_NAME]
    return name if name.strip("_") else default


def hexapod_grid() -> np.ndarray:
    """(10, 6, 4) bool: a 10 x 6 x 2 torso on z = 2..3 standing on six 2 x 2 x 2 legs, at x = 0-1, 4-5, 8-9 and
    y = 0-1, 4-5; 168 voxels."""
    grid = np.zeros((10, 6, 4), dtype=bool)
    grid[:, :, 2:] = True
    for x in (0, 4, 8):
        for y in (0, 4):
            grid[x:x + 2, y:y + 2, 0:2] = True
    return grid


def worm_grid() -> np.ndarray:
    """(12, 2, 2) bool: a solid 12 x 2 x 2 bar lying along x; 48 voxels."""
    return np.ones((12, 2, 2), dtype=bool)


BODIES = MappingProxyType({
    "quadruped": QUADRUPED,
    "hexapod": Structure(hexapod_grid(), name="hexapod"),
    "worm": Structure(worm_grid(), name="worm"),
})
"""The built-in bodies by name. Each walks under the travelling wave phase = x / nx cycles (tests/structure)."""


def check_grid(grid, name: str, where: str) -> Structure:
    """The body of a grid from elsewhere, checked: 3-D, boolean, MIN_SIDE..MAX_SIDE cells per axis, at most
    MAX_VOXELS voxels, non-empty and one face-connected piece.

    Args:
      grid: the (nx, ny, nz) array, indexed [x, y, z], z up.
      name: the body's name (made safe with ``safe_name``).
      where: what the grid came from, for the refusal (e.g. "body.npz").

    Raises:
      BodyError: one line naming ``where`` and what is wrong (the pieces' sizes of a body in pieces).
    """
    grid = np.asarray(grid)
    if grid.ndim != 3:
        raise BodyError(f"{where}: a body is an (nx, ny, nz) grid, got an array of shape {grid.shape}")
    if grid.dtype != bool:
        nan = " with nan" if grid.dtype.kind in "fc" and np.isnan(grid).any() else ""
        raise BodyError(f"{where}: a body's grid must be boolean (True where a voxel sits), got {grid.dtype}{nan}")
    if not all(MIN_SIDE <= n <= MAX_SIDE for n in grid.shape):
        raise BodyError(f"{where}: a body's grid must have {MIN_SIDE} to {MAX_SIDE} cells along each axis, got "
                        f"{' x '.join(map(str, grid.shape))} (pad a one-layer body with an empty layer)")
    voxels = int(grid.sum())
    if voxels > MAX_VOXELS:
        raise BodyError(f"{where}: {voxels} voxels is more than a body may have ({MAX_VOXELS})")
    try:
        return Structure(grid, name=safe_name(name, "body"))
    except StructureError as error:
        raise BodyError(f"{where}: {error}") from None


def _npz_grid(path: Path) -> tuple[np.ndarray, str]:
    """The grid of an .npz body file (its ``occupied``) or champion file, and what it is."""
    from mjshift.records.champion import load_champion
    from mjshift.records.npz import load_npz

    arrays = load_npz(path, MAX_BODY_FILE_BYTES, "body", BodyError)
    if "metadata_json" in arrays:  # a champion file: its own reader checks it
        return load_champion(path).occupied, "champion"
    if "occupied" not in arrays:
        raise BodyError(f"{path} holds no array 'occupied' (it has {', '.join(sorted(arrays)) or 'none'}); a body "
                        "file holds a boolean (nx, ny, nz) array 'occupied', True where a voxel sits")
    return arrays["occupied"], "body"


def load_body(spec: str) -> Structure:
    """The body a user names: a built-in name (BODIES), or the path of a .vxa / .vxc, .npz body or champion file
    (the module docstring); a file's body is named after the file.

    Raises:
      BodyError: one line, for an unknown name, a missing or unreadable file, or a grid that is not a body
        (``check_grid``); nothing is written.
    """
    from mjshift.records.champion import ChampionError
    from mjshift.export.vxa import VxaError, read_vxa_cells

    if spec in BODIES:
        return BODIES[spec]
    path = Path(spec)
    if path.suffix.lower() not in BODY_SUFFIXES:
        raise BodyError(f"unknown body {spec!r}: give one of {', '.join(BODIES)}, or a .vxa, .vxc or .npz file")
    if not path.is_file():
        raise BodyError(f"body file {path} does not exist" if not path.exists() else f"body {path} is not a file")
    try:
        if path.suffix.lower() == ".npz":
            grid, _ = _npz_grid(path)
        else:
            grid = read_vxa_cells(path)
    except (VxaError, ChampionError) as error:
        raise BodyError(f"body {error}" if str(error).startswith(str(path)) else f"body {path}: {error}") from None
    except OSError as error:
        raise BodyError(f"cannot read body file {path} ({error.strerror or error})") from None
    return check_grid(grid, path.stem, str(path))


def grid_to_runs(grid: np.ndarray) -> str:
    """Run-length text of a bool grid in voxel order (x fastest, then y, then z): counts of alternately empty and
    filled cells, starting with empty ones (the module docstring)."""
    cells = np.asarray(grid, dtype=bool).transpose(2, 1, 0).ravel()
    edges = np.flatnonzero(np.diff(cells.astype(np.int8))) + 1
    runs = np.diff(np.concatenate([[0], edges, [cells.size]])).tolist()
    return " ".join(map(str, ([0] if cells[0] else []) + runs))


def grid_from_runs(text, shape, where: str) -> np.ndarray:
    """The (nx, ny, nz) bool grid of ``grid_to_runs`` text.

    Raises:
      BodyError: if the text is not counts that fill the grid exactly, or the shape is not three sizes within
        1..MAX_SIDE.
    """
    if not (isinstance(shape, (list, tuple)) and len(shape) == 3
            and all(isinstance(n, int) and not isinstance(n, bool) and 1 <= n <= MAX_SIDE for n in shape)):
        raise BodyError(f"{where}: shape must be three whole numbers of cells within 1..{MAX_SIDE}, got {shape!r}")
    if not isinstance(text, str) or not all(part.isascii() and part.isdigit() for part in text.split()):
        raise BodyError(f"{where}: cells must be run-length text (whole numbers separated by spaces)")
    runs = [int(part) for part in text.split()]
    nx, ny, nz = shape
    if sum(runs) != nx * ny * nz:
        raise BodyError(f"{where}: the runs count {sum(runs)} cells, but the grid {nx} x {ny} x {nz} has "
                        f"{nx * ny * nz}")
    cells = np.repeat(np.arange(len(runs)) % 2 == 1, runs)
    return cells.reshape(nz, ny, nx).transpose(2, 1, 0).copy()


def body_record(body: Structure) -> dict:
    """A body by value, JSON-ready: {"name", "shape", "occupied"} (the module docstring)."""
    return {"name": body.name, "shape": list(body.shape), "occupied": grid_to_runs(body.occupied)}


def body_from_record(data, where: str) -> Structure:
    """The body of ``body_record``'s data.

    Raises:
      BodyError: for data of another form or a grid that is not a body (``check_grid``).
    """
    if not isinstance(data, dict) or not {"name", "shape", "occupied"} <= set(data) \
            or not isinstance(data["name"], str):
        raise BodyError(f"{where}: a recorded body is an object with a name, a shape and occupied cells")
    return check_grid(grid_from_runs(data["occupied"], data["shape"], where), data["name"], where)

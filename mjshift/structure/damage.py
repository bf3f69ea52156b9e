"""Damage as data: the nine damage scenarios of the paper (reference-spec section 2), as boxes of cells cut from the
quadruped, and a user's damage of any body (``apply_damage``).

Each cut uses the original scripts' slices of the 6 x 6 x 5 grid (half of 6 is 3, half of 5 is 2), so a damaged
body stays on the same grid as the controller that drove it before the damage.

A damage ``spec`` (``apply_damage``, the command line's --damage) is one of

  a name of DAMAGES      its cut of the 6 x 6 x 5 grid (for the quadruped: the paper's damaged body itself);
  a box "x0:x1,y0:y1,z0:z1"
                         the cells x0 <= x < x1, y0 <= y < y1, z0 <= z < z1 removed (a bound left out is the
                         grid's edge: ":,0:3,0:2"); its scenario name is "box_<x0>_<x1>_<y0>_<y1>_<z0>_<z1>";
  an .npz file           a boolean array ``remove`` of the body's grid shape, True where a voxel is cut off; its
                         scenario name is the file's name made safe (letters, digits, underscore).

The damaged body keeps the body's grid and must remain one face-connected piece with a voxel left, and the damage
must remove at least one voxel; anything else is refused with a BodyError (one line, naming the pieces).

Records (campaign.json) hold a damage by value (``damage_record``): {"removed": RUNS}, the removed cells of the
body's grid as mjshift.structure.bodies.grid_to_runs text.
"""

import re
from pathlib import Path
from types import MappingProxyType

import numpy as np

from mjshift.structure.bodies import SAFE_NAME, BodyError, grid_from_runs, grid_to_runs, safe_name
from mjshift.structure.grid import Structure, piece_sizes
from mjshift.structure.quadruped import GRID_SHAPE, QUADRUPED

_X_LOW, _X_HIGH = slice(0, 3), slice(3, 6)
_Y_LOW, _Y_HIGH = slice(0, 3), slice(3, 6)
_LEGS = slice(0, 2)
_ALL = slice(None)

_CUTS = {
    # the lower half (z = 0) of leg "front_right", x in {4, 5}, y in {0, 1}
    "half_leg": [(slice(4, 6), slice(0, 2), slice(0, 1))],
    # leg "front_left", x in {0, 1}, y in {0, 1}
    "one_leg": [(_X_LOW, _Y_LOW, _LEGS)],
    "two_adjacent_legs": [(_X_LOW, _Y_LOW, _LEGS), (_X_HIGH, _Y_LOW, _LEGS)],
    "three_legs": [(_X_LOW, _Y_LOW, _LEGS), (_X_HIGH, _Y_LOW, _LEGS), (_X_LOW, _Y_HIGH, _LEGS)],
    "all_legs": [(_ALL, _ALL, _LEGS)],
    "two_diagonal_legs": [(_X_LOW, _Y_LOW, _LEGS), (_X_HIGH, _Y_HIGH, _LEGS)],
    # one leg and the 27 torso voxels above it
    "quarter_body": [(_X_LOW, _Y_LOW, _ALL)],
    "half_body": [(_ALL, _Y_LOW, _ALL)],
    # everything but the x 3-5, y 3-5 column: 27 torso voxels and one leg
    "three_quarter_body": [(_X_LOW, _ALL, _ALL), (_X_HIGH, _Y_LOW, _ALL)],
}


def _cut_mask(boxes) -> np.ndarray:
    mask = np.zeros(GRID_SHAPE, dtype=bool)
    for box in boxes:
        mask[box] = True
    return mask


DAMAGES = MappingProxyType(
    {name: QUADRUPED.with_cells_removed(_cut_mask(boxes), name=name) for name, boxes in _CUTS.items()}
)
"""The nine damaged bodies by the paper's scenario name, in the paper's order."""


def damage(name: str) -> Structure:
    """The quadruped after the named damage scenario.

    Raises:
      KeyError: for an unknown name; the message lists the nine scenarios.
    """
    try:
        return DAMAGES[name]
    except KeyError:
        raise KeyError(f"unknown damage scenario {name!r}; choose one of: {', '.join(DAMAGES)}") from None


INTACT_NAME = "intact"
"""The scenario name of the undamaged body's runs (mjshift.records.layout.INTACT), which no damage may take."""
MAX_MASK_BYTES = 16 << 20
"""Largest damage mask file read, and most bytes its arrays may declare."""
_BOX = re.compile(r"(\d*):(\d*),(\d*):(\d*),(\d*):(\d*)")


def _box_mask(spec: str, shape: tuple[int, int, int]) -> tuple[np.ndarray, str] | None:
    """The mask and scenario name of a box spec "x0:x1,y0:y1,z0:z1"; None if ``spec`` is not one."""
    found = _BOX.fullmatch(spec.replace(" ", ""))
    if found is None:
        return None
    numbers = [None if text == "" else int(text) for text in found.groups()]
    bounds = []
    for axis, n, (low, high) in zip("xyz", shape, zip(numbers[0::2], numbers[1::2])):
        low, high = 0 if low is None else low, n if high is None else high
        if not 0 <= low < high <= n:
            raise BodyError(f"damage box {spec!r}: {axis} {low}:{high} is not a range of cells within 0:{n} of the "
                            f"body's {' x '.join(map(str, shape))} grid (x0:x1 removes x0 <= x < x1)")
        bounds.append((low, high))
    mask = np.zeros(shape, dtype=bool)
    mask[tuple(slice(low, high) for low, high in bounds)] = True
    return mask, "box_" + "_".join(f"{low}_{high}" for low, high in bounds)


def _file_mask(path: Path, shape: tuple[int, int, int]) -> tuple[np.ndarray, str]:
    """The ``remove`` mask of an .npz damage file and its scenario name."""
    from mjshift.records.npz import load_npz

    if not path.is_file():
        raise BodyError(f"damage file {path} does not exist" if not path.exists() else f"damage {path} is not a file")
    arrays = load_npz(path, MAX_MASK_BYTES, "damage", BodyError)
    if "remove" not in arrays:
        raise BodyError(f"{path} holds no array 'remove' (it has {', '.join(sorted(arrays)) or 'none'}); a damage "
                        "file holds a boolean array 'remove' of the body's grid shape, True where a voxel is cut off")
    mask = arrays["remove"]
    if mask.dtype != bool or mask.shape != shape:
        raise BodyError(f"{path}: 'remove' must be a boolean array of the body's grid shape {shape}, got {mask.dtype} "
                        f"{mask.shape}")
    return mask, safe_name(path.stem, "damage")


def damaged_body(body: Structure, remove: np.ndarray, name: str, where: str) -> Structure:
    """``body`` with the cells where ``remove`` ((nx, ny, nz) bool) is True cut off, named ``name``.

    Raises:
      BodyError: if nothing or everything is removed, or what is left falls apart (naming the pieces' sizes).
    """
    removed = body.occupied & remove
    left = body.occupied & ~remove
    if not removed.any():
        raise BodyError(f"damage {where} removes no voxel of the body {body.name!r}")
    if not left.any():
        raise BodyError(f"damage {where} removes every voxel of the body {body.name!r} ({body.n_voxels}): nothing "
                        "is left to recover")
    sizes = piece_sizes(left)
    if len(sizes) > 1:
        raise BodyError(f"damage {where} leaves the body {body.name!r} in {len(sizes)} pieces of "
                        f"{', '.join(map(str, sizes))} voxels; a damaged body must stay one connected piece")
    return Structure(left, name=name)


def apply_damage(body: Structure, spec: str) -> Structure:
    """The damaged body of a damage ``spec`` (the module docstring): a DAMAGES name, a box or an .npz mask file;
    named by its scenario name.

    Raises:
      BodyError: one line, for a named cut of a body not on the 6 x 6 x 5 grid, a box outside the grid, an
        unreadable mask or one of another shape, a scenario name that is another damage's or "intact", or a
        damage that removes nothing or everything or leaves pieces.
    """
    spec = str(spec)
    if spec in DAMAGES:
        if body == QUADRUPED:
            return DAMAGES[spec]
        if body.shape != GRID_SHAPE:
            raise BodyError(f"damage {spec!r} is a cut of the quadruped's 6 x 6 x 5 grid, and the body "
                            f"{body.name!r} has {' x '.join(map(str, body.shape))}: give a box x0:x1,y0:y1,z0:z1 "
                            "or an .npz mask of cells to remove")
        return damaged_body(body, _cut_mask(_CUTS[spec]), spec, repr(spec))
    box = _box_mask(spec, body.shape)
    if box is None:
        path = Path(spec)
        if path.suffix.lower() != ".npz":
            raise BodyError(f"unknown damage {spec!r}: give one of {', '.join(DAMAGES)}, a box x0:x1,y0:y1,z0:z1 of "
                            "cells to remove, or an .npz file holding a boolean mask 'remove'")
        box = _file_mask(path, body.shape)
    mask, name = box
    if name in DAMAGES or name == INTACT_NAME:
        raise BodyError(f"damage {spec!r} would be named {name!r}, which names "
                        f"{'the undamaged body' if name == INTACT_NAME else 'one of the paper damages'}: rename the file")
    return damaged_body(body, mask, name, repr(spec))


def damage_record(body: Structure, damaged: Structure) -> dict:
    """A damage by value, JSON-ready: {"removed": RUNS}, the cells of ``body`` that ``damaged`` lacks."""
    return {"removed": grid_to_runs(body.occupied & ~damaged.occupied)}


def damage_from_record(body: Structure, name: str, data, where: str) -> Structure:
    """The damaged body of ``damage_record``'s data, named ``name``.

    Raises:
      BodyError: for another form of data, an unsafe name, or a damage that ``damaged_body`` refuses.
    """
    if not isinstance(name, str) or not SAFE_NAME.fullmatch(name) or name == INTACT_NAME:
        raise BodyError(f"{where}: a damage's name must be letters, digits and underscores (not 'intact'), got "
                        f"{name!r}")
    if not isinstance(data, dict) or "removed" not in data:
        raise BodyError(f"{where}: the recorded damage {name!r} is an object with its removed cells")
    remove = grid_from_runs(data["removed"], list(body.shape), f"{where}, damage {name!r}")
    return damaged_body(body, remove, name, f"{name!r} ({where})")

"""The run's CSV log: one row per individual of every generation's selection pool, readable with pandas.

Columns:
  gen        generation (0 = the random start)
  id         individual id, unique in the run
  parent_id  the parent's id, -1 for a random individual
  variation  "random", "immigrant", "<field>.<operator>" or "clone"
  age        age in generations, after this generation's aging
  fitness    fitness (WORST_FITNESS for a failed evaluation), written exactly (shortest round-trip repr)
  level      number of dominators (+100 for the worst fitness)
  survived   1 if kept in the population, else 0
  phenotype  first 16 hex digits of the phenotype key; equal values mean equal phenotypes

Rows are written in rank order, so the first row of a generation is the best of its front. Nothing in the log
depends on wall time, so a resumed run writes exactly the bytes an uninterrupted one does.
"""

from __future__ import annotations

import csv
import io
import os
import stat
from pathlib import Path

from mjshift.evolve.afpo import AfpoState
from mjshift.records.atomic import ShortFile, open_log, read_file, truncate_file

MAX_LOG_BYTES = 1 << 30
"""Largest log.csv read, bytes (a paper-sized run writes a few MB)."""
LOG_COLUMNS = ("gen", "id", "parent_id", "variation", "age", "fitness", "level", "survived", "phenotype")


def best_per_generation(path: Path) -> dict[int, float]:
    """{generation: the best fitness logged in it} of a log.csv; {} when there is no log yet.

    Raises:
      ValueError, KeyError: if a row does not parse (a garbled log; the caller names the file).
    """
    path = Path(path)
    if not path.exists():
        return {}
    best: dict[int, float] = {}
    text = read_file(path, MAX_LOG_BYTES).decode()
    for row in csv.DictReader(io.StringIO(text, newline="")):
        generation, fitness = int(row["gen"]), float(row["fitness"])
        best[generation] = max(fitness, best.get(generation, fitness))
    return best


def read_prefix(path: Path, size: int) -> bytes | None:
    """The first ``size`` bytes of a log (the part its checkpoint vouches for), read without following a symbolic
    link; None when the log is a link, not a regular file, missing or shorter than ``size`` (``truncate_log``
    refuses each of those in its own words).

    Raises:
      ValueError: if ``size`` is more than MAX_LOG_BYTES (nothing read).
    """
    if size > MAX_LOG_BYTES:
        raise ValueError(f"it names a log of {size} bytes, more than the {MAX_LOG_BYTES} a run's log can have")
    try:
        descriptor = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError:
        return None
    try:
        info = os.fstat(descriptor)
        if not stat.S_ISREG(info.st_mode) or info.st_size < size:
            return None
        chunks, total = [], 0
        while total < size and (chunk := os.read(descriptor, min(1 << 20, size - total))):
            chunks.append(chunk)
            total += len(chunk)
        return b"".join(chunks) if total == size else None
    finally:
        os.close(descriptor)


def logged_fitnesses(text: str) -> list[tuple[int, float]]:
    """(generation, fitness) of every row of a log's text, in file order.

    Raises:
      ValueError, KeyError: if the header is not LOG_COLUMNS or a row does not parse.
    """
    reader = csv.DictReader(io.StringIO(text, newline=""))
    if tuple(reader.fieldnames or ()) != LOG_COLUMNS:
        raise ValueError(f"its header is not {','.join(LOG_COLUMNS)}")
    return [(int(row["gen"]), float(row["fitness"])) for row in reader]


def generation_rows(state: AfpoState) -> str:
    """The CSV text (no header) of the generation just told: one line per individual of ``state.ranked``."""
    survivors = {individual.id for individual in state.population}
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    for i in state.ranked:
        writer.writerow(
            (state.generation, i.id, i.parent_id, i.variation, i.age, repr(i.fitness), i.level,
             int(i.id in survivors), i.phenotype.key[:16])
        )
    return text.getvalue()


def append_rows(path: Path, text: str) -> int:
    """Appends rows to the log (writing the header first if the file is empty), fsyncs it, returns its size, bytes.

    Raises:
      FileRefused: if the log is a symbolic link or not a regular file (nothing written).
    """
    with open_log(path) as file:
        if file.tell() == 0:
            file.write((",".join(LOG_COLUMNS) + "\n").encode())
        file.write(text.encode())
        file.flush()
        os.fsync(file.fileno())
        return file.tell()


def truncate_log(path: Path, size: int) -> None:
    """Cuts the log back to ``size`` bytes, dropping rows written after the matching checkpoint.

    Raises:
      FileNotFoundError, ValueError: if the log is missing or shorter than ``size`` (rows were lost).
      FileRefused: if the log is a symbolic link or not a regular file (nothing changed).
    """
    path = Path(path)
    if size == 0 and not path.exists() and not path.is_symlink():
        return
    try:
        truncate_file(path, size)
    except ShortFile as short:
        raise ValueError(f"log {path} has {short.size} bytes but its checkpoint expects at least {size}: rows were "
                         "lost") from None

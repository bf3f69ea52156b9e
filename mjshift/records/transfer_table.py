"""``transfer.csv``: every champion of a campaign in both engines (written by mjshift.campaign.transfer).

"Both engines" are a MuJoCo engine (the ``engine`` column: MuJoCo C, or MuJoCo Warp for a campaign that evolved
there) and the reference beam model. A header, then one row per champion in the design's run order, columns
COLUMNS:

    run                 the run's directory in the campaign, e.g. recovery/all_legs/shape/controller_0
    experiment          "pretrain", "recovery" or "size_effect"
    scenario            the damage name, or "intact"
    option              "control", "shape", "both"; "pretrain" or "big" for the intact runs (the physics kind)
    controller          the run's index k or c
    champion_cm         the fitness stored in champion.npz, cm: what the run evolved on (MuJoCo's displacement
                        then); it differs from mujoco_cm if the engine changed since or the run used another fitness
    mujoco_cm           the displacement now in the MuJoCo engine of the engine column, cm; nan if it diverged
    reference_cm        the beam model's displacement, cm; nan if it diverged
    transfer            reference_cm / mujoco_cm, dimensionless; nan as above
    mujoco_diverged     "true" or "false"
    reference_diverged  "true" or "false"
    champion_digest     the first 16 hex digits of the sha256 of the champion.npz bytes the row was computed from
    engine              the engine of mujoco_cm: "mujoco" (MuJoCo C) or "warp" (MuJoCo Warp)

A file written before the engine column existed (OLD_COLUMNS, its first 12 columns) reads with engine "mujoco".

Read against its campaign: ``relative_performance`` divides each recovery row by its paired predamage champion's
row, in each engine (what the report's recovery tables and claims use), and ``out_of_date`` names the runs whose
champion file changed since its row was written.

Floats are written with ``repr`` (they read back bit for bit). The whole table is rewritten atomically (temporary
file, fsync, rename) after every chunk of runs, so an interrupted transfer leaves the rows done so far and a later
call computes only the rest; a champion file that changed since its row was written is computed again.
"""

from __future__ import annotations

import csv
import hashlib
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mjshift.records.atomic import atomic_write, read_file
from mjshift.records.campaign_file import CampaignFileError, read_record, recorded_runs
from mjshift.records.champion import CHAMPION_NAME
from mjshift.records.layout import CAMPAIGN_FILE, RunKey
from mjshift.errors import MjshiftError
from mjshift.simulate import MUJOCO_ENGINES

OLD_COLUMNS = ("run", "experiment", "scenario", "option", "controller", "champion_cm", "mujoco_cm", "reference_cm",
               "transfer", "mujoco_diverged", "reference_diverged", "champion_digest")
"""The columns of a transfer.csv written before the engine column existed (its rows ran MuJoCo C)."""
COLUMNS = (*OLD_COLUMNS, "engine")
"""The columns of transfer.csv, in order."""
GOOD_TRANSFER = 0.8
"""A champion that keeps at least this fraction of its MuJoCo displacement in the reference transfers well."""
POOR_TRANSFER = 0.5
"""Below this fraction a champion mostly exploits the MuJoCo lattice (the export cross-check's threshold too)."""
_BOOLS = {"true": True, "false": False}


class TransferError(MjshiftError, RuntimeError):
    """A campaign that cannot be transferred (no record, no champions) or a transfer.csv that cannot be read."""


@dataclass(frozen=True)
class TransferRow:
    """One champion in both engines: one row of transfer.csv (see the module docstring for each column).

    Attributes:
      run: the run's directory inside the campaign, e.g. "pretrain/run_0".
      experiment, scenario, option, controller: the run's key; option is also its physics kind.
      champion_cm: the fitness stored in the champion file, cm (the run's fitness when it was evolved).
      mujoco_cm: the displacement in ``engine``, cm; nan if diverged.
      reference_cm: the beam model's displacement, cm; nan if diverged.
      transfer: reference_cm / mujoco_cm, dimensionless; nan if either diverged or mujoco_cm is 0.
      mujoco_diverged, reference_diverged: whether that engine's simulation blew up.
      champion_digest: 16 hex digits of the sha256 of the champion file's bytes.
      engine: the MuJoCo engine of mujoco_cm, "mujoco" (MuJoCo C) or "warp" (MuJoCo Warp).
    """

    run: str
    experiment: str
    scenario: str
    option: str
    controller: int
    champion_cm: float
    mujoco_cm: float
    reference_cm: float
    transfer: float
    mujoco_diverged: bool
    reference_diverged: bool
    champion_digest: str
    engine: str = "mujoco"

    @property
    def kind(self) -> tuple[str, str, str]:
        """(experiment, scenario, option): the group the report summarises."""
        return (self.experiment, self.scenario, self.option)


@dataclass(frozen=True)
class KindSummary:
    """The transfer of the champions of one (experiment, scenario, option).

    Attributes:
      experiment, scenario, option: the group.
      runs: its champions (rows).
      with_ratio: those with a finite transfer (neither engine diverged, MuJoCo moved).
      median: median finite transfer; nan if none.
      min: smallest finite transfer; nan if none.
    """

    experiment: str
    scenario: str
    option: str
    runs: int
    with_ratio: int
    median: float
    min: float


@dataclass(frozen=True)
class TransferTable:
    """The rows of transfer.csv, in the design's run order.

    Attributes:
      rows: one TransferRow per champion.
    """

    rows: tuple[TransferRow, ...]

    @property
    def ratios(self) -> np.ndarray:
        """(n_rows,) transfer of every row, nan where there is none."""
        return np.array([row.transfer for row in self.rows], dtype=float)

    @property
    def median(self) -> float:
        """Median transfer over the rows that have one; nan if none do."""
        finite = _finite(self.ratios)
        return float(np.median(finite)) if finite.size else math.nan

    @property
    def min(self) -> float:
        """Smallest transfer over the rows that have one; nan if none do."""
        finite = _finite(self.ratios)
        return float(finite.min()) if finite.size else math.nan

    def fraction_at_least(self, x: float) -> float:
        """Fraction of all rows with transfer >= x (a row without a ratio counts as not reaching x); nan if empty."""
        if not self.rows:
            return math.nan
        with np.errstate(invalid="ignore"):
            return float(np.mean(self.ratios >= x))

    def by_kind(self) -> dict[tuple[str, str, str], KindSummary]:
        """Median and minimum transfer per (experiment, scenario, option), in order of first appearance."""
        groups: dict[tuple[str, str, str], list[TransferRow]] = {}
        for row in self.rows:
            groups.setdefault(row.kind, []).append(row)
        out = {}
        for kind, rows in groups.items():
            finite = _finite([row.transfer for row in rows])
            out[kind] = KindSummary(*kind, runs=len(rows), with_ratio=int(finite.size),
                                    median=float(np.median(finite)) if finite.size else math.nan,
                                    min=float(finite.min()) if finite.size else math.nan)
        return out

    def summary(self) -> str:
        """One line: champions, median and minimum transfer, how many keep >= 0.8 and how many fall below 0.5."""
        n = len(self.rows)
        if n == 0:
            return "no champions in the table"
        finite = _finite(self.ratios)
        good, poor = int(np.sum(finite >= GOOD_TRANSFER)), int(np.sum(finite < POOR_TRANSFER))
        text = (f"{n} champions: median transfer {_fmt(self.median)}, min {_fmt(self.min)}; "
                f"{good} ({good / n:.0%}) at least {GOOD_TRANSFER:g}, {poor} below {POOR_TRANSFER:g}")
        if finite.size < n:
            text += f"; {n - finite.size} without a ratio (a diverged engine or no MuJoCo motion)"
        return text

    def kind_table(self) -> str:
        """A text table per (experiment, scenario, option): runs, median and minimum transfer."""
        lines = [f"{'experiment':>11} {'scenario':>20} {'option':>8} {'runs':>5} {'median':>8} {'min':>8}"]
        for kind in self.by_kind().values():
            lines.append(f"{kind.experiment:>11} {kind.scenario:>20} {kind.option:>8} {kind.runs:5d} "
                         f"{_fmt(kind.median):>8} {_fmt(kind.min):>8}")
        return "\n".join(lines)


def _finite(values) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    return values[np.isfinite(values)]


def _fmt(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{value:.3g}"


# --- the file -------------------------------------------------------------------------------------------------


def read_transfer(path: Path) -> TransferTable:
    """Reads and checks a transfer.csv.

    Args:
      path: the file (DIR/transfer.csv).

    Returns:
      Its rows, in file order.

    Raises:
      TransferError: if the file is missing or unreadable, its header is neither COLUMNS nor OLD_COLUMNS, or a
        line does not parse (the message names the file and the line, and says to delete the file to recompute it).
    """
    path = Path(path)
    hint = f"delete it and run `mjshift transfer {path.parent}` to recompute it"
    try:
        text = read_file(path).decode()
    except (OSError, UnicodeDecodeError) as error:
        raise TransferError(f"cannot read {path} ({error})") from None
    if "\0" in text:
        raise TransferError(f"{path} is not a text table (it holds NUL bytes); {hint}")
    reader = csv.reader(io.StringIO(text, newline=""))
    header = next(reader, None)
    if header is None or tuple(header) not in (COLUMNS, OLD_COLUMNS):
        raise TransferError(f"{path}, line 1: expected the header {','.join(COLUMNS)}; {hint}")
    columns = tuple(header)
    rows, seen = [], set()
    for cells in reader:
        line = reader.line_num
        try:
            row = _parse_row(cells, columns)
        except ValueError as error:
            raise TransferError(f"{path}, line {line}: {error}; {hint}") from None
        if row.run in seen:
            raise TransferError(f"{path}, line {line}: run {row.run} appears twice; {hint}")
        seen.add(row.run)
        rows.append(row)
    return TransferTable(tuple(rows))


def _parse_row(cells: list[str], columns: tuple[str, ...]) -> TransferRow:
    if len(cells) != len(columns):
        raise ValueError(f"expected {len(columns)} fields, got {len(cells)}")
    values = {"engine": "mujoco", **dict(zip(columns, cells))}  # a file without the column ran MuJoCo C
    experiment, scenario, option, controller = RunKey.parse(values["run"])
    if (values["experiment"], values["scenario"], values["option"], values["controller"]) != (
            experiment, scenario, option, str(controller)):
        raise ValueError(f"experiment, scenario, option and controller do not match run {values['run']}")
    floats = {}
    for column in ("champion_cm", "mujoco_cm", "reference_cm", "transfer"):
        try:
            floats[column] = float(values[column])
        except ValueError:
            raise ValueError(f"{column} is not a number: {values[column]!r}") from None
    flags = {}
    for column in ("mujoco_diverged", "reference_diverged"):
        if values[column] not in _BOOLS:
            raise ValueError(f"{column} must be true or false, got {values[column]!r}")
        flags[column] = _BOOLS[values[column]]
    digest = values["champion_digest"]
    if len(digest) != 16 or any(c not in "0123456789abcdef" for c in digest):
        raise ValueError(f"champion_digest must be 16 hex digits, got {digest!r}")
    if values["engine"] not in MUJOCO_ENGINES:
        raise ValueError(f"engine must be one of {', '.join(MUJOCO_ENGINES)}, got {values['engine']!r}")
    return TransferRow(values["run"], experiment, scenario, option, controller, **floats, **flags,
                       champion_digest=digest, engine=values["engine"])


def write_transfer(path: Path, table: TransferTable) -> Path:
    """Writes a table as transfer.csv atomically (records.atomic_write) and returns its path."""
    path = Path(path)
    buffer = io.StringIO(newline="")
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in table.rows:
        writer.writerow([row.run, row.experiment, row.scenario, row.option, row.controller, repr(row.champion_cm),
                         repr(row.mujoco_cm), repr(row.reference_cm), repr(row.transfer),
                         str(row.mujoco_diverged).lower(), str(row.reference_diverged).lower(),
                         row.champion_digest, row.engine])
    return atomic_write(path, buffer.getvalue())


def champion_digest(path: Path) -> str:
    """The first 16 hex digits of the sha256 of a file's bytes."""
    return hashlib.sha256(read_file(Path(path))).hexdigest()[:16]


# --- the table against its campaign --------------------------------------------------------------------------


@dataclass(frozen=True)
class RelativeRow:
    """A recovery run's relative performance in both engines.

    Attributes:
      run, scenario, option, controller: the recovery run.
      pretrain_run: the run path of its paired pretraining champion (controller c pairs with c % n_pretrain).
      mujoco: mujoco_cm / the paired champion's mujoco_cm, dimensionless; nan if either is unknown or the paired
        champion did not move.
      reference: reference_cm / the paired champion's reference_cm, likewise.
    """

    run: str
    scenario: str
    option: str
    controller: int
    pretrain_run: str
    mujoco: float
    reference: float


def relative_performance(table: TransferTable, n_pretrain: int) -> tuple[RelativeRow, ...]:
    """Every recovery run's displacement relative to its paired predamage champion, in MuJoCo and in the reference.

    Both engines are divided by the same engine's displacement of the paired champion, so the two columns answer
    "does recovery recover?" once in the engine evolution ran on and once in the reference.

    Args:
      table: the transfer table (its pretrain and recovery rows are used).
      n_pretrain: pretraining runs of the campaign (campaign.json's design): controller c pairs with run c % n.

    Returns:
      One RelativeRow per recovery row, in table order.

    Raises:
      ValueError: if n_pretrain < 1.
    """
    if n_pretrain < 1:
        raise ValueError(f"n_pretrain must be at least 1, got {n_pretrain}")
    pretrain = {row.controller: row for row in table.rows if row.experiment == "pretrain"}
    out = []
    for row in table.rows:
        if row.experiment != "recovery":
            continue
        k = row.controller % n_pretrain
        paired = pretrain.get(k)
        ratios = [math.nan, math.nan]
        if paired is not None:
            ratios = [_ratio(getattr(row, column), getattr(paired, column)) for column in ("mujoco_cm", "reference_cm")]
        out.append(RelativeRow(row.run, row.scenario, row.option, row.controller, f"pretrain/run_{k}", *ratios))
    return tuple(out)


def _ratio(numerator: float, denominator: float) -> float:
    if not (math.isfinite(numerator) and math.isfinite(denominator)) or denominator <= 0:
        return math.nan
    return numerator / denominator


def campaign_runs(directory: Path) -> tuple[list[str], dict]:
    """(the design's run paths, the campaign record) of a campaign directory.

    Raises:
      TransferError: for a missing or unreadable campaign.json, or one without the runs of its design.
    """
    try:
        record = read_record(directory)
        runs = [str(key.path) for key in recorded_runs(record, directory / CAMPAIGN_FILE)]
    except CampaignFileError as error:
        raise TransferError(str(error)) from None
    return runs, record


def out_of_date(directory: Path, table: TransferTable) -> tuple[str, ...]:
    """The runs of a campaign whose champion file has no row in ``table`` or a different digest (in design order).

    Returns an empty tuple when campaign.json does not list its runs (e.g. a synthetic campaign)."""
    directory = Path(directory)
    try:
        runs, _ = campaign_runs(directory)
    except TransferError:
        return ()
    digests = {row.run: row.champion_digest for row in table.rows}
    stale = []
    for run in runs:
        path = directory / run / CHAMPION_NAME
        if path.is_file() and digests.get(run) != champion_digest(path):
            stale.append(run)
    return tuple(stale)

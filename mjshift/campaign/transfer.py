"""How far evolved champions move in the reference beam model: the transfer of a campaign, in ``transfer.csv``.

Evolution runs on the MuJoCo lattice, in MuJoCo C or MuJoCo Warp (the campaign's engine, recorded in
campaign.json); the numpy beam model (mjshift.simulate.beam, Voxelyze's algorithm) is the trusted reference. A
champion may exploit something the MuJoCo lattice gets wrong, so every champion of a campaign is simulated again
in the campaign's engine (or another MuJoCo engine, if asked) and in the beam model, with the physics recorded in
campaign.json for its kind of run, and its

    transfer = reference displacement / MuJoCo displacement

is kept (nan if either engine diverged or MuJoCo's displacement is 0).

    table = transfer_campaign("campaigns/quick")     # resumes: rows whose champion and engine are unchanged are kept
    print(table.summary())

The file's format and its reader are mjshift.records.transfer_table's.
"""

from __future__ import annotations

import math
import sys
from collections import defaultdict
from pathlib import Path
from typing import Callable, Iterable

from tqdm import tqdm

from mjshift.records.champion import CHAMPION_NAME, ChampionError, load_champion
from mjshift.physics import Physics
from mjshift.records.campaign_file import CampaignFileError, recorded_engine, recorded_physics
from mjshift.records import DirectoryLock
from mjshift.records.layout import CAMPAIGN_FILE, TRANSFER_FILE, RunKey, campaign_directory
from mjshift.records.transfer_table import (
    RelativeRow,  # re-exported, with out_of_date and relative_performance: their home is records.transfer_table
    TransferError,
    TransferRow,
    TransferTable,
    campaign_runs,
    champion_digest,
    out_of_date,
    read_transfer,
    relative_performance,
    write_transfer,
)
from mjshift.robot import Robot
from mjshift.simulate import LABELS, MUJOCO_ENGINES, REFERENCE, check, evaluator
from mjshift.simulate import require as require_engine
from mjshift.simulate.outcome import Outcome, transfer

__all__ = ["CHUNK_SIZE", "RelativeRow", "champion_table", "out_of_date", "relative_performance", "transfer_campaign"]

CHUNK_SIZE = 8
"""Runs simulated between two writes of transfer.csv."""


# --- computing it ---------------------------------------------------------------------------------------------


def _row(run: str, champion_cm: float, digest: str, simulated: Outcome, reference: Outcome,
         engine: str) -> TransferRow:
    experiment, scenario, option, controller = RunKey.parse(run)
    return TransferRow(run, experiment, scenario, option, controller, float(champion_cm),
                       float(simulated.displacement), float(reference.displacement),
                       transfer(simulated, reference), bool(simulated.diverged), bool(reference.diverged),
                       digest, engine)


def _chunks(items: list, size: int) -> Iterable[list]:
    for first in range(0, len(items), size):
        yield items[first:first + size]


def transfer_campaign(
    directory: Path,
    *,
    engine: str | None = None,
    nthread: int = 0,
    progress: bool = False,
    report: Callable[[str], None] = print,
    chunk_size: int = CHUNK_SIZE,
) -> TransferTable:
    """Simulates every champion of a campaign in a MuJoCo engine and in the reference beam model; writes
    DIR/transfer.csv.

    Each champion runs with the physics campaign.json records for its kind of run ("pretrain", the recovery
    option, or "big"), so a campaign with a shortened duration is transferred at that duration. Runs are grouped by
    kind and simulated chunk_size at a time (one call of the engine's and one of the beam model's ``evaluate`` per
    chunk); after every chunk the whole table is rewritten atomically. Rows already in transfer.csv whose champion
    file is unchanged (same digest) and whose engine is this one are kept and not simulated; rows of runs without
    a champion file now are dropped.

    Args:
      directory: the campaign directory (campaign.json, run folders with champion.npz).
      engine: the MuJoCo engine to re-simulate in, "mujoco" or "warp" (mjshift.simulate.MUJOCO_ENGINES); None:
        the one the campaign evolved in (campaign.json's preset.engine; "mujoco" in records without it).
      nthread: MuJoCo simulation threads (0: all CPUs); the beam model runs on one, Warp ignores it.
      progress: show a tqdm bar over the runs to simulate (stderr).
      report: called with one line per champion that cannot be read (skipped) and a closing line.
      chunk_size: runs per chunk (>= 1).

    Returns:
      The table written, in the design's run order.

    Raises:
      TransferError: if the directory or its campaign.json is missing or unreadable, no run has a champion file
        yet, the existing transfer.csv does not parse, or campaign.json lacks the physics of a kind of run or
        records an unknown engine.
      ConfigurationError: for an ``engine`` that is not a MuJoCo engine.
      MjshiftError: for the "warp" engine without mujoco-warp installed (one line naming the extra; nothing is
        written).
      LockError: if a campaign or another transfer is using the directory (nothing is written).
      KeyboardInterrupt: passed on; transfer.csv then holds every chunk finished before it.
    """
    if chunk_size < 1:
        raise ValueError(f"chunk_size must be at least 1, got {chunk_size}")
    directory = campaign_directory(directory)
    runs, record = campaign_runs(directory)
    if engine is None:
        try:
            engine = recorded_engine(record, directory / CAMPAIGN_FILE)
        except CampaignFileError as error:
            raise TransferError(str(error)) from None
    require_engine(check(engine, MUJOCO_ENGINES))
    with DirectoryLock(directory):  # refused (LockError) while a campaign or another transfer writes here
        return _transfer(directory, runs, record, engine, nthread, progress, report, chunk_size)


def _transfer(directory: Path, runs: list[str], record: dict, engine: str, nthread: int, progress: bool,
              report: Callable[[str], None], chunk_size: int) -> TransferTable:
    """``transfer_campaign``'s work, under the campaign directory's lock."""
    path = directory / TRANSFER_FILE
    existing = {row.run: row for row in read_transfer(path).rows} if path.exists() else {}
    found = [run for run in runs if (directory / run / CHAMPION_NAME).is_file()]
    if not found:
        raise TransferError(f"{directory} has no champions yet: no run of its campaign has finished (`mjshift "
                            "campaign` writes each run's champion.npz)")
    done: dict[str, TransferRow] = {}
    pending: dict[str, list[tuple[str, str, float, Robot]]] = defaultdict(list)  # kind -> (run, digest, cm, robot)
    for run in found:
        file = directory / run / CHAMPION_NAME
        digest = champion_digest(file)
        if run in existing and existing[run].champion_digest == digest and existing[run].engine == engine:
            done[run] = existing[run]
            continue
        try:
            champion = load_champion(file)
            robot = champion.robot()
        except (ChampionError, ValueError, KeyError, TypeError) as error:
            report(f"skipped {file}: {str(error).splitlines()[0]}")
            continue
        pending[RunKey.parse(run)[2]].append((run, digest, champion.fitness, robot))
    physics: dict[str, Physics] = {}
    for kind in pending:
        try:
            physics[kind] = recorded_physics(record, kind, directory / CAMPAIGN_FILE)
        except CampaignFileError as error:
            raise TransferError(str(error)) from None
    order = {run: i for i, run in enumerate(runs)}

    def table() -> TransferTable:
        return TransferTable(tuple(sorted(done.values(), key=lambda row: order[row.run])))

    total = sum(len(items) for items in pending.values())
    kept = len(done)
    write_transfer(path, table())  # drops rows of runs without a champion now; keeps the file consistent
    bar = tqdm(total=total, unit="run", file=sys.stderr, disable=not progress or total == 0, desc="transfer")
    simulate, reference_model = evaluator(engine), evaluator(REFERENCE)
    with bar:
        for kind, items in pending.items():
            for chunk in _chunks(items, chunk_size):
                robots = [robot for _, _, _, robot in chunk]
                simulated = simulate(robots, physics[kind], nthread=nthread)
                reference = reference_model(robots, physics[kind])
                for (run, digest, cm, _), m, b in zip(chunk, simulated, reference):
                    done[run] = _row(run, cm, digest, m, b, engine)
                write_transfer(path, table())
                bar.update(len(chunk))
    result = table()
    where = "" if engine == "mujoco" else f" (in {LABELS[engine]} and the {LABELS[REFERENCE]})"
    report(f"transfer: {total} champions simulated now{where}, {kept} unchanged since the last call; written {path}")
    return result


def champion_table(directory: Path, table: TransferTable) -> str:
    """A text table of every champion of a campaign: its MuJoCo and reference displacement (cm), the transfer
    (reference / MuJoCo) and, for recovery runs, the relative performance in each engine (a champion's
    displacement over its paired predamage champion's in the same engine), with a line on how to read it.

    Raises:
      TransferError: for a missing or unreadable campaign.json.
    """
    _, record = campaign_runs(Path(directory))
    n_pretrain = int(record.get("design", {}).get("n_pretrain") or 1)
    relative = {row.run: row for row in relative_performance(table, n_pretrain)}
    width = max([len("run"), *(len(row.run) for row in table.rows)])
    lines = [f"{'run':<{width}} {'MuJoCo cm':>9} {'reference cm':>12} {'transfer':>8} {'relative MuJoCo':>15} "
             f"{'relative reference':>18}"]
    for row in table.rows:
        paired = relative.get(row.run)
        columns = ["-", "-"] if paired is None else [_shown(paired.mujoco), _shown(paired.reference)]
        lines.append(f"{row.run:<{width}} {_shown(row.mujoco_cm):>9} {_shown(row.reference_cm):>12} "
                     f"{_shown(row.transfer):>8} {columns[0]:>15} {columns[1]:>18}")
    lines.append("transfer = reference cm / MuJoCo cm (1: the result holds in the reference); relative = a recovered "
                 "champion's displacement over its predamage champion's, in the same engine (the paper's measure)")
    return "\n".join(lines)


def _shown(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{value:.3g}"

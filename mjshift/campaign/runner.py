"""The campaign runner: every run of a preset's design in one directory, skipping what is done, resuming the rest.

    summary = run_campaign("campaigns/quick", QUICK)       # or backend=make_backend("dask", scheduler=...)

``campaign.json`` records the preset, the full configuration (preset with the engine the runs evolve in, AFPO
settings, every physics value), the code version and the expected design. Starting over a directory whose
configuration differs is refused with a CampaignError naming the differences (another engine or MuJoCo preset also says
which flag resumes it). A run with a champion file is done and skipped; any other run is started, or resumed from
its checkpoint (a Ctrl-C at any moment leaves every run resumable: each generation is logged and
checkpointed atomically by mjshift.evolve). ``curves.csv`` is rebuilt from the run logs on disk after every run
and on an interruption (``rebuild_curves``), so a partial campaign has a partial table and a rerun that stops
early never drops the runs already finished.

A run in which every robot diverged (its champion holds the failed-evaluation fitness WORST_FITNESS, and its file
says "diverged") is said to be so in one line, not as a displacement; the runs' MuJoCo warnings are counted
(mjshift.simulate.mujoco.quiet_warnings), one line per run that had any; the campaign ends with a count of the
diverged runs, and with a CampaignDiverged error (after every file is written) when every run diverged.
"""

from __future__ import annotations

import csv
import dataclasses
import importlib.metadata
import json
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Callable, Sequence

import mujoco
import numpy as np

from mjshift.records.champion import CHAMPION_NAME, Champion, ChampionError, load_champion
from mjshift.campaign.curves import best_so_far, curve_rows
from mjshift.campaign.design import RunSpec, design, pretrain_path
from mjshift.campaign.presets import CampaignPreset
from mjshift.campaign.pretrained import install_pretrained, pretrained_to_install
from mjshift.campaign.recovery import pretrain, recover, size_effect
from mjshift.evolve import AfpoConfig, Backend, GenerationStatus, ProgressBar
from mjshift.evolve.loop import LOG_NAME
from mjshift.fitness import WORST_FITNESS
from mjshift.physics import MUJOCO_PRESETS, PHYSICS_OF, MujocoPhysics
from mjshift.records import DirectoryLock
from mjshift.records.atomic import inner_directory
from mjshift.records.campaign_file import (
    CampaignFileError,
    new_record,
    read_record,
    recorded_confirmation,
    recorded_runs,
    write_record,
)
from mjshift.records.compat import (  # noqa: F401  (the first three re-exported for old imports)
    ADDED_PRESET_FIELDS,
    RECORDED_DEFAULT_LATTICE,
    recorded_paper_damages,
    with_added_preset_fields,
)
from mjshift.records.curves import write_curves
from mjshift.records.layout import CAMPAIGN_FILE, CURVES_FILE, campaign_directory
from mjshift.records.lock import LOCK_NAME
from mjshift.simulate import MUJOCO_ENGINES
from mjshift.simulate import require as require_engine
from mjshift.simulate.mujoco import describe_warnings, warning_counts, warnings_between
from mjshift.errors import MjshiftError
from mjshift.structure import BodyError, Structure
from mjshift.structure.bodies import body_from_record, body_record
from mjshift.structure.damage import damage_from_record, damage_record



class CampaignError(MjshiftError, RuntimeError):
    """A campaign directory that cannot be used with this configuration.

    Args:
      message: one self-contained line: what is wrong and what to do.
      details: a few lines that explain it (e.g. the decisive configuration differences); ``str(error)`` is the
        message then the details, indented, and the command line prints them below its one-line message.
    """

    def __init__(self, message: str, details: Sequence[str] = ()):
        self.message, self.details = message, tuple(details)
        super().__init__("\n".join([message, *(f"  {line}" for line in self.details)]))


def code_version(engine: str = "mujoco") -> str:
    """The package version plus ``git describe --always --dirty`` of its checkout when there is one, then the
    versions of the libraries that decide the numbers, e.g. "0.1.0+git.91e18d1 (mujoco 4.0.1, numpy 2.4.6)": a
    campaign resumed under another MuJoCo or numpy release can differ in the last digits, and the note that
    ``run_campaign`` prints on a changed code version then says so. With ``engine`` "warp" the versions of
    mujoco-warp and warp-lang follow ("absent" where one is not installed)."""
    try:
        version = importlib.metadata.version("mjshift")
    except importlib.metadata.PackageNotFoundError:
        version = "unknown"
    try:
        described = subprocess.run(["git", "describe", "--always", "--dirty"], capture_output=True, text=True,
                                   cwd=Path(__file__).resolve().parent, timeout=10)
    except (OSError, subprocess.SubprocessError):
        described = None
    if described is not None and described.returncode == 0:
        version = f"{version}+git.{described.stdout.strip()}"
    libraries = [f"mujoco {mujoco.__version__}", f"numpy {np.__version__}"]
    if engine == "warp":
        for name in ("mujoco-warp", "warp-lang"):
            try:
                libraries.append(f"{name} {importlib.metadata.version(name)}")
            except importlib.metadata.PackageNotFoundError:
                libraries.append(f"{name} absent")
    return f"{version} ({', '.join(libraries)})"


def configuration(preset: CampaignPreset) -> dict:
    """Everything that decides a campaign's results, as JSON-ready data; the body and every scenario's damage by
    value (preset.body: mjshift.structure.bodies.body_record; preset.damages: {scenario: damage_record}, the
    removed cells of each scenario, paper damages included)."""
    kinds = ("pretrain", *preset.options, "big")
    afpo = AfpoConfig(population=preset.population, immigrants=preset.immigrants, fill=preset.fill)
    fields = {field.name: getattr(preset, field.name) for field in dataclasses.fields(preset)}
    fields["lattice"] = dataclasses.asdict(preset.lattice or MujocoPhysics())  # None: today's default, named
    fields["body"] = body_record(preset.body)
    fields["damages"] = {scenario: damage_record(preset.body, preset.damaged(scenario))
                         for scenario in preset.scenarios}
    data = {"preset": fields, "afpo": dataclasses.asdict(afpo),
            "physics": {kind: {"preset": PHYSICS_OF[kind], **dataclasses.asdict(preset.physics(kind))}
                        for kind in kinds}}
    return json.loads(json.dumps(data))


def expected_design(preset: CampaignPreset) -> dict:
    return {"scenarios": list(preset.scenarios), "options": list(preset.options), "n_pretrain": preset.n_pretrain,
            "n_controllers": preset.n_controllers, "size_effect_runs": preset.size_effect_runs,
            "generations": {"pretrain": preset.pretrain_generations, "recovery": preset.recovery_generations,
                            "size_effect": preset.size_effect_generations},
            "runs": [str(spec.path) for spec in design(preset)]}


_with_added_fields = with_added_preset_fields
"""Deprecated name of mjshift.records.compat.with_added_preset_fields."""


DECISIVE = ("preset.name", "preset.body", "preset.scenarios", "preset.options", "preset.damages",
            "preset.n_pretrain", "preset.n_controllers", "preset.size_effect_runs", "preset.population",
            "preset.immigrants", "preset.pretrain_generations", "preset.recovery_generations",
            "preset.size_effect_generations", "preset.seed", "preset.control_start", "preset.transfer_aware",
            "preset.transfer_penalty", "preset.transfer_hold", "preset.engine", "preset.lattice", "preset.duration",
            "preset.physics_settings", "preset.fill", "preset.pretrained")
"""Configuration keys in the order a refusal names their differences: the design (preset, body, scenarios,
options, the scenarios' damages), its counts and seed, then the other preset fields. AFPO settings and physics values,
which follow from these (or from the code), come after them."""
SHOWN_DIFFERENCES = 5
"""Differences a refusal lists; the rest are counted."""
_ABSENT = object()


def differences(old, new, key: str = "") -> list[tuple[str, object, object]]:
    """(dotted key, old value, new value) for every leaf that differs; a whole section present on one side only
    (e.g. the physics of an option one campaign lacks) is one difference. Keys in ``new``'s order, then old's."""
    if isinstance(old, dict) and isinstance(new, dict):
        out = []
        for name in [*new, *(name for name in old if name not in new)]:
            out += differences(old.get(name, _ABSENT), new.get(name, _ABSENT), f"{key}.{name}" if key else name)
        return out
    return [] if old == new else [(key, old, new)]


def _shown(value) -> str:
    """A recorded value, short: lists of more than 4 items and whole sections are summarised."""
    if value is _ABSENT:
        return "absent"
    if isinstance(value, dict):
        return f"{{{len(differences({}, value))} values}}"
    if isinstance(value, list) and len(value) > 4:
        return f"[{', '.join(repr(item) for item in value[:3])}, ... {len(value)} in all]"
    return repr(value)


def _rank(key: str) -> tuple[int, int]:
    for rank, decisive in enumerate(DECISIVE):
        if key == decisive or key.startswith(decisive + "."):
            return 0, rank
    return (1, 0) if key.startswith("afpo.") else (2, 0)


def configuration_differences(existing: dict, wanted: dict) -> list[str]:
    """Lines "key: OLD there, NEW now", the decisive differences first (DECISIVE), then AFPO's, then physics (in
    the order of the kinds of run). The damage of a scenario on one side only is left out: the scenarios' line
    names it."""
    found = [(key, old, new) for key, old, new in differences(existing, wanted)
             if not (key.startswith("preset.damages.") and _ABSENT in (old, new))]
    found = sorted(found, key=lambda item: _rank(item[0]))  # stable: kind order kept
    return [f"{key}: {_shown(old)} there, {_shown(new)} now" for key, old, new in found]


def resumed_confirmation(directory, transfer_aware: int | None, transfer_penalty: float | None,
                         transfer_hold: float | None = None) -> dict:
    """transfer_aware, transfer_penalty and transfer_hold for ``preset(...)``: as given (a command line's); when none
    is given, as the campaign in ``directory`` recorded them (``recorded_confirmation``: a campaign made under other
    defaults resumes as it was made); else None each (the preset's default)."""
    given = {"transfer_aware": transfer_aware, "transfer_penalty": transfer_penalty, "transfer_hold": transfer_hold}
    if all(value is None for value in given.values()) and directory:
        recorded = recorded_confirmation(directory)
        if recorded is not None:
            return dict(zip(given, recorded))
    return given


def trained_itself(directory) -> bool:
    """Whether ``directory`` holds a campaign that pretrained itself (its preset recorded no released champions
    to recover from, or predates them), which resumes as it was made; False without a readable campaign.json."""
    try:
        recorded = read_record(Path(directory))["configuration"]["preset"]
    except (CampaignFileError, KeyError, TypeError):
        return False
    return isinstance(recorded, dict) and not recorded.get("pretrained")


def recorded_bodies(directory: Path) -> tuple[Structure, tuple[Structure, ...]] | None:
    """(body, damaged bodies) of the campaign in ``directory``, read back by value from its campaign.json (each
    damaged body named by its scenario, in the record's order); None for a directory without a readable
    campaign.json, or a record older than recorded bodies (it ran the quadruped and the paper's damages).

    A command that resumes a campaign without being given its body uses these, so that a campaign on a user's
    body resumes without the user's files.

    Raises:
      BodyError: for a recorded body or damage that is not one (a garbled record), in one line.
    """
    try:
        record = read_record(Path(directory))
    except CampaignFileError:
        return None
    configuration = record.get("configuration")
    preset = configuration.get("preset") if isinstance(configuration, dict) else None
    if not isinstance(preset, dict) or "body" not in preset:
        return None
    where = str(Path(directory) / CAMPAIGN_FILE)
    body = body_from_record(preset["body"], where)
    damages = preset.get("damages")
    if not isinstance(damages, dict):
        raise BodyError(f"{where}: preset.damages must be an object of removed cells by scenario")
    return body, tuple(damage_from_record(body, name, data, where) for name, data in damages.items())


def _check_record(directory: Path, preset: CampaignPreset, wanted: dict) -> dict:
    """The campaign record in ``directory``, checked against ``wanted`` (see ``open_campaign``)."""
    path = directory / CAMPAIGN_FILE
    try:
        record = read_record(directory)
        recorded_runs(record, path)  # a garbled design is refused here as transfer refuses it
        existing = with_added_preset_fields(record["configuration"])
    except CampaignFileError as error:
        raise CampaignError(str(error)) from None
    except (KeyError, TypeError) as error:
        raise CampaignError(f"{path} is not a readable campaign record (no {error}); use a new directory") from None
    if existing != wanted:
        lines = configuration_differences(existing, wanted)
        rest = lines[SHOWN_DIFFERENCES:]
        physics = sum(line.startswith("physics.") for line in rest)
        more = [f"and {len(rest)} more, {physics} of them physics values; see {path}"] if rest else []
        there = record.get("preset")
        names = f"preset {there!r}" if there == preset.name else f"preset {there!r} there, {preset.name!r} now"
        recorded = existing.get("preset") if isinstance(existing.get("preset"), dict) else {}
        engine = recorded.get("engine")
        if engine != wanted["preset"]["engine"]:
            more.append(f"it ran the engine {engine!r}: resume it with --engine {engine}" if engine in MUJOCO_ENGINES
                        else f"it ran an engine this code does not know ({engine!r}; see preset.engine in its "
                             f"campaign.json)")
        body, damages, now = recorded.get("body"), recorded.get("damages"), wanted["preset"]["damages"]
        cut_otherwise = isinstance(damages, dict) and any(damages[name] != now[name] for name in now if name in damages)
        if body != wanted["preset"]["body"] or cut_otherwise:
            name = body.get("name") if isinstance(body, dict) else None
            more.append(f"it ran the body {name!r} and its damages, which its campaign.json holds: resume it "
                        "without --body and --damage")
        ran = recorded.get("lattice")
        if ran != wanted["preset"]["lattice"]:
            known = [name for name, settings in MUJOCO_PRESETS.items() if dataclasses.asdict(settings) == ran]
            more.append(f"it ran the MuJoCo preset {known[0]!r}: resume it with --mujoco {known[0]}" if known else
                        "it ran MuJoCo settings that have no name now (see preset.lattice in its campaign.json)")
        raise CampaignError(
            f"{directory} holds a campaign with another configuration ({names}; {len(lines)} "
            f"difference{'s' * (len(lines) > 1)}), refusing to mix runs: use a new directory, or the settings it was "
            "made with", lines[:SHOWN_DIFFERENCES] + more)
    return record


def _check_directory(directory: str | Path) -> Path:
    """``directory`` as a Path, refused if it is empty text or a file."""
    directory = campaign_directory(directory)
    if directory.exists() and not directory.is_dir():
        raise CampaignError(f"{directory} is a file, not a campaign directory: give a directory (a new one starts a "
                            "campaign, an existing one is resumed)")
    return directory


def _check_not_campaign(directory: Path) -> None:
    """Refuses a directory without campaign.json that holds run folders or anything else but its lock file: it is
    not a campaign, and starting one there would replace or mix with its files."""
    if any((directory / name).exists() for name in ("pretrain", "recovery", "size_effect")):
        raise CampaignError(f"{directory} holds run folders but no {CAMPAIGN_FILE}; refusing to guess their "
                            "configuration. Use a new directory.")
    if directory.is_dir():
        others = sorted(entry.name for entry in directory.iterdir() if entry.name != LOCK_NAME)
        if others:
            raise CampaignError(f"{directory} is not empty ({len(others)} entries, e.g. {others[0]!r}) and holds no "
                                f"{CAMPAIGN_FILE}, so it is not a campaign: give a new or empty directory")


def runs_done(directory: Path, preset: CampaignPreset) -> int:
    """How many of the preset's runs are finished in ``directory`` (champion file present); 0 for a new directory.

    The checks of ``run_campaign`` without its writes, so that a command can refuse a directory before it prints
    or measures anything: an existing directory's lock is taken and released at once (its lock file is the only
    file this may write).

    Raises:
      CampaignError: as ``open_campaign`` would: a file, another configuration, an unreadable campaign.json, or run
        folders without one.
      LockError: if another process is using the directory.
    """
    directory = _check_directory(directory)
    if directory.is_dir():
        with DirectoryLock(directory):
            pass
    if (directory / CAMPAIGN_FILE).exists():
        _check_record(directory, preset, configuration(preset))
    else:
        _check_not_campaign(directory)
    return sum((directory / spec.path / CHAMPION_NAME).exists() for spec in design(preset))


def open_campaign(directory: Path, preset: CampaignPreset, version: str) -> dict:
    """Creates campaign.json in a new directory, or checks the existing one against ``preset``.

    A record written before a preset field of ADDED_PRESET_FIELDS existed compares as if it held that field's
    value then (so an old campaign reopens with ``transfer_aware`` 0, and is refused with any other value; the
    rules: mjshift.records.compat).

    Returns:
      the campaign record (the contents of campaign.json, as written).

    Raises:
      CampaignError: if ``directory`` is a file, the directory's campaign has another configuration (the message's
        first line says so; its details list the decisive differences first: preset, scenarios, options, counts,
        seed), its campaign.json is unreadable, or it holds run folders or any other file without a campaign.json.
      ConfigurationError: if ``directory`` is empty text.
    """
    directory = _check_directory(directory)
    wanted = configuration(preset)
    if (directory / CAMPAIGN_FILE).exists():
        return _check_record(directory, preset, wanted)
    _check_not_campaign(directory)
    directory.mkdir(parents=True, exist_ok=True)
    record = new_record(preset.name, wanted, version, expected_design(preset))
    write_record(directory, record)
    return record


def champion_diverged(champion: Champion) -> bool:
    """Whether every robot of the run that made ``champion`` diverged: its file says ``"diverged": true``
    (mjshift.campaign.recovery), or its fitness is the failed-evaluation fitness WORST_FITNESS (a file written
    before the mark existed)."""
    return champion.metadata.get("diverged") is True or champion.fitness <= WORST_FITNESS


@dataclass(frozen=True)
class CampaignSummary:
    """What a call of ``run_campaign`` did.

    Attributes:
      directory: the campaign directory.
      preset: the preset it ran.
      ran: runs started or resumed in this call.
      skipped: runs that were already done.
      evaluations: fitness evaluations in this call (cache hits excluded).
      champions: run path -> champion, for every finished run.
    """

    directory: Path
    preset: CampaignPreset
    ran: int
    skipped: int
    evaluations: int
    champions: dict[PurePosixPath, Champion]

    @property
    def diverged(self) -> tuple[PurePosixPath, ...]:
        """The finished runs in which every robot diverged (``champion_diverged``), in design order."""
        return tuple(path for path, champion in self.champions.items() if champion_diverged(champion))


class CampaignDiverged(CampaignError):
    """Every run of a campaign diverged entirely: its files are written, but no robot of it could be simulated.

    Attributes:
      summary: the CampaignSummary ``run_campaign`` would have returned.
    """

    def __init__(self, message: str, summary: CampaignSummary):
        super().__init__(message)
        self.summary = summary


def _settings_hint(preset: CampaignPreset) -> str:
    """" (--set a=1 b=2)" naming the campaign's physics settings, or "" without any."""
    if not preset.physics_settings:
        return ""
    return " (--set " + " ".join(f"{target}={value}" for target, value in preset.physics_settings) + ")"


def _diverged_line(prefix: str, evaluations: int, seconds: float, warnings: str) -> str:
    return (f"{prefix}: every robot diverged ({WORST_FITNESS:.4g} cm is the failed-evaluation fitness), "
            f"{evaluations} evaluations, {seconds:.0f} s{'; ' + warnings if warnings else ''}; its champion is "
            "marked diverged")


class _EvaluationCounter:
    """A run hook that adds up the evaluations it sees."""

    def __init__(self):
        self.evaluations = 0

    def __call__(self, status: GenerationStatus) -> None:
        self.evaluations += status.evaluations


def denominator(spec: RunSpec, preset: CampaignPreset, champions: dict) -> float | None:
    """The displacement a run's relative performance is divided by, cm; None while unknown (or not positive).

    Recovery: the paired pretraining run's champion. Pretrain and size effect: the mean over all pretraining
    champions, once every one is done, those in which every robot diverged left out (None if that is all).
    """
    if spec.experiment == "recovery":
        paired = champions.get(pretrain_path(spec.pretrain_run))
        value = None if paired is None else paired.fitness
    else:
        done = [champions.get(pretrain_path(k)) for k in range(preset.n_pretrain)]
        scored = [c.fitness for c in done if c is not None and not champion_diverged(c)]
        value = None if any(c is None for c in done) or not scored else float(np.mean(scored))
    return value if value is not None and value > 0 else None


def rebuild_curves(directory: Path, preset: CampaignPreset) -> Path:
    """Rewrites ``directory / curves.csv`` from what is on disk: every run's log, each made relative to the
    pretraining champions present (a damaged pretraining champion file leaves its runs' relative nan).

    The table is derived from the files alone, never from what one call of ``run_campaign`` happened to see, so
    a rerun that stops early (a bad file, Ctrl-C) cannot drop the runs finished before it.

    Raises:
      CampaignError: if a run's log.csv cannot be parsed (the message names it).
      OSError: if a file cannot be read or written.
    """
    directory = Path(directory)
    pretrained = {}
    for k in range(preset.n_pretrain):
        path = directory / pretrain_path(k) / CHAMPION_NAME
        try:
            pretrained[pretrain_path(k)] = load_champion(path) if path.is_file() else None
        except ChampionError:
            pretrained[pretrain_path(k)] = None
    pretrained = {path: champion for path, champion in pretrained.items() if champion is not None}
    rows = []
    for spec in design(preset):
        log = directory / spec.path / LOG_NAME
        try:
            curve = best_so_far(log)
        except (ValueError, KeyError, TypeError, csv.Error) as error:  # garbled text, a lost column, a short row
            raise CampaignError(f"{log} is not a readable run log ({type(error).__name__}: {error}); move that run's "
                                f"folder {directory / spec.path} away to run it again") from None
        rows += curve_rows(spec, curve, denominator(spec, preset, pretrained))
    return write_curves(directory / CURVES_FILE, rows)


def _logged_champion(run_dir: Path) -> Champion:
    """The champion of a finished run, refused unless its fitness is the best its run's log holds (the value
    curves.csv shows); a champion without a log (a released one, mjshift.campaign.pretrained) is taken as it is.

    Raises:
      ChampionError: for a corrupt champion file.
      CampaignError: for a champion whose fitness the log does not hold, or an unreadable log.
    """
    path, log = run_dir / CHAMPION_NAME, run_dir / LOG_NAME
    champion = load_champion(path)
    if not log.exists():
        return champion
    try:
        curve = best_so_far(log)
    except (ValueError, KeyError, TypeError, csv.Error) as error:
        detail = " ".join(str(error).split())[:120]
        raise CampaignError(f"{log} is not a readable run log ({type(error).__name__}: {detail}); move that run's "
                            f"folder {run_dir} away to run it again") from None
    if not curve or curve[-1][1] != champion.fitness:
        held = f"its best is {curve[-1][1]:.6g}" if curve else "it holds no generation"
        raise CampaignError(f"{path} records fitness {champion.fitness:.6g}, but its run's log {log} does not hold "
                            f"it ({held}); refusing an edited or mismatched champion: move that run's folder {run_dir} "
                            "away to run it again")
    return champion


def _execute(spec: RunSpec, preset, run_dir: Path, champions, **options) -> Champion:
    if spec.experiment == "pretrain":
        return pretrain(spec, preset, run_dir, **options)
    if spec.experiment == "recovery":
        return recover(spec, preset, run_dir, champions[pretrain_path(spec.pretrain_run)], **options)
    return size_effect(spec, preset, run_dir, **options)


def run_campaign(
    directory: Path,
    preset: CampaignPreset,
    *,
    backend: Backend | None = None,
    nthread: int = 0,
    hooks: Sequence[Callable[[GenerationStatus], None]] = (),
    progress: bool = False,
    report: Callable[[str], None] = print,
    pretrained: Sequence[Path] = (),
) -> CampaignSummary:
    """Runs (or finishes) a whole campaign in ``directory``.

    Args:
      directory: the campaign directory (created if missing).
      preset: the design and sizes.
      backend: where evaluations run (mjshift.evolve.make_backend); None evaluates in this process.
      nthread: simulation threads per evaluation batch (0: all CPUs).
      hooks: extra GenerationStatus hooks, called in every run.
      progress: show a progress bar over each run's generations (stderr).
      report: called with one line per run started, finished or skipped.
      pretrained: with ``preset.pretrained``, the champion files recovery starts from (mjshift.campaign.pretrained);
        those already copied into the directory are not needed again.

    Raises:
      CampaignError: see ``open_campaign``; or a run's log.csv that cannot be parsed (``rebuild_curves``).
      MjshiftError: for ``preset.engine`` "warp" without mujoco-warp installed (one line naming the extra).
      LockError: if another process (a campaign or a transfer) is using the directory; nothing is written.
      ChampionError: if a champion file in the directory is corrupt.
      PretrainedError: if a released champion the preset names is neither in the directory nor given.
      KeyboardInterrupt: passed on after curves.csv is rebuilt; every run can then be resumed.
    """
    directory = _check_directory(directory)
    require_engine(preset.engine)  # the warp engine without its extra: one line naming it, nothing written
    directory.mkdir(parents=True, exist_ok=True)
    with DirectoryLock(directory):  # a second campaign or a transfer on this directory: LockError, nothing written
        version = code_version(preset.engine)
        released = pretrained_to_install(directory, preset, pretrained) if preset.pretrained else {}
        record = open_campaign(directory, preset, version)
        if record["code_version"] != version:
            report(f"note: {directory} was started with code {record['code_version']}, continuing with {version} "
                   "(each champion file records the code that finished it)")
        if preset.pretrained:
            install_pretrained(directory, preset, released)
            for k in released:
                report(f"{pretrain_path(k)}: the released champion {preset.pretrained[k][:12]}... (no pretraining)")
        specs = design(preset)
        counter = _EvaluationCounter()
        run_hooks = [counter, *hooks, *([ProgressBar()] if progress else [])]
        champions: dict[PurePosixPath, Champion] = {}
        ran = skipped = 0
        try:
            for number, spec in enumerate(specs, 1):
                run_dir = inner_directory(directory, spec.path)  # no folder on the way is a link out of directory
                if (run_dir / CHAMPION_NAME).exists():
                    champions[spec.path] = _logged_champion(run_dir)
                    skipped += 1
                    continue
                prefix = f"[{number}/{len(specs)}] {spec.path}"
                report(f"{prefix}: {spec.generations} generations")
                start, before, warned = time.perf_counter(), counter.evaluations, warning_counts()
                champion = _execute(spec, preset, run_dir, champions, backend=backend, nthread=nthread,
                                    hooks=run_hooks, code_version=version)
                champions[spec.path] = champion
                ran += 1
                evaluations, seconds = counter.evaluations - before, time.perf_counter() - start
                warnings = describe_warnings(warnings_between(warned, warning_counts()))
                if champion_diverged(champion):
                    report(_diverged_line(prefix, evaluations, seconds, warnings))
                else:
                    relative = denominator(spec, preset, champions)
                    relative_text = "" if relative is None else f" (relative {champion.fitness / relative:.3g})"
                    kind = "confirmed fitness " if champion.confirmed else ""  # reference-confirmed: may be < 0
                    report(f"{prefix}: best {kind}{champion.fitness:.4g} cm{relative_text}, {evaluations} "
                           f"evaluations, {seconds:.0f} s")
                    if warnings:
                        report(f"{prefix}: {warnings}; each of those simulations stopped there and counts as a "
                               f"failed evaluation ({WORST_FITNESS:.4g} cm)")
                rebuild_curves(directory, preset)
        except BaseException:
            try:
                rebuild_curves(directory, preset)
            except (OSError, ValueError, KeyError, CampaignError):
                pass  # a log that cannot be read: the table keeps its last good version; the first error matters
            raise
        rebuild_curves(directory, preset)
        if skipped:
            report(f"{skipped} of {len(specs)} runs were already done")
        summary = CampaignSummary(directory, preset, ran, skipped, counter.evaluations, champions)
        diverged = summary.diverged
        if diverged and len(diverged) == len(champions):
            raise CampaignDiverged(
                f"every run of {directory} diverged entirely ({len(diverged)} of {len(specs)}): no robot could be "
                f"simulated, and its champions (each marked diverged) and curves.csv hold only the failed-evaluation "
                f"fitness {WORST_FITNESS:.4g} cm; check the physics{_settings_hint(preset)}", summary)
        if diverged:
            report(f"{len(diverged)} of {len(specs)} runs diverged entirely: check the physics"
                   f"{_settings_hint(preset)} before using these champions")
        return summary


def comparison_table(summary: CampaignSummary) -> str:
    """Per scenario and option: controllers done, mean champion displacement (cm) and mean relative performance;
    then the predamage and size-effect champions. Runs in which every robot diverged are counted in a last
    column, "diverged", and left out of the means ("-" where no other run is done)."""
    preset, champions = summary.preset, summary.champions
    diverged = set(summary.diverged)
    header = f"{'scenario':>20} {'option':>8} {'runs':>5} {'best (cm)':>10} {'relative':>9}"
    lines = [header + (f" {'diverged':>8}" if diverged else "")]

    def line(scenario, option, specs):
        done = [(s, champions[s.path]) for s in specs if s.path in champions]
        if not done:
            return
        scored = [(s, c) for s, c in done if s.path not in diverged]
        relatives = [c.fitness / d for s, c in scored if (d := denominator(s, preset, champions)) is not None]
        relative = f"{np.mean(relatives):9.3f}" if relatives else f"{'-':>9}"
        mean = f"{np.mean([c.fitness for _, c in scored]):10.3f}" if scored else f"{'-':>10}"
        count = f" {len(done) - len(scored):8d}" if diverged else ""
        lines.append(f"{scenario:>20} {option:>8} {len(done):5d} {mean} {relative}{count}")

    specs = design(preset)
    line("intact", "pretrain", [s for s in specs if s.experiment == "pretrain"])
    for scenario in preset.scenarios:
        for option in preset.options:
            line(scenario, option, [s for s in specs if s.scenario == scenario and s.option == option])
    line("intact", "big", [s for s in specs if s.experiment == "size_effect"])
    if any(champion.confirmed for champion in champions.values()):
        lines.append("best: the mean confirmed fitness, min(m, r) - penalty x max(0, m - r) for MuJoCo's m and the "
                     "reference's r (mjshift.evolve.confirm), so below 0 where MuJoCo overrated every robot")
    return "\n".join(lines)

"""``campaign.json``: what a campaign is (its preset, full configuration and expected design), written once.

    {"format": "mjshift-campaign 1",
     "preset": name,
     "configuration": {"preset": {...every CampaignPreset field...}, "afpo": {...},
                       "physics": {kind: {"preset": physics preset name, ...asdict(Physics)...}}},
     "code_version": "0.1.0+git.<describe>",
     "design": {"scenarios": [...], "options": [...], "n_pretrain": n, "n_controllers": n, "size_effect_runs": n,
                "generations": {"pretrain": G, "recovery": G, "size_effect": G}, "runs": [run path, ...]},
     "created": ISO time}

kind is "pretrain", each recovery option, and "big". The preset's "body" and "damages" hold the body and every
scenario's removed cells by value (mjshift.structure.bodies.body_record, mjshift.structure.damage.damage_record);
a record without them ran the quadruped and the paper's damages. The campaign layer builds the configuration and
the design (mjshift.campaign.runner); this module writes and reads the file and turns its parts back into values:
the design (``read_design``, tolerant of missing keys, for the report), the physics of a kind of run
(``recorded_physics``, exact) and the engine the runs evolved in (``recorded_engine``). What a record older than
a field means (no engine, no body, a null lattice, physics fields added since) is mjshift.records.compat's:
``with_added_preset_fields`` and its table. ``RECORDED_DEFAULT_ENGINE`` is re-exported from there.
"""

from __future__ import annotations

import datetime
import json
from dataclasses import dataclass
from pathlib import Path

from mjshift.physics import Physics
from mjshift.records.compat import RECORDED_DEFAULT_ENGINE, physics_from_dict, with_added_preset_fields
from mjshift.simulate import MUJOCO_ENGINES
from mjshift.records.atomic import FileRefused, atomic_write, read_file
from mjshift.records.layout import CAMPAIGN_FILE, EXPERIMENTS, RunKey
from mjshift.errors import MjshiftError

FORMAT = "mjshift-campaign 1"


class CampaignFileError(MjshiftError, RuntimeError):
    """A campaign.json that is missing, unreadable or malformed; the message is one line and says what to do."""


def new_record(preset: str, configuration: dict, code_version: str, design: dict) -> dict:
    """The contents of a new campaign.json (see the module docstring), stamped with the current UTC time."""
    return {"format": FORMAT, "preset": preset, "configuration": configuration, "code_version": code_version,
            "design": design,
            "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}


def write_record(directory: Path, record: dict) -> Path:
    """Writes ``directory / campaign.json`` atomically (indented JSON); returns its path."""
    return atomic_write(Path(directory) / CAMPAIGN_FILE, json.dumps(record, indent=1) + "\n")


def read_record(directory: Path) -> dict:
    """The JSON object of ``directory / campaign.json``.

    Raises:
      CampaignFileError: if the directory does not exist or is not a directory, has no campaign.json, or the
        file is not a JSON object of a known format (records without "format" are read as the first format).
    """
    directory = Path(directory)
    path = directory / CAMPAIGN_FILE
    if not directory.exists():
        raise CampaignFileError(f"{directory} does not exist")
    if not directory.is_dir():
        raise CampaignFileError(f"{directory} is not a directory")
    if not path.is_file():
        raise CampaignFileError(f"{directory} is not a campaign directory: no {CAMPAIGN_FILE}")
    try:
        record = json.loads(read_file(path).decode())
    except FileRefused as error:
        raise CampaignFileError(str(error)) from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as error:
        reason = "nested too deeply" if isinstance(error, RecursionError) else f"not JSON: {error}"
        raise CampaignFileError(f"{path} is not a readable campaign record ({reason}); it must come from "
                                "`mjshift campaign`, use a new directory") from None
    if not isinstance(record, dict):
        raise CampaignFileError(f"{path}: expected a JSON object, got {type(record).__name__}")
    if record.get("format", FORMAT) != FORMAT:
        raise CampaignFileError(f"{path} has format {record.get('format')!r}; this release reads {FORMAT!r}")
    return record


def recorded_runs(record: dict, where: Path | str = CAMPAIGN_FILE) -> list[RunKey]:
    """The keys of design.runs, in design order.

    Raises:
      CampaignFileError: if the record lists no runs or a run outside the layout.
    """
    try:
        runs = [str(run) for run in record["design"]["runs"]]
        return [RunKey.parse(run) for run in runs]
    except (KeyError, TypeError) as error:
        raise CampaignFileError(f"{where} is not a readable campaign record: it lacks or garbles design.runs "
                                f"({error!r}); it must come from `mjshift campaign`") from None
    except ValueError as error:
        raise CampaignFileError(f"{where}: design.runs holds {error}") from None


def recorded_physics(record: dict, kind: str, where: Path | str = CAMPAIGN_FILE) -> Physics:
    """The exact physics a kind of run ("pretrain", a recovery option or "big") ran with.

    Raises:
      CampaignFileError: if the record has no physics for that kind, or it does not make a Physics.
    """
    try:
        data = record["configuration"]["physics"][kind]
    except (KeyError, TypeError):
        raise CampaignFileError(f"{where} records no physics for {kind!r} runs") from None
    try:
        return physics_from_dict(data)
    except ValueError as error:
        raise CampaignFileError(f"{where}, physics of {kind!r} runs: {error}") from None


def recorded_confirmation(directory: Path) -> tuple[int, float, float] | None:
    """(transfer_aware, transfer_penalty, transfer_hold) of the campaign in ``directory``, as recorded (a record
    older than confirmation reads as (0, 0.0, 0.0), one older than widening with hold 0.0); None for a directory
    without a readable campaign.json.

    A command that resumes a campaign without being told how to confirm uses these, so that a campaign made
    under other defaults resumes as it was made.
    """
    try:
        record = read_record(Path(directory))
    except CampaignFileError:
        return None
    configuration = with_added_preset_fields(record.get("configuration"))
    preset = configuration.get("preset") if isinstance(configuration, dict) else None
    if not isinstance(preset, dict):
        return None
    top, penalty, hold = (preset.get(key) for key in ("transfer_aware", "transfer_penalty", "transfer_hold"))
    if isinstance(top, bool) or not isinstance(top, int) or any(
            isinstance(value, bool) or not isinstance(value, (int, float)) for value in (penalty, hold)):
        return None  # garbled: the configuration check that follows names it
    return top, float(penalty), float(hold)


def recorded_engine(record: dict, where: Path | str = CAMPAIGN_FILE) -> str:
    """The engine a campaign's runs evolved in: one of mjshift.simulate.MUJOCO_ENGINES.

    Raises:
      CampaignFileError: if the record names an engine this release does not know.
    """
    configuration = record.get("configuration")
    preset = configuration.get("preset") if isinstance(configuration, dict) else None
    engine = preset.get("engine", RECORDED_DEFAULT_ENGINE) if isinstance(preset, dict) else RECORDED_DEFAULT_ENGINE
    if engine not in MUJOCO_ENGINES:
        raise CampaignFileError(f"{where} records the engine {engine!r}; this release knows "
                                f"{', '.join(MUJOCO_ENGINES)}")
    return engine


@dataclass(frozen=True)
class Design:
    """What the campaign was meant to run, from campaign.json's "design".

    Attributes:
      preset: the campaign preset's name, e.g. "smoke" or "paper".
      code_version: the package version that ran it.
      scenarios: damage scenario names in the order to report them.
      options: recovery options, e.g. ("shape", "control").
      n_pretrain: predamage runs expected, or None if the design does not say.
      n_controllers: runs expected per scenario and option, or None if the design does not say.
      size_effect_runs: enlarged-quadruped runs expected (the optional design key "size_effect_runs"), or None.
      generations: last generation per experiment ({"pretrain": G, ...}); an experiment absent here is unknown.
      problems: one line per key the design lacks (empty for a complete design).
    """

    preset: str
    code_version: str
    scenarios: tuple[str, ...]
    options: tuple[str, ...]
    n_pretrain: int | None
    n_controllers: int | None
    size_effect_runs: int | None
    generations: dict[str, int]
    problems: tuple[str, ...]


def read_design(directory: Path) -> Design:
    """The design of ``directory / campaign.json``; keys it lacks become None (or empty) with a line in
    ``problems``, unknown extra keys are ignored.

    Raises:
      CampaignFileError: as ``read_record``, or for a design value of the wrong type.
    """
    record = read_record(directory)
    design = record.get("design", {})
    problems = []
    if "design" not in record:
        problems.append("campaign.json has no 'design': expected runs and generations are unknown")
    if not isinstance(design, dict):
        raise CampaignFileError(f"{Path(directory) / CAMPAIGN_FILE}: design must be an object, got {design!r}")

    def need(key, default):
        if key in design:
            return design[key]
        if "design" in record:
            problems.append(f"campaign.json design has no {key!r}")
        return default

    try:
        generations = need("generations", {})
        for experiment in EXPERIMENTS:
            if "generations" in design and experiment not in generations:
                problems.append(f"campaign.json design.generations has no {experiment!r}")
        n_pretrain, n_controllers = need("n_pretrain", None), need("n_controllers", None)
        return Design(
            preset=str(record.get("preset", "unknown")),
            code_version=str(record.get("code_version", "unknown")),
            scenarios=tuple(str(s) for s in need("scenarios", ())),
            options=tuple(str(o) for o in need("options", ())),
            n_pretrain=None if n_pretrain is None else int(n_pretrain),
            n_controllers=None if n_controllers is None else int(n_controllers),
            size_effect_runs=None if design.get("size_effect_runs") is None else int(design["size_effect_runs"]),
            generations={str(name): int(g) for name, g in generations.items()},
            problems=tuple(problems),
        )
    except (TypeError, ValueError, AttributeError) as error:
        raise CampaignFileError(f"{Path(directory) / CAMPAIGN_FILE}: malformed design ({error})") from None

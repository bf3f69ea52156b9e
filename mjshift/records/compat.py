"""Older records: every form an earlier release wrote, and what it is read as now.

Each record has one reader (its module below); where a record may predate a field, that reader brings it to
today's form through this module, so that each compatibility rule is written once. Today's values and presets
are in mjshift.physics, which does not import this module (it re-exports the physics-record names for old
imports). A rule that keeps its record's own module is listed here too, with the module that holds it.

==================================  ==========================================  =====================================
record (reader)                     older form                                  read as
==================================  ==========================================  =====================================
physics record: asdict(Physics) in  lacks a field of ADDED_FIELDS (written      the field's value before it existed
campaign.json, champion.npz's       before it existed)                          (ADDED_FIELDS, not today's default)
physics_values, checkpoints
(``physics_from_dict``,
``with_added_fields``)
physics record                      holds mujoco.contact_stiffness or           dropped where it equals its
                                    mujoco.contact_damping_ratio (now derived:  derivation 2 E L or
                                    REMOVED_FIELDS)                             damping.collision; refused otherwise
champion.npz metadata               no physics_values (0.1.0)                   LEGACY_PRESETS[metadata["physics"]]:
(records.champion)                                                              the preset on SOFT_FLOOR
champion.npz metadata               no "engine"; no "transfer_aware" /          "mujoco" (RECORDED_DEFAULT_ENGINE);
(campaign.pretrained)               "transfer_penalty"                          0 and 0.0 (not confirmed)
campaign.json preset                lacks a field of ADDED_PRESET_FIELDS        that field's value then: not
(``with_added_preset_fields``)      (transfer_aware, transfer_penalty,          transfer-aware, no widening, the
                                    transfer_hold, lattice,                     presets' lattice, no --set, MuJoCo
                                    physics_settings, engine,                   C, no
                                    pretrained, body)                           released champions, the quadruped
campaign.json preset                "lattice": null                             SOFT_FLOOR (RECORDED_DEFAULT_LATTICE,
                                                                                mjshift 0.1's), then ADDED_FIELDS
campaign.json preset.lattice        (today's key: it holds the run's            a MujocoPhysics as asdict; the key
                                    MujocoPhysics; the field kept its name)     is not renamed, so no migration
campaign.json preset                no "damages"                                each recorded scenario's paper
                                                                                damage of the quadruped
                                                                                (``recorded_paper_damages``)
campaign.json physics               as the physics record                       as the physics record
campaign.json                       no "format"                                 "mjshift-campaign 1"
                                                                                (records.campaign_file.read_record)
campaign.json preset                no "engine" (records.campaign_file.         "mujoco" (RECORDED_DEFAULT_ENGINE)
                                    recorded_engine)
checkpoint.npz configuration text   written before a field of ADDED_FIELDS      the same run where the current text
(evolve.loop, ``same_configuration``) existed                                   holds the field's old value
checkpoint.npz configuration text   names a class of RENAMED_CLASSES            the class's name now
                                    ("MujocoLattice(...)")
checkpoint.pkl (evolve.checkpoint)  a pickle of releases before checkpoint.npz  refused, never unpickled
transfer.csv (records.              the 12 columns before "engine"              engine "mujoco"
transfer_table)                     (OLD_COLUMNS)
curves.csv (records.curves)         written before the diverged mark was read   read as it is (no column for it)
run fingerprint (campaign.          no engine named                             "mujoco"
evaluation.BodyFitness)
==================================  ==========================================  =====================================
"""

from __future__ import annotations

import dataclasses
import math
import typing
from dataclasses import fields, is_dataclass, replace

from mjshift.errors import ConfigurationError
from mjshift.physics import PRESETS, SOFT_FLOOR, Physics, check_runnable
from mjshift.structure import DAMAGES, QUADRUPED
from mjshift.structure.bodies import body_record
from mjshift.structure.damage import damage_record

# -- physics records -------------------------------------------------------------------------------------------

LEGACY_PRESETS = {name: replace(physics, mujoco=SOFT_FLOOR) for name, physics in PRESETS.items()}
"""The physics presets as mjshift 0.1 had them: what a record means that names a preset without its values (a
champion file of 0.1.0). Not for new work."""

ADDED_FIELDS = {
    "mujoco": {"self_collision": False, "self_collision_reach": 3.0, "floor_impedance": 0.0, "cone": "pyramidal",
               "impratio": 1.0, "friction_damping": 0.0, "friction_dynamic": False, "stick_speed": 1e-3,
               "floor_bounds": False, "axial_stiffness": 1.0},
}
"""Physics fields added after physics was first recorded (campaign.json), by section, with the value that a
record without them means: the behaviour before they existed. Not today's defaults, which may differ."""


REMOVED_FIELDS = {
    "mujoco": {"contact_stiffness": ("floor_stiffness", "2 E L"),
               "contact_damping_ratio": ("damping.collision", "Damping.collision")},
}
"""Physics fields that older records hold and that are now derived, by section: field -> (what it is derived from
now, in words). A record's value is dropped when it equals the derivation (as it does in every record written
with the presets) and refused otherwise, since today's engines could not reproduce it."""


def _removed_value(data: dict, name: str) -> float | None:
    """What a REMOVED_FIELDS entry would hold for the physics record ``data``; None if data lacks what it needs."""
    try:
        if name == "contact_stiffness":
            return 2.0 * float(data["material"]["youngs_modulus"]) * float(data["voxel_size"])
        if name == "contact_damping_ratio":
            return float(data["damping"]["collision"])
    except (KeyError, TypeError, ValueError):
        return None
    raise KeyError(name)


def with_added_fields(data: dict) -> dict:
    """A recorded physics dict (as ``asdict``) brought to today's fields: those it predates filled in as they were
    then (ADDED_FIELDS), and those now derived (REMOVED_FIELDS) dropped where they equal the derivation (a value
    that differs is kept, so that comparing or loading the record names it)."""
    if not isinstance(data, dict):
        return data
    out = dict(data)
    for section, added in ADDED_FIELDS.items():
        if isinstance(out.get(section), dict):
            out[section] = {**added, **out[section]}
    for section, removed in REMOVED_FIELDS.items():
        if isinstance(out.get(section), dict):
            kept = dict(out[section])
            for name in removed:
                if name in kept and _equal(kept[name], _removed_value(out, name)):
                    del kept[name]
            out[section] = kept
    return out


def _equal(recorded, derived: float | None) -> bool:
    if derived is None or isinstance(recorded, bool) or not isinstance(recorded, (int, float)):
        return False
    return math.isclose(float(recorded), derived, rel_tol=1e-12, abs_tol=0.0)


def physics_from_dict(data: dict) -> Physics:
    """The Physics that ``dataclasses.asdict`` turned into ``data``: its exact inverse, nested sections included.

    campaign.json records each kind of run's physics as ``{"preset": name, **asdict(physics)}``; the top-level
    "preset" key (the preset's name) is ignored. Every field must be present (a recorded physics is complete, and
    a missing value is not silently replaced by today's default), except those of ADDED_FIELDS, which a record
    older than them lacks: they take the value that reproduces it. Fields now derived (REMOVED_FIELDS) are
    accepted where they equal their derivation. Integers are accepted for float fields.

    Args:
      data: {"voxel_size": m, "gravity": m/s^2, "duration": s, "material": {...}, "damping": {...},
        "actuation": {...}, "mujoco": {...}, "beam": {...}}, as in asdict(physics).

    Returns:
      The Physics; ``physics_from_dict(asdict(p)) == p`` for every Physics p.

    Raises:
      ConfigurationError (a ValueError): for an unknown, missing or mistyped key, naming it (e.g. "mujoco.timestep"), or a value the
        dataclass itself refuses, or a physics that cannot run (``check_runnable``).
    """
    data = {key: value for key, value in with_added_fields(_mapping(data, "physics")).items() if key != "preset"}
    for section, removed in REMOVED_FIELDS.items():
        for name, (source, words) in removed.items():
            if isinstance(data.get(section), dict) and name in data[section]:
                raise ConfigurationError(
                    f"physics key '{section}.{name}' = {data[section][name]!r} differs from its derivation "
                    f"{words} = {_removed_value(data, name)!r}: an older release let it differ, this one derives it "
                    f"from {source}; set that instead")
    return check_runnable(_from_dict(Physics, data, ""), "recorded physics")


def _mapping(data, where: str) -> dict:
    if not isinstance(data, dict):
        raise ConfigurationError(f"{where} must be a mapping of field names to values, got {type(data).__name__}")
    return data


def _from_dict(cls, data: dict, prefix: str):
    hints = typing.get_type_hints(cls)
    names = [f.name for f in fields(cls)]
    unknown = [key for key in data if key not in names]
    if unknown:
        raise ConfigurationError(f"unknown physics key {prefix + str(unknown[0])!r}; {cls.__name__} has {', '.join(names)}")
    missing = [name for name in names if name not in data]
    if missing:
        raise ConfigurationError(f"physics key {prefix + missing[0]!r} is missing ({cls.__name__} needs every field)")
    values = {}
    for name in names:
        key, kind, value = prefix + name, hints[name], data[name]
        if is_dataclass(kind):
            values[name] = _from_dict(kind, _mapping(value, f"physics key {key!r}"), key + ".")
        elif kind is float and isinstance(value, (int, float)) and not isinstance(value, bool):
            values[name] = float(value)
        elif kind in (int, bool, str) and type(value) is kind:
            values[name] = value
        else:
            raise ConfigurationError(f"physics key {key!r} must be {kind.__name__}, got {value!r}")
    return cls(**values)


# -- campaign.json ---------------------------------------------------------------------------------------------

RECORDED_DEFAULT_ENGINE = "mujoco"
"""What a record without configuration.preset.engine ran: MuJoCo C, the only engine campaigns had then."""


ADDED_PRESET_FIELDS = {"transfer_aware": 0, "transfer_penalty": 0.0, "transfer_hold": 0.0, "lattice": None,
                       "physics_settings": [], "engine": RECORDED_DEFAULT_ENGINE, "pretrained": [],
                       "body": body_record(QUADRUPED)}
"""Preset fields added after campaigns were first recorded, with the value a record without them means (an old
campaign.json without "transfer_aware" was not transfer-aware, ran the presets' lattice, and evolved in MuJoCo C;
one without "transfer_hold" confirmed K robots a generation and no more; one without "body" ran the paper's
quadruped). A record without "damages" ran the paper's cuts of the quadruped (``recorded_paper_damages``)."""


def recorded_paper_damages(scenarios) -> dict:
    """What a record without preset.damages means: each recorded scenario's paper damage of the quadruped, by value
    (a scenario that is no paper damage, or a garbled list, is left to the configuration check to name)."""
    if not isinstance(scenarios, list):
        return {}
    return {name: damage_record(QUADRUPED, DAMAGES[name]) for name in scenarios
            if isinstance(name, str) and name in DAMAGES}


RECORDED_DEFAULT_LATTICE = dataclasses.asdict(SOFT_FLOOR)
"""What a recorded ``"lattice": null`` means: the default lattice when it was written, mjshift 0.1's (records
written since name the lattice they ran)."""


def with_added_preset_fields(configuration: dict) -> dict:
    """A recorded campaign configuration (campaign.json's "configuration") with the preset and physics fields it
    predates filled in as they were then: ADDED_PRESET_FIELDS, the paper's damages, RECORDED_DEFAULT_LATTICE for a
    null lattice, and ``with_added_fields`` for the lattice and each kind of run's physics. Anything that is not a
    mapping is returned as it is (the configuration check names it)."""
    if not isinstance(configuration, dict):
        return configuration
    configuration = dict(configuration)
    preset = configuration.get("preset")
    if isinstance(preset, dict):
        preset = {**ADDED_PRESET_FIELDS, "damages": recorded_paper_damages(preset.get("scenarios")), **preset}
        lattice = RECORDED_DEFAULT_LATTICE if preset["lattice"] is None else preset["lattice"]
        preset["lattice"] = with_added_fields({"mujoco": lattice})["mujoco"] if isinstance(lattice, dict) else lattice
        configuration["preset"] = preset
    physics = configuration.get("physics")
    if isinstance(physics, dict):
        configuration["physics"] = {kind: with_added_fields(value) for kind, value in physics.items()}
    return configuration


# -- checkpoint configuration text -----------------------------------------------------------------------------

RENAMED_CLASSES = {"MujocoLattice": "MujocoPhysics"}
"""Classes whose name a checkpoint's configuration text (a repr) may hold from before a rename: old -> new."""


def _without_added_fields(configuration: str) -> str:
    """A run's configuration text with every renamed class of RENAMED_CLASSES given its name now, and every physics
    field of ADDED_FIELDS dropped where it holds the value that a text written before the field existed means."""
    for old, new in RENAMED_CLASSES.items():
        configuration = configuration.replace(f"{old}(", f"{new}(")
    for added in ADDED_FIELDS.values():
        for name, value in added.items():
            configuration = configuration.replace(f"{name}={value!r}, ", "").replace(f", {name}={value!r}", "")
    return configuration


def same_configuration(recorded: str, current: str) -> bool:
    """Whether a checkpoint's configuration text describes the run of ``current``: the same text, or the same
    once the physics fields added since it was written are dropped where they hold their old value (a field that
    changed behaviour since keeps its value in ``current`` and makes the texts differ), and renamed classes read
    by their name now."""
    return recorded == current or _without_added_fields(recorded) == _without_added_fields(current)

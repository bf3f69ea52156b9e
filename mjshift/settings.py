"""Physics settings from text: one field by its dotted name (``--set``), or named MuJoCo settings with changes.

    with_setting(PRETRAIN, "mujoco.timestep", "4e-4")                 # a Physics, checked
    with_settings(PRETRAIN, [("mujoco.cone", "pyramidal"), ("mujoco.friction_damping", "0")])
    parse_setting_argument("shape:duration=2")                        # ("shape:duration", "2"), from --set
    mujoco_variant("soft_floor:floor_bounds=true")                    # a MujocoPhysics

Values are typed by their field (float, int, bool, str; ints accepted for floats, text as typed on a command
line) and the result goes through the dataclasses' checks and ``check_runnable``. Every refusal is one line, a
ConfigurationError. The values and presets themselves are in mjshift.physics.
"""

from __future__ import annotations

import math
import typing
from dataclasses import fields, is_dataclass, replace

from mjshift.errors import ConfigurationError
from mjshift.physics import MUJOCO_PRESETS, PRETRAIN, MujocoPhysics, Physics, check_runnable


def parse_setting_argument(text: str) -> tuple[str, str]:
    """One ``--set [KIND:]FIELD=VALUE`` argument as its (target, value text) pair, the target stripped, e.g.
    ("shape:duration", "2"); for CampaignPreset.physics_settings, which checks KIND and FIELD.

    Raises:
      ConfigurationError: for an argument without "=" or without a target.
    """
    target, equals, value = text.partition("=")
    if not equals or not target.strip():
        raise ConfigurationError(f"--set takes [KIND:]FIELD=VALUE, e.g. mujoco.timestep=4e-4; got {text!r}")
    return target.strip(), value


def setting_names() -> tuple[str, ...]:
    """Every settable physics field as a dotted path ("duration", "mujoco.timestep", "material.youngs_modulus", ...)."""
    names = []
    for top in fields(Physics):
        kind = typing.get_type_hints(Physics)[top.name]
        if is_dataclass(kind):
            names += [f"{top.name}.{f.name}" for f in fields(kind)]
        else:
            names.append(top.name)
    return tuple(names)


def with_setting(physics: Physics, name: str, value) -> Physics:
    """``physics`` with one field replaced, by its dotted path, the value checked against the field's type.

    Args:
      physics: the physics to change.
      name: a dotted field path of ``setting_names()``, e.g. "mujoco.timestep".
      value: the new value, or its text as typed on a command line ("4e-4", "true", "elliptic"); ints are
        accepted for float fields.

    Returns:
      The changed Physics (the dataclasses' own checks applied).

    Raises:
      ConfigurationError (a ValueError): for an unknown name (the message lists the sections' fields) or a value of
        the wrong type or refused by the dataclass; one line.
    """
    return with_settings(physics, [(name, value)])


def with_settings(physics: Physics, settings) -> Physics:
    """``physics`` with several fields replaced at once: each (name, value) read as ``with_setting`` reads it, the
    dataclasses' checks applied to the result only, so that one change may need another (cone "pyramidal" with
    friction_damping 0). A name given twice keeps its last value.

    Raises:
      ConfigurationError: as ``with_setting``, and for a result that cannot run (``check_runnable``).
    """
    changes: dict[str | None, dict] = {}  # section (None: Physics itself) -> {field: parsed value}
    for name, value in settings:
        parts = name.split(".")
        changes.setdefault(None if len(parts) == 1 else parts[0], {})[parts[-1]] = setting_value(name, value)
    shown = ", ".join(f"{name}={value!r}" for name, value in settings)
    try:
        sections = {name: replace(getattr(physics, name), **values) for name, values in changes.items() if name}
        changed = replace(physics, **changes.get(None, {}), **sections)
    except (TypeError, ValueError) as error:
        raise ConfigurationError(f"physics setting{'s' * (len(settings) > 1)} {shown}: {error}") from None
    return check_runnable(changed, f"physics setting{'s' * (len(settings) > 1)} {shown}") if settings else changed


def setting_value(name: str, value):
    """A setting's value typed and checked against its field's type alone (not yet against the other fields).

    Args:
      name: a dotted field path of ``setting_names()``.
      value: the value or its text, as ``with_setting`` takes it.

    Raises:
      ConfigurationError: for an unknown name (the message lists the fields) or a value of the wrong type; one line.
    """
    parts = name.split(".")
    if name not in setting_names():
        section = parts[0] if len(parts) == 2 and parts[0] in {f.name for f in fields(Physics)} else None
        choices = [n for n in setting_names() if section is None or n.startswith(section + ".")]
        raise ConfigurationError(f"unknown physics setting {name!r}; choose one of: {', '.join(choices)}")
    owner_type = Physics if len(parts) == 1 else typing.get_type_hints(Physics)[parts[0]]
    return _parse_setting(name, typing.get_type_hints(owner_type)[parts[-1]], value)


def _parse_setting(name: str, kind, value):
    if isinstance(value, str):
        text = value.strip()
        if kind is bool:
            if text.lower() not in ("true", "false"):
                raise ConfigurationError(f"physics setting {name} must be true or false, got {value!r}")
            return text.lower() == "true"
        if kind is str:
            return text
        try:
            number = int(text) if kind is int else float(text)
        except ValueError:
            raise ConfigurationError(f"physics setting {name} must be {kind.__name__}, got {value!r}") from None
        value = number
    if kind is float and isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(value):
            raise ConfigurationError(f"physics setting {name} must be a finite number, got {value!r}")
        return float(value)
    if kind in (int, bool, str) and type(value) is kind:
        return value
    raise ConfigurationError(f"physics setting {name} must be {kind.__name__}, got {value!r}")


def mujoco_variant(text: str) -> MujocoPhysics:
    """Named MuJoCo settings with fields replaced, from their text: NAME or NAME:FIELD=VALUE,FIELD=VALUE.

    Args:
      text: e.g. "default", "soft_floor:floor_bounds=true", "default:timestep=4e-4,integrator=implicitfast";
        NAME is a key of MUJOCO_PRESETS, each FIELD a MujocoPhysics field, each VALUE as ``with_setting`` reads it.

    Raises:
      ConfigurationError: for an unknown name or field, a change without "=", or a value the field refuses; one
        line.
    """
    name, _, changes = text.partition(":")
    if name not in MUJOCO_PRESETS:
        raise ConfigurationError(f"unknown MuJoCo preset {name!r}; choose one of: {', '.join(MUJOCO_PRESETS)}")
    settings = []
    for item in filter(None, changes.split(",")):
        key, equals, value = item.partition("=")
        if not equals:
            raise ConfigurationError(f"MuJoCo change {item!r} in {text!r} needs FIELD=VALUE")
        settings.append((f"mujoco.{key}", value))
    try:
        return with_settings(replace(PRETRAIN, mujoco=MUJOCO_PRESETS[name]), settings).mujoco
    except ConfigurationError as error:
        raise ConfigurationError(f"MuJoCo variant {text!r}: {error}") from None


lattice_variant = mujoco_variant
"""Deprecated name of mujoco_variant."""

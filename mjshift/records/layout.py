"""Where everything of a campaign lives: the kinds of run, their keys, their directories and the file names.

A campaign directory::

  campaign.json                                   the design and the full configuration (records.campaign_file)
  curves.csv                                      every run's best-so-far curve (records.curves)
  transfer.csv                                    every champion in both engines, once `mjshift transfer` ran
  pretrain/run_<k>/                               predamage training run k
  recovery/<scenario>/<option>/controller_<c>/    recovery of damage <scenario> by <option> with controller c
  size_effect/big/run_<k>/                        size-effect control run k (the enlarged quadruped)

Each run directory holds the evolve run's ``log.csv`` and ``checkpoint.npz`` (mjshift.evolve) and, once the run
is finished, ``champion.npz`` (records.champion). A run is named by its key, (experiment, scenario, option,
controller): the scenario is "intact" for pretraining and size-effect runs, the option "pretrain" and "big".
"""

from __future__ import annotations

import enum
import os
from pathlib import Path, PurePosixPath
from typing import NamedTuple

from mjshift.errors import ConfigurationError

CAMPAIGN_FILE = "campaign.json"
CURVES_FILE = "curves.csv"
TRANSFER_FILE = "transfer.csv"
CHAMPION_FILE = "champion.npz"

INTACT = "intact"
"""The scenario name of the runs on the undamaged quadruped (pretraining and size effect)."""
PRETRAIN_OPTION = "pretrain"
"""The option name of pretraining runs."""
SIZE_EFFECT_OPTION = "big"
"""The option name of size-effect runs (the enlarged quadruped)."""


def campaign_directory(directory: str | Path) -> Path:
    """A campaign directory as given (a command's argument) made a Path; empty or blank text, which Path would
    read as the working directory, is refused, and so is a directory inside another campaign (``enclosing_campaign``:
    e.g. ``runs/demo/pretrain`` where ``runs/demo`` holds campaign.json), whose run folders a campaign there would
    mix with; unless it holds a campaign.json itself (a campaign made there before this check, which may be read
    and resumed).

    Raises:
      ConfigurationError: for empty text or a directory inside a campaign, in one line.
    """
    if not str(directory).strip():
        raise ConfigurationError(f"the campaign directory is empty text ({str(directory)!r}); give a folder's "
                                 "name (\".\" for the working directory)")
    path = Path(directory)
    outer = enclosing_campaign(path)
    if outer is not None and not (path / CAMPAIGN_FILE).is_file():
        raise ConfigurationError(f"{path} is inside the campaign {outer} (it holds {CAMPAIGN_FILE}), whose folders are "
                                 f"its runs': give {outer} itself, or a directory outside it")
    return path


def enclosing_campaign(directory: str | Path) -> Path | None:
    """The nearest folder above ``directory`` (not the directory itself) that holds a campaign.json, or None.

    The folders above the path as written are looked at first and named as written (``runs/demo`` for
    ``runs/demo/pretrain``); then those above the path with its symbolic links resolved (named absolutely), so a
    link into a campaign is found too. A folder that cannot be read counts as no campaign.
    """
    given = Path(directory)
    absolute = Path(os.path.abspath(given))
    named = list(given.parents)  # as written: runs/demo, runs, . for runs/demo/pretrain
    candidates = [(parent, named[i] if i < len(named) and not given.is_absolute() else parent)
                  for i, parent in enumerate(absolute.parents)]
    try:
        candidates += [(parent, parent) for parent in given.resolve().parents]
    except (OSError, RuntimeError):  # a link loop: the folders as written were looked at
        pass
    for parent, name in candidates:
        try:
            if (parent / CAMPAIGN_FILE).is_file():
                return name
        except OSError:
            continue
    return None


class Experiment(enum.StrEnum):
    """The three kinds of run, in the order a campaign runs them; members are equal to their str values."""

    PRETRAIN = "pretrain"
    RECOVERY = "recovery"
    SIZE_EFFECT = "size_effect"


EXPERIMENTS = tuple(kind.value for kind in Experiment)
"""("pretrain", "recovery", "size_effect")."""


class RunKey(NamedTuple):
    """A run of a campaign: (experiment, scenario, option, controller), as in curves.csv and transfer.csv.

    controller is the recovery controller c, or the pretraining / size-effect run k.
    """

    experiment: str
    scenario: str
    option: str
    controller: int

    @classmethod
    def pretrain(cls, k: int) -> RunKey:
        return cls(Experiment.PRETRAIN.value, INTACT, PRETRAIN_OPTION, int(k))

    @classmethod
    def size_effect(cls, k: int) -> RunKey:
        return cls(Experiment.SIZE_EFFECT.value, INTACT, SIZE_EFFECT_OPTION, int(k))

    @classmethod
    def recovery(cls, scenario: str, option: str, c: int) -> RunKey:
        return cls(Experiment.RECOVERY.value, scenario, option, int(c))

    @property
    def path(self) -> PurePosixPath:
        """The run's directory inside the campaign directory (the module docstring's layout)."""
        if self.experiment == Experiment.PRETRAIN:
            return PurePosixPath("pretrain", f"run_{self.controller}")
        if self.experiment == Experiment.RECOVERY:
            return PurePosixPath("recovery", self.scenario, self.option, f"controller_{self.controller}")
        if self.experiment == Experiment.SIZE_EFFECT:
            return PurePosixPath("size_effect", self.option, f"run_{self.controller}")
        raise ValueError(f"unknown experiment {self.experiment!r}; expected one of {', '.join(EXPERIMENTS)}")

    def champion_path(self, campaign_dir: Path) -> Path:
        """Where this run keeps its champion file in ``campaign_dir``."""
        return Path(campaign_dir) / self.path / CHAMPION_FILE

    @classmethod
    def parse(cls, run: str | PurePosixPath) -> RunKey:
        """The key of a run directory given relative to the campaign directory, e.g. "recovery/one_leg/shape/controller_0".

        Raises:
          ValueError: for a path outside the layout.
        """
        text = str(run)
        parts = PurePosixPath(text).parts

        def index(name: str, prefix: str) -> int:
            digits = name[len(prefix):]
            if not name.startswith(prefix) or not digits.isdigit() or not digits.isascii():
                raise ValueError(f"{text!r} is not a run of the campaign layout")
            return int(digits)

        if len(parts) == 2 and parts[0] == "pretrain":
            return cls.pretrain(index(parts[1], "run_"))
        if len(parts) == 3 and parts[:2] == ("size_effect", SIZE_EFFECT_OPTION):
            return cls.size_effect(index(parts[2], "run_"))
        if len(parts) == 4 and parts[0] == "recovery" and ".." not in parts[1:3]:
            return cls.recovery(parts[1], parts[2], index(parts[3], "controller_"))
        raise ValueError(f"{text!r} is not a run of the campaign layout")


def runs_on_disk(campaign_dir: Path) -> list[RunKey]:
    """The keys of the run directories present in a campaign directory (any with a file in it), sorted by path."""
    campaign_dir = Path(campaign_dir)
    found = []
    for pattern in ("pretrain/run_*", "recovery/*/*/controller_*", "size_effect/*/run_*"):
        for directory in campaign_dir.glob(pattern):
            if not directory.is_dir() or not any(directory.iterdir()):
                continue
            try:
                found.append(RunKey.parse(directory.relative_to(campaign_dir).as_posix()))
            except ValueError:
                continue
    return sorted(found, key=lambda key: str(key.path))

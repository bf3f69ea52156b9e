"""Arguments shared by several commands: argparse types, the help formatter, help texts and run options.

The types refuse a bad value before anything runs: argparse prints its usage line and "argument --NAME: must be
..., got VALUE", with exit status 2.
"""

from __future__ import annotations

import argparse
import math

from mjshift.errors import MjshiftError

TRANSFER_AWARE_HELP = ("re-simulate the K best new robots of every generation in the reference beam model and "
                       "evolve on the fitness it confirms; 0: MuJoCo alone (default: the preset's, 2 for demo, quick "
                       "and paper, 0 for smoke; an existing campaign resumes with what it recorded)")
TRANSFER_PENALTY_HELP = ("with --transfer-aware: the confirmed fitness also loses P times what MuJoCo promised "
                         "beyond the beam model, pushing evolution towards robots that transfer (default: the "
                         "preset's, 1 where it confirms)")
TRANSFER_HOLD_HELP = ("with --transfer-aware: a generation none of whose confirmed robots keeps this share of its "
                      "MuJoCo displacement in the beam model confirms its next K best too, until one does; 0: "
                      "confirm K alone (default: the preset's, 0.5 where it confirms)")
SET_HELP = ("change one physics value of every run, or of one kind of run (pretrain, control, shape, both, big), "
            "e.g. --set mujoco.timestep=4e-4 --set shape:duration=2; repeatable; recorded in campaign.json")
MUJOCO_HELP = ("evolve on named MuJoCo settings (mjshift.physics.MUJOCO_PRESETS): voxelyze_floor adds Voxelyze's "
               "static / dynamic friction switch to the default; soft_floor is mjshift 0.1's, which campaigns made "
               "with it resume on (default: default)")
LATTICE_HELP = MUJOCO_HELP
"""Deprecated name of MUJOCO_HELP."""
ENGINE_HELP = ("simulator: MuJoCo C, the reference beam model, or MuJoCo Warp (pip install -e \".[gpu]\"; a GPU if "
               "there is one, else Warp's CPU device)")
MUJOCO_ENGINE_HELP = ("the MuJoCo engine the beam model is compared with: MuJoCo C, or MuJoCo Warp (pip install -e "
                      "\".[gpu]\"; a GPU if there is one, else Warp's CPU device, about 18x slower than MuJoCo C)")
CAMPAIGN_ENGINE_HELP = ("the engine evolution runs on: MuJoCo C, or MuJoCo Warp (pip install -e \".[gpu]\"; a GPU if "
                        "there is one, else Warp's CPU device, about 18x slower); recorded in campaign.json, so a "
                        "campaign resumes only on the engine it ran (transfer-aware confirmations stay in the beam "
                        "model)")
CONNECT_TIMEOUT = 10.0
"""Seconds to wait for a Dask scheduler to answer (--connect-timeout's default)."""


class UsageError(MjshiftError, ValueError):
    """A command line whose options do not go together (e.g. --scheduler without --backend dask)."""


class DefaultsShown(argparse.ArgumentDefaultsHelpFormatter):
    """argparse's ArgumentDefaultsHelpFormatter, quiet where there is no default to show (None, or a flag's
    False): those options' help says what happens without them."""

    def _get_help_string(self, action):
        if action.default is None or action.default is False:
            return action.help
        return super()._get_help_string(action)


def integer(text: str) -> int:
    """Any integer (argparse's message for anything else)."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None


def number(text: str) -> float:
    """A finite number."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return value


def require(value, ok: bool, condition: str):
    """``value`` if ``ok``, else argparse's refusal "must <condition>, got <value>" (floats as :g)."""
    if not ok:
        got = f"{value:g}" if isinstance(value, float) else str(value)
        raise argparse.ArgumentTypeError(f"must {condition}, got {got}")
    return value


def positive_int(text: str) -> int:
    """An integer >= 1 (a count: controllers, resamples, phenotypes per task)."""
    value = integer(text)
    return require(value, value >= 1, "be >= 1")


def nonnegative_int(text: str) -> int:
    """An integer >= 0 (a seed, robots to confirm)."""
    value = integer(text)
    return require(value, value >= 0, "be >= 0")


def threads(text: str) -> int:
    """--nthread: an integer >= 0 (0: all CPUs)."""
    value = integer(text)
    return require(value, value >= 0, "be >= 0 (0: all CPUs)")


def nonnegative_float(text: str) -> float:
    """A finite number >= 0 (a penalty factor)."""
    value = number(text)
    return require(value, value >= 0, "be >= 0")


def positive_float(text: str) -> float:
    """A finite number > 0 (a time in seconds)."""
    value = number(text)
    return require(value, value > 0, "be > 0")


def probability(text: str) -> float:
    """A number strictly between 0 and 1 (a significance level)."""
    value = number(text)
    return require(value, 0 < value < 1, "lie strictly between 0 and 1")


def share(text: str) -> float:
    """A number in [0, 1] (a share of a displacement)."""
    value = number(text)
    return require(value, 0 <= value <= 1, "lie between 0 and 1")


def add_mujoco_argument(command) -> None:
    """--mujoco NAME: named MuJoCo settings (mjshift.physics.MUJOCO_PRESETS) into ``args.mujoco``; --lattice NAME,
    its deprecated name, is accepted too and not shown in the help."""
    from mjshift.physics import MUJOCO_PRESETS

    command.add_argument("--mujoco", choices=sorted(MUJOCO_PRESETS), help=MUJOCO_HELP)
    command.add_argument("--lattice", dest="mujoco", choices=sorted(MUJOCO_PRESETS), help=argparse.SUPPRESS)


def add_run_arguments(command) -> None:
    """Where and how evaluations run: threads, backend, Dask scheduler and chunks, progress bars."""
    command.add_argument("--nthread", type=threads, default=0, metavar="N",
                         help="simulation threads per batch; 0 uses every CPU")
    command.add_argument("--backend", default="local", choices=["local", "dask"],
                         help="where evaluations run: in this process, or on a Dask cluster")
    command.add_argument("--scheduler", metavar="ADDRESS",
                         help="with --backend dask: the scheduler's address, e.g. tcp://host:8786 (default: a local "
                              "Dask cluster)")
    command.add_argument("--connect-timeout", type=positive_float, default=CONNECT_TIMEOUT, metavar="SECONDS",
                         help="with --scheduler: how long to wait for the scheduler to answer")
    command.add_argument("--chunk-size", type=positive_int, metavar="N",
                         help="with --backend dask: phenotypes per task (default: spread evenly over the workers)")
    command.add_argument("--no-progress", action="store_true", help="no progress bars")


def check_run_arguments(args) -> None:
    """Refuses Dask options without --backend dask (they would be ignored silently), and a campaign directory
    (``campaign DIRECTORY``, ``demo --out``) that is empty text or inside another campaign
    (mjshift.records.layout.campaign_directory), before the command prints anything.

    Raises:
      UsageError: for --scheduler or --chunk-size with the local backend.
      ConfigurationError: for the directory.
    """
    from mjshift.records.layout import campaign_directory

    for name in ("directory", "out"):
        if getattr(args, name, None) is not None:
            campaign_directory(getattr(args, name))
    if args.backend != "dask":
        given = [name for name, value in (("--scheduler", args.scheduler), ("--chunk-size", args.chunk_size))
                 if value is not None]
        if given:
            both = len(given) > 1
            raise UsageError(f"{' and '.join(given)} only appl{'y' if both else 'ies'} with --backend dask "
                             f"(evaluations run here otherwise); add --backend dask, or leave "
                             f"{'them' if both else 'it'} out")

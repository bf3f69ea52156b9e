"""Recovery from released predamage champions: a campaign that skips pretraining and starts from given files.

    files = pretrained_files(["experiments/results/study/pretrained"])      # champion files or campaign folders
    chosen = with_pretrained(preset("demo"), files)                         # n_pretrain and digests set
    run_campaign("runs/from_study", chosen, pretrained=files)

A campaign made so records, in ``CampaignPreset.pretrained``, the sha256 digest of each champion file's bytes
(in pretraining-run order), so campaign.json names exactly which robots it recovered from. The runner copies the
files, byte for byte, to ``pretrain/run_<k>/champion.npz`` of the campaign directory, where every later step
(recovery, the report, transfer, resume) finds them like champions it evolved itself; a resumed campaign needs
the files no longer. A champion is accepted only if it is the intact quadruped at 1 cm, evolved with exactly the
campaign's pretraining physics and confirmation, since its fitness is the denominator of every relative
performance and its controller is what shape recovery keeps.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from mjshift.campaign.presets import CampaignPreset
from mjshift.errors import MjshiftError
from mjshift.records.champion import CHAMPION_NAME, Champion, ChampionError, load_champion
from mjshift.records.compat import RECORDED_DEFAULT_ENGINE
from mjshift.records.layout import RunKey
from mjshift.units import CM
from mjshift.structure import QUADRUPED

RELEASED = Path(__file__).resolve().parents[1] / "data" / "pretrained"
"""The predamage champions released with the package (their README.md says where each came from): what
``mjshift demo`` recovers from."""
MAX_PRETRAINED = 64
"""Pretrained champions one campaign may start from (each is a pretraining run of the design)."""
MAX_FILE_BYTES = 16 * 2**20
"""Largest pretrained champion file read, bytes (a champion of the 6 x 6 x 5 grid is a few kB)."""


class PretrainedError(MjshiftError, ValueError):
    """A pretrained champion that a campaign cannot start from; the message is one line naming the file."""


def digest(data: bytes) -> str:
    """The sha256 hex digest of a champion file's bytes, as ``CampaignPreset.pretrained`` records it."""
    return hashlib.sha256(data).hexdigest()


def pretrained_files(paths: Sequence[str | Path]) -> list[Path]:
    """The champion files named by ``paths``, in order: a file as it is; a campaign directory as its
    ``pretrain/run_<k>/champion.npz`` files (k ascending); a folder of champion files as its ``*.npz`` (sorted).

    Raises:
      PretrainedError: for a path that does not exist, a folder with no champion in it, or too many files.
    """
    files: list[Path] = []
    for given in paths:
        path = Path(given)
        if path.is_file():
            files.append(path)
        elif path.is_dir():
            runs = sorted(path.glob(f"pretrain/run_*/{CHAMPION_NAME}"), key=lambda p: RunKey.parse(
                p.parent.relative_to(path).as_posix()).controller)
            found = runs or sorted(path.glob("*.npz"))
            if not found:
                raise PretrainedError(f"{path} holds no pretrained champion (neither pretrain/run_<k>/{CHAMPION_NAME} "
                                      "of a campaign nor *.npz champion files)")
            files += found
        else:
            raise PretrainedError(f"pretrained champion {path} does not exist")
    if not files:
        raise PretrainedError("no pretrained champion given")
    if len(files) > MAX_PRETRAINED:
        raise PretrainedError(f"{len(files)} pretrained champions given; a campaign starts from at most "
                              f"{MAX_PRETRAINED}")
    return files


def released_champions() -> list[Path]:
    """The champion files released with the package (RELEASED/*.npz, sorted).

    Raises:
      PretrainedError: if the package holds none (an installation without its data files).
    """
    files = sorted(RELEASED.glob("*.npz"))
    if not files:
        raise PretrainedError(f"this installation has no released champions in {RELEASED}; reinstall mjshift, or "
                              "train one here (mjshift demo --train)")
    return files


def with_pretrained(preset: CampaignPreset, files: Sequence[Path]) -> CampaignPreset:
    """``preset`` recovering from ``files`` (one pretraining run each): n_pretrain and pretrained set, the files
    checked against it (``check_pretrained``).

    Raises:
      PretrainedError: for an unreadable file or a champion the campaign cannot start from.
      ConfigurationError: if the preset's controllers do not fit that many pretraining runs.
    """
    digests = tuple(digest(_read(path)) for path in files)
    chosen = replace(preset, n_pretrain=len(files), pretrained=digests)
    for path in files:
        check_pretrained(chosen, path)
    return chosen


def check_pretrained(preset: CampaignPreset, path: Path) -> Champion:
    """The champion in ``path``, if a campaign of ``preset`` can start recovery from it.

    Raises:
      PretrainedError: if it is unreadable, not the intact quadruped at 1 cm, or evolved with other pretraining
        physics, another engine or another confirmation than the preset's (the message names the first
        difference).
    """
    try:
        champion = load_champion(path)
    except ChampionError as error:
        raise PretrainedError(f"pretrained champion: {error}") from None
    body = preset.body
    if champion.occupied.shape != body.shape or not np.array_equal(champion.occupied, body.occupied):
        intact = "the intact quadruped" if body == QUADRUPED else f"the campaign's intact body {body.name!r}"
        raise PretrainedError(f"{path} is a champion of another body ({int(champion.occupied.sum())} voxels, scenario "
                              f"{champion.metadata.get('scenario')!r}); recovery starts from {intact}")
    sizes = champion.rest_size[champion.occupied]
    if not np.all(sizes == CM):
        what = "quadruped" if body == QUADRUPED else f"{body.name!r}"
        raise PretrainedError(f"{path} is not a 1 cm {what} (rest sizes {sizes.min():.4g}-{sizes.max():.4g} m); "
                              "recovery starts from a pretraining champion")
    if not champion.exact_physics:
        raise PretrainedError(f"{path} records no exact physics (a file of mjshift 0.1); it cannot be checked "
                              "against the campaign's")
    wanted = preset.physics("pretrain")
    if champion.physics != wanted:
        field = _first_difference(champion.physics, wanted)
        raise PretrainedError(f"{path} evolved with other physics than this campaign's pretraining ({field}); use "
                              "the preset, --mujoco and --set it was made with")
    engine = champion.metadata.get("engine", RECORDED_DEFAULT_ENGINE)
    if engine != preset.engine:
        raise PretrainedError(f"{path} evolved in the engine {engine!r}; this campaign runs {preset.engine!r}")
    # transfer_hold is not compared: widening changes which robots are confirmed, not what a confirmed fitness means
    confirmation = (champion.metadata.get("transfer_aware", 0), champion.metadata.get("transfer_penalty", 0.0))
    if confirmation != (preset.transfer_aware, preset.transfer_penalty):
        raise PretrainedError(f"{path} evolved with --transfer-aware {confirmation[0]} --transfer-penalty "
                              f"{confirmation[1]:g}, this campaign with {preset.transfer_aware} and "
                              f"{preset.transfer_penalty:g}: its fitness would mean another thing; give those")
    return champion


def pretrained_to_install(directory: Path, preset: CampaignPreset, files: Sequence[Path]) -> dict[int, bytes]:
    """The bytes of each released champion of ``preset.pretrained`` that ``directory`` lacks, by pretraining run,
    taken from ``files`` (each goes to the run whose recorded digest its bytes match). Writes nothing.

    Raises:
      PretrainedError: if a pretraining run has no champion and no given file matches its digest, a given file
        matches none of them, or a champion in the directory is not the one recorded.
    """
    directory = Path(directory)
    contents = {}
    for path in files:
        data = _read(path)
        contents.setdefault(digest(data), (path, data))
    unknown = sorted(set(contents) - set(preset.pretrained))
    if unknown:
        raise PretrainedError(f"{contents[unknown[0]][0]} is not one of the pretrained champions this campaign "
                              "recorded (its campaign.json names their sha256 digests)")
    wanted = {}
    for k, expected in enumerate(preset.pretrained):
        target = directory / RunKey.pretrain(k).path / CHAMPION_NAME
        if target.exists():
            if digest(_read(target)) != expected:
                raise PretrainedError(f"{target} is not the pretrained champion this campaign recorded (sha256 "
                                      f"{expected[:12]}...); move it away and give --pretrained again")
        elif expected in contents:
            wanted[k] = contents[expected][1]
        else:
            raise PretrainedError(f"{target} is missing: this campaign recovers from released champions; give them "
                                  "with --pretrained (the files its campaign.json names by sha256)")
    return wanted


def install_pretrained(directory: Path, preset: CampaignPreset, contents: dict[int, bytes]) -> None:
    """Writes each champion of ``contents`` (``pretrained_to_install``) to its pretraining run in ``directory``,
    atomically, and checks the copy there."""
    from mjshift.records.atomic import atomic_write

    for k, data in contents.items():
        target = Path(directory) / RunKey.pretrain(k).path / CHAMPION_NAME
        target.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(target, data)
        check_pretrained(preset, target)


def _read(path: Path) -> bytes:
    """The bytes of a pretrained champion file (records.atomic.read_file: a regular file of at most
    MAX_FILE_BYTES).

    Raises:
      PretrainedError: for a special file, a file too large, or one that cannot be read.
    """
    from mjshift.records.atomic import FileRefused, read_file

    try:
        return read_file(Path(path), MAX_FILE_BYTES)
    except FileRefused as error:
        raise PretrainedError(f"pretrained champion: {error}") from None
    except OSError as error:
        raise PretrainedError(f"cannot read pretrained champion {path}: {error.strerror or error}") from None


def _first_difference(have, want) -> str:
    """The first field in which two physics differ, "KEY HAVE there, WANT here", found by the runner's comparison
    of configurations (mjshift.campaign.runner.differences)."""
    import dataclasses

    from mjshift.campaign.runner import differences  # here: the runner imports this module

    key, there, here = differences(dataclasses.asdict(have), dataclasses.asdict(want))[0]
    return f"{key} {there!r} there, {here!r} here"

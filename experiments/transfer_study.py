"""How well MuJoCo lattice variants agree with the reference beam model, on evolved and on random robots.

    python experiments/transfer_study.py --champions runs/demo runs/fit1 --variants default soft_floor
    python experiments/transfer_study.py --champions runs/heldout --seed 1 --variants default   # held-out check
    python experiments/transfer_study.py --variants voxelyze_floor:diagonal_stiffness=0.75,body_diagonals=true

For each named MuJoCo lattice (mjshift.physics.MUJOCO_PRESETS) it re-simulates, in MuJoCo:

* every champion of the given campaign directories, with its run's recorded physics but the variant's lattice:
  transfer = reference cm / MuJoCo cm (median, minimum, how many >= 0.8 and < 0.5);
* random sets of N robots drawn with --seed: CPPN controllers on the quadruped and on two damaged bodies
  (half_body, two_adjacent_legs), and CPPN rest sizes on the legless body with phi = x / 6: Spearman rank
  correlation and median MuJoCo / reference ratio (targets: >= 0.8 and within [0.8, 1.25]);
* the legless slab with its top layer at 2 cm and phi = x / 6 (target: within 2x of the reference).

The reference never depends on the lattice, so its outcomes are cached (--cache) by robot and physics. Champions
evolved on a lattice are that lattice's fitting set: report a variant only on champions and random seeds it was
not tuned on.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from scipy import stats

from mjshift.records.champion import load_champion
from mjshift.crosscheck import random_controllers, random_shapes
from mjshift.errors import ConfigurationError
from mjshift.physics import MUJOCO_PRESETS, PRETRAIN, Physics, SHAPE_RECOVERY
from mjshift.records.compat import physics_from_dict
from mjshift.settings import mujoco_variant
from mjshift.robot import Robot
from mjshift.simulate import beam, mujoco
from mjshift.structure import QUADRUPED, damage

RESULTS = Path(__file__).resolve().parent / "results"


def champions(directories: list[Path]) -> list[tuple[str, Robot, Physics]]:
    """(label, robot, recorded physics) of every champion of the campaigns."""
    found = []
    for directory in directories:
        record = json.loads((directory / "campaign.json").read_text())
        kinds = record["configuration"]["physics"]
        for run in record["design"]["runs"]:
            path = directory / run / "champion.npz"
            if not path.exists():
                continue
            kind = "pretrain" if run.startswith("pretrain") else "big" if run.startswith("size_effect") else \
                run.split("/")[2]
            found.append((f"{directory.name}/{run}", load_champion(path).robot(), physics_from_dict(kinds[kind])))
    return found


def random_sets(n: int, seed: int) -> dict[str, list[tuple[str, Robot, Physics]]]:
    rng = np.random.default_rng(seed)
    legless = damage("all_legs")
    sets = {"controllers quadruped": [(r.label, r, PRETRAIN) for r in random_controllers(QUADRUPED, n, rng)]}
    for body in ("half_body", "two_adjacent_legs"):
        sets[f"controllers {body}"] = [(r.label, r, PRETRAIN) for r in random_controllers(damage(body), n, rng)]
    sets["shapes all_legs"] = [(r.label, r, SHAPE_RECOVERY)
                               for r in random_shapes(legless, n, rng, phase=legless.coords[:, 0] / 6)]
    return sets


def slab() -> tuple[str, Robot, Physics]:
    legless = damage("all_legs")
    top = legless.coords[:, 2] == legless.coords[:, 2].max()
    return ("slab, top layer 2 cm", Robot(legless, np.where(top, 0.02, 0.01), legless.coords[:, 0] / 6), PRETRAIN)


def _key(robot: Robot, physics: Physics) -> str:
    text = repr((robot.key, repr(replace(physics, mujoco=None))))
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def reference(items, cache: Path) -> list[float]:
    """Beam-model displacements (cm; nan if diverged) of (label, robot, physics) items, through the cache."""
    stored = json.loads(cache.read_text()) if cache.exists() else {}
    keys = [_key(robot, physics) for _, robot, physics in items]
    missing: dict[Physics, list[int]] = {}
    for index, key in enumerate(keys):
        if key not in stored:
            missing.setdefault(items[index][2], []).append(index)
    for physics, indices in missing.items():
        start = time.perf_counter()
        outcomes = beam.evaluate([items[i][1] for i in indices], physics)
        for i, outcome in zip(indices, outcomes):
            stored[keys[i]] = math.nan if outcome.diverged else outcome.displacement
        print(f"  reference: {len(indices)} robots in {time.perf_counter() - start:.0f} s", flush=True)
        cache.parent.mkdir(parents=True, exist_ok=True)
        cache.write_text(json.dumps(stored))
    return [stored[key] for key in keys]


def in_mujoco(items, lattice) -> list[float]:
    """MuJoCo displacements (cm; nan if diverged) with each item's physics and the given lattice (None: its own)."""
    groups: dict[Physics, list[int]] = {}
    for index, (_, _, physics) in enumerate(items):
        groups.setdefault(physics if lattice is None else replace(physics, mujoco=lattice), []).append(index)
    result = [math.nan] * len(items)
    for physics, indices in groups.items():
        for i, outcome in zip(indices, mujoco.evaluate([items[i][1] for i in indices], physics)):
            result[i] = math.nan if outcome.diverged else outcome.displacement
    return result


def agreement(ours: list[float], ref: list[float]) -> str:
    ours, ref = np.array(ours), np.array(ref)
    ok = np.isfinite(ours) & np.isfinite(ref) & (ref > 0)
    rho = stats.spearmanr(ours[ok], ref[ok]).statistic if ok.sum() >= 3 else math.nan
    return f"rho {rho:5.2f} ratio {np.median(ours[ok] / ref[ok]):5.2f} ({(~ok).sum()} failed)"


def transfer(ours: list[float], ref: list[float]) -> str:
    ratio = np.array(ref) / np.array(ours)
    ratio = ratio[np.isfinite(ratio)]
    if len(ratio) == 0:
        return "no champions"
    return (f"{len(ratio)} champions: median {np.median(ratio):.2f}, min {ratio.min():.3f}, "
            f">= 0.8: {(ratio >= 0.8).sum()}, < 0.5: {(ratio < 0.5).sum()}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--champions", nargs="*", type=Path, default=[])
    parser.add_argument("--variants", nargs="+", default=["default"],
                        help=f"NAME[:field=value,...], NAME one of {', '.join(MUJOCO_PRESETS)}")
    parser.add_argument("--robots", type=int, default=30)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--sets", nargs="*", default=None, help="random sets to run (default: all)")
    parser.add_argument("--cache", type=Path, default=RESULTS / "transfer_reference_cache.json")
    args = parser.parse_args()
    try:
        lattices = {variant: mujoco_variant(variant) for variant in args.variants}
    except ConfigurationError as error:
        parser.error(str(error))

    sets = {"champions": champions(args.champions)} if args.champions else {}
    sets.update({name: items for name, items in random_sets(args.robots, args.seed).items()
                 if args.sets is None or name in args.sets})
    sets["slab"] = [slab()]
    refs = {name: reference(items, args.cache) for name, items in sets.items()}
    for variant, lattice in lattices.items():
        start = time.perf_counter()
        print(f"{variant}:", flush=True)
        for name, items in sets.items():
            ours = in_mujoco(items, lattice)
            if name == "champions":
                line = transfer(ours, refs[name])
            elif name == "slab":
                line = f"MuJoCo {ours[0]:.3f} cm, reference {refs[name][0]:.3f} cm, ratio {ours[0] / refs[name][0]:.2f}"
            else:
                line = agreement(ours, refs[name])
            print(f"  {name:>24}: {line}", flush=True)
        print(f"  ({time.perf_counter() - start:.0f} s)", flush=True)


if __name__ == "__main__":
    main()

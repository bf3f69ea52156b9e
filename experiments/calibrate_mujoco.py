"""Calibrates the MuJoCo lattice against the reference beam model (Voxelyze's algorithm).

Two test sets, as in the tracker's calibration issue:
  controllers: the quadruped driven by N random phase CPPNs, pretraining physics (DtFrac 0.9);
  shapes:      the legless body (all_legs) with N random rest-size CPPNs and the travelling wave phi = x/6,
               shape-recovery physics (DtFrac 0.3, MinTempFact 0.25).
The beam model's displacements are computed once and cached (--cache); then every MuJoCo setting given on the
command line is evaluated on both sets, and the Spearman rank correlation and median transfer (beam / MuJoCo
displacement) printed.
Targets: Spearman >= 0.8 and median transfer in [0.8, 1.25] on both.

  python experiments/calibrate_mujoco.py                                  # the current defaults
  python experiments/calibrate_mujoco.py --grid diagonal_stiffness=0.5,1,2 friction=0.5,1
"""

import argparse
from dataclasses import replace
import itertools
import json
from pathlib import Path
import time

import numpy as np

from mjshift.crosscheck import crosscheck, random_controllers, random_shapes
from mjshift.errors import ConfigurationError
from mjshift.physics import PRETRAIN, Physics, SHAPE_RECOVERY, with_setting
from mjshift.simulate import beam
from mjshift.simulate.outcome import Outcome
from mjshift.structure import QUADRUPED, damage

RESULTS = Path(__file__).resolve().parent / "results"


def test_sets(n: int, seed: int) -> dict[str, tuple[list, Physics]]:
    rng = np.random.default_rng(seed)
    legless = damage("all_legs")
    return {
        "controllers": (random_controllers(QUADRUPED, n, rng), PRETRAIN),
        "shapes": (random_shapes(legless, n, rng, phase=legless.coords[:, 0] / 6), SHAPE_RECOVERY),
    }


def beam_settings(physics: Physics) -> str:
    """What the beam model's result depends on: everything but the MuJoCo mapping."""
    return repr(replace(physics, mujoco=None))


def beam_reference(sets, cache: Path) -> dict[str, list[Outcome]]:
    """The beam model's outcomes per set, from the cache when its robots match, else simulated and cached."""
    stored = json.loads(cache.read_text()) if cache.exists() else {}
    result = {}
    for name, (robots, physics) in sets.items():
        keys = [r.key for r in robots]
        entry = stored.get(name)
        if entry is None or entry["keys"] != keys or entry["physics"] != beam_settings(physics):
            start = time.perf_counter()
            outcomes = beam.evaluate(robots, physics)
            print(f"beam model, {name}: {len(robots)} robots in {time.perf_counter() - start:.0f} s", flush=True)
            entry = {"keys": keys, "physics": beam_settings(physics),
                     "outcomes": [[o.displacement, list(o.com_start), list(o.com_end), o.diverged, o.reason]
                                  for o in outcomes]}
            stored[name] = entry
            cache.parent.mkdir(parents=True, exist_ok=True)
            cache.write_text(json.dumps(stored))
        result[name] = [Outcome(d, tuple(s), tuple(e), dv, why) for d, s, e, dv, why in entry["outcomes"]]
    return result


def parse_grid(items: list[str]) -> list[dict]:
    """["a=1,2", "b=x"] -> [{a: "1", b: "x"}, {a: "2", b: "x"}]: MujocoPhysics fields and values as typed."""
    axes = []
    for item in items:
        name, _, values = item.partition("=")
        axes.append([(name, v) for v in values.split(",")])
    return [dict(combo) for combo in itertools.product(*axes)] if axes else [{}]


def tuned(physics: Physics, setting: dict) -> Physics:
    """physics with the MujocoPhysics fields of one grid point replaced (values read by with_setting)."""
    for name, value in setting.items():
        physics = with_setting(physics, f"mujoco.{name}", value)
    return physics


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", type=int, default=30)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--grid", nargs="*", default=[], help="MujocoPhysics field=value,value,... to try")
    parser.add_argument("--cache", type=Path, default=RESULTS / "calibration_beam_reference.json")
    parser.add_argument("--sets", nargs="+", default=["controllers", "shapes"])
    args = parser.parse_args()

    grid = parse_grid(args.grid)
    try:
        for setting in grid:
            tuned(PRETRAIN, setting)
    except ConfigurationError as error:
        parser.error(str(error))
    sets = {k: v for k, v in test_sets(args.robots, args.seed).items() if k in args.sets}
    reference = beam_reference(sets, args.cache)
    print("rho: Spearman; (n): robots diverged in either engine; transfer: median beam / MuJoCo displacement")
    print(f"{'setting':50s} " + " ".join(f"{name + ' rho (n)':>21} {'transfer':>8}" for name in sets) + f" {'wall':>5}")
    for setting in grid:
        start = time.perf_counter()
        cells = []
        for name, (robots, physics) in sets.items():
            check = crosscheck(robots, tuned(physics, setting), beam_outcomes=reference[name])
            failed = len(check.rows) - len(check.valid)
            cells.append(f"{check.spearman:12.3f} ({failed:2d}) {check.median_transfer:8.2f}")
        label = ", ".join(f"{k}={v}" for k, v in setting.items()) or "defaults"
        print(f"{label:50s} " + " ".join(cells) + f" {time.perf_counter() - start:5.0f}", flush=True)


if __name__ == "__main__":
    main()

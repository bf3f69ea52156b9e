"""Largest stable MuJoCo timestep for the voxel lattice, by spring damping ratio.

For each (damping ratio, timestep) it simulates the quadruped with random rest sizes (i.i.d. uniform in
[0.25, 2] cm, the hardest case: neighbouring voxels of very different sizes) and random phases, and with
uniform 1 cm voxels and random phases, and prints how many diverged and the median displacement.

  python experiments/stability_scan.py --robots 8 --ratios 0.5 0.3 --timesteps 4e-4 4.53e-4 5e-4 6e-4
  python experiments/stability_scan.py --lattice soft_floor --ratios 0 --timesteps 5e-4 5.5e-4 6e-4
"""

import argparse
from dataclasses import replace
import time

import numpy as np

from mjshift.errors import ConfigurationError
from mjshift.physics import MUJOCO_PRESETS, PRETRAIN
from mjshift.settings import mujoco_variant
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE, Robot
from mjshift.simulate.mujoco import evaluate
from mjshift.structure import QUADRUPED


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", type=int, default=8)
    parser.add_argument("--ratios", type=float, nargs="+", default=[0.5, 0.3])
    parser.add_argument("--timesteps", type=float, nargs="+", default=[4e-4, 4.53e-4, 5e-4, 6e-4])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--nthread", type=int, default=0)
    parser.add_argument("--lattice", default="default", metavar="NAME[:FIELD=VALUE,...]",
                        help=f"the MuJoCo settings scanned: NAME one of {', '.join(MUJOCO_PRESETS)} "
                             "(mjshift.settings.mujoco_variant)")
    parser.add_argument("--bracing", default=PRETRAIN.mujoco.bracing, choices=["both", "alternate"])
    parser.add_argument("--diagonal-stiffness", type=float, default=PRETRAIN.mujoco.diagonal_stiffness)
    args = parser.parse_args()
    try:
        base = replace(PRETRAIN, mujoco=mujoco_variant(args.lattice))
    except ConfigurationError as error:
        parser.error(str(error))

    rng = np.random.default_rng(args.seed)
    n = QUADRUPED.n_voxels
    bodies = {
        "random b": [Robot(QUADRUPED, rng.uniform(MIN_REST_SIZE, MAX_REST_SIZE, n), rng.uniform(-1, 1, n))
                     for _ in range(args.robots)],
        "b = 1 cm": [Robot(QUADRUPED, phase=rng.uniform(-1, 1, n)) for _ in range(args.robots)],
        "b = 0.25 cm": [Robot(QUADRUPED, np.full(n, MIN_REST_SIZE), rng.uniform(-1, 1, n)) for _ in range(args.robots)],
    }
    print(f"lattice {args.lattice}, bracing {args.bracing}, diagonal stiffness {args.diagonal_stiffness} x E L")
    print(f"{'zeta':>5} {'dt (s)':>9} {'body':>11} {'diverged':>9} {'median disp (cm)':>17} {'max (cm)':>9} "
          f"{'wall (s)':>9}")
    for ratio in args.ratios:
        for dt in args.timesteps:
            physics = replace(base, mujoco=replace(
                base.mujoco, timestep=dt, spring_damping_ratio=ratio, bracing=args.bracing,
                diagonal_stiffness=args.diagonal_stiffness))
            for label, robots in bodies.items():
                start = time.perf_counter()
                outcomes = evaluate(robots, physics, nthread=args.nthread)
                wall = time.perf_counter() - start
                diverged = sum(o.diverged for o in outcomes)
                ok = [o.displacement for o in outcomes if not o.diverged]
                median, largest = (np.median(ok), np.max(ok)) if ok else (float("nan"), float("nan"))
                print(f"{ratio:5.2f} {dt:9.2e} {label:>11} {diverged:5d}/{len(robots):<3d} {median:17.3f} "
                      f"{largest:9.2f} {wall:9.1f}", flush=True)


if __name__ == "__main__":
    main()

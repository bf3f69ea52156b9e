"""Measures the MuJoCo evaluation cost that the campaign presets are sized from.

Evaluates batches of random robots (random phases and rest sizes) of the intact quadruped and of three damaged
bodies, for the paper's 4.4 s, with the given threads, and prints the wall time per evaluation and per
voxel-step. The campaign's cost estimates use one number, wall seconds per voxel-step at 2 threads
(mjshift.campaign.design.SECONDS_PER_VOXEL_STEP), measured over a whole `mjshift demo` campaign; this script
measures bare batches, to see how far the machine's load moves it (5.2e-7 s idle, 6.5e-7 s under moderate load).

  python experiments/time_evaluation.py                  # batches of 10, 2 threads (about 20 s)
  python experiments/time_evaluation.py --robots 20 --nthread 1
"""

import argparse
import time

import numpy as np

from mjshift.fitness import steps_after
from mjshift.physics import SHAPE_RECOVERY
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE, Robot
from mjshift.simulate.mujoco import compiled, evaluate
from mjshift.structure import QUADRUPED, damage


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", type=int, default=10, help="robots per batch")
    parser.add_argument("--nthread", type=int, default=2)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    physics = SHAPE_RECOVERY
    total_seconds, total_voxel_steps = 0.0, 0
    print(f"{'body':>20} {'voxels':>6} {'s per evaluation':>17} {'s per voxel-step':>17}")
    for structure in (QUADRUPED, damage("all_legs"), damage("half_body"), damage("three_quarter_body")):
        robots = [Robot(structure, rest_size=rng.uniform(MIN_REST_SIZE, MAX_REST_SIZE, structure.n_voxels),
                        phase=rng.uniform(-1, 1, structure.n_voxels)) for _ in range(args.robots)]
        evaluate(robots[:1], physics, nthread=args.nthread)  # compile outside the timing
        start = time.perf_counter()
        evaluate(robots, physics, nthread=args.nthread)
        seconds = time.perf_counter() - start
        steps = steps_after(physics.duration, compiled(structure, physics)[0].opt.timestep)
        voxel_steps = args.robots * structure.n_voxels * steps
        total_seconds += seconds
        total_voxel_steps += voxel_steps
        print(f"{structure.name:>20} {structure.n_voxels:6d} {seconds / args.robots:17.3f} "
              f"{seconds / voxel_steps:17.3e}")
    print(f"overall: {total_seconds / total_voxel_steps:.3e} wall s per voxel-step with {args.nthread} threads")


if __name__ == "__main__":
    main()

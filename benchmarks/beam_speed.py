"""Speed of the reference beam model: evaluations per minute and microseconds per voxel-step.

Evaluates a generation-sized batch of 50 random-phase quadrupeds (DtFrac 0.9, the pretraining physics) for a
shortened run and extrapolates to the full 4.4 s (the cost per step does not depend on time). The original
Voxelyze binary needs about 5 s of one core per 4.4 s quadruped evaluation (12 per minute).

    OMP_NUM_THREADS=1 python benchmarks/beam_speed.py [--duration 1.0] [--robots 50] [--batch-size 50]
"""

import argparse
import time
from dataclasses import replace

import numpy as np

from mjshift.fitness import steps_after
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate.beam import evaluate
from mjshift.structure import QUADRUPED


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=1.0, help="simulated seconds per robot (>= 0.5)")
    parser.add_argument("--robots", type=int, default=50)
    parser.add_argument("--batch-size", type=int, default=50, help="robots simulated together")
    args = parser.parse_args()

    rng = np.random.default_rng(0)
    robots = [Robot(QUADRUPED, phase=rng.uniform(-1.0, 1.0, QUADRUPED.n_voxels)) for _ in range(args.robots)]
    physics = replace(PRETRAIN, duration=args.duration)
    steps = steps_after(physics.duration, physics.beam_timestep)
    full_steps = steps_after(PRETRAIN.duration, PRETRAIN.beam_timestep)

    start = time.perf_counter()
    outcomes = evaluate(robots, physics, batch_size=args.batch_size)
    seconds = time.perf_counter() - start

    per_eval = seconds / args.robots * full_steps / steps
    voxel_steps = args.robots * QUADRUPED.n_voxels * steps
    print(
        f"{args.robots} quadrupeds, batches of {args.batch_size}, {steps} steps of {physics.beam_timestep:.4g} s "
        f"({args.duration} s simulated) in {seconds:.1f} s wall"
    )
    print(f"  {1e6 * seconds / voxel_steps:.3f} us per voxel-step")
    print(f"  {per_eval:.2f} s per full {PRETRAIN.duration} s evaluation ({full_steps} steps, extrapolated)")
    print(f"  {60.0 / per_eval:.1f} evaluations per minute (Voxelyze: about 12 per core)")
    print(f"  diverged: {sum(o.diverged for o in outcomes)} of {args.robots}")


if __name__ == "__main__":
    main()

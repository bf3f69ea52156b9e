"""Evaluation speed and memory of the MuJoCo engine.

Simulates two batches of quadrupeds for the paper's 4.4 s, with 1 and with 2 threads, alternating the settings
over the repeats so that all see the same machine load, and prints medians: evaluations per minute (total and per
thread), microseconds per voxel-step, and the ratio to the original simulator (about 5 s of one core per
quadruped evaluation, i.e. 12 per minute per core).
  controllers: random controllers (i.i.d. uniform phases) on 1 cm voxels, as in predamage training and control
               recovery; robots of one shape share the 0.4 s before the drive starts.
  shapes:      random rest-size CPPNs (0.25-2 cm) with the travelling wave phi = x/6, as in shape recovery;
               every robot is simulated from t = 0.
Then it measures the peak resident memory of a batch of 101 robots in a fresh process.

  python benchmarks/eval_speed.py                   # 50 robots, 1 and 2 threads, 3 repeats
  python benchmarks/eval_speed.py --robots 10 --repeats 1 --duration 1.4
  python benchmarks/eval_speed.py --lattices default voxelyze_floor   # named lattices side by side, interleaved
"""

import argparse
from dataclasses import replace
import os
import statistics
import subprocess
import sys
import time

import numpy as np

from mjshift.crosscheck import random_shapes
from mjshift.fitness import steps_after
from mjshift.physics import LATTICES, PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate.mujoco import compiled, evaluate
from mjshift.structure import QUADRUPED

ORIGINAL_EVALS_PER_MINUTE_PER_CORE = 60 / 5.0


def random_robots(n: int, seed: int) -> list[Robot]:
    rng = np.random.default_rng(seed)
    return [Robot(QUADRUPED, phase=rng.uniform(-1, 1, QUADRUPED.n_voxels)) for _ in range(n)]


def workloads(n: int, seed: int) -> dict[str, list[Robot]]:
    """The two batches of the module docstring."""
    shapes = random_shapes(QUADRUPED, n, np.random.default_rng(seed), phase=QUADRUPED.coords[:, 0] / 6)
    return {"controllers": random_robots(n, seed), "shapes": shapes}


def peak_memory_mb(n: int, duration: float) -> float:
    """Peak RSS, MB, of a fresh process that evaluates n robots."""
    code = (
        "import resource, sys; sys.argv=['']\n"
        "from dataclasses import replace\n"
        "from benchmarks.eval_speed import random_robots\n"
        "from mjshift.physics import PRETRAIN\n"
        "from mjshift.simulate.mujoco import evaluate\n"
        f"evaluate(random_robots({n}, 1), replace(PRETRAIN, duration={duration}), nthread=2)\n"
        "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n"
    )
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=root)
    return int(out.stdout.split()[-1]) / 1024


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", type=int, default=50)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--duration", type=float, default=PRETRAIN.duration, help="simulated s per robot")
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--memory-robots", type=int, default=101)
    parser.add_argument("--lattices", nargs="+", default=["default"], choices=sorted(LATTICES),
                        help="named MuJoCo lattices (mjshift.physics.LATTICES), timed side by side")
    args = parser.parse_args()

    base = replace(PRETRAIN, duration=args.duration)
    variants = {name: replace(base, mujoco=LATTICES[name]) for name in args.lattices}
    batches = workloads(args.robots, seed=0)
    for physics in variants.values():
        compiled(QUADRUPED, physics)  # compile outside the timing
    steps = steps_after(args.duration, base.mujoco.timestep)
    print(f"machine: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f} at start")
    print(f"{args.robots} quadrupeds per batch x {args.duration} s = {steps} steps of {base.mujoco.timestep} s "
          f"each; {len(compiled(QUADRUPED, base)[1])} springs; bracing {base.mujoco.bracing}")
    walls = {(lattice, name, n): [] for lattice in variants for name in batches for n in args.threads}
    for _ in range(args.repeats):
        for lattice, name, n in walls:
            start = time.perf_counter()
            evaluate(batches[name], variants[lattice], nthread=n)
            walls[lattice, name, n].append(time.perf_counter() - start)
    print(f"{'lattice':>15} {'batch':>11} {'threads':>7} {'median wall (s)':>15} {'evals/min':>10} {'per thread':>10} "
          f"{'us/voxel-step':>13} {'x original/core':>15}")
    for (lattice, name, n), times in walls.items():
        wall = statistics.median(times)
        per_minute = args.robots / wall * 60 * args.duration / PRETRAIN.duration  # full 4.4 s evaluations
        per_voxel_step = wall * n / (args.robots * steps * QUADRUPED.n_voxels) * 1e6
        print(f"{lattice:>15} {name:>11} {n:7d} {wall:15.2f} {per_minute:10.1f} {per_minute / n:10.1f} "
              f"{per_voxel_step:13.3f} {per_minute / n / ORIGINAL_EVALS_PER_MINUTE_PER_CORE:15.2f}")
    for lattice in variants:
        if len(args.threads) > 1:
            a, b = args.threads[0], args.threads[-1]
            for name in batches:
                ratio = statistics.median(walls[lattice, name, a]) / statistics.median(walls[lattice, name, b])
                print(f"speed-up {b} vs {a} threads, {lattice}, {name}: {ratio:.2f}")
    first = args.lattices[0]
    for lattice in args.lattices[1:]:
        for name in batches:
            for n in args.threads:
                ratio = statistics.median(walls[first, name, n]) / statistics.median(walls[lattice, name, n])
                print(f"speed {lattice} / {first}, {name}, {n} thread(s): {ratio:.2f}")
    print(f"load average {os.getloadavg()[0]:.2f} at end")
    if args.memory_robots:
        mb = peak_memory_mb(args.memory_robots, duration=0.5)
        print(f"peak memory, batch of {args.memory_robots} (fresh process, 0.5 s): {mb:.0f} MB")


if __name__ == "__main__":
    main()

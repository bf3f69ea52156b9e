"""Evaluation speed and memory of the MuJoCo engine, side by side with the original simulator where it is at hand.

Simulates two batches of quadrupeds for the paper's 4.4 s with the pretraining physics, with 1 and with 2 threads:
  controllers: random controllers (i.i.d. uniform phases) on 1 cm voxels, as in predamage training and control
               recovery; robots of one shape share the 0.4 s before the drive starts.
  shapes:      random rest-size CPPNs (0.25-2 cm) with the travelling wave phi = x/6, as in shape recovery;
               every robot is simulated from t = 0.
Every repeat runs the original Voxelyze binary on the first --original-robots robots of each batch (one process
per robot, one core), then every lattice variant on every batch and thread count, so that all of them see the
same machine load. It prints medians: evaluations per minute (total and per thread), microseconds per voxel-step,
and the ratio to the original per core, measured in this run; without the binary it says so and divides by the
original's last measured figure (ORIGINAL_SECONDS_PER_EVALUATION). Then the peak resident memory of a batch of 101
robots in a fresh process.

  python benchmarks/eval_speed.py                              # 50 robots, 1 and 2 threads, 3 repeats
  python benchmarks/eval_speed.py --robots 10 --repeats 1 --duration 1.4
  python benchmarks/eval_speed.py --variants default soft_floor default:timestep=4e-4   # lattices side by side
  python benchmarks/eval_speed.py --original ../shared/voxelyze/voxelyze --original-robots 3
"""

import argparse
from dataclasses import replace
import os
from pathlib import Path
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from mjshift.crosscheck import random_shapes
from mjshift.errors import ConfigurationError
from mjshift.fitness import steps_after
from mjshift.physics import MUJOCO_PRESETS, PRETRAIN, Physics
from mjshift.settings import mujoco_variant
from mjshift.export.vxa import write_vxa
from mjshift.robot import Robot
from mjshift.simulate.mujoco import compiled, evaluate
from mjshift.structure import QUADRUPED

ORIGINAL_SECONDS_PER_EVALUATION = 3.8
"""One 4.4 s quadruped evaluation of the original binary at DtFrac 0.9 on one core, s (last measured on the project's
2-core machine, lightly loaded); used only when the binary is not at hand."""

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_ORIGINAL = ROOT.parent / "shared" / "voxelyze" / "voxelyze"


def random_robots(n: int, seed: int) -> list[Robot]:
    rng = np.random.default_rng(seed)
    return [Robot(QUADRUPED, phase=rng.uniform(-1, 1, QUADRUPED.n_voxels)) for _ in range(n)]


def workloads(n: int, seed: int) -> dict[str, list[Robot]]:
    """The two batches of the module docstring."""
    shapes = random_shapes(QUADRUPED, n, np.random.default_rng(seed), phase=QUADRUPED.coords[:, 0] / 6)
    return {"controllers": random_robots(n, seed), "shapes": shapes}


def original_seconds(binary: Path, robot: Robot, physics: Physics, timeout: float = 120.0) -> float:
    """Wall seconds of one evaluation by the original binary (one process, one core).

    Raises:
      RuntimeError: if it fails, or runs past ``timeout`` (it loops for ever once a bond diverges).
    """
    with tempfile.TemporaryDirectory() as scratch:
        Path(scratch, "fitnessFiles").mkdir()
        write_vxa(robot, physics, Path(scratch, "robot.vxa"), fitness_file="fitnessFiles/out.xml")
        start = time.perf_counter()
        try:
            done = subprocess.run([str(binary), "-f", "robot.vxa"], cwd=scratch, capture_output=True, timeout=timeout,
                                  env={**os.environ, "LC_ALL": "C"})
        except subprocess.TimeoutExpired:
            raise RuntimeError(f"the original binary ran past {timeout} s on robot {robot.key}") from None
        seconds = time.perf_counter() - start
        if not Path(scratch, "fitnessFiles", "out.xml").exists():  # it exits 1 after a normal run too
            raise RuntimeError(f"the original binary wrote no fitness file for robot {robot.key} "
                               f"(exit {done.returncode})")
    return seconds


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
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    return int(out.stdout.split()[-1]) / 1024


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", type=int, default=50)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--duration", type=float, default=PRETRAIN.duration, help="simulated s per robot")
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--memory-robots", type=int, default=101, help="0: skip the memory measurement")
    parser.add_argument("--variants", nargs="+", default=["default"], metavar="NAME[:FIELD=VALUE,...]",
                        help=f"MuJoCo presets timed side by side: NAME one of {', '.join(MUJOCO_PRESETS)}, with "
                             "fields replaced (mjshift.settings.mujoco_variant)")
    parser.add_argument("--original", type=Path, default=DEFAULT_ORIGINAL if DEFAULT_ORIGINAL.exists() else None,
                        help="the original Voxelyze binary (default: ../shared/voxelyze/voxelyze when present)")
    parser.add_argument("--original-robots", type=int, default=3, help="robots of each batch the original runs per "
                        "repeat (0: do not run it)")
    args = parser.parse_args()
    try:
        variants = {text: replace(PRETRAIN, duration=args.duration, mujoco=mujoco_variant(text))
                    for text in args.variants}
    except ConfigurationError as error:
        parser.error(str(error))
    original = args.original if args.original_robots > 0 else None
    if original is not None and not os.access(original, os.X_OK):
        parser.error(f"--original {original}: not an executable file")

    batches = workloads(args.robots, seed=0)
    for physics in variants.values():
        compiled(QUADRUPED, physics)  # compile outside the timing
    print(f"machine: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f} at start")
    for text, physics in variants.items():
        steps = steps_after(args.duration, physics.mujoco.timestep)
        print(f"{text}: {args.robots} quadrupeds per batch x {args.duration} s = {steps} steps of "
              f"{physics.mujoco.timestep} s; {len(compiled(QUADRUPED, physics)[1])} springs")
    walls = {(text, name, n): [] for text in variants for name in batches for n in args.threads}
    anchor = {name: [] for name in batches}  # original: s per full evaluation, one core
    full = replace(PRETRAIN, duration=PRETRAIN.duration)
    for _ in range(args.repeats):
        if original is not None:
            for name, robots in batches.items():
                for robot in robots[:args.original_robots]:
                    anchor[name].append(original_seconds(original, robot, full))
        for text, name, n in walls:
            start = time.perf_counter()
            evaluate(batches[name], variants[text], nthread=n)
            walls[text, name, n].append(time.perf_counter() - start)

    original_steps = steps_after(PRETRAIN.duration, PRETRAIN.beam_timestep)
    if original is not None:
        print(f"original ({original}), 4.4 s, DtFrac {PRETRAIN.beam.dt_frac}, {original_steps} steps, one core:")
        for name, seconds in anchor.items():
            median = statistics.median(seconds)
            print(f"  {name:>11}: {median:.2f} s per evaluation (median of {len(seconds)}), {60 / median:.1f} "
                  f"evaluations/min, {median / (original_steps * QUADRUPED.n_voxels) * 1e6:.3f} us/voxel-step")
        per_evaluation = {name: statistics.median(seconds) for name, seconds in anchor.items()}
    else:
        print(f"original binary not at hand (--original): ratios use its last measured "
              f"{ORIGINAL_SECONDS_PER_EVALUATION} s per evaluation, measured on another day, not side by side")
        per_evaluation = {name: ORIGINAL_SECONDS_PER_EVALUATION for name in batches}

    print(f"{'variant':>32} {'batch':>11} {'threads':>7} {'median wall (s)':>15} {'evals/min':>10} "
          f"{'per thread':>10} {'us/voxel-step':>13} {'x original/core':>15}")
    for (text, name, n), times in walls.items():
        wall = statistics.median(times)
        steps = steps_after(args.duration, variants[text].mujoco.timestep)
        per_minute = args.robots / wall * 60 * args.duration / PRETRAIN.duration  # full 4.4 s evaluations
        per_voxel_step = wall * n / (args.robots * steps * QUADRUPED.n_voxels) * 1e6
        times_original = per_minute / n / (60 / per_evaluation[name])
        print(f"{text:>32} {name:>11} {n:7d} {wall:15.2f} {per_minute:10.1f} {per_minute / n:10.1f} "
              f"{per_voxel_step:13.3f} {times_original:15.2f}")
    for text in variants:
        if len(args.threads) > 1:
            a, b = args.threads[0], args.threads[-1]
            for name in batches:
                ratio = statistics.median(walls[text, name, a]) / statistics.median(walls[text, name, b])
                print(f"speed-up {b} vs {a} threads, {text}, {name}: {ratio:.2f}")
    first = args.variants[0]
    for text in args.variants[1:]:
        for name in batches:
            for n in args.threads:
                ratio = statistics.median(walls[first, name, n]) / statistics.median(walls[text, name, n])
                print(f"speed {text} / {first}, {name}, {n} thread(s): {ratio:.2f}")
    print(f"load average {os.getloadavg()[0]:.2f} at end")
    if args.memory_robots:
        mb = peak_memory_mb(args.memory_robots, duration=0.5)
        print(f"peak memory, batch of {args.memory_robots} (fresh process, 0.5 s): {mb:.0f} MB")


if __name__ == "__main__":
    main()

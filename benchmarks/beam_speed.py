"""Speed of the reference beam model: the numpy model, the compiled one (numba) and the original Voxelyze binary.

Evaluates random-phase quadrupeds (1 cm voxels, the pretraining physics) for --duration simulated seconds at DtFrac
0.9 and 0.3, in batches of 1, 2 and 20 robots, with the numpy model (beam.evaluate(fast=False)) and the compiled
one (fast=True), and runs the original binary (../shared/voxelyze/voxelyze, when present; one process per robot,
LC_ALL=C, in a scratch directory, through benchmarks.eval_speed.original_seconds) on the first robot of the batch.
Every repeat times every configuration once, interleaved, so that all see the same machine load; the table gives
medians of the CPU seconds each needs per robot per simulated second (the binary's: its process's CPU time), and
the speed-ups: numpy / fast and original / fast. The compiled model's first call in a fresh process (numba
compiling, or loading its cache) is timed apart and excluded from the table.

    OMP_NUM_THREADS=1 python benchmarks/beam_speed.py [--duration 0.5] [--repeats 3] [--batches 1 2 20]
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

if __package__ in (None, ""):  # run as a script: make the benchmarks package importable
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.eval_speed import DEFAULT_ORIGINAL, original_seconds  # noqa: E402
from mjshift.fitness import steps_after  # noqa: E402
from mjshift.physics import PRETRAIN  # noqa: E402
from mjshift.robot import Robot  # noqa: E402
from mjshift.simulate import beam, beam_fast  # noqa: E402
from mjshift.structure import QUADRUPED  # noqa: E402

FIRST_CALL = (
    "import time; t = time.perf_counter()\n"
    "import numpy as np\n"
    "from mjshift.physics import PRETRAIN\n"
    "from mjshift.simulate import beam_fast\n"
    "from mjshift.structure import QUADRUPED\n"
    "n = QUADRUPED.n_voxels\n"
    "beam_fast.Simulation(QUADRUPED, np.full((1, n), PRETRAIN.voxel_size), np.zeros((1, n)), PRETRAIN)"
    ".advance(np.array([1]))\n"
    "print(time.perf_counter() - t)\n"
)
"""A fresh process's import and first compiled step; prints its wall seconds."""


def first_call_seconds(cache_dir: str | None) -> float:
    """Wall seconds of FIRST_CALL in a fresh process: with numba's cache in cache_dir (None: the package's own)."""
    env = dict(os.environ)
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = cache_dir
    out = subprocess.run([sys.executable, "-c", FIRST_CALL], capture_output=True, text=True, check=True, env=env)
    return float(out.stdout.split()[-1])


def cpu_seconds(function) -> float:
    """CPU seconds this process spends in function()."""
    start = time.process_time()
    function()
    return time.process_time() - start


def original_cpu_seconds(binary: Path, robot: Robot, physics) -> float:
    """CPU seconds (user + system) of one evaluation by the original binary."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    original_seconds(binary, robot, physics)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration", type=float, default=0.5, help="simulated seconds per robot (> 0.4)")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--batches", type=int, nargs="+", default=[1, 2, 20])
    parser.add_argument("--dt-fracs", type=float, nargs="+", default=[0.9, 0.3])
    parser.add_argument("--original", type=Path, default=DEFAULT_ORIGINAL if DEFAULT_ORIGINAL.exists() else None,
                        help="the original Voxelyze binary (default: ../shared/voxelyze/voxelyze when present)")
    args = parser.parse_args()
    if not beam_fast.AVAILABLE:
        parser.error("numba is not installed: there is no compiled model to time")
    if args.original is not None and not os.access(args.original, os.X_OK):
        parser.error(f"--original {args.original}: not an executable file")

    with tempfile.TemporaryDirectory() as empty:
        compile_seconds = first_call_seconds(empty)
    load_seconds = first_call_seconds(None)
    rng = np.random.default_rng(0)
    robots = [Robot(QUADRUPED, phase=rng.uniform(-1.0, 1.0, QUADRUPED.n_voxels)) for _ in range(max(args.batches))]
    physics = {f: replace(PRETRAIN, duration=args.duration, beam=replace(PRETRAIN.beam, dt_frac=f))
               for f in args.dt_fracs}
    for p in physics.values():
        beam.evaluate(robots[:1], replace(p, duration=0.41))  # warm up: compiled, atan2 probed

    runs = {}  # (dt_frac, engine, batch) -> CPU s per robot per simulated second, one per repeat
    for _ in range(args.repeats):
        for f, p in physics.items():
            for n in args.batches:
                for engine in ("numpy", "fast"):
                    seconds = cpu_seconds(lambda: beam.evaluate(robots[:n], p, batch_size=n, fast=engine == "fast"))
                    runs.setdefault((f, engine, n), []).append(seconds / (n * args.duration))
            if args.original is not None:
                seconds = original_cpu_seconds(args.original, robots[0], p)
                runs.setdefault((f, "original", 1), []).append(seconds / args.duration)
    median = {key: statistics.median(values) for key, values in runs.items()}

    print(f"quadrupeds ({QUADRUPED.n_voxels} voxels), random phases, {args.duration} s simulated per robot, "
          f"medians of {args.repeats} interleaved repeats, one core each; load average {os.getloadavg()[0]:.2f}")
    print(f"compiled model's first call in a fresh process: {compile_seconds:.1f} s compiling (empty numba cache), "
          f"{load_seconds:.2f} s loading its cache (import included); excluded below")
    original = "original" if args.original is not None else "original (not at hand)"
    print(f"CPU s per robot per simulated second; speed-ups are ratios of these ({original}: "
          f"{args.original or 'pass --original'})")
    print(f"{'DtFrac':>6} {'steps/s':>8} {'batch':>5} {'numpy':>8} {'fast':>8} {'original':>8} "
          f"{'numpy/fast':>10} {'original/fast':>13}")
    for f, p in physics.items():
        steps = steps_after(1.0, p.beam_timestep)
        binary = median.get((f, "original", 1))
        for n in args.batches:
            slow, fast = median[f, "numpy", n], median[f, "fast", n]
            binary_text = "-" if binary is None else f"{binary:8.3f}"
            ratio_text = "-" if binary is None else f"{binary / fast:13.1f}"
            print(f"{f:6.1f} {steps:8d} {n:5d} {slow:8.3f} {fast:8.3f} {binary_text:>8} {slow / fast:10.1f} "
                  f"{ratio_text:>13}")


if __name__ == "__main__":
    main()

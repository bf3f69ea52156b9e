"""The cost of one robot in MuJoCo against the compiled reference beam model, on champions' own physics.

    python benchmarks/engine_cost.py experiments/results/study/recovery/all_legs/shape/controller_4/champion.npz ...

Each champion file gives a robot and the exact physics of its run (a shape run's reference uses DtFrac 0.3, three
times the steps of a control run's). Every repeat times both engines once, interleaved, on --batch copies of the
robot, one thread each, so that both see the same machine load; the table gives the medians of the CPU seconds
per robot (this process's CPU time) and their ratio, reference / MuJoCo. The compiled model's first call
(numba compiling, or loading its cache) is made before the timing and excluded.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

if __package__ in (None, ""):  # run as a script: make the benchmarks package importable
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.beam_speed import cpu_seconds  # noqa: E402
from mjshift.records.champion import ChampionError, load_champion  # noqa: E402
from mjshift.simulate import evaluator  # noqa: E402

ENGINES = ("mujoco", "beam")


def cpu_seconds_per_robot(engine: str, robots: list, physics) -> float:
    """CPU seconds of this process per robot for one batch in ``engine`` on one thread."""
    simulate = evaluator(engine)
    return cpu_seconds(lambda: simulate(robots, physics, nthread=1)) / len(robots)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("champions", nargs="+", type=Path, help="champion.npz files")
    parser.add_argument("--batch", type=int, default=4, help="copies of the robot per timed call")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    if args.batch < 1 or args.repeats < 1:
        parser.error("--batch and --repeats must be at least 1")
    width = max(len(str(path)) for path in args.champions)
    print(f"{'champion':{width}} {'MuJoCo s':>9} {'reference s':>12} {'ref/MuJoCo':>11}")
    for path in args.champions:
        try:
            champion = load_champion(path)
        except ChampionError as error:
            raise SystemExit(f"engine_cost: {error}") from None
        robots = [champion.robot()] * args.batch
        evaluator("beam")(robots[:1], champion.physics, nthread=1)
        seconds = {engine: [] for engine in ENGINES}
        for _ in range(args.repeats):
            for engine in ENGINES:
                seconds[engine].append(cpu_seconds_per_robot(engine, robots, champion.physics))
        mujoco_s, beam_s = (statistics.median(seconds[engine]) for engine in ENGINES)
        print(f"{str(path):{width}} {mujoco_s:9.3f} {beam_s:12.3f} {beam_s / mujoco_s:11.2f}")
    print("CPU seconds per robot, medians of interleaved repeats, one thread per engine")


if __name__ == "__main__":
    main()

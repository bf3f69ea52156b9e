"""What confirmation costs: one confirmed campaign, with the time of its MuJoCo evaluations and of its reference
confirmations measured apart (wall and CPU seconds of this process, MuJoCo's threads included).

    python benchmarks/confirmation_cost.py --preset demo --released         # the demo as a user runs it
    python benchmarks/confirmation_cost.py --preset quick --controllers 1 --duration 1.5   # quick, shrunk

The ratio printed is (MuJoCo + confirmations) / MuJoCo: the same design's cost with and without confirmation, per
evaluation made in this one run (the cost of everything else, AFPO, logs and checkpoints, is printed apart and
is the same with or without). Shrinking the duration scales both parts alike (both are linear in the steps), so
it leaves the ratio as it is; fewer controllers keep every kind of run in the design, in other proportions.
The campaign runs in a temporary directory, which is removed (``--out DIR`` keeps it in DIR, a directory that
does not exist yet: ``mjshift demo --out DIR`` then prints its tables without running anything).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

from mjshift.campaign import preset, run_campaign
from mjshift.campaign.design import estimate, measure_speed
from mjshift.campaign.pretrained import released_champions, with_pretrained
from mjshift.simulate import beam, mujoco


@dataclass
class Timer:
    """Seconds spent in one engine's evaluate, wall and process CPU."""

    wall: float = 0.0
    cpu: float = 0.0
    calls: int = 0
    robots: int = 0

    def wrap(self, evaluate):
        def timed(robots, physics, **options):
            wall, cpu = time.perf_counter(), time.process_time()
            try:
                return evaluate(robots, physics, **options)
            finally:
                self.wall += time.perf_counter() - wall
                self.cpu += time.process_time() - cpu
                self.calls += 1
                self.robots += len(robots)

        return timed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="demo", help="a preset that confirms (demo, quick, study, paper)")
    parser.add_argument("--controllers", type=int, help="controllers per scenario and option (default: the preset's)")
    parser.add_argument("--scenarios", nargs="+", help="scenarios (default: the preset's)")
    parser.add_argument("--duration", type=float, help="simulated seconds per evaluation (default: the preset's)")
    parser.add_argument("--threads", type=int, default=0, help="MuJoCo threads (0: every CPU)")
    parser.add_argument("--out", type=Path, help="keep the campaign in this new directory")
    parser.add_argument("--released", action="store_true",
                        help="recover from the released champions instead of pretraining (as mjshift demo does)")
    args = parser.parse_args()
    if args.out is not None and args.out.exists():
        parser.error(f"{args.out} exists; give a new directory")
    chosen = preset(args.preset, n_controllers=args.controllers, duration=args.duration,
                    scenarios=None if args.scenarios is None else tuple(args.scenarios))
    if args.controllers is not None:
        chosen = replace(chosen, size_effect_runs=min(chosen.size_effect_runs, 1))
    files = ()
    if args.released:
        files = released_champions()
        chosen = with_pretrained(chosen, files)
    if not chosen.transfer_aware:
        parser.error(f"preset {args.preset} does not confirm; nothing to measure")
    speed = measure_speed(chosen, args.threads)
    planned = estimate(chosen, speed)[-1]
    widened = f" (widened below {chosen.transfer_hold:g})" if chosen.transfer_hold else ""
    print(f"preset {chosen.name}: {len(chosen.scenarios)} scenarios, {chosen.n_controllers} controllers, "
          f"{chosen.physics('pretrain').duration:g} s simulations, top {chosen.transfer_aware} confirmed per "
          f"generation{widened}; planned {planned.hours - planned.reference_hours:.3g} h MuJoCo + "
          f"{planned.reference_hours:.3g} h confirmations")

    timers = {"mujoco": Timer(), "beam": Timer()}
    original = {"mujoco": mujoco.evaluate, "beam": beam.evaluate}
    mujoco.evaluate = timers["mujoco"].wrap(original["mujoco"])
    beam.evaluate = timers["beam"].wrap(original["beam"])
    wall, cpu = time.perf_counter(), time.process_time()
    try:
        with tempfile.TemporaryDirectory() as scratch:
            summary = run_campaign(args.out or scratch, chosen, nthread=args.threads, report=lambda line: None,
                                   pretrained=files)
    finally:
        mujoco.evaluate, beam.evaluate = original["mujoco"], original["beam"]
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu

    m, r = timers["mujoco"], timers["beam"]
    print(f"{summary.ran} runs, {m.robots} MuJoCo evaluations in {m.calls} batches, {r.robots} confirmations in "
          f"{r.calls} batches")
    print(f"{'':>14} {'wall s':>9} {'CPU s':>9}")
    print(f"{'MuJoCo':>14} {m.wall:9.1f} {m.cpu:9.1f}")
    print(f"{'confirmations':>14} {r.wall:9.1f} {r.cpu:9.1f}")
    print(f"{'everything else':>14} {wall - m.wall - r.wall:9.1f} {cpu - m.cpu - r.cpu:9.1f}")
    print(f"{'whole campaign':>14} {wall:9.1f} {cpu:9.1f}")
    print(f"with / without confirmation: {(wall) / (wall - r.wall):.3f}x wall, {cpu / (cpu - r.cpu):.3f}x CPU "
          f"(target <= 1.25); confirmations {r.wall / m.wall:.1%} of MuJoCo's wall time, {r.cpu / m.cpu:.1%} of its "
          "CPU time")


if __name__ == "__main__":
    main()

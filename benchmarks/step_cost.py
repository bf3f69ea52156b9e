"""CPU time of one MuJoCo step of the quadruped, per lattice variant, and where it goes.

Steps one MjData of the compiled 140-voxel quadruped (nominal sizes, no drive) per variant, after 800 steps that
settle it onto the floor, and measures the calling thread's CPU time (time.thread_time) over --steps steps,
--repeats times with the variants interleaved: CPU time rather than wall time, so that other jobs on the machine
move it less. Then MuJoCo's own timers of the first variant's step (share of mjTIMER_STEP by stage). The lever
table of the CPU-speed issue is made of these figures and benchmarks/eval_speed.py's.

  python benchmarks/step_cost.py
  python benchmarks/step_cost.py --variants default default:relative_damping=false default:self_collision=false
"""

import argparse
from dataclasses import replace
import statistics
import time

import mujoco

from mjshift.errors import ConfigurationError
from mjshift.physics import MUJOCO_PRESETS, PRETRAIN
from mjshift.settings import mujoco_variant
from mjshift.simulate.mujoco import compiled
from mjshift.structure import QUADRUPED


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--variants", nargs="+", default=["default", "soft_floor"], metavar="NAME[:FIELD=VALUE,...]",
                        help=f"lattices: NAME one of {', '.join(MUJOCO_PRESETS)} (mjshift.settings.mujoco_variant)")
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    try:
        lattices = {text: mujoco_variant(text) for text in args.variants}
    except ConfigurationError as error:
        parser.error(str(error))

    sims = {}
    for text, lattice in lattices.items():
        model, _ = compiled(QUADRUPED, replace(PRETRAIN, mujoco=lattice))
        data = mujoco.MjData(model)
        for _ in range(800):
            mujoco.mj_step(model, data)
        sims[text] = (model, data)
    cost = {text: [] for text in lattices}
    for _ in range(args.repeats):
        for text, (model, data) in sims.items():
            started = time.thread_time()
            for _ in range(args.steps):
                mujoco.mj_step(model, data)
            cost[text].append((time.thread_time() - started) / args.steps * 1e6)
    print(f"mujoco {mujoco.__version__}; quadruped, {QUADRUPED.n_voxels} voxels; CPU us per step, median of "
          f"{args.repeats} x {args.steps} steps")
    first = statistics.median(cost[args.variants[0]])
    for text, (model, data) in sims.items():
        median = statistics.median(cost[text])
        per_evaluation = median * 1e-6 * round(PRETRAIN.duration / model.opt.timestep)
        print(f"  {text:55s} {median:7.1f} us/step ({median / first:4.2f} of the first), {per_evaluation:5.2f} s of "
              f"steps per 4.4 s evaluation; {model.ntendon} tendons, {model.npair} pairs, {data.nefc} constraint rows")
    model, data = sims[args.variants[0]]
    total = data.timer[mujoco.mjtTimer.mjTIMER_STEP].duration
    print(f"where {args.variants[0]}'s step goes (MuJoCo's timers):")
    skipped = (mujoco.mjtTimer.mjTIMER_STEP, mujoco.mjtTimer.mjTIMER_FORWARD)
    for index in range(mujoco.mjtTimer.mjNTIMER):
        timer = mujoco.mjtTimer(index)
        if timer not in skipped and data.timer[index].duration > 0.02 * total:
            print(f"  {timer.name:28s} {data.timer[index].duration / total * 100:5.1f} %")


if __name__ == "__main__":
    main()

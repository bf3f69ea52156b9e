"""Steps per second of the mjshift.control environment against the batched evaluator, one robot, one thread.

    python3 benchmarks/control_speed.py [--duration 4.4] [--repeats 5]

Prints the time per physics step of ``mjshift.simulate.mujoco.evaluate`` (one robot, nthread=1) and of the
environment driven by the paper's open-loop controller, at one physics step per action and at 10 ms per action,
and the control overhead per physics step: (environment time - evaluator time) / evaluator time. Both run the
same model and the same per-step writes, so the difference is dm-control's step, the policy and the observations.
Times are process CPU time (one thread each, so a core taken by another process delays a run without adding to
its time), the median and the best of ``--repeats`` runs of each, the three interleaved (evaluator, env, env,
evaluator, ...) so that a change in the machine's load falls on all of them alike; the overhead is the ratio of
medians, and the load average is printed with the numbers.
"""

import argparse
from dataclasses import replace
import os
import statistics
import time

import mjshift.control as mc
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate.mujoco import evaluate
from mjshift.structure import QUADRUPED


def cpu_times(runs, repeats: int) -> list[list[float]]:
    """The process CPU time of each of runs, s, in repeats rounds that each run every one once: one list a run."""
    times = [[] for _ in runs]
    for _ in range(repeats):
        for run, runs_times in zip(runs, times):
            started = time.process_time()
            run()
            runs_times.append(time.process_time() - started)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=PRETRAIN.duration, help="simulated time, s")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    physics = replace(PRETRAIN, duration=args.duration)
    robot = Robot(QUADRUPED, phase=QUADRUPED.coords[:, 0] / 6)
    evaluate([robot], physics, nthread=1)  # compiles the model once (cached)

    def episode(env):
        policy = mc.paper_policy(env, robot.phase)

        def run():
            step = env.reset()
            while not step.last():
                step = env.step(policy(step))
        return run

    labels = ("env, 1 physics step / action", "env, 10 ms / action")
    envs = [mc.make(physics=physics, control_timestep=control_timestep) for control_timestep in (None, 0.01)]
    evaluator, *seconds = cpu_times([lambda: evaluate([robot], physics, nthread=1)] + [episode(e) for e in envs],
                                    args.repeats)
    nstep = envs[0].task.end_step
    print(f"quadruped, {args.duration:g} s = {nstep} physics steps of {physics.mujoco.timestep:g} s, one thread, CPU time "
          f"per physics step, median (best) of {args.repeats}; load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())} on {os.cpu_count()} CPUs")
    base = statistics.median(evaluator) / nstep
    print(f"  evaluate:                       {1e6 * base:6.1f} us/step ({1e6 * min(evaluator) / nstep:6.1f})")
    for label, env, times in zip(labels, envs, seconds):
        steps = env.physics.steps
        per_step = statistics.median(times) / steps
        print(f"  {label:30s} {1e6 * per_step:6.1f} us/step ({1e6 * min(times) / steps:6.1f})  "
              f"control overhead {100 * (per_step / base - 1.0):+5.1f} % of the evaluator's step")


if __name__ == "__main__":
    main()

"""The dm-control environment driven by the paper's controller and by a random policy; prints their returns.

    python3 experiments/control_example.py [--body all_legs] [--duration 1.0] [--video build/control.mp4]

The paper's controller is the open-loop x-wave (phase = x cell / 6 cycles) at one physics step per action, which
reproduces mjshift.simulate.mujoco.evaluate (printed beside it): the return (the summed reward) is the paper's
fitness, the displacement from the start state in any direction; the random policy draws uniform drive commands in
[-1, 1] every 10 ms. With --video (and a working offscreen OpenGL back-end) it writes the paper controller's
episode as a short video with mjshift.render.write_video.
"""

import argparse
from dataclasses import replace
import os

import numpy as np

from mjshift.physics import PRETRAIN
from mjshift.robot import Robot


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--body", default="quadruped", help="quadruped or a damage scenario")
    parser.add_argument("--duration", type=float, default=1.0, help="episode length, s")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--video", default=None, help="write the paper controller's episode here (.mp4 or .gif)")
    args = parser.parse_args()
    if args.video:  # dm-control reads MUJOCO_GL when it is imported
        from mjshift.render import choose_backend
        os.environ.setdefault("MUJOCO_GL", choose_backend())
    import mjshift.control as mc
    from mjshift.simulate.mujoco import evaluate

    physics = replace(PRETRAIN, duration=args.duration)
    env = mc.load(args.body, "walk", physics=physics, random_state=args.seed)
    structure = env.task.robot.structure
    robot = Robot(structure, phase=structure.coords[:, 0] / 6)
    policy = mc.paper_policy(env, robot.phase)
    frames, every = [], max(1, round(1 / 30 / env.control_timestep()))
    step, total = env.reset(), 0.0
    while not step.last():
        step = env.step(policy(step))
        total += step.reward
        if args.video and env.physics.steps % every == 0:
            frames.append(env.physics.render(240, 320))
    (outcome,) = evaluate([robot], physics, nthread=1)
    print(f"{args.body}, {args.duration:g} s")
    print(f"  paper controller: return {total:.6f} cm, the fitness so far {env.task.displacement():.6f} cm "
          f"(evaluate: displacement {outcome.displacement:.6f} cm, "
          f"{(outcome.com_end[0] - outcome.com_start[0]) / physics.voxel_size:+.6f} cm along x)")

    env = mc.load(args.body, "walk", physics=physics, control_timestep=0.01, random_state=args.seed)
    spec = env.action_spec()
    step, total = env.reset(), 0.0
    while not step.last():
        step = env.step(env.task.random.uniform(spec.minimum, spec.maximum))
        total += step.reward
    print(f"  random policy:    return {total:.6f} cm, the fitness so far {env.task.displacement():.6f} cm"
          + (f" (diverged: {env.task.reason})" if env.task.diverged else ""))
    if args.video and frames:
        from mjshift.render import write_video
        write_video(np.stack(frames), args.video, fps=30.0)
        print(f"  wrote {args.video} ({len(frames)} frames)")


if __name__ == "__main__":
    main()

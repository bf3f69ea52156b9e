"""Speed of the MuJoCo Warp engine (mjshift.simulate.warp) on the 140-voxel quadruped, and its agreement with
the CPU engine.

For each world count, solver and iteration cap it builds one Warp model with that many worlds (random
controllers, i.i.d. uniform phases on 1 cm voxels, PRETRAIN physics), runs --warmup steps (Warp compiles its
kernels then) and times the next --duration s of simulated time (default 0.5 s: growth, settling and the drive's
first 0.1 s; a walking window may take more solver iterations per step, so this is not a full evaluation's
speed) step by step as mjshift.simulate.warp.simulate runs it: the host's ScaleSchedule, the per-step writes, the
physics step and, every CHECK_EVERY steps, the positions read back and the divergence test. It prints
robot-steps per second, evaluations per minute (the paper's 4.4 s = 8801 steps per evaluation), the share of
the time spent on the host (schedule and divergence test), and Warp's peak device memory where its memory pool
reports it (CUDA). Then it simulates --agree robots on both engines for --agree-duration s and prints the
largest displacement difference.

  python benchmarks/gpu_speed.py                                   # GPU: 1024, 4096, 16384 worlds, Newton and CG
  python benchmarks/gpu_speed.py --worlds 4096 --solvers newton --iterations 16 4   # the float32 cap's cost
  python benchmarks/gpu_speed.py --device cpu --worlds 4 --duration 0.1 --warmup 5 --agree 2 --agree-duration 0.45
"""

import argparse
import itertools
from dataclasses import replace
import time

import numpy as np

from mjshift.actuation import ScaleSchedule
from mjshift.fitness import steps_after
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import mujoco as cpu_engine
from mjshift.simulate import warp as warp_engine
from mjshift.simulate.mujoco import CHECK_EVERY
from mjshift.structure import QUADRUPED


def random_robots(n: int, seed: int) -> list[Robot]:
    rng = np.random.default_rng(seed)
    return [Robot(QUADRUPED, phase=rng.uniform(-1, 1, QUADRUPED.n_voxels)) for _ in range(n)]


def peak_memory(wp, device) -> str:
    """Warp's memory-pool high-water mark on the device so far, or why there is none."""
    if not device.is_cuda:
        return "n/a (CPU device)"
    if not wp.is_mempool_enabled(device):
        return "n/a (memory pool off)"
    return f"{wp.get_mempool_used_mem_high(device) / 2**30:.2f} GiB"


def time_steps(wp, batch: "warp_engine.WarpBatch", robots: list[Robot], nsteps: int, warmup: int) -> dict:
    """Times nsteps steps after warmup untimed ones; returns seconds in all and on the host's schedule."""
    physics = batch.physics
    dt = batch.model.opt.timestep
    schedule = ScaleSchedule(np.stack([r.rest_size for r in robots]), np.stack([r.phase for r in robots]), physics)
    scale = schedule.last
    host = 0.0
    for k in range(warmup + nsteps):
        if k == warmup:
            wp.synchronize_device(batch.device)
            started, host = time.perf_counter(), 0.0
        used = scale
        batch.write(used)
        batch.step()
        tick = time.perf_counter()
        scale = schedule(k * dt)
        host += time.perf_counter() - tick
        if (k + 1) % CHECK_EVERY == 0:
            tick = time.perf_counter()
            warp_engine.health(batch.lattice, batch.positions(), used)
            host += time.perf_counter() - tick
    wp.synchronize_device(batch.device)
    return {"seconds": time.perf_counter() - started, "host": host}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--worlds", type=int, nargs="+", default=[1024, 4096, 16384])
    parser.add_argument("--solvers", nargs="+", default=["newton", "cg"], choices=["newton", "cg"])
    parser.add_argument("--iterations", type=int, nargs="+", default=[warp_engine.FLOAT32_SOLVER_ITERATIONS],
                        help="Newton/CG iteration caps to compare (the engine's default first)")
    parser.add_argument("--duration", type=float, default=0.5, help="simulated seconds timed per run")
    parser.add_argument("--warmup", type=int, default=20, help="untimed steps first (kernel compilation)")
    parser.add_argument("--device", default=None, help='Warp device, e.g. "cuda:0" or "cpu"; default: Warp\'s')
    parser.add_argument("--agree", type=int, default=8, help="robots simulated on both engines (0: skip)")
    parser.add_argument("--agree-duration", type=float, default=PRETRAIN.duration, help="s, > 0.4")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    warp_engine.require()
    import warp as wp

    wp.config.quiet = True
    wp.init()
    device = wp.get_device(args.device)
    physics = PRETRAIN
    dt = physics.mujoco.timestep
    per_evaluation = steps_after(physics.duration, dt)
    nsteps = max(1, round(args.duration / dt))
    print(f"device: {device.alias} ({device.name}); warp {wp.config.version}, mujoco_warp "
          f"{warp_engine.mjw.__version__}; float32")
    print(f"quadruped, {QUADRUPED.n_voxels} voxels; {nsteps} timed steps after {args.warmup} untimed; "
          f"{per_evaluation} steps per {physics.duration} s evaluation")
    print(f"{'worlds':>7} {'solver':>6} {'iter':>4} {'robot-steps/s':>14} {'evals/min':>10} {'s/step':>9} {'host':>5} "
          f"{'peak memory':>16}")
    for nworld in sorted(args.worlds):
        robots = random_robots(nworld, args.seed)
        for solver, cap in itertools.product(args.solvers, args.iterations):
            batch = warp_engine.WarpBatch(QUADRUPED, physics, nworld, device, solver=solver, iterations=cap)
            timing = time_steps(wp, batch, robots, nsteps, args.warmup)
            rate = nworld * nsteps / timing["seconds"]
            print(f"{nworld:>7} {solver:>6} {cap:>4} {rate:>14,.0f} {60 * rate / per_evaluation:>10,.1f} "
                  f"{timing['seconds'] / nsteps:>9.2e} {timing['host'] / timing['seconds']:>5.0%} "
                  f"{peak_memory(wp, device):>16}", flush=True)
            del batch

    if args.agree:
        agree = replace(physics, duration=args.agree_duration)
        robots = random_robots(args.agree, args.seed + 1)
        tick = time.perf_counter()
        cpu = cpu_engine.evaluate(robots, agree)
        cpu_seconds = time.perf_counter() - tick
        print(f"agreement with the CPU engine, {args.agree} robots x {args.agree_duration} s "
              f"(CPU engine {cpu_seconds:.1f} s):")
        for solver, cap in itertools.product(args.solvers, args.iterations):
            batch = warp_engine.WarpBatch(QUADRUPED, agree, len(robots), device, solver=solver, iterations=cap)
            gpu = warp_engine.simulate(robots, agree, batch=batch)
            a = np.array([o.displacement for o in cpu])
            b = np.array([o.displacement for o in gpu])
            verdicts = sum(c.diverged == g.diverged for c, g in zip(cpu, gpu))
            with np.errstate(invalid="ignore", divide="ignore"):
                rel = np.abs(b - a) / np.abs(a)
            print(f"  {solver:>6}, {cap:>2} iterations: max |difference| {np.nanmax(np.abs(b - a)):.2e} cm, "
                  f"max relative "
                  f"{np.nanmax(rel):.2e}, median relative {np.nanmedian(rel):.2e}; CPU displacements "
                  f"{np.nanmin(a):.3f}-{np.nanmax(a):.3f} cm; same divergence verdict {verdicts}/{len(robots)}")


if __name__ == "__main__":
    main()

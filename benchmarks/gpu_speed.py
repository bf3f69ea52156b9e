"""Speed of the MuJoCo Warp engine (mjshift.simulate.warp) on the 140-voxel quadruped, and its agreement with
the CPU engine.

For each world count, solver, iteration cap and graph setting it builds one Warp model and batch with that many
worlds (random controllers, i.i.d. uniform phases on 1 cm voxels, PRETRAIN physics; the build timed), reloads
the batch as a cached one is reused (timed), runs --warmup steps (the first step loads the kernels, the second
captures the step in a graph) and times the next --duration s of simulated time (default 0.5 s: growth,
settling and the drive's first 0.1 s; a walking window may take more solver iterations per step, so this is not
a full evaluation's speed) as mjshift.simulate.warp runs it: WarpBatch.advance each step (the scale, write, physics
and check kernels; a graph replay with graphs on) and, at each check state, the live flags copied back. It prints
robot-steps per second, evaluations per minute (the paper's 4.4 s = 8801 steps per evaluation), whether the step
was replayed from a graph, the build and reuse times, the engine's memory estimate for the batch
(per_world_bytes) and Warp's peak device memory where its memory pool reports it (CUDA), and the batch size the
engine would choose on this device. Then it simulates --agree robots on both engines for --agree-duration s and
prints the largest displacement difference.

  python benchmarks/gpu_speed.py                                   # GPU: 1024, 4096, 16384 worlds, Newton and CG
  python benchmarks/gpu_speed.py --worlds 4096 --solvers newton --iterations 16 4   # the float32 cap's cost
  python benchmarks/gpu_speed.py --worlds 4096 --solvers newton --graph on off      # what the CUDA graph saves
  python benchmarks/gpu_speed.py --device cpu --worlds 4 --duration 0.1 --warmup 5 --agree 2 --agree-duration 0.45
"""

import argparse
import itertools
from dataclasses import replace
import time

import numpy as np

from mjshift.fitness import steps_after
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import mujoco as cpu_engine
from mjshift.simulate import warp as warp_engine
from mjshift.structure import QUADRUPED


def random_robots(n: int, seed: int) -> list[Robot]:
    rng = np.random.default_rng(seed)
    return [Robot(QUADRUPED, phase=rng.uniform(-1, 1, QUADRUPED.n_voxels)) for _ in range(n)]


def peak_memory(wp, device) -> str:
    """Warp's memory-pool high-water mark on the device so far, or why there is none."""
    if not device.is_cuda:
        return "n/a (CPU)"
    if not wp.is_mempool_enabled(device):
        return "n/a (pool off)"
    return f"{wp.get_mempool_used_mem_high(device) / 2**30:.2f} GiB"


def time_steps(wp, batch: "warp_engine.WarpBatch", robots: list[Robot], nsteps: int, warmup: int) -> dict:
    """Loads the robots (timed: a cached batch's reuse), then times nsteps steps after warmup untimed ones."""
    physics = batch.physics
    dt = batch.model.opt.timestep
    duration = max(physics.duration, (warmup + nsteps + 1) * dt)
    tick = time.perf_counter()
    batch.load(np.stack([r.rest_size for r in robots]), np.stack([r.phase for r in robots]), duration)
    wp.synchronize_device(batch.device)
    load = time.perf_counter() - tick
    due = warp_engine._check_states(*batch.window)
    alive = np.ones(batch.nworld, dtype=bool)
    for k in range(warmup + nsteps):
        if k == warmup:
            wp.synchronize_device(batch.device)
            started = time.perf_counter()
        alive = batch.advance_checked(due[k + 1], alive)
    wp.synchronize_device(batch.device)
    return {"seconds": time.perf_counter() - started, "load": load, "failed": int((~alive).sum())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--worlds", type=int, nargs="+", default=[1024, 4096, 16384])
    parser.add_argument("--solvers", nargs="+", default=["newton", "cg"], choices=["newton", "cg"])
    parser.add_argument("--iterations", type=int, nargs="+", default=[warp_engine.FLOAT32_SOLVER_ITERATIONS],
                        help="Newton/CG iteration caps to compare (the engine's default first)")
    parser.add_argument("--graph", nargs="+", default=["on"], choices=["on", "off"],
                        help="replay the step from a captured graph (the engine's default) or launch each kernel")
    parser.add_argument("--duration", type=float, default=0.5, help="simulated seconds timed per run")
    parser.add_argument("--warmup", type=int, default=20, help="untimed steps first (>= 2: load, then capture)")
    parser.add_argument("--device", default=None, help='Warp device, e.g. "cuda:0" or "cpu"; default: Warp\'s')
    parser.add_argument("--agree", type=int, default=8, help="robots simulated on both engines (0: skip)")
    parser.add_argument("--agree-duration", type=float, default=PRETRAIN.duration, help="s, > 0.4")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    warp_engine.require()
    import warp as wp

    with warp_engine.quiet():  # no start-up banner in the benchmark's output
        wp.init()
    device = wp.get_device(args.device)
    physics = PRETRAIN
    dt = physics.mujoco.timestep
    per_evaluation = steps_after(physics.duration, dt)
    nsteps = max(1, round(args.duration / dt))
    per_world = warp_engine.per_world_bytes(QUADRUPED, physics, device.alias)
    print(f"device: {device.alias} ({device.name}); warp {wp.config.version}, mujoco_warp "
          f"{warp_engine.mjw.__version__}; float32 physics, float64 schedule and checks")
    print(f"quadruped, {QUADRUPED.n_voxels} voxels; {nsteps} timed steps after {args.warmup} untimed; "
          f"{per_evaluation} steps per {physics.duration} s evaluation")
    print(f"engine's estimate: {per_world / 2**20:.3f} MiB per world; batch size it would choose here: "
          f"{warp_engine.batch_limit(QUADRUPED, physics, device)} worlds"
          + (f" (free memory {device.free_memory / 2**30:.1f} GiB)" if device.is_cuda else " (CPU_MAX_WORLDS)"))
    print(f"{'worlds':>7} {'solver':>6} {'iter':>4} {'graph':>5} {'robot-steps/s':>14} {'evals/min':>10} "
          f"{'s/step':>9} {'build s':>7} {'reuse s':>7} {'estimate':>12} {'peak memory':>14}")
    for nworld in sorted(args.worlds):
        robots = random_robots(nworld, args.seed)
        for solver, cap, graph in itertools.product(args.solvers, args.iterations, args.graph):
            tick = time.perf_counter()
            batch = warp_engine.WarpBatch(QUADRUPED, physics, nworld, device, solver=solver, iterations=cap,
                                          graph=graph == "on")
            wp.synchronize_device(device)
            build = time.perf_counter() - tick
            timing = time_steps(wp, batch, robots, nsteps, args.warmup)
            rate = nworld * nsteps / timing["seconds"]
            used = "yes" if batch.graph_used else "no"
            print(f"{nworld:>7} {solver:>6} {cap:>4} {used:>5} {rate:>14,.0f} {60 * rate / per_evaluation:>10,.1f} "
                  f"{timing['seconds'] / nsteps:>9.2e} {build:>7.2f} {timing['load']:>7.3f} "
                  f"{nworld * per_world / 2**20:>8,.0f} MiB {peak_memory(wp, device):>14}"
                  + (f"  ({timing['failed']} worlds failed)" if timing["failed"] else ""), flush=True)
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
            tick = time.perf_counter()
            gpu = warp_engine.simulate(robots, agree, batch=batch)
            seconds = time.perf_counter() - tick
            a = np.array([o.displacement for o in cpu])
            b = np.array([o.displacement for o in gpu])
            verdicts = sum(c.diverged == g.diverged for c, g in zip(cpu, gpu))
            with np.errstate(invalid="ignore", divide="ignore"):
                rel = np.abs(b - a) / np.abs(a)
            print(f"  {solver:>6}, {cap:>2} iterations ({seconds:.1f} s, graph {'yes' if batch.graph_used else 'no'}): "
                  f"max |difference| {np.nanmax(np.abs(b - a)):.2e} cm, max relative "
                  f"{np.nanmax(rel):.2e}, median relative {np.nanmedian(rel):.2e}; CPU displacements "
                  f"{np.nanmin(a):.3f}-{np.nanmax(a):.3f} cm; same divergence verdict {verdicts}/{len(robots)}")


if __name__ == "__main__":
    main()

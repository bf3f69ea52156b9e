"""The Warp engine's device side on Warp's CPU device: the schedule kernel against ScaleSchedule, the check kernel's
strain against the CPU engine's formula, and that caching, graph replay and splitting into batches change no
outcome (bit for bit: on Warp's CPU device each world's arithmetic is the same whatever shares its batch).

The schedule runs in float64 on the device, as ScaleSchedule on the host: measured here, the device's scales equal
ScaleSchedule's bit for bit at every step (1 s of schedule, 3 worlds, both clamps binding). The test allows
SCALE_ATOL = 1e-15 m (a few float64 ulps of a 1 cm scale, e.g. for a compiler's fused multiply-add on a GPU); the
float32 model fields are roundings of these values.
"""

from dataclasses import replace
import types

import numpy as np
import pytest

from mjshift.actuation import ScaleSchedule
from mjshift.fitness import steps_after
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import warp as warp_engine
from mjshift.simulate.mujoco import CHECK_EVERY
from mjshift.structure import Structure
from mjshift.units import CM

PHYSICS = replace(PRETRAIN, duration=0.41)  # growth, settling, the drive's start and 20 steps of it: 821 steps
STRICT = replace(PHYSICS, mujoco=replace(PHYSICS.mujoco, divergence_strain=0.5))
BLOCK = Structure(np.ones((3, 2, 2), dtype=bool), name="block_3x2x2")
PAIR = Structure(np.ones((2, 1, 1), dtype=bool), name="pair_2x1x1")
SCALE_ATOL = 1e-15  # m


@pytest.fixture(scope="module")
def wp():
    pytest.importorskip("mujoco_warp", reason='mujoco-warp is not installed (pip install -e ".[gpu]")')
    import warp

    warp.config.quiet = True
    return warp


def robots() -> list[Robot]:
    """Five robots of the block: phases, rest sizes, and one (index 1) that fails STRICT's strain test."""
    rng = np.random.default_rng(3)
    n = BLOCK.n_voxels
    return [
        Robot(BLOCK, phase=rng.uniform(-1, 1, n)),
        Robot(BLOCK, rest_size=np.where(np.arange(n) % 2, 0.25 * CM, 2 * CM)),
        Robot(BLOCK, rest_size=rng.uniform(0.5 * CM, 1.8 * CM, n), phase=rng.uniform(-1, 1, n)),
        Robot(BLOCK, rest_size=np.full(n, 1.6 * CM), phase=BLOCK.coords[:, 0] / 3),
        Robot(BLOCK, rest_size=rng.uniform(0.5 * CM, 1.8 * CM, n)),
    ]


def assert_same(got, expected):
    """Outcomes equal bit for bit (nan where both are nan: a failed outcome's fields)."""
    assert len(got) == len(expected)
    for a, b in zip(got, expected):
        assert (a.diverged, a.reason) == (b.diverged, b.reason)
        np.testing.assert_array_equal([a.displacement, *a.com_start, *a.com_end],
                                      [b.displacement, *b.com_start, *b.com_end])


def test_the_schedule_kernel_is_scale_schedule_at_every_step(wp):
    """1 s of the schedule (growth ramp, the drive from 0.4 s, 3 drive cycles) with both clamps binding: the
    device's scales after each step are ScaleSchedule's."""
    physics = replace(PHYSICS, actuation=replace(PHYSICS.actuation, min_scale=0.5, max_scale=1.7))
    nworld, n = 3, BLOCK.n_voxels
    rng = np.random.default_rng(4)
    rest, phase = rng.uniform(0.25 * CM, 2 * CM, (nworld, n)), rng.uniform(-1, 1, (nworld, n))
    batch = warp_engine.WarpBatch(BLOCK, physics, nworld, device="cpu", graph=False)
    batch.load(rest, phase)
    schedule = ScaleSchedule(rest, phase, physics)
    np.testing.assert_array_equal(batch.scale.numpy(), schedule.last)
    dt = batch.model.opt.timestep
    low, high = 0.5 * physics.voxel_size, 1.7 * physics.voxel_size
    held_low = held_high = 0
    for k in range(steps_after(1.0, dt)):
        batch.step_index.assign(np.array([k], dtype=np.int32))
        batch.schedule()
        target = schedule.target(k * dt)
        expected = schedule(k * dt)
        np.testing.assert_allclose(batch.scale.numpy(), expected, rtol=0, atol=SCALE_ATOL, err_msg=f"step {k}")
        held = expected != target
        held_low += (held & (target < low)).sum()
        held_high += (held & (target > high)).sum()
    assert held_low > 100 and held_high > 100  # voxel-steps at which each clamp kept a scale


def test_the_step_keeps_the_schedules_time_and_tests_strain_as_the_cpu_engine(wp):
    """After CHECK_EVERY steps of the real sequence, the device's scales are ScaleSchedule's after those steps
    (its time k dt from the device's step counter) and the check kernel's strain is the CPU engine's formula on
    the positions, with the rest lengths of the scales the last step used."""
    chosen = robots()[2:4]
    rest, phase = np.stack([r.rest_size for r in chosen]), np.stack([r.phase for r in chosen])
    batch = warp_engine.WarpBatch(BLOCK, PHYSICS, 2, device="cpu", graph=False)
    batch.load(rest, phase)
    schedule = ScaleSchedule(rest, phase, PHYSICS)
    dt = batch.model.opt.timestep
    for k in range(CHECK_EVERY):
        used = np.array(schedule.last)
        batch.advance()
        schedule(k * dt)
    assert batch.step_index.numpy()[0] == CHECK_EVERY
    np.testing.assert_allclose(batch.scale.numpy(), schedule.last, rtol=0, atol=SCALE_ATOL)
    pos = batch.positions()
    first, second = batch.lattice.pairs.T
    length = np.linalg.norm(pos[:, second] - pos[:, first], axis=-1)
    strain = np.abs(length / batch.lattice.rest_lengths(used) - 1.0).max(axis=1)
    assert strain.min() > 1e-3  # the bodies are still growing: the springs are strained
    np.testing.assert_allclose(batch.strain.numpy(), strain, rtol=1e-12)
    assert batch.live().all()


def test_cached_models_and_batches_give_the_uncached_outcomes(wp):
    """Calls of 3, 5, 2 and 2 robots: the model is rebuilt only when it has too few rows, a smaller batch runs on
    its first rows, an equal one reuses the batch; every call's outcomes equal a fresh model's and Data's."""
    warp_engine.clear_cache()
    batch = robots()
    seen = []
    for part in (batch[:3], batch, batch[2:4], batch[2:4]):
        cached = warp_engine.evaluate(part, STRICT, device="cpu")
        cache = warp_engine._CACHE.batch
        seen.append((cache, cache.device_model))
        fresh = warp_engine.WarpBatch(BLOCK, STRICT, len(part), device="cpu")
        assert_same(cached, warp_engine.simulate(part, STRICT, batch=fresh))
    (_, m0), (b1, m1), (b2, m2), (b3, m3) = seen
    assert m0.capacity == 3 and m1 is not m0 and m1.capacity == 5  # more worlds than rows: a new model
    assert m2 is m1 and b2 is not b1 and b2.nworld == 2  # fewer: the same model's first rows, a new Data
    assert b3 is b2 and m3 is m2  # as many: the same batch, reset
    assert b3.graph_used


def test_graph_replay_is_the_eager_sequence(wp):
    """The captured step replayed gives what launching each kernel from Python gives, with a world failing (and
    reset between replays) in the batch."""
    batch = robots()
    eager = warp_engine.evaluate(batch, STRICT, device="cpu", graph=False)
    assert not warp_engine._CACHE.batch.graph_used
    replayed = warp_engine.evaluate(batch, STRICT, device="cpu")
    assert warp_engine._CACHE.batch.graph_used
    assert eager[1].diverged and "strain" in eager[1].reason and not any(o.diverged for o in eager[2:])
    assert_same(replayed, eager)


def test_batches_split_by_a_cap_give_the_outcomes_of_one_batch(wp):
    """Five robots of one body and two of another, at most 2 worlds per batch (3 batches of 2, the last padded,
    then 1 of 2): the outcomes of one batch per body."""
    batch = robots()
    pair = [Robot(PAIR, phase=np.array([0.0, 0.3])), Robot(PAIR, phase=np.array([0.5, 0.1]))]
    mixed = batch[:2] + pair[:1] + batch[2:] + pair[1:]
    whole = warp_engine.evaluate(mixed, STRICT, device="cpu")
    split = warp_engine.evaluate(mixed, STRICT, device="cpu", max_worlds=2)
    assert warp_engine._CACHE.batch.nworld == 2
    assert_same(split, whole)
    assert whole[1].diverged and sum(o.diverged for o in whole) == 1
    assert len({o.displacement for o in whole if not o.diverged}) == 6  # every robot has its own outcome


def test_batch_plan_takes_the_fewest_batches_of_one_size():
    assert warp_engine.batch_plan(5, 2) == (3, 2)
    assert warp_engine.batch_plan(6, 4) == (2, 3)
    assert warp_engine.batch_plan(4, 256) == (1, 4)
    assert warp_engine.batch_plan(1000, 300) == (4, 250)
    for n in range(1, 40):
        for limit in range(1, 12):
            batches, size = warp_engine.batch_plan(n, limit)
            assert batches == -(-n // limit) and size <= limit and (batches - 1) * size < n <= batches * size
    with pytest.raises(ValueError):
        warp_engine.batch_plan(0, 3)


def test_batch_limit_from_free_gpu_memory(wp, monkeypatch):
    """A fixed cap on the CPU device, a given cap as given, and on a GPU MEMORY_FRACTION of the free memory (here a
    stand-in GPU's) over the bytes a world takes, which grow linearly with the worlds of a Data."""
    assert warp_engine.batch_limit(BLOCK, PHYSICS, "cpu") == warp_engine.CPU_MAX_WORLDS
    assert warp_engine.batch_limit(BLOCK, PHYSICS, "cpu", max_worlds=3) == 3
    with pytest.raises(ValueError):
        warp_engine.batch_limit(BLOCK, PHYSICS, "cpu", max_worlds=0)
    per_world = warp_engine.per_world_bytes(BLOCK, PHYSICS, "cpu")
    model, _ = warp_engine.compiled(BLOCK, PHYSICS)
    nconmax, njmax = warp_engine.constraint_capacity(model)
    with wp.ScopedDevice("cpu"):
        sizes = [warp_engine._nbytes(warp_engine.mjw.make_data(model, nworld=n, nconmax=nconmax, njmax=njmax))
                 for n in (1, 2, 5)]
    assert sizes[2] - sizes[0] == 4 * (sizes[1] - sizes[0]) and per_world > sizes[1] - sizes[0] > 0

    gpu = types.SimpleNamespace(is_cuda=True, alias="cpu", free_memory=1000 * per_world)  # per_world_bytes' key
    stand_in = types.SimpleNamespace(get_device=lambda device=None: gpu, synchronize_device=lambda device: None,
                                     config=types.SimpleNamespace())  # batch_limit runs quietly: reads wp.config
    monkeypatch.setattr(warp_engine, "wp", stand_in)
    assert warp_engine.batch_limit(BLOCK, PHYSICS) == int(warp_engine.MEMORY_FRACTION * 1000)
    gpu.free_memory = per_world // 2
    assert warp_engine.batch_limit(BLOCK, PHYSICS) == 1

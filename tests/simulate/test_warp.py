"""The MuJoCo Warp engine on Warp's CPU device against the CPU engine: per-robot displacements, per-step writes,
divergence, and the message without the extra.

Warp computes in float32 on every device, its CPU device included (MuJoCo C: float64), so the engines agree to
a tolerance, not bit for bit. Measured here (3 x 2 x 2 block, 0.45 s of PRETRAIN: growth ramp, settling, the
drive's start at 0.4 s and a quarter drive cycle; Warp's Newton cap FLOAT32_SOLVER_ITERATIONS = 16): displacements
within 2.3e-6 cm of the CPU engine's (relative: at most 7e-5, on the robot that moves least), centres of mass
within 4e-8 m. The test allows 1e-3 of each displacement and 1e-6 m on each centre-of-mass coordinate (issue 16's
target is 1e-2). With C's cap of 4 iterations the robot of random rest sizes was 0.4 % off (see
mjshift/simulate/warp.py).

The first run compiles Warp's kernels for the CPU (about 35 s here; cached in ~/.cache/warp after that).
"""

from dataclasses import replace

import numpy as np
import pytest

from mjshift.errors import MjshiftError
from mjshift.physics import PRETRAIN
from mjshift.robot import Robot
from mjshift.simulate import mujoco as cpu_engine
from mjshift.simulate import warp as warp_engine
from mjshift.structure import Structure
from mjshift.units import CM

PHYSICS = replace(PRETRAIN, duration=0.45)  # growth 0-0.2 s, drive from 0.4 s: 901 steps
RTOL = 1e-3  # of each displacement
COM_ATOL = 1e-6  # m, each centre of mass coordinate
BLOCK = Structure(np.ones((3, 2, 2), dtype=bool), name="block_3x2x2")


def robots() -> list[Robot]:
    """Four robots of one body: different phases and different rest sizes."""
    rng = np.random.default_rng(0)
    n = BLOCK.n_voxels
    return [
        Robot(BLOCK),
        Robot(BLOCK, phase=rng.uniform(-1, 1, n)),
        Robot(BLOCK, rest_size=rng.uniform(0.5 * CM, 1.8 * CM, n), phase=rng.uniform(-1, 1, n)),
        Robot(BLOCK, rest_size=np.full(n, 1.6 * CM), phase=BLOCK.coords[:, 0] / 3),
    ]


@pytest.fixture(scope="module")
def wp():
    pytest.importorskip("mujoco_warp", reason='mujoco-warp is not installed (pip install -e ".[gpu]")')
    import warp

    warp.config.quiet = True
    return warp


@pytest.fixture(scope="module")
def both(wp):
    batch = robots()
    return cpu_engine.evaluate(batch, PHYSICS, nthread=1), warp_engine.evaluate(batch, PHYSICS, device="cpu")


def assert_close(cpu, gpu):
    assert not cpu.diverged and not gpu.diverged
    assert gpu.displacement == pytest.approx(cpu.displacement, rel=RTOL)
    np.testing.assert_allclose(gpu.com_start, cpu.com_start, rtol=0, atol=COM_ATOL)
    np.testing.assert_allclose(gpu.com_end, cpu.com_end, rtol=0, atol=COM_ATOL)


def test_each_robot_moves_as_in_the_cpu_engine(both):
    cpu, gpu = both
    displacements = [o.displacement for o in cpu]
    assert min(displacements) > 0.01  # cm: every robot moves, so the comparison means something
    # the robots differ from one another by far more than the tolerance: each world has its own rest lengths
    assert min(np.diff(sorted(displacements))) > 5 * RTOL * max(displacements)
    for c, g in zip(cpu, gpu):
        assert_close(c, g)


def test_the_per_step_writes_are_the_scale_writers(wp):
    """One write of random scales, with every optional write on (floor bounds, hulls, friction switching), gives
    the CPU engine's ScaleWriter values in each world (to float32 rounding)."""
    physics = replace(PHYSICS, mujoco=replace(PHYSICS.mujoco, friction_dynamic=True))
    nworld = 3
    batch = warp_engine.WarpBatch(BLOCK, physics, nworld, device="cpu")
    rng = np.random.default_rng(1)
    scale = rng.uniform(0.3 * CM, 2.5 * CM, (nworld, BLOCK.n_voxels))
    qvel = rng.normal(0.0, 2e-3, (nworld, batch.model.nv))  # about half the voxels above stick_speed
    batch.d.qvel.assign(qvel.astype(np.float32))
    batch.scale.assign(scale)
    batch.write()

    model = batch.model
    lengths = np.tile(model.tendon_lengthspring, (nworld, 1, 1))
    size, bound = np.tile(model.geom_size, (nworld, 1, 1)), np.tile(model.geom_rbound, (nworld, 1))
    friction = np.tile(model.pair_friction, (nworld, 1, 1))
    writer = cpu_engine.ScaleWriter(batch.lattice, physics, lengths[:, :batch.n_springs], size, bound, friction)
    writer.write(scale, qvel.astype(np.float32).astype(float))
    for name, expected in (("tendon_lengthspring", lengths), ("geom_size", size), ("geom_rbound", bound),
                           ("pair_friction", friction)):
        np.testing.assert_allclose(getattr(batch.m, name).numpy(), expected, rtol=1e-6, atol=0, err_msg=name)
    assert len(np.unique(friction[:, :BLOCK.n_voxels, 0])) == 2  # both coefficients occur


def test_a_diverging_robot_is_flagged_and_spares_its_batch(wp, both):
    """With a strict strain limit, a body alternating 0.25 and 2 cm voxels fails (as in the CPU engine) and the
    robots beside it get the outcomes they get without it."""
    strict = replace(PHYSICS, mujoco=replace(PHYSICS.mujoco, divergence_strain=0.5))
    mixed = Robot(BLOCK, rest_size=np.where(np.arange(BLOCK.n_voxels) % 2, 0.25 * CM, 2 * CM))
    batch = robots()
    batch.insert(1, mixed)
    cpu = cpu_engine.evaluate([mixed], strict, nthread=1)[0]
    gpu = warp_engine.evaluate(batch, strict, device="cpu")
    assert cpu.diverged and "strain" in cpu.reason
    assert gpu[1].diverged and gpu[1].reason == cpu.reason and gpu[1].fitness == cpu.fitness
    others = gpu[:1] + gpu[2:]
    assert not any(o.diverged for o in others)
    for alone, beside in zip(both[1], others):
        assert beside.displacement == pytest.approx(alone.displacement, rel=1e-6)
        np.testing.assert_allclose(beside.com_end, alone.com_end, rtol=0, atol=1e-9)


def test_contact_capacity_covers_every_pair():
    model, _ = cpu_engine.compiled(BLOCK, PHYSICS)
    nconmax, njmax = warp_engine.constraint_capacity(model)
    assert nconmax == model.npair
    floor = BLOCK.n_voxels  # condim 3, elliptic: 3 rows each; the hull pairs are frictionless: 1 row each
    assert njmax == 3 * floor + (model.npair - floor)


def test_the_engine_prints_nothing_on_stdout(wp):
    """Warp's start-up banner and its per-module load lines would land in every command's output (a fresh process:
    they are printed once per process and module)."""
    import subprocess
    import sys

    script = ("from dataclasses import replace; import numpy as np; from mjshift.physics import PRETRAIN; "
              "from mjshift.robot import Robot; from mjshift.structure import Structure; "
              "from mjshift.simulate import warp; "
              "warp.evaluate([Robot(Structure(np.ones((2, 1, 1), dtype=bool)))], replace(PRETRAIN, duration=0.401), "
              "device='cpu')")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout == ""


def test_importing_or_running_the_engine_leaves_warps_config_as_it_was(wp):
    """wp.config is the user's: importing the engine changes none of its settings, and after an evaluation they
    are those of wp.init() (which sets the kernel cache's path) again: the log level it raised is restored (a fresh
    process, so that the import is the first)."""
    import subprocess
    import sys

    script = ("import types, warp; from dataclasses import replace; import numpy as np\n"
              "def settings():\n"
              "    return {k: v for k, v in vars(warp.config).items() if not k.startswith('_') and not "
              "isinstance(v, (types.ModuleType, types.FunctionType, type))}\n"
              "before = settings()\n"
              "from mjshift.simulate import warp as engine\n"
              "imported = settings()\n"
              "warp.init(); initialised = settings()\n"
              "from mjshift.physics import PRETRAIN; from mjshift.robot import Robot; "
              "from mjshift.structure import Structure\n"
              "engine.evaluate([Robot(Structure(np.ones((2, 1, 1), dtype=bool)))], replace(PRETRAIN, duration=0.401), "
              "device='cpu')\n"
              "ran = settings()\n"
              "print(len(before), imported == before, ran == initialised, "
              "sorted(k for k in {*initialised, *ran} if initialised.get(k) != ran.get(k)))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    count, imported, ran, changed = done.stdout.splitlines()[-1].split(maxsplit=3)  # after wp.init()'s banner
    assert int(count) > 10 and (imported, ran, changed.strip()) == ("True", "True", "[]")


def test_the_engine_raises_warps_log_level_only_while_it_runs(wp):
    """quiet(): at least WARNING inside (nested blocks too), the user's level back after the outermost; a quieter
    user level stays as it is."""
    before = wp.config.log_level
    try:
        wp.config.log_level = wp.LOG_DEBUG
        with warp_engine.quiet():
            assert wp.config.log_level == wp.LOG_WARNING
            with warp_engine.quiet():
                assert wp.config.log_level == wp.LOG_WARNING
            assert wp.config.log_level == wp.LOG_WARNING
        assert wp.config.log_level == wp.LOG_DEBUG
        assert warp_engine.batch_limit(BLOCK, PHYSICS, "cpu") == warp_engine.CPU_MAX_WORLDS
        assert wp.config.log_level == wp.LOG_DEBUG
        wp.config.log_level = wp.LOG_ERROR
        with warp_engine.quiet():
            assert wp.config.log_level == wp.LOG_ERROR
        assert wp.config.log_level == wp.LOG_ERROR
    finally:
        wp.config.log_level = before


def test_without_the_extra_the_engine_names_it(monkeypatch):
    if warp_engine.available():
        monkeypatch.setattr(warp_engine, "_IMPORT_ERROR", ImportError("No module named 'mujoco_warp'"))
    with pytest.raises(MjshiftError) as caught:
        warp_engine.evaluate([Robot(BLOCK)], PHYSICS)
    message = str(caught.value)
    assert 'pip install -e ".[gpu]"' in message and "\n" not in message


def test_where_the_extra_is_required_its_absence_stops_the_session_instead_of_skipping(tmp_path):
    """CI installs the gpu extra and sets MJSHIFT_REQUIRE_GPU_EXTRA=1 (.ci/run): a broken install must not pass as
    skipped tests. Here the extra is hidden from a child pytest (None in sys.modules, as if not installed)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    hide = ("import sys; sys.modules['mujoco_warp'] = sys.modules['warp'] = None; import pytest; "
            "sys.exit(pytest.main(['-q', '-p', 'no:cacheprovider', '-rs', sys.argv[1]]))")
    target = str(root / "tests" / "simulate" / "test_warp_device.py")
    env = {key: value for key, value in os.environ.items() if key != "MJSHIFT_REQUIRE_GPU_EXTRA"}
    skipped = subprocess.run([sys.executable, "-c", hide, target], cwd=root, env=env, capture_output=True,
                             text=True, timeout=300)
    assert skipped.returncode == 0 and 'mujoco-warp is not installed (pip install -e ".[gpu]")' in skipped.stdout
    required = subprocess.run([sys.executable, "-c", hide, target], cwd=root, capture_output=True, text=True,
                              timeout=300, env={**env, "MJSHIFT_REQUIRE_GPU_EXTRA": "1"})
    assert required.returncode == 4, required.stdout + required.stderr  # pytest's usage error
    assert "MJSHIFT_REQUIRE_GPU_EXTRA=1 but the gpu extra cannot be imported" in required.stderr

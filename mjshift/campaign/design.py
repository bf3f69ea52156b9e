"""The runs of a campaign and what they will cost; where each run lives is mjshift.records.layout's (RunSpec.key).

Controllers (reference-spec section 2): recovery run c uses pretraining run c % n_pretrain and, for "shape" and
"both" (and "control" started from the predamage controller), that run's controller turned c // n_pretrain
quarter-turns about z (half turns on a body whose grid is not square: CampaignPreset.turn_step). Its relative
performance is divided by that pretraining run's champion displacement.
"""

from __future__ import annotations

import hashlib
import os
import time
from dataclasses import dataclass, replace
from pathlib import PurePosixPath

import numpy as np

from mjshift.campaign.presets import CampaignPreset
from mjshift.fitness import steps_after
from mjshift.physics import MUJOCO_PRESETS
from mjshift.records.layout import EXPERIMENTS, INTACT, RunKey
from mjshift.structure import QUADRUPED, Structure, damage


SECONDS_PER_VOXEL_STEP = 9.0e-7
"""Wall seconds per voxel per MuJoCo step on a 2-core machine (2 simulation threads), everything included, for
plans made without measuring (FALLBACK_SPEED).

Measured over a whole `mjshift demo` campaign (344 evaluations of 140 and 108 voxels, 4.4 s each: 413 s for
4.6e8 voxel-steps) while another simulation job held one of the two cores. A 4.4 s quadruped evaluation is 140
voxels x 8801 steps."""

REFERENCE_SECONDS_PER_VOXEL_STEP = 3.1e-7
"""Wall seconds per voxel per step of the reference beam model's compiled path (mjshift.simulate.beam_fast) on
one core, for plans made without measuring: ``measure_reference_speed``'s two quadrupeds on a 2-core machine at
load average 2.2."""

NUMPY_REFERENCE_SECONDS_PER_VOXEL_STEP = 1.7e-6
"""The same for the numpy beam model (where numba is missing) at batch 2, which its per-call overhead dominates:
0.48 ms per step for one quadruped and 0.61 ms for two on a loaded 2-core machine (benchmarks/beam_speed.py)."""

CALIBRATION_TIME = 0.3
"""Simulated seconds of ``measure_speed``'s MuJoCo batch, s (the drive on from CALIBRATION_DRIVE_START)."""
CALIBRATION_DRIVE_START = 0.1
"""When the drive starts in ``measure_speed``'s batches, s: early, so that most of their steps are driven ones."""
REFERENCE_CALIBRATION_TIME = 0.2
"""Simulated seconds of ``measure_speed``'s reference batch, s."""


@dataclass(frozen=True)
class Speed:
    """What the estimates charge: wall seconds per voxel per step in MuJoCo and in the reference, and where those
    numbers come from.

    Attributes:
      seconds_per_voxel_step: wall s per voxel-step of a campaign's MuJoCo evaluations, everything included.
      source: how it was found, for the printed plan, e.g. "measured here just now (...)".
      reference_seconds_per_voxel_step: wall s per voxel-step of a generation's confirmations in the reference
        beam model (one batch of the confirmed robots, on one core).
      reference_source: how that was found.
    """

    seconds_per_voxel_step: float
    source: str
    reference_seconds_per_voxel_step: float = REFERENCE_SECONDS_PER_VOXEL_STEP
    reference_source: str = "the compiled reference's speed on a loaded 2-core machine"


def _reference_fallback() -> tuple[float, str]:
    """The stored reference speed of the path that will run: compiled, or numpy where numba is missing."""
    from mjshift.simulate import beam_fast

    if beam_fast.AVAILABLE:
        return REFERENCE_SECONDS_PER_VOXEL_STEP, "the compiled reference's speed on a loaded 2-core machine"
    return NUMPY_REFERENCE_SECONDS_PER_VOXEL_STEP, "the numpy reference's speed on a loaded 2-core machine"


STORED_SOURCE = "stored, measured on a 2-core machine with one core busy elsewhere"
"""Where SECONDS_PER_VOXEL_STEP comes from, as a plan made without measuring names it."""

FALLBACK_SPEED = Speed(SECONDS_PER_VOXEL_STEP, STORED_SOURCE)
"""The stored speed with the compiled reference's (``fallback_speed`` picks the reference path that will run)."""


def fallback_speed() -> Speed:
    """The speed of plans made without measuring: FALLBACK_SPEED with the reference path that will run."""
    reference, source = _reference_fallback()
    return replace(FALLBACK_SPEED, reference_seconds_per_voxel_step=reference, reference_source=source)


def _load() -> str:
    try:
        return f", load average {os.getloadavg()[0]:.1f}"
    except OSError:  # no load average on this platform
        return ""


def _calibration_robots(n: int, body: Structure = QUADRUPED) -> list:
    """n robots of ``body`` with random phases and rest sizes within 0.1 % of 1 cm (distinct, so every one is
    stepped)."""
    from mjshift.robot import Robot

    rng = np.random.default_rng(0)
    voxels = body.n_voxels
    return [Robot(body, rest_size=0.01 * (1 + 1e-3 * rng.random(voxels)), phase=rng.uniform(-1, 1, voxels))
            for _ in range(n)]


def _robots_text(n: int, body: Structure) -> str:
    """"2 quadrupeds", or "1 robot of the body 'tray'"."""
    if body == QUADRUPED:
        return f"{n} quadruped{'s' * (n > 1)}"
    return f"{n} robot{'s' * (n > 1)} of the body {body.name!r}"


def measure_reference_speed(preset: CampaignPreset) -> tuple[float, str]:
    """Times one batch of ``preset.transfer_aware`` robots of the campaign's body in the reference beam model (the
    path confirmations run, compiled or numpy), now: (wall s per voxel-step, where it comes from). A first tiny run
    loads or compiles the compiled path and is not timed."""
    from mjshift.simulate import beam, beam_fast

    physics = preset.physics("pretrain")
    physics = replace(physics, actuation=replace(physics.actuation, start_time=CALIBRATION_DRIVE_START))
    n = max(1, preset.transfer_aware)
    robots = _calibration_robots(n, preset.body)
    beam.evaluate(robots[:1], replace(physics, duration=CALIBRATION_DRIVE_START + 0.01))
    timed = replace(physics, duration=REFERENCE_CALIBRATION_TIME)
    start = time.perf_counter()
    beam.evaluate(robots, timed)
    seconds = time.perf_counter() - start
    steps = steps_after(timed.duration, timed.beam_timestep)
    path = "compiled" if beam_fast.AVAILABLE else "numpy"
    return (seconds / (n * robots[0].structure.n_voxels * steps),
            f"the {path} reference measured here just now ({_robots_text(n, preset.body)}: {seconds:.2g} s{_load()})")


def measure_speed(preset: CampaignPreset, nthread: int = 0) -> Speed:
    """Times one MuJoCo batch of the campaign's body on this machine, now, with the campaign's physics and threads, and,
    for a confirming preset, one reference batch of its confirmations (``measure_reference_speed``).

    It times MuJoCo C whatever ``preset.engine`` is (``mjshift campaign --engine warp`` does not call it: Warp's
    first batch compiles its kernels, and its speed on a GPU is unmeasured).

    The MuJoCo batch is one quadruped per thread (at most population + immigrants, a generation's batch)
    simulated for CALIBRATION_TIME with the drive on from CALIBRATION_DRIVE_START: about 0.2 s of wall time on an
    idle 2-core machine, and proportionally more when other work slows it down, which is the point. Compiling the
    model is not timed. It is a snapshot of the machine's load: a load that changes during a campaign moves the
    rest, and evaluations are an upper bound (the fitness cache skips repeated phenotypes).

    Args:
      preset: the campaign; its pretraining physics (--mujoco and --set values included) is simulated.
      nthread: simulation threads, as the campaign will use them (0: all CPUs).

    Returns:
      Speed: the measured wall s per voxel-step of both, with sources naming the batches and the load average.
    """
    from mjshift.simulate.mujoco import compiled, simulate

    physics = preset.physics("pretrain")
    physics = replace(physics, duration=CALIBRATION_TIME,
                      actuation=replace(physics.actuation, start_time=CALIBRATION_DRIVE_START))
    threads = nthread or os.cpu_count() or 1
    n = max(1, min(threads, preset.population + preset.immigrants))
    robots = _calibration_robots(n, preset.body)
    voxels = robots[0].structure.n_voxels
    model, _ = compiled(robots[0].structure, physics)
    start = time.perf_counter()
    simulate(robots, physics, nthread)
    seconds = time.perf_counter() - start
    mujoco = (seconds / (n * voxels * steps_after(physics.duration, model.opt.timestep)),
              f"measured here just now ({_robots_text(n, preset.body)} on {threads} thread{'s' * (threads > 1)}: "
              f"{seconds:.2g} s{_load()})")
    reference = measure_reference_speed(preset) if preset.transfer_aware else _reference_fallback()
    return Speed(*mujoco, *reference)


@dataclass(frozen=True)
class RunSpec:
    """One evolution run of a campaign.

    Attributes:
      experiment: "pretrain", "recovery" or "size_effect".
      scenario: the damage name, or "intact".
      option: "control", "shape" or "both" for recovery; "pretrain" or "big" otherwise.
      index: the pretraining run k, the recovery controller c, or the size-effect run k.
      generations: the last generation of the run.
      pretrain_run: the paired pretraining run (c % n_pretrain) of a recovery run; None otherwise.
      quarter_turns: quarter-turns of the paired controller of a recovery run (c // n_pretrain, times
        CampaignPreset.turn_step); 0 otherwise.
      body: the body the run evolves on (the intact body, or the scenario's damaged body); None: the paper's,
        the quadruped or its damage named by ``scenario`` (``structure``).
    """

    experiment: str
    scenario: str
    option: str
    index: int
    generations: int
    pretrain_run: int | None = None
    quarter_turns: int = 0
    body: Structure | None = None

    @property
    def key(self) -> RunKey:
        """(experiment, scenario, option, controller): the run's name in curves.csv and transfer.csv."""
        return RunKey(self.experiment, self.scenario, self.option, self.index)

    @property
    def path(self) -> PurePosixPath:
        """The run's directory inside the campaign directory (mjshift.records.layout)."""
        return self.key.path

    @property
    def structure(self) -> Structure:
        """The body the run evolves on: ``body``, else the quadruped or its paper damage ``scenario``."""
        if self.body is not None:
            return self.body
        return QUADRUPED if self.scenario == INTACT else damage(self.scenario)

    def seed(self, campaign_seed: int) -> int:
        """The run's seed: the first 8 bytes of sha256("<campaign seed>/<path>") as an integer."""
        return int(hashlib.sha256(f"{campaign_seed}/{self.path}".encode()).hexdigest()[:16], 16)


def pretrain_path(k: int) -> PurePosixPath:
    return RunKey.pretrain(k).path


def design(preset: CampaignPreset) -> tuple[RunSpec, ...]:
    """Every run of a campaign in the order the runner does them: pretraining, recovery, size effect."""
    body = preset.body
    runs = [RunSpec("pretrain", INTACT, "pretrain", k, preset.pretrain_generations, body=body)
            for k in range(preset.n_pretrain)]
    for scenario in preset.scenarios:
        damaged = preset.damaged(scenario)
        for option in preset.options:
            for c in range(preset.n_controllers):
                runs.append(RunSpec("recovery", scenario, option, c, preset.recovery_generations,
                                    pretrain_run=c % preset.n_pretrain,
                                    quarter_turns=c // preset.n_pretrain * preset.turn_step, body=damaged))
    runs += [RunSpec("size_effect", INTACT, "big", k, preset.size_effect_generations, body=body)
             for k in range(preset.size_effect_runs)]
    return tuple(runs)


def max_evaluations(preset: CampaignPreset, generations: int) -> int:
    """Evaluations of one run at most: the random start, then a child per parent and the immigrants per generation
    (the fitness cache makes the actual number smaller when a child repeats a phenotype)."""
    return preset.population + generations * (preset.population + preset.immigrants)


def max_reference_evaluations(preset: CampaignPreset, generations: int) -> int:
    """Reference (beam-model) evaluations of one transfer-aware run at most: the top ``preset.transfer_aware`` new
    robots of the random start and of every later generation (fewer when fewer are new and valid); 0 when off."""
    k = preset.transfer_aware
    return min(k, preset.population) + generations * min(k, preset.population + preset.immigrants)


def reference_seconds(preset: CampaignPreset, spec: RunSpec, speed: Speed = FALLBACK_SPEED) -> float:
    """Estimated wall seconds of one run's confirmations in the reference: per generation, one batch of the top
    ``preset.transfer_aware`` robots for the reference's steps (duration / physics.beam_timestep: the shape
    physics' DtFrac 0.3 takes three times the steps of the others') at ``speed.reference_seconds_per_voxel_step``;
    0 when not transfer-aware."""
    if preset.transfer_aware == 0:
        return 0.0
    physics = preset.physics(spec.option)
    steps = steps_after(physics.duration, physics.beam_timestep)
    return (max_reference_evaluations(preset, spec.generations) * spec.structure.n_voxels * steps
            * speed.reference_seconds_per_voxel_step)


def mujoco_seconds(preset: CampaignPreset, spec: RunSpec, speed: Speed = FALLBACK_SPEED) -> float:
    """Estimated wall seconds of one run's MuJoCo evaluations at ``speed``."""
    physics = preset.physics(spec.option)
    steps = steps_after(physics.duration, physics.mujoco.timestep)
    voxel_steps = max_evaluations(preset, spec.generations) * spec.structure.n_voxels * steps
    return voxel_steps * speed.seconds_per_voxel_step


def run_seconds(preset: CampaignPreset, spec: RunSpec, speed: Speed = FALLBACK_SPEED) -> float:
    """Estimated wall seconds of one run: its MuJoCo evaluations plus its confirmations in the reference."""
    return mujoco_seconds(preset, spec, speed) + reference_seconds(preset, spec, speed)


@dataclass(frozen=True)
class Cost:
    """What a group of runs costs: runs, evaluations (at most) and estimated wall hours on this machine.

    Attributes:
      hours: everything, the beam-model confirmations of a transfer-aware campaign included.
      reference_evaluations: beam-model evaluations (at most) of a transfer-aware campaign; 0 otherwise.
      reference_hours: the part of ``hours`` they take.
    """

    label: str
    runs: int
    evaluations: int
    hours: float
    reference_evaluations: int = 0
    reference_hours: float = 0.0


def estimate(preset: CampaignPreset, speed: Speed = FALLBACK_SPEED) -> tuple[Cost, ...]:
    """The cost of each experiment of a campaign at ``speed``, then the total (label "total"). The pretraining
    runs of a campaign that recovers from released champions (``preset.pretrained``) cost nothing: they are copied,
    not run."""
    costs = []
    for experiment in EXPERIMENTS:
        specs = [s for s in design(preset) if s.experiment == experiment]
        if experiment == "pretrain" and preset.pretrained:
            costs.append(Cost(experiment, len(specs), 0, 0.0))
            continue
        costs.append(Cost(experiment, len(specs), sum(max_evaluations(preset, s.generations) for s in specs),
                          sum(run_seconds(preset, s, speed) for s in specs) / 3600,
                          sum(max_reference_evaluations(preset, s.generations) for s in specs),
                          sum(reference_seconds(preset, s, speed) for s in specs) / 3600))
    costs.append(Cost("total", sum(c.runs for c in costs), sum(c.evaluations for c in costs),
                      sum(c.hours for c in costs), sum(c.reference_evaluations for c in costs),
                      sum(c.reference_hours for c in costs)))
    return tuple(costs)


def mujoco_preset_name(mujoco) -> str:
    """The name of MuJoCo settings in mjshift.physics.MUJOCO_PRESETS, or "custom"."""
    return next((name for name, known in MUJOCO_PRESETS.items() if known == mujoco), "custom")


def cost_table(preset: CampaignPreset, speed: Speed = FALLBACK_SPEED) -> str:
    """A text table of ``estimate(preset, speed)`` with a heading naming the design and lines saying where the
    speeds come from (``measure_speed``'s measurement, or the stored constants of ``fallback_speed``) and, for a
    confirming preset, what the confirmations add."""
    lines = [
        f"preset {preset.name}: {len(preset.scenarios)} scenarios x {len(preset.options)} options "
        f"({', '.join(preset.options)}) x {preset.n_controllers} controllers, {preset.n_pretrain} pretraining and "
        f"{preset.size_effect_runs} size-effect runs; population {preset.population}, generations "
        f"{preset.pretrain_generations} / {preset.recovery_generations} / {preset.size_effect_generations} "
        f"(pretrain / recovery / size effect), {preset.physics('pretrain').duration:g} s simulations"
        + ("" if preset.body == QUADRUPED else f", body {preset.body.name!r} ({preset.body.n_voxels} voxels on "
                                              f"{' x '.join(map(str, preset.body.shape))})")
        + ("" if preset.lattice is None else f", MuJoCo preset {mujoco_preset_name(preset.lattice)}")
        + ("" if preset.engine == "mujoco" else f", engine {preset.engine}")
        + ("" if not preset.physics_settings else
           ", physics set: " + " ".join(f"{target}={value}" for target, value in preset.physics_settings))
        + ("" if not preset.pretrained else f", recovering from {len(preset.pretrained)} released "
                                            f"champion{'s' * (len(preset.pretrained) > 1)} (no pretraining)"),
        f"{'':>12} {'runs':>6} {'evaluations':>12} {'hours':>11}",
    ]
    costs = estimate(preset, speed)
    for cost in costs:
        lines.append(f"{cost.label:>12} {cost.runs:6d} {cost.evaluations:12d} {cost.hours:11.3g}")
    lines.append(f"(MuJoCo at {speed.seconds_per_voxel_step:.2g} s per voxel-step, {speed.source}; evaluations are "
                 "an upper bound)")
    total = costs[-1]
    if preset.transfer_aware:
        penalty = f", overshoot penalty {preset.transfer_penalty:g}" if preset.transfer_penalty else ""
        widening = "" if not preset.transfer_hold else (
            f"; a generation none of whose confirmed robots keeps {preset.transfer_hold:.0%} of its MuJoCo "
            f"displacement there confirms its next {preset.transfer_aware} too, up to all "
            f"{preset.population + preset.immigrants}, which the estimate does not count")
        mujoco = total.hours - total.reference_hours
        share = f", {total.reference_hours / mujoco:.0%} of MuJoCo's" if mujoco > 0 else ""
        lines.append(f"reference confirmations (top {preset.transfer_aware} new robots per generation in the beam "
                     f"model{penalty}): {total.reference_evaluations} evaluations, +{total.reference_hours:.3g} h "
                     f"(included above{share}; {speed.reference_seconds_per_voxel_step:.2g} s per voxel-step, "
                     f"{speed.reference_source}){widening}")
    else:
        lines.append("MuJoCo alone (--transfer-aware 0): nothing is confirmed in the reference; `mjshift transfer "
                     "DIR` measures afterwards how much of it holds")
    if preset.engine == "warp":
        lines.append("engine warp: the hours are at MuJoCo C's speed; MuJoCo Warp's on a GPU is unmeasured, and on "
                     "Warp's CPU device it runs about 18x slower than MuJoCo C")
    return "\n".join(lines)

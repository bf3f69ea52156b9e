"""The runs of a campaign and what they will cost; where each run lives is mjshift.records.layout's (RunSpec.key).

Controllers (reference-spec section 2): recovery run c uses pretraining run c % n_pretrain and, for "shape" and
"both" (and "control" started from the predamage controller), that run's controller turned c // n_pretrain
quarter-turns about z. Its relative performance is divided by that pretraining run's champion displacement.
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
from mjshift.physics import LATTICES
from mjshift.records.layout import EXPERIMENTS, INTACT, RunKey
from mjshift.structure import QUADRUPED, Structure, damage


SECONDS_PER_VOXEL_STEP = 9.0e-7
"""Wall seconds per voxel per MuJoCo step on this 2-core machine (2 simulation threads), everything included.

Measured over a whole `mjshift demo` campaign (344 evaluations of 140 and 108 voxels, 4.4 s each: 413 s for
4.6e8 voxel-steps) while another engineer's simulation job held one of the two cores. Batches alone on an idle
machine run at 5.2e-7 s and under moderate load at 6.5e-7 s (experiments/time_evaluation.py), so estimates are
upper bounds there. A 4.4 s quadruped evaluation is 140 voxels x 11001 steps.

The documented fallback: `mjshift presets` and `--plan` use it (they must be instant); a campaign that is about to
run measures the machine at hand instead (``measure_speed``)."""

BEAM_SECONDS_PER_STEP = 3.6e-4
"""Wall seconds per step of one reference beam-model batch, whatever its size (numpy's per-call overhead), on one
core of this machine: the fixed part of the beam model's cost, which dominates the small batches of a
transfer-aware run's confirmations."""
BEAM_SECONDS_PER_VOXEL_STEP = 8.6e-7
"""Wall seconds per voxel per step of the reference beam model on one core, on top of BEAM_SECONDS_PER_STEP.

Measured with benchmarks/beam_speed.py (quadrupeds, DtFrac 0.9, batches of 1, 2, 8 and 25 for 1-2 s) on this
2-core machine while other jobs kept it loaded (load average 2.5): a batch of n quadrupeds takes 0.48, 0.61, 1.36
and 3.4 ms per step for n = 1, 2, 8 and 25, i.e. 3.6e-4 s + 8.6e-7 s x 140 n. A batch of 50 is thus 0.91 us per
voxel-step (the README: 0.94); a 4.4 s quadruped alone costs 4.6 s at DtFrac 0.9 (9714 steps) and 14 s at the
shape physics' DtFrac 0.3 (29142 steps), against about 1.1 s in MuJoCo."""

CALIBRATION_TIME = 0.3
"""Simulated seconds of ``measure_speed``'s batch, s (the drive on from CALIBRATION_DRIVE_START)."""
CALIBRATION_DRIVE_START = 0.1
"""When the drive starts in ``measure_speed``'s batch, s: early, so that most of its steps are driven ones."""


@dataclass(frozen=True)
class Speed:
    """What the estimates charge for MuJoCo: wall seconds per voxel per step, and where that number comes from.

    Attributes:
      seconds_per_voxel_step: wall s per voxel-step of a campaign's evaluations, everything included.
      source: how it was found, for the printed plan, e.g. "measured here just now (...)".
    """

    seconds_per_voxel_step: float
    source: str


FALLBACK_SPEED = Speed(SECONDS_PER_VOXEL_STEP, "measured on a 2-core machine with one core busy elsewhere")
"""The speed of plans made without measuring (``mjshift presets``, ``--plan``): SECONDS_PER_VOXEL_STEP."""


def measure_speed(preset: CampaignPreset, nthread: int = 0) -> Speed:
    """Times one MuJoCo batch of quadrupeds on this machine, now, with the campaign's physics and threads.

    It times MuJoCo C whatever ``preset.engine`` is (``mjshift campaign --engine warp`` does not call it: Warp's
    first batch compiles its kernels, and its speed on a GPU is unmeasured).

    One quadruped per thread (at most population + immigrants, a generation's batch) with random phases and rest
    sizes within 0.1 % of 1 cm (distinct shapes, so that every robot is stepped), simulated for CALIBRATION_TIME
    with the drive on from CALIBRATION_DRIVE_START: about 0.2 s of wall time on an idle 2-core machine, and
    proportionally more when other work slows it down, which is the point. Compiling the model is not timed.
    It is a snapshot of the machine's load: a reduced demo campaign (4 + 3 generations, 270 s on this 2-core
    machine at load average 4) took 0.76 times the estimate measured just before it (its evaluations are an upper
    bound: the fitness cache skips repeated phenotypes), and a load that changes during a campaign moves the rest.

    Args:
      preset: the campaign; its pretraining physics (lattice and --set values included) is simulated.
      nthread: simulation threads, as the campaign will use them (0: all CPUs).

    Returns:
      Speed: the measured wall s per voxel-step, with a source naming the batch, the threads and the load average.
    """
    from mjshift.robot import Robot
    from mjshift.simulate.mujoco import compiled, simulate
    from mjshift.structure import QUADRUPED

    physics = preset.physics("pretrain")
    physics = replace(physics, duration=CALIBRATION_TIME,
                      actuation=replace(physics.actuation, start_time=CALIBRATION_DRIVE_START))
    threads = nthread or os.cpu_count() or 1
    n = max(1, min(threads, preset.population + preset.immigrants))
    rng = np.random.default_rng(0)
    voxels = QUADRUPED.n_voxels
    robots = [Robot(QUADRUPED, rest_size=0.01 * (1 + 1e-3 * rng.random(voxels)), phase=rng.uniform(-1, 1, voxels))
              for _ in range(n)]
    model, _ = compiled(QUADRUPED, physics)
    start = time.perf_counter()
    simulate(robots, physics, nthread)
    seconds = time.perf_counter() - start
    try:
        load = f", load average {os.getloadavg()[0]:.1f}"
    except OSError:  # no load average on this platform
        load = ""
    return Speed(seconds / (n * voxels * steps_after(physics.duration, model.opt.timestep)),
                 f"measured here just now ({n} quadruped{'s' * (n > 1)} on {threads} thread{'s' * (threads > 1)}: "
                 f"{seconds:.2g} s{load})")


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
      quarter_turns: turns of the paired controller (c // n_pretrain) of a recovery run; 0 otherwise.
    """

    experiment: str
    scenario: str
    option: str
    index: int
    generations: int
    pretrain_run: int | None = None
    quarter_turns: int = 0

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
        return QUADRUPED if self.scenario == INTACT else damage(self.scenario)

    def seed(self, campaign_seed: int) -> int:
        """The run's seed: the first 8 bytes of sha256("<campaign seed>/<path>") as an integer."""
        return int(hashlib.sha256(f"{campaign_seed}/{self.path}".encode()).hexdigest()[:16], 16)


def pretrain_path(k: int) -> PurePosixPath:
    return RunKey.pretrain(k).path


def design(preset: CampaignPreset) -> tuple[RunSpec, ...]:
    """Every run of a campaign in the order the runner does them: pretraining, recovery, size effect."""
    runs = [RunSpec("pretrain", INTACT, "pretrain", k, preset.pretrain_generations) for k in range(preset.n_pretrain)]
    for scenario in preset.scenarios:
        for option in preset.options:
            for c in range(preset.n_controllers):
                runs.append(RunSpec("recovery", scenario, option, c, preset.recovery_generations,
                                    pretrain_run=c % preset.n_pretrain, quarter_turns=c // preset.n_pretrain))
    runs += [RunSpec("size_effect", INTACT, "big", k, preset.size_effect_generations)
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


def reference_seconds(preset: CampaignPreset, spec: RunSpec) -> float:
    """Estimated wall seconds of one run's beam-model confirmations: per generation, one batch of the top
    ``preset.transfer_aware`` robots for the beam's steps (duration / physics.beam_timestep) at
    BEAM_SECONDS_PER_STEP + BEAM_SECONDS_PER_VOXEL_STEP per voxel; 0 when not transfer-aware."""
    if preset.transfer_aware == 0:
        return 0.0
    physics = preset.physics(spec.option)
    steps = steps_after(physics.duration, physics.beam_timestep)
    voxels = spec.structure.n_voxels
    start = min(preset.transfer_aware, preset.population)
    batch = min(preset.transfer_aware, preset.population + preset.immigrants)
    per_step = [BEAM_SECONDS_PER_STEP + n * voxels * BEAM_SECONDS_PER_VOXEL_STEP for n in (start, batch)]
    return steps * (per_step[0] + spec.generations * per_step[1])


def run_seconds(preset: CampaignPreset, spec: RunSpec, speed: Speed = FALLBACK_SPEED) -> float:
    """Estimated wall seconds of one run: its MuJoCo voxel-steps at ``speed`` (default SECONDS_PER_VOXEL_STEP),
    plus its beam-model confirmations (``reference_seconds``) when the preset is transfer-aware."""
    physics = preset.physics(spec.option)
    steps = steps_after(physics.duration, physics.mujoco.timestep)
    voxel_steps = max_evaluations(preset, spec.generations) * spec.structure.n_voxels * steps
    return voxel_steps * speed.seconds_per_voxel_step + reference_seconds(preset, spec)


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
    """The cost of each experiment of a campaign at ``speed``, then the total (label "total")."""
    costs = []
    for experiment in EXPERIMENTS:
        specs = [s for s in design(preset) if s.experiment == experiment]
        costs.append(Cost(experiment, len(specs), sum(max_evaluations(preset, s.generations) for s in specs),
                          sum(run_seconds(preset, s, speed) for s in specs) / 3600,
                          sum(max_reference_evaluations(preset, s.generations) for s in specs),
                          sum(reference_seconds(preset, s) for s in specs) / 3600))
    costs.append(Cost("total", sum(c.runs for c in costs), sum(c.evaluations for c in costs),
                      sum(c.hours for c in costs), sum(c.reference_evaluations for c in costs),
                      sum(c.reference_hours for c in costs)))
    return tuple(costs)


def lattice_name(lattice) -> str:
    """The name of a lattice in mjshift.physics.LATTICES, or "custom"."""
    return next((name for name, known in LATTICES.items() if known == lattice), "custom")


def cost_table(preset: CampaignPreset, speed: Speed = FALLBACK_SPEED) -> str:
    """A text table of ``estimate(preset, speed)`` with a heading naming the design and a line saying where the
    speed comes from (FALLBACK_SPEED: the constant measured on a 2-core machine; or ``measure_speed``'s)."""
    lines = [
        f"preset {preset.name}: {len(preset.scenarios)} scenarios x {len(preset.options)} options "
        f"({', '.join(preset.options)}) x {preset.n_controllers} controllers, {preset.n_pretrain} pretraining and "
        f"{preset.size_effect_runs} size-effect runs; population {preset.population}, generations "
        f"{preset.pretrain_generations} / {preset.recovery_generations} / {preset.size_effect_generations} "
        f"(pretrain / recovery / size effect), {preset.physics('pretrain').duration:g} s simulations"
        + ("" if preset.lattice is None else f", MuJoCo lattice {lattice_name(preset.lattice)}")
        + ("" if preset.engine == "mujoco" else f", engine {preset.engine}")
        + ("" if not preset.physics_settings else
           ", physics set: " + " ".join(f"{target}={value}" for target, value in preset.physics_settings)),
        f"{'':>12} {'runs':>6} {'evaluations':>12} {'hours here':>11}",
    ]
    for cost in estimate(preset, speed):
        lines.append(f"{cost.label:>12} {cost.runs:6d} {cost.evaluations:12d} {cost.hours:11.3g}")
    lines.append(f"(hours at {speed.seconds_per_voxel_step:.2g} s per voxel-step, {speed.source}; evaluations are "
                 "an upper bound)")
    if preset.transfer_aware:
        total = estimate(preset, speed)[-1]
        penalty = f", overshoot penalty {preset.transfer_penalty:g}" if preset.transfer_penalty else ""
        lines.append(f"reference confirmations (transfer-aware, top {preset.transfer_aware} per generation in the "
                     f"beam model{penalty}): {total.reference_evaluations} evaluations, +{total.reference_hours:.3g} h "
                     f"(included in the hours above; {BEAM_SECONDS_PER_STEP:.2g} s per step + "
                     f"{BEAM_SECONDS_PER_VOXEL_STEP:.2g} s per voxel-step on one core)")
    else:
        aware = estimate(replace(preset, transfer_aware=1), speed)[-1]
        lines.append(f"transfer-aware (--transfer-aware 1: the best new robot of each generation confirmed in the "
                     f"beam model): +{aware.reference_evaluations} reference evaluations, +{aware.reference_hours:.3g} h")
    if preset.engine == "warp":
        lines.append("engine warp: the hours are at MuJoCo C's speed; MuJoCo Warp's on a GPU is unmeasured, and on "
                     "Warp's CPU device it runs about 18x slower than MuJoCo C")
    return "\n".join(lines)

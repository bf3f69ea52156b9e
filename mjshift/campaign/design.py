"""The runs of a campaign, where each lives, and what they will cost.

Layout of a campaign directory (the report layer reads these names):
  pretrain/run_<k>/                                 predamage training run k
  recovery/<scenario>/<option>/controller_<c>/      recovery with controller c
  size_effect/big/run_<k>/                          size-effect control run k
Each holds an evolve run (log.csv, checkpoint.pkl) and, once finished, champion.npz.

Controllers (reference-spec section 2): recovery run c uses pretraining run c % n_pretrain and, for "shape" and
"both" (and "control" started from the predamage controller), that run's controller turned c // n_pretrain
quarter-turns about z. Its relative performance is divided by that pretraining run's champion displacement.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import PurePosixPath

from mjshift.campaign.presets import CampaignPreset
from mjshift.fitness import steps_after
from mjshift.structure import QUADRUPED, Structure, damage

EXPERIMENTS = ("pretrain", "recovery", "size_effect")
INTACT = "intact"
"""The scenario name of runs on the undamaged quadruped."""

SECONDS_PER_VOXEL_STEP = 9.0e-7
"""Wall seconds per voxel per MuJoCo step on this 2-core machine (2 simulation threads), everything included.

Measured over a whole `mjshift demo` campaign (344 evaluations of 140 and 108 voxels, 4.4 s each: 413 s for
4.6e8 voxel-steps) while another engineer's simulation job held one of the two cores. Batches alone on an idle
machine run at 5.2e-7 s and under moderate load at 6.5e-7 s (experiments/time_evaluation.py), so estimates are
upper bounds there. A 4.4 s quadruped evaluation is 140 voxels x 11001 steps."""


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
    def path(self) -> PurePosixPath:
        """The run's directory inside the campaign directory."""
        if self.experiment == "pretrain":
            return PurePosixPath("pretrain", f"run_{self.index}")
        if self.experiment == "recovery":
            return PurePosixPath("recovery", self.scenario, self.option, f"controller_{self.index}")
        return PurePosixPath("size_effect", "big", f"run_{self.index}")

    @property
    def structure(self) -> Structure:
        return QUADRUPED if self.scenario == INTACT else damage(self.scenario)

    def seed(self, campaign_seed: int) -> int:
        """The run's seed: the first 8 bytes of sha256("<campaign seed>/<path>") as an integer."""
        return int(hashlib.sha256(f"{campaign_seed}/{self.path}".encode()).hexdigest()[:16], 16)


def pretrain_path(k: int) -> PurePosixPath:
    return PurePosixPath("pretrain", f"run_{k}")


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


def run_seconds(preset: CampaignPreset, spec: RunSpec) -> float:
    """Estimated wall seconds of one run on this machine: its voxel-steps at SECONDS_PER_VOXEL_STEP."""
    physics = preset.physics(spec.option)
    steps = steps_after(physics.duration, physics.mujoco.timestep)
    return max_evaluations(preset, spec.generations) * spec.structure.n_voxels * steps * SECONDS_PER_VOXEL_STEP


@dataclass(frozen=True)
class Cost:
    """What a group of runs costs: runs, evaluations (at most) and estimated wall hours on this machine."""

    label: str
    runs: int
    evaluations: int
    hours: float


def estimate(preset: CampaignPreset) -> tuple[Cost, ...]:
    """The cost of each experiment of a campaign, then the total (label "total")."""
    costs = []
    for experiment in EXPERIMENTS:
        specs = [s for s in design(preset) if s.experiment == experiment]
        costs.append(Cost(experiment, len(specs), sum(max_evaluations(preset, s.generations) for s in specs),
                          sum(run_seconds(preset, s) for s in specs) / 3600))
    costs.append(Cost("total", sum(c.runs for c in costs), sum(c.evaluations for c in costs),
                      sum(c.hours for c in costs)))
    return tuple(costs)


def cost_table(preset: CampaignPreset) -> str:
    """A text table of ``estimate(preset)`` with a heading naming the design."""
    lines = [
        f"preset {preset.name}: {len(preset.scenarios)} scenarios x {len(preset.options)} options "
        f"({', '.join(preset.options)}) x {preset.n_controllers} controllers, {preset.n_pretrain} pretraining and "
        f"{preset.size_effect_runs} size-effect runs; population {preset.population}, generations "
        f"{preset.pretrain_generations} / {preset.recovery_generations} / {preset.size_effect_generations} "
        f"(pretrain / recovery / size effect), {preset.physics('pretrain').duration:g} s simulations",
        f"{'':>12} {'runs':>6} {'evaluations':>12} {'hours here':>11}",
    ]
    for cost in estimate(preset):
        lines.append(f"{cost.label:>12} {cost.runs:6d} {cost.evaluations:12d} {cost.hours:11.3g}")
    lines.append(f"(hours at the measured {SECONDS_PER_VOXEL_STEP:.2g} s per voxel-step on this 2-core machine; "
                 "evaluations are an upper bound)")
    return "\n".join(lines)

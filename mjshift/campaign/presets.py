"""Campaign presets: frozen descriptions of a whole experimental design and its sizes.

    SMOKE   minutes: every scenario and all three options, tiny populations, 0.6 s simulations (the tests).
    DEMO    the README's first command: one predamage run, the all-legs cut, recovery by shape and by control.
    QUICK   a scaled-down design of the paper (all nine scenarios, control and shape).
    STUDY   the reproduction study: the paper's design with 12 controllers per group, sized for statistics that
            can decide on a 2-core machine over several sittings.
    PAPER   the paper's numbers: population 50, 1500 + 500 generations, 20 controllers (meant for a cluster).

Every preset a user runs (DEMO, QUICK, STUDY, PAPER) evolves on confirmed fitness: the CONFIRM_TOP best new robots of
every generation are re-simulated in the reference beam model and scored against it with the overshoot penalty
CONFIRM_PENALTY (mjshift.evolve.confirm), so that what a campaign prints holds in the reference. MuJoCo alone:
``preset("quick", transfer_aware=0)`` (``--transfer-aware 0``); SMOKE, the tests' preset, is MuJoCo alone.

A variant is one line, e.g. ``replace(QUICK, options=("control", "shape", "both"))``; ``preset(name, ...)`` does
that with checks. ``mjshift presets`` prints what each costs (mjshift.campaign.design.estimate). On MuJoCo
Warp: ``replace(QUICK, engine="warp")``. On another body (``mjshift campaign --body FILE --damage ...``)::

    body = load_body("tray.vxa")                          # mjshift.structure
    cut = apply_damage(body, "0:2,0:4,0:1")               # scenario "box_0_2_0_4_0_1"
    replace(SMOKE, body=body, damages=(cut,), scenarios=(cut.name,))

Physics per experiment (reference-spec sections 0 and 2): predamage training "pretrain" (DtFrac 0.9,
MinTempFact 0.1), control recovery "control" (MinTempFact 0.25), shape recovery and shape-plus-control "shape"
(DtFrac 0.3, MinTempFact 0.25), size effect "big"; names of mjshift.physics.PRESETS.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import MappingProxyType

from mjshift.errors import ConfigurationError
from mjshift.evolve import FILL_RULES
from mjshift.physics import PRESETS as PHYSICS_PRESETS
from mjshift.physics import PHYSICS_OF, MujocoPhysics, Physics  # PHYSICS_OF re-exported
from mjshift.records.transfer_table import POOR_TRANSFER
from mjshift.settings import setting_value, with_settings
from mjshift.simulate import MUJOCO_ENGINES
from mjshift.structure import DAMAGES, GRID_SHAPE, QUADRUPED, Structure, apply_damage
from mjshift.structure.bodies import SAFE_NAME
from mjshift.structure.damage import INTACT_NAME

OPTIONS = ("control", "shape", "both")
"""Recovery options: re-evolve the phase CPPN (shape fixed at 1 cm); keep the turned predamage controller and
evolve the rest-size CPPN; evolve both, starting from the turned predamage phase CPPN (the paper's future work)."""
PAPER_OPTIONS = ("control", "shape")
CONTROL_STARTS = ("random", "predamage")
"""How control recovery starts: from random CPPNs (the original D scripts) or from the paired predamage CPPN."""
CONFIRM_TOP = 2
"""Robots confirmed in the reference per generation in the user-facing presets (``transfer_aware``). Held-out
campaigns on the default lattice (experiments/results/transfer/README.md): with one confirmation per generation a
median transfer of 1.06 but 2 of 20 champions below 0.5; with two, none below 0.5."""
CONFIRM_PENALTY = 1.0
"""The user-facing presets' ``transfer_penalty``: a confirmed robot loses once more what MuJoCo promised beyond
the reference (fitness 2 r - m for m > r)."""
CONFIRM_HOLD = POOR_TRANSFER
"""The user-facing presets' ``transfer_hold``: a generation whose confirmed robots all keep less than half their
MuJoCo displacement in the reference confirms its next best ones too (Confirmation.hold). The study's three
champions below 0.5 (experiments/results/study/) came from runs in which no confirmed robot ever held; on a fresh
campaign with it (seed 2034, 38 champions, experiments/results/transfer/) none fell below 0.5 (median 1.08)."""


@dataclass(frozen=True)
class CampaignPreset:
    """The design and sizes of a campaign.

    Attributes:
      name: the preset's name, recorded in campaign.json.
      population: AFPO population (also the random individuals of generation 0).
      pretrain_generations: generations of each predamage training run (the paper: 1500).
      recovery_generations: generations of each recovery run (the paper: 500).
      n_pretrain: predamage training runs (the original: 5).
      n_controllers: recovery runs per scenario and option (the original: 20). Run c pairs with pretraining run
        c % n_pretrain, its controller turned c // n_pretrain quarter-turns, so at most 4 * n_pretrain; on a body
        whose grid is not square (nx != ny) a quarter-turned controller does not fit, and run c's controller is
        turned c // n_pretrain half turns instead, so at most 2 * n_pretrain (``turns``).
      size_effect_runs: runs of the size-effect control (a phase CPPN on the intact quadruped at 2 cm).
      size_effect_generations: generations of each size-effect run.
      scenarios: damage scenarios: names of ``damages``, or of mjshift.structure.DAMAGES (their cuts of the 6 x 6
        x 5 grid) for a body on that grid.
      options: recovery options, a subset of OPTIONS.
      control_start: "random" or "predamage" (CONTROL_STARTS).
      duration: simulated time per evaluation, s; None keeps the physics presets' 4.4 s.
      immigrants: random individuals added every generation.
      fill: AFPO's fill rule, "log_rank" (the original code) or "proportional" (the paper's wording).
      seed: the campaign seed every run's seed is derived from.
      transfer_aware: 0 evolves on the MuJoCo fitness alone; K > 0 re-evaluates the K best new robots of every
        generation (the random start included) in the reference beam model and evolves on the confirmed fitness,
        min(MuJoCo, beam), bounded for the others (mjshift.evolve.confirm). At most population + immigrants.
      transfer_penalty: with transfer_aware, the confirmed fitness also loses this many times what MuJoCo
        promised beyond the beam model (Confirmation.overshoot); 0 (the default) is min(MuJoCo, beam) alone.
      transfer_hold: with transfer_aware, the share of its MuJoCo displacement a confirmed robot must keep in the
        beam model to hold, in [0, 1]; a generation none of whose confirmed robots holds confirms its next K best
        too, until one holds or all are confirmed (Confirmation.hold). 0 (the default) confirms K alone.
      lattice: the MuJoCo settings of every run, a MujocoPhysics (e.g. ``replace(MujocoPhysics(),
        self_collision=True)``, or one of mjshift.physics.MUJOCO_PRESETS, ``--mujoco``); None keeps the physics
        presets'. Recorded in campaign.json as preset.lattice, which is why the field keeps that older name.
      physics_settings: changes to the physics of the runs, applied after ``lattice`` and duration, each
        ("[KIND:]FIELD", value): FIELD a dotted name of mjshift.settings.setting_names() (e.g. "mujoco.timestep"),
        KIND one of "pretrain", "control", "shape", "both", "big" to change only those runs' physics (all of them
        without). Values are numbers, bools or strings, or their text as typed (``mjshift campaign --set``).
      pretrained: sha256 digests of released predamage champion files, one per pretraining run (then
        n_pretrain of them), that recovery starts from instead of pretraining (mjshift.campaign.pretrained); ()
        pretrains as the design says.
      engine: the engine every run evolves on, "mujoco" (MuJoCo C) or "warp" (MuJoCo Warp, the gpu extra); one of
        mjshift.simulate.MUJOCO_ENGINES. Recorded in campaign.json (a record without it ran "mujoco"), so a
        campaign resumes only in the engine it ran. Transfer-aware confirmations stay in the beam model.
      body: the intact body every pretraining and size-effect run evolves on (mjshift.structure.load_body; the
        paper's quadruped by default). Recorded by value in campaign.json (a record without it ran the quadruped).
      damages: damaged bodies (mjshift.structure.apply_damage), each named by its scenario, on the body's grid
        and holding only its cells; a scenario names one of these, or else a paper damage (DAMAGES), cut from
        ``body`` (``damaged``). Every scenario's removed cells are recorded by value in campaign.json.
    """

    name: str
    population: int
    pretrain_generations: int
    recovery_generations: int
    n_pretrain: int
    n_controllers: int
    size_effect_runs: int
    size_effect_generations: int
    scenarios: tuple[str, ...] = tuple(DAMAGES)
    options: tuple[str, ...] = PAPER_OPTIONS
    control_start: str = "random"
    duration: float | None = None
    immigrants: int = 1
    fill: str = "log_rank"
    seed: int = 0
    transfer_aware: int = 0
    transfer_penalty: float = 0.0
    transfer_hold: float = 0.0
    lattice: MujocoPhysics | None = None
    physics_settings: tuple[tuple[str, object], ...] = ()
    engine: str = "mujoco"
    pretrained: tuple[str, ...] = ()
    body: Structure = QUADRUPED
    damages: tuple[Structure, ...] = ()

    def __post_init__(self):
        object.__setattr__(self, "scenarios", tuple(self.scenarios))
        object.__setattr__(self, "options", tuple(self.options))
        object.__setattr__(self, "damages", tuple(self.damages))
        self._check_bodies()
        for name in ("population", "n_pretrain"):
            if getattr(self, name) < 1:
                raise ConfigurationError(f"{name} must be at least 1, got {getattr(self, name)}")
        for name in ("pretrain_generations", "recovery_generations", "size_effect_generations", "size_effect_runs",
                     "immigrants"):
            if getattr(self, name) < 0:
                raise ConfigurationError(f"{name} must be >= 0, got {getattr(self, name)}")
        if self.turn_step == 1 and not 1 <= self.n_controllers <= 4 * self.n_pretrain:
            raise ConfigurationError(f"n_controllers must lie in 1..{4 * self.n_pretrain} (4 quarter-turns of each of the "
                             f"{self.n_pretrain} pretraining runs), got {self.n_controllers}")
        if self.turn_step == 2 and not 1 <= self.n_controllers <= 2 * self.n_pretrain:
            raise ConfigurationError(
                f"n_controllers must lie in 1..{2 * self.n_pretrain} (2 half turns of each of the {self.n_pretrain} "
                f"pretraining runs: the body {self.body.name!r} is {' x '.join(map(str, self.body.shape))}, not "
                f"square, so its controllers cannot turn a quarter), got {self.n_controllers}")
        known = self.damage_names
        unknown = [s for s in self.scenarios if s not in known]
        if unknown or len(set(self.scenarios)) != len(self.scenarios):
            raise ConfigurationError(f"scenarios must be distinct names out of "
                                     f"{', '.join(known) or '(none: give damages)'}; got {self.scenarios}")
        for scenario in self.scenarios:
            self.damaged(scenario)  # a paper damage that does not fit the body: one line here
        unknown = [o for o in self.options if o not in OPTIONS]
        if unknown or len(set(self.options)) != len(self.options):
            raise ConfigurationError(f"options must be distinct names out of {', '.join(OPTIONS)}; got {self.options}")
        if self.control_start not in CONTROL_STARTS:
            raise ConfigurationError(f"control_start must be one of {', '.join(CONTROL_STARTS)}, got {self.control_start!r}")
        if not isinstance(self.engine, str) or self.engine not in MUJOCO_ENGINES:
            raise ConfigurationError(f"engine must be one of {', '.join(MUJOCO_ENGINES)} (the engines evolution runs "
                                     f"on; the beam model is the reference), got {self.engine!r}")
        object.__setattr__(self, "pretrained", tuple(self.pretrained))
        if self.pretrained and (len(self.pretrained) != self.n_pretrain or not all(
                isinstance(d, str) and len(d) == 64 and set(d) <= set("0123456789abcdef") for d in self.pretrained)):
            raise ConfigurationError(f"pretrained must hold one sha256 hex digest per pretraining run "
                                     f"({self.n_pretrain}), got {self.pretrained!r}")
        if self.fill not in FILL_RULES:
            raise ConfigurationError(f"fill must be one of {', '.join(FILL_RULES)}, got {self.fill!r}")
        if isinstance(self.transfer_aware, bool) or not isinstance(self.transfer_aware, int):
            raise ConfigurationError(f"transfer_aware must be an integer number of robots, got {self.transfer_aware!r}")
        if not 0 <= self.transfer_aware <= self.population + self.immigrants:
            raise ConfigurationError(f"transfer_aware must lie in 0..{self.population + self.immigrants} (population + "
                             f"immigrants: the new robots of a generation), got {self.transfer_aware}")
        if isinstance(self.transfer_penalty, bool) or not isinstance(self.transfer_penalty, (int, float)) \
                or not (math.isfinite(self.transfer_penalty) and self.transfer_penalty >= 0):
            raise ConfigurationError(f"transfer_penalty must be a finite number >= 0, got {self.transfer_penalty!r}")
        object.__setattr__(self, "transfer_penalty", float(self.transfer_penalty))
        if self.transfer_penalty and not self.transfer_aware:
            raise ConfigurationError("transfer_penalty needs transfer_aware > 0: only confirmed robots have a reference "
                             "fitness to be penalised against")
        if isinstance(self.transfer_hold, bool) or not isinstance(self.transfer_hold, (int, float)) \
                or not (math.isfinite(self.transfer_hold) and 0 <= self.transfer_hold <= 1):
            raise ConfigurationError(f"transfer_hold must be a share in [0, 1], got {self.transfer_hold!r}")
        object.__setattr__(self, "transfer_hold", float(self.transfer_hold))
        if self.transfer_hold and not self.transfer_aware:
            raise ConfigurationError("transfer_hold needs transfer_aware > 0: only confirmed robots can be found to "
                                     "hold")
        if self.duration is not None:
            start = min(PHYSICS_PRESETS[name].actuation.start_time for name in PHYSICS_OF.values())
            if not self.duration > start:
                raise ConfigurationError(f"duration must exceed the drive start {start} s, got {self.duration}")
        settings = []
        for item in self.physics_settings:
            if isinstance(item, str) or len(item) != 2 or not isinstance(item[0], str):
                raise ConfigurationError(f"physics_settings holds (\"[KIND:]FIELD\", value) pairs, got {item!r}")
            kind, _, name = item[0].rpartition(":")
            if kind and kind not in PHYSICS_OF:
                raise ConfigurationError(f"physics setting {item[0]!r}: unknown kind of run {kind!r}; choose one of "
                                 f"{', '.join(PHYSICS_OF)}")
            settings.append((item[0], setting_value(name, item[1])))  # typed: from text equals from numbers
        object.__setattr__(self, "physics_settings", tuple(settings))
        for kind in ("pretrain", *self.options, "big"):
            self.physics(kind)  # every kind's settings together: ConfigurationError here, not in the middle of a run

    def _check_bodies(self) -> None:
        if not isinstance(self.body, Structure):
            raise ConfigurationError(f"body must be a mjshift.structure.Structure, got {type(self.body).__name__}")
        names = []
        for damaged in self.damages:
            if not isinstance(damaged, Structure):
                raise ConfigurationError(f"damages must be Structures (damaged bodies), got {type(damaged).__name__}")
            if not SAFE_NAME.fullmatch(damaged.name) or damaged.name == INTACT_NAME:
                raise ConfigurationError(f"damage name {damaged.name!r} must be letters, digits and underscores, and "
                                         f"not {INTACT_NAME!r}: it names the runs' folders")
            if damaged.shape != self.body.shape or (damaged.occupied & ~self.body.occupied).any():
                raise ConfigurationError(f"damage {damaged.name!r} is not a cut of the body {self.body.name!r}: it "
                                         f"must lie on its {' x '.join(map(str, self.body.shape))} grid and hold only "
                                         "its cells")
            names.append(damaged.name)
        if len(set(names)) != len(names):
            raise ConfigurationError(f"damages must have distinct names, got {', '.join(names)}")

    @property
    def damage_names(self) -> tuple[str, ...]:
        """The scenarios a campaign of this body may run: its ``damages``, then the paper's (for a 6 x 6 x 5 body)."""
        own = tuple(d.name for d in self.damages)
        paper = tuple(name for name in DAMAGES if name not in own) if self.body.shape == GRID_SHAPE else ()
        return own + paper

    def damaged(self, scenario: str) -> Structure:
        """The damaged body of a scenario: the damage of that name, else the paper damage cut from ``body``.

        Raises:
          BodyError: for a paper damage that does not fit the body (it removes nothing or leaves pieces).
        """
        for damaged in self.damages:
            if damaged.name == scenario:
                return damaged
        return apply_damage(self.body, scenario)

    @property
    def turn_step(self) -> int:
        """Quarter-turns between a pretraining run's successive recovery controllers: 1 on a square grid (nx ==
        ny, the paper's), 2 (half turns) otherwise (``n_controllers``)."""
        return 1 if self.body.shape[0] == self.body.shape[1] else 2

    def physics(self, option: str) -> Physics:
        """The physics of a kind of run ("pretrain", "big" or a recovery option), with this preset's duration."""
        physics = PHYSICS_PRESETS[PHYSICS_OF[option]]
        if self.lattice is not None:
            physics = replace(physics, mujoco=self.lattice)
        if self.duration is not None:
            physics = replace(physics, duration=self.duration)
        mine = [(target.rpartition(":")[2], value) for target, value in self.physics_settings
                if target.rpartition(":")[0] in ("", option)]
        return with_settings(physics, mine) if mine else physics


SMOKE = CampaignPreset(
    name="smoke", population=3, pretrain_generations=2, recovery_generations=1, n_pretrain=1, n_controllers=2,
    size_effect_runs=1, size_effect_generations=1, options=OPTIONS, duration=0.6,
)
"""Every scenario with all three options and 2 controllers (the second turned a quarter), 0.6 s simulations."""

DEMO = CampaignPreset(
    name="demo", population=8, pretrain_generations=16, recovery_generations=10, n_pretrain=1, n_controllers=1,
    size_effect_runs=0, size_effect_generations=0, scenarios=("all_legs",), transfer_aware=CONFIRM_TOP,
    transfer_penalty=CONFIRM_PENALTY, transfer_hold=CONFIRM_HOLD,
)
"""Train briefly, cut all four legs, recover by control and by shape, all confirmed in the reference."""

QUICK = CampaignPreset(
    name="quick", population=8, pretrain_generations=20, recovery_generations=7, n_pretrain=2, n_controllers=4,
    size_effect_runs=2, size_effect_generations=20, transfer_aware=CONFIRM_TOP, transfer_penalty=CONFIRM_PENALTY,
    transfer_hold=CONFIRM_HOLD,
)
"""The paper's design scaled down: 2 pretraining runs x 2 quarter-turns = 4 controllers per scenario and option,
population 8, 20 predamage and 7 postdamage generations, confirmed in the reference (``mjshift presets`` prices
it on the machine at hand)."""

STUDY = CampaignPreset(
    name="study", population=8, pretrain_generations=60, recovery_generations=12, n_pretrain=3, n_controllers=12,
    size_effect_runs=3, size_effect_generations=60, seed=2033, transfer_aware=CONFIRM_TOP,
    transfer_penalty=CONFIRM_PENALTY, transfer_hold=CONFIRM_HOLD,
)
"""The reproduction study (experiments/results/study/): 3 pretraining runs x 4 quarter-turns = 12 controllers
per scenario and option in all nine scenarios, population 8, 60 predamage and 12 postdamage generations, 3
size-effect runs, confirmed in the reference; its own seed, used by no earlier study."""

PAPER = CampaignPreset(
    name="paper", population=50, pretrain_generations=1500, recovery_generations=500, n_pretrain=5,
    n_controllers=20, size_effect_runs=5, size_effect_generations=1500, transfer_aware=CONFIRM_TOP,
    transfer_penalty=CONFIRM_PENALTY, transfer_hold=CONFIRM_HOLD,
)
"""The paper: population 50, 1500 predamage and 500 postdamage generations, 5 runs x 4 quarter-turns = 20
controllers; the size-effect control runs like pretraining (quadrupeds_BIG.py is quadrupeds.py at 2 cm)."""

PRESETS = MappingProxyType({p.name: p for p in (SMOKE, DEMO, QUICK, STUDY, PAPER)})
"""Campaign presets by name."""


def preset(name: str, **changes) -> CampaignPreset:
    """The named preset, with the given fields replaced (checked like any preset); None values are ignored.

    ``transfer_aware=0`` without a ``transfer_penalty`` or ``transfer_hold`` also sets that to 0 (MuJoCo alone
    has nothing to penalise against, and confirms nothing).

    Raises:
      ConfigurationError: for an unknown name (the message lists the presets).
      ConfigurationError: for a bad field value (unknown scenario or option, ...).
    """
    if name not in PRESETS:
        raise ConfigurationError(f"unknown campaign preset {name!r}; choose one of: {', '.join(PRESETS)}")
    changes = {key: value for key, value in changes.items() if value is not None}
    if changes.get("transfer_aware") == 0:
        changes.setdefault("transfer_penalty", 0.0)
        changes.setdefault("transfer_hold", 0.0)
    return replace(PRESETS[name], **changes)

"""The paper's three kinds of run, each an evolve run in its own directory ending in a champion file.

  pretrain     a phase CPPN on the intact quadruped (1 cm voxels), physics "pretrain".
  recover      after damage, one of:
                 control  a phase CPPN on the damaged body at 1 cm, physics "control"; from random CPPNs as the
                          original D scripts, or (control_start "predamage") from the paired predamage CPPN turned
                          like the shape runs' controller;
                 shape    the paired predamage controller turned k quarter-turns, frozen; a rest-size CPPN evolves;
                          physics "shape";
                 both     phase and rest-size CPPNs evolve together (the paper's future work): every random
                          individual starts from the turned predamage phase CPPN plus a random rest-size CPPN;
                          physics "shape".
  size_effect  a phase CPPN on the intact quadruped with every voxel at 2 cm, physics "big" (quadrupeds_BIG.py).

Every function resumes a run found in ``run_dir`` (evolve checkpoint) and returns the run's champion, which it
also writes to ``run_dir / "champion.npz"``. Every run evolves in ``preset.engine`` ("mujoco" or "warp"; the
champion's fitness is that engine's displacement).

With ``preset.transfer_aware`` = K > 0 every run is transfer-aware: the K best new robots of each generation are
re-simulated in the reference beam model (the same body, physics and frozen fields, whatever the engine) and
evolution runs on min(MuJoCo, beam), less ``preset.transfer_penalty`` times MuJoCo's excess over the beam,
bounded for the unconfirmed ones (mjshift.evolve.confirm); with ``preset.transfer_hold``, a generation none of
whose confirmed robots keeps that share in the beam model confirms its next K too. The champion's fitness is then
its confirmed value.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from mjshift.records.champion import CHAMPION_NAME, Champion, champion_from_robot, save_champion
from mjshift.campaign.design import RunSpec
from mjshift.campaign.evaluation import BodyFitness
from mjshift.campaign.presets import OPTIONS, CampaignPreset
from mjshift.physics import PHYSICS_OF
from mjshift.evolve import Afpo, AfpoConfig, Backend, Confirmation, Encoding, GenerationStatus, Genome, run
from mjshift.evolve.genome import genome_from_json, genome_to_json
from mjshift.fitness import WORST_FITNESS
from mjshift.robot import MAX_REST_SIZE
from mjshift.structure import rotate_quarter_turns

Hooks = Sequence[Callable[[GenerationStatus], None]]


def _afpo_config(preset: CampaignPreset) -> AfpoConfig:
    return AfpoConfig(population=preset.population, immigrants=preset.immigrants, fill=preset.fill)


def _encoding(spec: RunSpec, evolve: str, quarter_turns: int = 0) -> Encoding:
    """The CPPNs' map on the body's grid; rest sizes 0.25-2 cm as in the paper (Encoding's default clamp)."""
    return Encoding(evolve, grid_shape=spec.structure.shape, phase_quarter_turns=quarter_turns)


def confirmation(preset: CampaignPreset, fitness: BodyFitness) -> Confirmation | None:
    """The reference check of a run: ``fitness`` in the beam model for the top ``preset.transfer_aware`` new
    robots of each generation; None when the preset is not transfer-aware."""
    if preset.transfer_aware == 0:
        return None
    return Confirmation(replace(fitness, engine="beam"), top=preset.transfer_aware,
                        overshoot=preset.transfer_penalty, hold=preset.transfer_hold)


def _evolve(
    spec: RunSpec, preset: CampaignPreset, afpo: Afpo, fitness: BodyFitness, run_dir: Path, *,
    backend: Backend | None, hooks: Hooks, code_version: str, metadata: dict,
) -> Champion:
    seed = spec.seed(preset.seed)
    result = run(afpo, fitness, spec.generations, seed=seed, backend=backend, run_dir=run_dir, hooks=hooks,
                 confirm=confirmation(preset, fitness))
    if preset.engine != "mujoco":  # champions of MuJoCo C runs keep the metadata they had before engines were named
        metadata = {**metadata, "engine": preset.engine}
    if preset.transfer_aware:
        metadata = {**metadata, "transfer_aware": preset.transfer_aware,
                    "reference_evaluations": result.reference_evaluations}
        if preset.transfer_penalty:
            metadata["transfer_penalty"] = preset.transfer_penalty
        if preset.transfer_hold:
            metadata["transfer_hold"] = preset.transfer_hold
    best = result.champion
    if best.fitness <= WORST_FITNESS:  # every evaluation of the run failed: say so in the file
        metadata = {**metadata, "diverged": True}
    champion = champion_from_robot(fitness.robot(best.phenotype), best.fitness, {
        "experiment": spec.experiment, "scenario": spec.scenario, "option": spec.option, "controller": spec.index,
        "generation": result.state.generation, "physics": PHYSICS_OF[spec.option], "seed": seed,
        "code_version": code_version, "genome": genome_to_json(best.genome), "preset": preset.name, **metadata,
    }, physics=fitness.physics)
    save_champion(Path(run_dir) / CHAMPION_NAME, champion)
    return champion


def pretrain(
    spec: RunSpec, preset: CampaignPreset, run_dir: Path, *, backend: Backend | None = None, nthread: int = 0,
    hooks: Hooks = (), code_version: str = "",
) -> Champion:
    """Predamage training run ``spec`` (experiment "pretrain"): a phase CPPN on the intact quadruped."""
    fitness = BodyFitness(spec.structure, "phase", preset.physics("pretrain"), PHYSICS_OF["pretrain"],
                          nthread=nthread, engine=preset.engine)
    afpo = Afpo(_afpo_config(preset), _encoding(spec, "phase"))
    return _evolve(spec, preset, afpo, fitness, run_dir, backend=backend, hooks=hooks, code_version=code_version,
                   metadata={})


def recover(
    spec: RunSpec, preset: CampaignPreset, run_dir: Path, predamage: Champion, *, backend: Backend | None = None,
    nthread: int = 0, hooks: Hooks = (), code_version: str = "",
) -> Champion:
    """Recovery run ``spec`` (experiment "recovery") from the paired predamage champion (pretraining run
    ``spec.pretrain_run``), by ``spec.option``: "control", "shape" or "both" (see the module docstring)."""
    if spec.option not in OPTIONS:
        raise ValueError(f"unknown recovery option {spec.option!r}; choose one of {', '.join(OPTIONS)}")
    physics = preset.physics(spec.option)
    k = spec.quarter_turns
    predamage_phase = Genome(phase=genome_from_json(predamage.metadata["genome"]).phase)
    if spec.option == "control":
        fitness = BodyFitness(spec.structure, "phase", physics, PHYSICS_OF["control"], nthread=nthread,
                              engine=preset.engine)
        if preset.control_start == "predamage":
            afpo = Afpo(_afpo_config(preset), _encoding(spec, "phase", k), start=predamage_phase)
        else:
            afpo = Afpo(_afpo_config(preset), _encoding(spec, "phase"))
    elif spec.option == "shape":
        phase = rotate_quarter_turns(predamage.phase, k)
        fitness = BodyFitness(spec.structure, "rest_size", physics, PHYSICS_OF["shape"], phase=phase,
                              nthread=nthread, engine=preset.engine)
        afpo = Afpo(_afpo_config(preset), _encoding(spec, "rest_size"))
    else:
        fitness = BodyFitness(spec.structure, "both", physics, PHYSICS_OF["both"], nthread=nthread,
                              engine=preset.engine)
        afpo = Afpo(_afpo_config(preset), _encoding(spec, "both", k), start=predamage_phase)
    metadata = {"pretrain_run": spec.pretrain_run, "quarter_turns": k, "control_start": preset.control_start,
                "predamage_fitness": predamage.fitness}
    return _evolve(spec, preset, afpo, fitness, run_dir, backend=backend, hooks=hooks, code_version=code_version,
                   metadata=metadata)


def size_effect(
    spec: RunSpec, preset: CampaignPreset, run_dir: Path, *, backend: Backend | None = None, nthread: int = 0,
    hooks: Hooks = (), code_version: str = "",
) -> Champion:
    """Size-effect run ``spec`` (experiment "size_effect"): a phase CPPN on the intact quadruped at 2 cm."""
    big = np.full(spec.structure.shape, MAX_REST_SIZE)
    fitness = BodyFitness(spec.structure, "phase", preset.physics("big"), PHYSICS_OF["big"], rest_size=big,
                          nthread=nthread, engine=preset.engine)
    afpo = Afpo(_afpo_config(preset), _encoding(spec, "phase"))
    return _evolve(spec, preset, afpo, fitness, run_dir, backend=backend, hooks=hooks, code_version=code_version,
                   metadata={})

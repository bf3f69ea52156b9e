"""Age-fitness Pareto optimisation (AFPO) as ask/tell on an explicit, frozen state (reference-spec section 7).

    afpo = Afpo(AfpoConfig(), Encoding("phase"))
    state = afpo.init()
    while ...:
        candidates = afpo.ask(state, rng)              # gen 0: 50 random; then 50 children + 1 immigrant
        fitness = evaluate([c.phenotype for c in candidates])
        state = afpo.tell(state, candidates, fitness, rng)

Objectives: fitness (maximised) and age (minimised). Selection never sees the simulator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import MappingProxyType

import numpy as np

from mjshift.evolve.genome import Encoding, Genome, Phenotype, check_start, mutate_genome, random_genome
from mjshift.fitness import WORST_FITNESS

WORST_PENALTY = 100
"""Extra dominators counted for an individual with the worst fitness (a diverged or failed simulation)."""


@dataclass(frozen=True)
class AfpoConfig:
    """Static AFPO settings.

    Attributes:
      population: individuals kept after each selection (and random ones in generation 0).
      immigrants: random individuals of age 0 added every generation.
      fill: how the overflowing Pareto level is thinned, a key of FILL_RULES: "log_rank" (the original code) or
        "proportional" (the paper's wording).
      max_mutation_tries: attempts to find a child whose CPPN output differs from its parent's.
    """

    population: int = 50
    immigrants: int = 1
    fill: str = "log_rank"
    max_mutation_tries: int = 1500

    def __post_init__(self):
        if self.population < 1:
            raise ValueError(f"population must be at least 1, got {self.population}")
        if self.immigrants < 0:
            raise ValueError(f"immigrants must be >= 0, got {self.immigrants}")
        if self.fill not in FILL_RULES:
            raise ValueError(f"fill must be one of {', '.join(FILL_RULES)}, got {self.fill!r}")
        if self.max_mutation_tries < 1:
            raise ValueError(f"max_mutation_tries must be at least 1, got {self.max_mutation_tries}")


@dataclass(frozen=True)
class Individual:
    """One genome with its bookkeeping; a frozen value.

    Attributes:
      id: unique within a run, increasing in creation order.
      genome, phenotype: the genotype and its mapped grids.
      age: generations since the individual's lineage was last started by a random genome.
      parent_id: id of the parent, or -1 for a random individual.
      variation: how it was made: "random" (generation 0), "immigrant", "<field>.<operator>" or "clone".
      fitness: evaluated fitness (WORST_FITNESS for a failed one), or None before evaluation.
      level: number of dominators in its last selection (plus WORST_PENALTY if its fitness is the worst).
    """

    id: int
    genome: Genome
    phenotype: Phenotype
    age: int
    parent_id: int
    variation: str
    fitness: float | None = None
    level: int = 0


@dataclass(frozen=True)
class AfpoState:
    """Everything AFPO carries from one generation to the next.

    Attributes:
      generation: the last generation told (0 = the random start); -1 before the first tell.
      population: the survivors, in rank order.
      ranked: every individual of the last generation's selection pool, in rank order, with levels.
      next_id: the id the next new individual gets.
      champion_id: id of the best individual of the run so far (always in population); -1 before the first tell.
    """

    generation: int = -1
    population: tuple[Individual, ...] = ()
    ranked: tuple[Individual, ...] = ()
    next_id: int = 0
    champion_id: int = -1

    @property
    def champion(self) -> Individual:
        """The run's best individual so far (ties go to the earlier champion)."""
        for individual in self.population:
            if individual.id == self.champion_id:
                return individual
        raise LookupError("no champion yet: nothing has been told")


def clean_fitness(value: float) -> float:
    """The fitness selection uses: a finite value as it is, anything else (nan, +-inf) WORST_FITNESS."""
    value = float(value)
    return value if math.isfinite(value) else WORST_FITNESS


def dominated_by(a: Individual, b: Individual) -> bool:
    """True if b dominates a on (fitness max, age min).

    Weak dominance: b dominates a when a is better in neither objective. For an exact tie in both, only the
    smaller id is dominated (by the larger).
    """
    if a.id == b.id or a.fitness > b.fitness or a.age < b.age:
        return False
    if a.fitness == b.fitness and a.age == b.age:
        return a.id < b.id
    return True


def rank(individuals) -> tuple[Individual, ...]:
    """The individuals with their levels set, sorted by (level asc, fitness desc, age asc, id desc).

    The level is the number of dominators, plus WORST_PENALTY for a fitness equal to WORST_FITNESS.
    """
    leveled = []
    for a in individuals:
        level = sum(dominated_by(a, b) for b in individuals)
        level += WORST_PENALTY if a.fitness == WORST_FITNESS else 0
        leveled.append(replace(a, level=level))
    return tuple(sorted(leveled, key=lambda i: (i.level, -i.fitness, i.age, -i.id)))


def fill_log_rank(level: tuple[Individual, ...], count: int, rng: np.random.Generator) -> list[Individual]:
    """The original code's rule: `count` members of an overflowing level, which is in rank order.

    The first member (the fittest) is always taken. Then r ~ U[0, 1) is drawn repeatedly and index i in 1..n-1
    with ln(i)/ln(n) <= r < ln(i+1)/ln(n), i.e. i = floor(n^r), is taken if not taken yet; so
    P(i) = ln((i + 1)/i) / ln(n), a log bias toward the front of the level.
    """
    n = len(level)
    taken = [0]
    while len(taken) < count:
        i = min(max(int(n ** rng.random()), 1), n - 1)
        if i not in taken:
            taken.append(i)
    return [level[i] for i in taken]


def fill_proportional(level: tuple[Individual, ...], count: int, rng: np.random.Generator) -> list[Individual]:
    """The paper's rule: `count` members drawn without replacement with probability proportional to fitness.

    The weight of a member is max(fitness, 0): a displacement is >= 0, and zero, negative and WORST_FITNESS
    fitnesses get weight 0. Each draw is proportional to the weights of the members not yet taken; once those
    weights are all 0, the rest are drawn uniformly.
    """
    weights = np.array([max(member.fitness, 0.0) for member in level])
    left = list(range(len(level)))
    taken = []
    while len(taken) < count:
        w = weights[left]
        p = w / w.sum() if w.sum() > 0 else None
        taken.append(left.pop(rng.choice(len(left), p=p)))
    return [level[i] for i in taken]


FILL_RULES = MappingProxyType({"log_rank": fill_log_rank, "proportional": fill_proportional})
"""How to take part of the Pareto level that would overflow the population, by name."""


def select(ranked: tuple[Individual, ...], size: int, fill: str, champion_id: int, rng) -> tuple[Individual, ...]:
    """The survivors of a ranked pool (see ``rank``), in rank order.

    Levels are taken whole, best first, while they fit; the level that would overflow is thinned with the named
    fill rule and selection stops. If the champion was not taken, it replaces the last individual taken.
    """
    chosen: list[Individual] = []
    start = 0
    while len(chosen) < size and start < len(ranked):
        stop = start
        while stop < len(ranked) and ranked[stop].level == ranked[start].level:
            stop += 1
        level = ranked[start:stop]
        room = size - len(chosen)
        chosen += level if len(level) <= room else FILL_RULES[fill](level, room, rng)
        start = stop
    ids = {individual.id for individual in chosen}
    if champion_id not in ids:
        ids.discard(chosen[-1].id)
        ids.add(champion_id)
    return tuple(individual for individual in ranked if individual.id in ids)


@dataclass(frozen=True)
class Afpo:
    """AFPO's static settings; the state goes in and out of ``ask``/``tell``, and randomness is an argument.

    Attributes:
      config: population, immigrants, fill rule, mutation attempts.
      encoding: the genome -> phenotype map.
      start: networks that every new random individual (generation 0 and each immigrant) starts from instead of
        random ones, for the fields it has; e.g. a pretrained phase CPPN when shape and control evolve together.
        None: every evolved field starts random.

    Raises:
      GenomeError: if ``start`` has a network for a field the encoding does not evolve, or one that gives nan.
    """

    config: AfpoConfig = AfpoConfig()
    encoding: Encoding = Encoding()
    start: Genome | None = None

    def __post_init__(self):
        check_start(self.start, self.encoding)

    def init(self) -> AfpoState:
        """The state before generation 0."""
        return AfpoState()

    def _random(self, id_: int, variation: str, rng) -> Individual:
        genome, phenotype = random_genome(self.encoding, rng, self.start)
        return Individual(id_, genome, phenotype, age=0, parent_id=-1, variation=variation)

    def ask(self, state: AfpoState, rng: np.random.Generator) -> tuple[Individual, ...]:
        """The next individuals to evaluate (fitness None), with ids from state.next_id on.

        Before generation 0: `population` random individuals. Afterwards: one child per parent, in a random
        order of the parents, each with its parent's age + 1 (the age the parent has after this generation's
        aging), then `immigrants` random individuals of age 0.
        """
        if state.generation < 0:
            return tuple(self._random(state.next_id + k, "random", rng) for k in range(self.config.population))
        candidates = []
        for k in rng.permutation(len(state.population)):
            parent = state.population[k]
            genome, phenotype, variation = mutate_genome(
                parent.genome, self.encoding, rng, self.config.max_mutation_tries
            )
            candidates.append(
                Individual(state.next_id + len(candidates), genome, phenotype, parent.age + 1, parent.id, variation)
            )
        for _ in range(self.config.immigrants):
            candidates.append(self._random(state.next_id + len(candidates), "immigrant", rng))
        return tuple(candidates)

    def tell(self, state: AfpoState, candidates, fitness, rng: np.random.Generator) -> AfpoState:
        """The state after evaluating `candidates` (from ``ask`` on the same state).

        Generation 0 keeps all its individuals (ranked for the record). Later generations age the survivors by
        one, pool them with the evaluated candidates, and select ``population`` of them.

        Args:
          fitness: (len(candidates),) fitnesses; nan or infinite values count as WORST_FITNESS.

        Raises:
          ValueError: if the candidates are not the ones ``ask`` would give for this state, or fitness has the
            wrong length.
        """
        candidates = tuple(candidates)
        fitness = np.asarray(fitness, dtype=float)
        if fitness.shape != (len(candidates),):
            raise ValueError(f"fitness must have shape ({len(candidates)},), one per candidate, got {fitness.shape}")
        ids = [c.id for c in candidates]
        if ids != list(range(state.next_id, state.next_id + len(candidates))):
            raise ValueError(f"candidates must have ids {state.next_id}.. in order, as ask gives them; got {ids[:5]}...")
        evaluated = [replace(c, fitness=clean_fitness(f)) for c, f in zip(candidates, fitness)]
        if state.generation < 0:
            pool = evaluated
        else:
            pool = [replace(p, age=p.age + 1) for p in state.population] + evaluated
        ranked = rank(pool)
        best = max(ranked, key=lambda i: i.fitness)  # the first in rank order among the fittest
        champion_id = state.champion_id
        if champion_id < 0 or best.fitness > next(i.fitness for i in ranked if i.id == champion_id):
            champion_id = best.id
        if state.generation < 0:
            population = ranked
        else:
            population = select(ranked, self.config.population, self.config.fill, champion_id, rng)
        return AfpoState(state.generation + 1, population, ranked, state.next_id + len(candidates), champion_id)

"""AFPO: dominance, ranking, both fill rules and the champion on hand-made pools; ask/tell bookkeeping."""

import math

import numpy as np
import pytest

from mjshift.evolve import Afpo, AfpoConfig, Encoding, dominated_by, rank, select
from mjshift.evolve.afpo import WORST_PENALTY, fill_log_rank, fill_proportional
from mjshift.fitness import WORST_FITNESS


def test_dominance_is_weak_on_fitness_max_and_age_min(individual):
    old_good, young_bad = individual(1, 5.0, 3), individual(2, 1.0, 0)
    assert not dominated_by(old_good, young_bad) and not dominated_by(young_bad, old_good)
    assert dominated_by(individual(3, 1.0, 4), individual(4, 2.0, 4))  # same age, fitter
    assert dominated_by(individual(5, 2.0, 4), individual(6, 2.0, 1))  # same fitness, younger
    assert dominated_by(individual(7, 1.0, 5), individual(8, 2.0, 1))  # better in both
    assert not dominated_by(old_good, old_good)


def test_exact_ties_dominate_the_smaller_id_only(individual):
    a, b, c = individual(10, 3.0, 2), individual(11, 3.0, 2), individual(12, 3.0, 2)
    assert dominated_by(a, b) and not dominated_by(b, a)
    assert [i.level for i in sorted(rank([b, c, a]), key=lambda i: i.id)] == [2, 1, 0]


def test_rank_counts_dominators_and_sorts_by_level_fitness_age_and_id(individual):
    pool = [
        individual(1, 4.0, 5),  # dominated by 2 (fitter, same age) and 3 (same fitness, younger): level 2
        individual(2, 6.0, 5),  # dominated by nobody (best fitness): level 0
        individual(3, 4.0, 1),  # level 0
        individual(4, 1.0, 0),  # level 0
        individual(5, 1.0, 0),  # exact tie with 4: dominates 4 -> 4 has level 1
        individual(6, WORST_FITNESS, 0),  # dominated by 4, 5: level 2 + penalty
    ]
    ranked = rank(pool)
    assert [(i.id, i.level) for i in ranked] == [(2, 0), (3, 0), (5, 0), (4, 1), (1, 2), (6, 2 + WORST_PENALTY)]


def test_whole_levels_are_kept_while_they_fit(individual):
    ranked = rank([individual(k, float(k), k) for k in range(1, 6)] + [individual(9, 0.5, 9)])
    assert [i.level for i in ranked] == [0, 0, 0, 0, 0, 5]  # fitness and age increase together
    chosen = select(ranked, 5, "log_rank", champion_id=5, rng=np.random.default_rng(0))
    assert [i.id for i in chosen] == [5, 4, 3, 2, 1]


def test_the_run_champion_survives_even_when_its_level_does_not(individual):
    champion = individual(1, 5.0, 3)  # the run's best so far
    younger_twin = individual(2, 5.0, 1)  # same fitness, younger: dominates the champion
    pool = rank([champion, younger_twin, individual(3, 1.0, 0), individual(4, 0.5, 0)])
    assert [(i.id, i.level) for i in pool] == [(2, 0), (3, 0), (1, 1), (4, 1)]
    chosen = select(pool, 2, "log_rank", champion_id=1, rng=np.random.default_rng(0))
    assert [i.id for i in chosen] == [2, 1]  # the champion replaced the last one taken


def test_log_rank_takes_the_first_member_then_indices_with_log_probability(individual):
    n, draws = 8, 40000
    level = tuple(individual(k, float(100 - k), 1) for k in range(n))
    rng = np.random.default_rng(1)
    second = np.zeros(n)
    for _ in range(draws):
        taken = fill_log_rank(level, 2, rng)
        assert taken[0] is level[0]
        second[taken[1].id] += 1
    expected = [0] + [math.log((i + 1) / i) / math.log(n) for i in range(1, n)]
    np.testing.assert_allclose(second / draws, expected, atol=0.01)


def test_log_rank_takes_distinct_members(individual):
    level = tuple(individual(k, 1.0, k) for k in range(10))
    taken = fill_log_rank(level, 9, np.random.default_rng(2))
    assert len({i.id for i in taken}) == 9


def test_proportional_draws_in_proportion_to_fitness_and_never_prefers_zero_weight(individual):
    level = (individual(0, 3.0, 0), individual(1, 1.0, 1), individual(2, 0.0, 2), individual(3, -2.0, 3),
             individual(4, WORST_FITNESS, 4))
    rng = np.random.default_rng(3)
    first = [fill_proportional(level, 1, rng)[0].id for _ in range(8000)]
    assert np.mean(np.array(first) == 0) == pytest.approx(0.75, abs=0.02)
    assert set(first) == {0, 1}
    for _ in range(200):
        ids = [i.id for i in fill_proportional(level, 3, rng)]
        assert sorted(ids[:2]) == [0, 1] and ids[2] in (2, 3, 4)


def test_proportional_with_no_positive_fitness_is_uniform(individual):
    level = tuple(individual(k, 0.0, k) for k in range(4))
    rng = np.random.default_rng(4)
    counts = np.bincount([fill_proportional(level, 1, rng)[0].id for _ in range(4000)], minlength=4)
    np.testing.assert_allclose(counts / 4000, 0.25, atol=0.03)


@pytest.mark.parametrize("fill", ["log_rank", "proportional"])
def test_an_overflowing_front_is_thinned_by_the_fill_rule(fill, individual):
    # ten non-dominated individuals: fitter ones are older
    ranked = rank([individual(k, float(k), k) for k in range(10)])
    assert all(i.level == 0 for i in ranked)
    chosen = select(ranked, 4, fill, champion_id=9, rng=np.random.default_rng(5))
    assert len(chosen) == 4 and chosen[0].id == 9
    assert [i.id for i in chosen] == sorted((i.id for i in chosen), reverse=True)  # in rank order


def test_config_validation():
    with pytest.raises(ValueError, match="fill must be one of log_rank, proportional"):
        AfpoConfig(fill="tournament")
    with pytest.raises(ValueError, match="population"):
        AfpoConfig(population=0)
    with pytest.raises(ValueError, match="immigrants"):
        AfpoConfig(immigrants=-1)
    with pytest.raises(ValueError, match="max_mutation_tries"):
        AfpoConfig(max_mutation_tries=0)
    assert AfpoConfig() == AfpoConfig(population=50, immigrants=1, fill="log_rank", max_mutation_tries=1500)


def test_generation_zero_is_random_and_not_reduced(rng, small):
    state = small.init()
    candidates = small.ask(state, rng)
    assert [c.id for c in candidates] == list(range(8))
    assert all(c.age == 0 and c.parent_id == -1 and c.variation == "random" and c.fitness is None for c in candidates)
    state = small.tell(state, candidates, np.arange(8.0), rng)
    assert state.generation == 0 and state.next_id == 8
    assert [i.id for i in state.population] == list(range(7, -1, -1))  # all kept, in rank order
    assert state.ranked == state.population and state.champion.id == 7


def test_a_generation_ages_everyone_adds_one_child_per_parent_and_an_immigrant(rng, small):
    state = small.init()
    first = small.ask(state, rng)
    state = small.tell(state, first, np.arange(8.0), rng)
    candidates = small.ask(state, rng)
    assert len(candidates) == 9 and [c.id for c in candidates] == list(range(8, 17))
    children, immigrant = candidates[:-1], candidates[-1]
    assert sorted(c.parent_id for c in children) == list(range(8))
    assert all(c.age == 1 for c in children) and all(c.variation.startswith("phase.") for c in children)
    assert (immigrant.age, immigrant.parent_id, immigrant.variation) == (0, -1, "immigrant")
    after = small.tell(state, candidates, np.full(9, -1.0), rng)
    assert after.generation == 1 and after.next_id == 17 and len(after.ranked) == 17
    assert len(after.population) == 8
    parents = [i for i in after.ranked if i.id < 8]
    assert all(i.age == 1 for i in parents)
    assert after.champion.id == 7 and after.champion.fitness == 7.0


def test_tell_turns_nan_and_infinite_fitness_into_the_worst(rng, small):
    candidates = small.ask(small.init(), rng)
    fitness = np.arange(8.0)
    fitness[[2, 5]] = [np.nan, np.inf]
    state = small.tell(small.init(), candidates, fitness, rng)
    worst = {i.id: i for i in state.ranked if i.fitness == WORST_FITNESS}
    assert set(worst) == {2, 5} and all(i.level >= WORST_PENALTY for i in worst.values())
    assert state.population[-2:] == tuple(sorted(worst.values(), key=lambda i: -i.id))


def test_tell_refuses_foreign_candidates_and_bad_fitness(rng, small):
    state = small.init()
    candidates = small.ask(state, rng)
    with pytest.raises(ValueError, match=r"shape \(8,\)"):
        small.tell(state, candidates, np.zeros(7), rng)
    with pytest.raises(ValueError, match="ids 0.. in order"):
        small.tell(state, candidates[::-1], np.zeros(8), rng)


@pytest.mark.parametrize("fill", ["log_rank", "proportional"])
def test_over_a_run_the_champion_is_the_best_ever_and_always_survives(fill):
    afpo = Afpo(AfpoConfig(population=6, fill=fill), Encoding("phase", grid_shape=(3, 3, 2)))
    rng = np.random.default_rng(6)
    noise = np.random.default_rng(7)  # fitness unrelated to the genome, so survival comes from selection alone
    state, best = afpo.init(), -np.inf
    for _ in range(12):
        candidates = afpo.ask(state, rng)
        fitness = noise.random(len(candidates))
        best = max(best, fitness.max())
        state = afpo.tell(state, candidates, fitness, rng)
        assert state.champion.fitness == best
        assert state.champion in state.population and len(state.population) == 6


def test_random_individuals_start_from_the_start_networks(rng):
    from mjshift.evolve import Genome
    from mjshift.evolve.mutation import random_network

    start = Genome(phase=random_network(np.random.default_rng(8)))
    afpo = Afpo(AfpoConfig(population=4), Encoding("both"), start=start)
    state = afpo.init()
    first = afpo.ask(state, rng)
    assert all(c.genome.phase == start.phase for c in first)
    assert len({c.genome.rest_size for c in first}) == 4
    state = afpo.tell(state, first, np.arange(4.0), rng)
    immigrant = afpo.ask(state, rng)[-1]
    assert immigrant.variation == "immigrant" and immigrant.genome.phase == start.phase


def test_a_start_network_for_a_field_that_is_not_evolved_is_refused():
    from mjshift.evolve import Genome, GenomeError
    from mjshift.evolve.mutation import minimal_network

    with pytest.raises(GenomeError, match="start has a rest_size network, but the encoding evolves only"):
        Afpo(AfpoConfig(), Encoding("phase"), start=Genome(rest_size=minimal_network()))

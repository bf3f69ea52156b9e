"""The six mutation operators, pruning and the random initial network."""

import numpy as np
import pytest

from mjshift.evolve import ACTIVATIONS, OPERATORS, OUTPUT, Network, mutate, prune, random_network
from mjshift.evolve.mutation import (
    INITIAL_MUTATIONS,
    add_link,
    add_node,
    minimal_network,
    mutate_function,
    mutate_weight,
    remove_link,
    remove_node,
)

X, Y, Z, D, BIAS = range(5)

# x -> 6 -> out, y -> 6, 6 -> 7 -> out, bias -> out
CHAIN = Network(
    ((6, "sin"), (7, "abs")),
    ((X, 6, 0.5), (Y, 6, -0.4), (6, OUTPUT, 0.8), (6, 7, 0.6), (7, OUTPUT, -0.9), (BIAS, OUTPUT, 0.2)),
)


def edge_map(network):
    return {(s, t): w for s, t, w in network.edges}


def test_minimal_network_connects_every_input_to_the_output_with_weight_zero():
    net = minimal_network()
    assert net.hidden == () and edge_map(net) == {(i, OUTPUT): 0.0 for i in range(5)}
    assert np.all(net.field((6, 6, 5)) == 0)


def test_add_node_splits_an_edge_keeping_its_weight_and_adding_weight_one(rng):
    for _ in range(20):
        child = add_node(CHAIN, rng)
        (new, activation), = [h for h in child.hidden if h not in CHAIN.hidden]
        assert new == 8 and activation in ACTIVATIONS
        before, after = edge_map(CHAIN), edge_map(child)
        (split,) = set(before) - set(after)
        source, target = split
        assert after[(source, new)] == before[split] and after[(new, target)] == 1.0
        assert len(after) == len(before) + 1
        assert {k: v for k, v in after.items() if new not in k} == {k: v for k, v in before.items() if k != split}


def test_add_node_without_edges_changes_nothing(rng):
    assert add_node(Network(), rng) == Network()


def test_remove_node_joins_sources_to_targets_with_weight_products(rng):
    net = Network(((6, "sin"),), ((X, 6, 0.5), (Y, 6, -0.4), (6, OUTPUT, 0.8), (X, OUTPUT, 0.3)))
    child = remove_node(net, rng)
    assert child.hidden == ()
    assert edge_map(child) == pytest.approx({(X, OUTPUT): 0.4, (Y, OUTPUT): -0.32})  # x -> out overwritten


def test_remove_node_keeps_the_graph_acyclic(rng):
    for _ in range(20):
        child = remove_node(CHAIN, rng)  # would raise CppnError on a cycle
        assert len(child.hidden) == 1
    assert remove_node(minimal_network(), rng) == minimal_network()


def test_add_link_adds_one_allowed_edge_of_weight_plus_or_minus_a_tenth(rng):
    weights = set()
    for _ in range(50):
        child = add_link(CHAIN, rng)
        before, after = edge_map(CHAIN), edge_map(child)
        ((source, target),) = set(after) - set(before)
        assert {k: after[k] for k in before} == before
        assert source != OUTPUT and target >= 5 and (target, source) not in before
        weights.add(after[(source, target)])
    assert weights == {0.1, -0.1}


def test_add_link_never_closes_a_cycle(rng):
    net = CHAIN
    for _ in range(40):
        net = add_link(net, rng)  # Network() would raise CppnError on a cycle
    # 7 sources (5 inputs, 6, 7) x 3 targets, minus self-loops and the pair 7 -> 6 that would close a cycle
    assert len(net.edges) == 7 * 3 - 2 - 1
    assert add_link(net, rng) == net  # nothing left to add


def test_add_link_on_a_complete_network_changes_nothing(rng):
    assert add_link(minimal_network(), rng) == minimal_network()


def test_remove_link_removes_one_edge(rng):
    child = remove_link(CHAIN, rng)
    assert set(child.edges) < set(CHAIN.edges) and len(child.edges) == len(CHAIN.edges) - 1
    assert child.hidden == CHAIN.hidden
    assert remove_link(Network(), rng) == Network()


def test_mutate_function_gives_one_node_a_different_activation_or_picks_the_output(rng):
    unchanged = 0
    for _ in range(300):
        child = mutate_function(CHAIN, rng)
        assert child.edges == CHAIN.edges
        changed = [node for node, name in child.hidden if CHAIN.activations[node] != name]
        assert len(changed) <= 1
        unchanged += not changed
    assert 60 < unchanged < 140  # the output is one of 3 candidates
    assert mutate_function(minimal_network(), rng) == minimal_network()


def test_mutate_weight_draws_a_new_clipped_gaussian_weight(rng):
    net = Network((), ((X, OUTPUT, 0.9),))
    new = np.array([edge_map(mutate_weight(net, rng))[(X, OUTPUT)] for _ in range(4000)])
    assert np.all(new != 0.9) and np.all(np.abs(new) <= 1)
    assert 0.35 < np.mean(new == 1.0) < 0.47  # P(N(0.9, 0.5) > 1) = 0.42
    inside = new[np.abs(new) < 1]
    assert np.median(inside) == pytest.approx(0.6, abs=0.08)


def test_mutate_weight_from_the_clip_bound_still_changes(rng):
    net = Network((), ((X, OUTPUT, 1.0),))
    assert all(edge_map(mutate_weight(net, rng))[(X, OUTPUT)] < 1.0 for _ in range(100))


def test_prune_removes_dead_hidden_nodes_repeatedly():
    # 8 has no out-edge; once it goes, 7 has none either; 9 has no in-edge
    net = Network(
        ((6, "sin"), (7, "abs"), (8, "square"), (9, "sin")),
        ((X, 6, 1.0), (6, OUTPUT, 1.0), (Y, 7, 1.0), (7, 8, 1.0), (9, OUTPUT, 1.0)),
    )
    assert prune(net) == Network(((6, "sin"),), ((X, 6, 1.0), (6, OUTPUT, 1.0)))
    assert prune(CHAIN) == CHAIN


def test_initial_mutations_are_the_originals_defaults():
    assert INITIAL_MUTATIONS == (
        ("add_node", 10), ("remove_node", 0), ("add_link", 10), ("remove_link", 5),
        ("mutate_function", 100), ("mutate_weight", 100),
    )


def test_random_network_is_valid_pruned_and_reproducible():
    nets = [random_network(np.random.default_rng(seed)) for seed in range(10)]
    again = [random_network(np.random.default_rng(seed)) for seed in range(10)]
    assert nets == again
    assert len(set(nets)) == 10
    for net in nets:
        assert prune(net) == net
        assert 1 <= len(net.hidden) <= 10
        assert all(abs(w) <= 1 for _, _, w in net.edges)
        field = net.field((6, 6, 5))
        assert field.shape == (6, 6, 5) and np.all(np.abs(field) < 1)


def test_mutate_applies_the_named_operator_then_prunes(rng):
    net = Network(((6, "sin"),), ((X, 6, 1.0), (6, OUTPUT, 1.0)))
    # removing either edge leaves node 6 dangling, so pruning removes it
    assert mutate(net, "remove_link", rng).hidden == ()
    with pytest.raises(KeyError, match="unknown mutation operator 'swap'.*add_node"):
        mutate(net, "swap", rng)
    assert list(OPERATORS) == ["add_node", "remove_node", "add_link", "remove_link", "mutate_function", "mutate_weight"]

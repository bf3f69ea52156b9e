"""The six CPPN mutation operators, pruning, and the random initial network (reference-spec section 6).

Every operator takes a network and an explicit ``numpy.random.Generator`` and returns a new network; the input is
never modified. An operator that cannot apply (e.g. remove_link on a network without edges) returns the network
unchanged, which the caller sees as "phenotype did not change" and redraws.
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from mjshift.evolve.cppn import ACTIVATIONS, FIRST_HIDDEN, INPUTS, OUTPUT, Network

_FUNCTIONS = tuple(ACTIVATIONS)
WEIGHT_SIGMA = 0.5
"""Standard deviation of the Gaussian weight mutation."""
LINK_WEIGHT = 0.1
"""Magnitude of a new link's weight; its sign is + or - with probability 1/2."""


def _edge_dict(network: Network) -> dict[tuple[int, int], float]:
    return {(source, target): weight for source, target, weight in network.edges}


def _rebuilt(network: Network, hidden: dict[int, str], edges: dict[tuple[int, int], float]) -> Network:
    return Network(tuple(hidden.items()), tuple((s, t, w) for (s, t), w in edges.items()))


def add_node(network: Network, rng: np.random.Generator) -> Network:
    """Splits a random edge u->v into u->new (the old weight) and new->v (weight 1) through a new hidden node.

    The new node gets a uniformly random activation.
    """
    if not network.edges:
        return network
    source, target, weight = network.edges[rng.integers(len(network.edges))]
    new = max((node for node, _ in network.hidden), default=FIRST_HIDDEN - 1) + 1
    hidden = dict(network.hidden)
    hidden[new] = _FUNCTIONS[rng.integers(len(_FUNCTIONS))]
    edges = _edge_dict(network)
    del edges[(source, target)]
    edges[(source, new)] = weight
    edges[(new, target)] = 1.0
    return _rebuilt(network, hidden, edges)


def remove_node(network: Network, rng: np.random.Generator) -> Network:
    """Removes a random hidden node, joining each of its sources to each of its targets.

    The joining edge a->b gets the product of the weights a->node and node->b, replacing any existing a->b edge.
    """
    if not network.hidden:
        return network
    node = network.hidden[rng.integers(len(network.hidden))][0]
    hidden = dict(network.hidden)
    del hidden[node]
    edges = _edge_dict(network)
    sources = [(s, w) for (s, t), w in edges.items() if t == node]
    targets = [(t, w) for (s, t), w in edges.items() if s == node]
    edges = {pair: w for pair, w in edges.items() if node not in pair}
    for source, w_in in sources:
        for target, w_out in targets:
            edges[(source, target)] = w_in * w_out
    return _rebuilt(network, hidden, edges)


def _descendants(network: Network) -> dict[int, set[int]]:
    """Node id -> the set of nodes reachable from it along edges."""
    children: dict[int, list[int]] = {node: [] for node in network.nodes}
    for source, target, _ in network.edges:
        children[source].append(target)
    reach: dict[int, set[int]] = {}

    def visit(node):
        if node not in reach:
            reach[node] = set()
            for child in children[node]:
                reach[node] |= {child} | visit(child)
        return reach[node]

    for node in network.nodes:
        visit(node)
    return reach


def add_link(network: Network, rng: np.random.Generator) -> Network:
    """Adds an edge with weight +0.1 or -0.1 between a uniformly random allowed pair of nodes.

    Allowed: not a self-loop, not from the output, not into an input, not already an edge in either direction,
    and not closing a cycle. (The original drew pairs up to 1000 times and then added the last pair even if it
    was not allowed; here the pair is drawn from the allowed ones, and nothing is added when there are none.)
    """
    edges = _edge_dict(network)
    reach = _descendants(network)
    candidates = [
        (source, target)
        for source in network.nodes
        if source != OUTPUT
        for target in network.nodes
        if target >= len(INPUTS)
        and target != source
        and (source, target) not in edges
        and (target, source) not in edges
        and source not in reach[target]
    ]
    if not candidates:
        return network
    pair = candidates[rng.integers(len(candidates))]
    edges[pair] = LINK_WEIGHT if rng.random() < 0.5 else -LINK_WEIGHT
    return _rebuilt(network, dict(network.hidden), edges)


def remove_link(network: Network, rng: np.random.Generator) -> Network:
    """Removes a uniformly random edge."""
    if not network.edges:
        return network
    edges = list(network.edges)
    del edges[rng.integers(len(edges))]
    return Network(network.hidden, tuple(edges))


def mutate_function(network: Network, rng: np.random.Generator) -> Network:
    """Gives a random non-input node a different, uniformly random activation.

    As in the original, the output node is one of the candidates; picking it changes nothing, because the output
    always applies ``squash``.
    """
    candidates = [node for node, _ in network.hidden] + [OUTPUT]
    node = candidates[rng.integers(len(candidates))]
    if node == OUTPUT:
        return network
    hidden = dict(network.hidden)
    others = [name for name in _FUNCTIONS if name != hidden[node]]
    hidden[node] = others[rng.integers(len(others))]
    return _rebuilt(network, hidden, _edge_dict(network))


def mutate_weight(network: Network, rng: np.random.Generator) -> Network:
    """Sets a random edge's weight w to clip(N(w, 0.5), -1, 1), redrawn until it differs from w."""
    if not network.edges:
        return network
    edges = list(network.edges)
    index = rng.integers(len(edges))
    source, target, weight = edges[index]
    new = weight
    while new == weight:
        new = float(np.clip(rng.normal(weight, WEIGHT_SIGMA), -1.0, 1.0))
    edges[index] = (source, target, new)
    return Network(network.hidden, tuple(edges))


def prune(network: Network) -> Network:
    """Repeatedly removes hidden nodes that have no in-edges or no out-edges, with their edges."""
    while True:
        has_in = {target for _, target, _ in network.edges}
        has_out = {source for source, _, _ in network.edges}
        dead = {node for node, _ in network.hidden if node not in has_in or node not in has_out}
        if not dead:
            return network
        network = Network(
            tuple(item for item in network.hidden if item[0] not in dead),
            tuple(edge for edge in network.edges if edge[0] not in dead and edge[1] not in dead),
        )


OPERATORS = MappingProxyType(
    {
        "add_node": add_node,
        "remove_node": remove_node,
        "add_link": add_link,
        "remove_link": remove_link,
        "mutate_function": mutate_function,
        "mutate_weight": mutate_weight,
    }
)
"""The six mutation operators by name; a child gets one of them, chosen uniformly."""

INITIAL_MUTATIONS = (
    ("add_node", 10),
    ("remove_node", 0),
    ("add_link", 10),
    ("remove_link", 5),
    ("mutate_function", 100),
    ("mutate_weight", 100),
)
"""The original's default mutate() pass that turns the minimal network into a random one: (operator, count), in order."""


def minimal_network() -> Network:
    """Every input connected straight to the output with weight 0; no hidden nodes."""
    return Network((), tuple((node, OUTPUT, 0.0) for node in range(len(INPUTS))))


def random_network(rng: np.random.Generator) -> Network:
    """A new random CPPN: the minimal network after the INITIAL_MUTATIONS pass, then pruned."""
    network = minimal_network()
    for name, count in INITIAL_MUTATIONS:
        for _ in range(count):
            network = OPERATORS[name](network, rng)
    return prune(network)


def mutate(network: Network, operator: str, rng: np.random.Generator) -> Network:
    """Applies one named operator, then prunes (one mutation of a child).

    Raises:
      KeyError: for an unknown operator name; the message lists the six.
    """
    if operator not in OPERATORS:
        raise KeyError(f"unknown mutation operator {operator!r}; choose one of: {', '.join(OPERATORS)}")
    return prune(OPERATORS[operator](network, rng))

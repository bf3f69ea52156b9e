"""CPPN inputs, activations, evaluation and validation."""

import pickle

import numpy as np
import pytest

from mjshift.evolve import ACTIVATIONS, INPUTS, OUTPUT, CppnError, Network, cppn_inputs, squash

X, Y, Z, D, BIAS = range(5)


def test_inputs_are_rescaled_cell_indices_distance_and_bias():
    inputs = cppn_inputs((6, 6, 5))
    assert inputs.shape == (5, 6, 6, 5)
    np.testing.assert_allclose(inputs[X, :, 0, 0], [-1, -0.6, -0.2, 0.2, 0.6, 1])
    np.testing.assert_allclose(inputs[Y, 0, :, 0], [-1, -0.6, -0.2, 0.2, 0.6, 1])
    np.testing.assert_allclose(inputs[Z, 0, 0, :], [-1, -0.5, 0, 0.5, 1])
    assert np.all(inputs[BIAS] == 1)
    norm = np.sqrt(inputs[X] ** 2 + inputs[Y] ** 2 + inputs[Z] ** 2)
    assert norm.min() == pytest.approx(np.sqrt(0.08))  # x, y = +-0.2, z = 0
    assert norm.max() == pytest.approx(np.sqrt(3))
    np.testing.assert_allclose(inputs[D], (norm - norm.min()) / (norm.max() - norm.min()) * 2 - 1)
    assert inputs[D, 2, 3, 2] == pytest.approx(-1) and inputs[D, 0, 5, 4] == pytest.approx(1)
    assert not inputs.flags.writeable


@pytest.mark.parametrize("shape", [(6, 6), (6, 1, 5), (0, 6, 5)])
def test_inputs_refuse_degenerate_grids(shape):
    with pytest.raises(ValueError, match="grid_shape"):
        cppn_inputs(shape)


def test_the_seven_activations():
    v = np.array([-4.0, 0.0, 2.25])
    assert list(ACTIVATIONS) == ["sin", "abs", "neg_abs", "square", "neg_square", "sqrt_abs", "neg_sqrt_abs"]
    expected = {
        "sin": np.sin(v),
        "abs": [4, 0, 2.25],
        "neg_abs": [-4, 0, -2.25],
        "square": [16, 0, 5.0625],
        "neg_square": [-16, 0, -5.0625],
        "sqrt_abs": [2, 0, 1.5],
        "neg_sqrt_abs": [-2, 0, -1.5],
    }
    for name, values in expected.items():
        np.testing.assert_allclose(ACTIVATIONS[name](v), values, err_msg=name)


def test_squash_maps_reals_into_minus_one_one():
    assert squash(np.array(0.0)) == 0
    assert squash(np.array(1.0)) == pytest.approx(2 / (1 + np.exp(-1)) - 1)
    with np.errstate(over="raise", invalid="raise", divide="raise"):  # no overflow warning escapes
        np.testing.assert_array_equal(squash(np.array([-1e4, 1e4])), [-1, 1])
    assert squash(np.array(-3.0)) == pytest.approx(-squash(np.array(3.0)))


def test_evaluation_follows_the_definition():
    hidden = ((6, "sin"), (7, "square"))
    edges = ((X, 6, 0.5), (6, OUTPUT, 2.0), (BIAS, OUTPUT, -1.0), (Y, 7, 1.0), (7, OUTPUT, 0.3))
    net = Network(hidden, edges)
    inputs = cppn_inputs((6, 6, 5))
    x, y = inputs[X], inputs[Y]
    np.testing.assert_allclose(net.field((6, 6, 5)), squash(2 * np.sin(0.5 * x) - 1 + 0.3 * y**2))


def test_every_consumer_of_a_node_gets_its_activated_value():
    """No node-cache quirk: a node feeding two consumers gives f(sum) to both, not the raw sum to the second."""
    hidden = ((6, "square"), (7, "abs"))
    edges = ((X, 6, 1.0), (6, 7, -1.0), (6, OUTPUT, 0.5), (7, OUTPUT, 0.25))
    x = cppn_inputs((6, 6, 5))[X]
    h = x**2
    np.testing.assert_allclose(Network(hidden, edges).field((6, 6, 5)), squash(0.5 * h + 0.25 * np.abs(-h)))


def test_output_without_inputs_is_zero_and_hidden_without_inputs_is_f_of_zero():
    assert np.all(Network().field((2, 2, 2)) == 0)
    assert np.all(cppn_inputs((2, 2, 2))[D] == 0)  # every cell is a corner: d is constant
    net = Network(((6, "neg_abs"),), ((6, OUTPUT, 1.0),))
    assert np.all(net.field((2, 2, 2)) == 0)  # -|0| = 0


def test_networks_compare_by_value_in_any_edge_order_and_pickle():
    a = Network(((7, "sin"), (6, "abs")), ((X, 6, 0.1), (6, 7, 0.2), (7, OUTPUT, 0.3)))
    b = Network(((6, "abs"), (7, "sin")), ((7, OUTPUT, 0.3), (X, 6, 0.1), (6, 7, 0.2)))
    assert a == b and hash(a) == hash(b)
    assert pickle.loads(pickle.dumps(a)) == a
    assert a != Network(a.hidden, ((X, 6, 0.1), (6, 7, 0.2), (7, OUTPUT, 0.31)))
    assert a.nodes == (0, 1, 2, 3, 4, 5, 6, 7)
    assert a.activations == {6: "abs", 7: "sin"}


@pytest.mark.parametrize(
    "hidden, edges, message",
    [
        (((6, "sin"), (7, "abs")), ((X, 6, 1.0), (6, 7, 1.0), (7, 6, 1.0), (7, OUTPUT, 1.0)), "cycle"),
        (((6, "tanh"),), ((X, 6, 1.0), (6, OUTPUT, 1.0)), "unknown activation 'tanh'"),
        ((), ((X, Y, 1.0),), "ends at input 'y'"),
        (((6, "sin"),), ((OUTPUT, 6, 1.0),), "starts at the output"),
        (((6, "sin"),), ((6, 6, 1.0),), "self-loop"),
        ((), ((X, 9, 1.0),), "unknown node 9"),
        ((), ((X, OUTPUT, 1.0), (X, OUTPUT, 0.5)), "appears twice"),
        ((), ((X, OUTPUT, float("nan")),), "non-finite weight"),
        (((3, "sin"),), (), "clashes"),
        (((6, "sin"), (6, "abs")), (), "unique"),
    ],
)
def test_bad_networks_are_refused_with_a_clear_error(hidden, edges, message):
    with pytest.raises(CppnError, match=message):
        Network(hidden, edges)


def test_evaluate_checks_the_input_shape():
    with pytest.raises(ValueError, match=r"inputs must have shape \(5, ...\)"):
        Network().evaluate(np.zeros((4, 3)))
    assert INPUTS == ("x", "y", "z", "d", "bias")

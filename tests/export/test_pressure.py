import csv
from dataclasses import replace
import json
import math

import numpy as np
import pytest

from mjshift.export.pressure import (ACTIONS, BLUE, DRAGON_SKIN_10_MODULUS, MEMBRANES, PSI, PURPLE, Membrane,
                                     action_legend, action_meanings, plan_pressures, vessel_pressure, write_csv,
                                     write_json)
from mjshift.robot import Robot
from mjshift.structure import Structure
from mjshift.units import CM

ROW = Structure(np.ones((6, 1, 1), dtype=bool), name="row")
SIZES_CM = np.array([0.5, 1.0, 1.2, 1.5, 1.8, 2.0])


@pytest.fixture
def row_robot():
    return Robot(ROW, SIZES_CM * CM)


def test_pressure_is_eq1_with_current_radius_and_thinned_wall():
    """p = 2 E eps t / r with r = r0 (1 + eps) and, for nu = 0.5, t = t0 / (1 + eps)^2."""
    eps = np.array([0.1, 0.5, 1.0])
    r = PURPLE.radius * (1 + eps)
    t = PURPLE.wall_thickness / (1 + eps) ** 2
    expected = 2 * PURPLE.youngs_modulus * eps * t / r
    np.testing.assert_allclose(vessel_pressure(eps, PURPLE), expected, rtol=1e-14)
    assert vessel_pressure(np.array([0.5]), PURPLE)[0] == pytest.approx(
        2 * 22 * PSI * 0.5 * 2e-3 / (1.25e-2 * 1.5**3))  # 7.19 kPa by hand


def test_wall_thinning_follows_poisson_ratio():
    """Small strains: p ~ 2 E t0 eps (1 - (1 + k) eps) / r0 with k = 2 nu / (1 - nu); the peak sits at eps = 1 / k."""
    for nu in (0.3, 0.4, 0.5):
        membrane = replace(BLUE, poisson_ratio=nu)
        k = 2 * nu / (1 - nu)
        eps = 1e-4
        linear = 2 * membrane.youngs_modulus * membrane.wall_thickness * eps / membrane.radius
        assert vessel_pressure(np.array([eps]), membrane)[0] == pytest.approx(linear * (1 - (1 + k) * eps), rel=1e-7)
        grid = np.linspace(0, 3, 300001)
        assert grid[np.argmax(vessel_pressure(grid, membrane))] == pytest.approx(1 / k, abs=1e-4)
        assert membrane.peak_strain == pytest.approx(1 / k)
    assert replace(BLUE, poisson_ratio=0.0).peak_strain == math.inf


def test_double_layer_doubles_pressure():
    """The paper: doubling the wall thickness doubles the operational pressure."""
    eps = np.linspace(0.01, 1.0, 50)
    np.testing.assert_allclose(vessel_pressure(eps, PURPLE), 2 * vessel_pressure(eps, BLUE), rtol=1e-14)


def test_presets_use_dragon_skin_datasheet_and_stay_below_20_kpa():
    assert MEMBRANES == {"blue": BLUE, "purple": PURPLE}
    for membrane in (BLUE, PURPLE):
        assert membrane.youngs_modulus == DRAGON_SKIN_10_MODULUS == pytest.approx(151.7e3, rel=1e-3)
        assert membrane.poisson_ratio == 0.5
        assert membrane.max_pressure == 20e3
        assert "ASSUMPTION" in membrane.source and "22 psi" in membrane.source
        assert membrane.peak_pressure < membrane.max_pressure
    assert PURPLE.wall_thickness == 2 * BLUE.wall_thickness


def test_negative_strain_is_not_pressurised():
    with pytest.raises(ValueError, match="punctured"):
        vessel_pressure(np.array([0.2, -0.1]), BLUE)


@pytest.mark.parametrize("change, message", [
    ({"poisson_ratio": 0.6}, "poisson_ratio"),
    ({"wall_thickness": 0.02}, "smaller than the voxel radius"),
    ({"youngs_modulus": -1.0}, "youngs_modulus"),
    ({"max_pressure": math.nan}, "max_pressure"),
])
def test_membrane_validation(change, message):
    with pytest.raises(ValueError, match=message):
        replace(BLUE, **change)


def test_plan_actions_flags_and_default_lines(row_robot):
    strict = replace(PURPLE, max_pressure=6e3)
    plan = plan_pressures(row_robot, strict)
    assert list(plan.action) == ["deflate", "atmospheric", "inflate", "inflate", "inflate", "inflate"]
    np.testing.assert_allclose(plan.strain, SIZES_CM - 1, atol=1e-12)
    assert plan.pressure[0] == 0.0 and plan.pressure[1] == 0.0  # punctured / nominal: gauge 0, never negative
    np.testing.assert_allclose(plan.pressure[2:], vessel_pressure(plan.strain[2:], strict))  # not clipped
    assert list(plan.over_max) == list(plan.pressure > 6e3) and plan.over_max.any()
    assert list(plan.beyond_peak) == [False, False, False, False, True, True]  # 1.8 and 2 cm are past eps = 0.5
    assert list(plan.inlet) == [0, 0, 1, 2, 3, 4]
    assert [n for _, _, n in plan.inlet_pressures()] == [1, 1, 1, 1]
    text = plan.summary()
    assert "4 to inflate (max " in text and "on 4 inlets, 1 atmospheric, 1 to deflate;" in text
    assert "above the 6 kPa" in text and "2 beyond the pressure peak" in text
    assert plan.counts() == {"inflate": 4, "atmospheric": 1, "deflate": 1}


def test_one_vocabulary_inflate_atmospheric_deflate_with_punctured_explained():
    """The build actions are the only words for a voxel's state; "punctured" appears only inside their meanings."""
    assert ACTIONS == ("inflate", "atmospheric", "deflate")
    meanings = action_meanings(CM)
    assert list(meanings) == list(ACTIONS)
    assert "punctured (pierced, open to the air)" in meanings["atmospheric"]
    assert "punctured too and rests at 1 cm" in meanings["deflate"] and "on an inlet" in meanings["inflate"]
    assert action_legend(CM).startswith("inflate = larger than the nominal 1 cm")
    assert "2 cm" in action_legend(2 * CM)
    one = plan_pressures(Robot(ROW, np.array([1.0, 1.5, 1.0, 1.0, 1.0, 1.0]) * CM), BLUE)
    assert "on 1 inlet, 5 atmospheric, 0 to deflate" in one.summary()


def test_plan_with_given_lines_checks_them(row_robot):
    grouped = Robot(ROW, np.array([0.5, 1.0, 1.5, 1.5, 1.9, 1.9]) * CM)
    plan = plan_pressures(grouped, BLUE, inlet=np.array([0, 0, 2, 2, 1, 1]))
    assert plan.n_inlets == 2
    (one, p1, n1), (two, p2, n2) = plan.inlet_pressures()
    assert (one, n1, two, n2) == (1, 2, 2, 2) and p2 > p1  # 1.5 cm is nearer the peak than 1.9 cm
    with pytest.raises(ValueError, match="different rest sizes"):
        plan_pressures(row_robot, BLUE, inlet=np.array([0, 0, 1, 1, 1, 1]))
    with pytest.raises(ValueError, match="voxel 5 is inflated .* no air line"):
        plan_pressures(row_robot, BLUE, inlet=np.array([0, 0, 1, 2, 3, 0]))
    with pytest.raises(ValueError, match="not above nominal"):
        plan_pressures(row_robot, BLUE, inlet=np.array([0, 5, 1, 2, 3, 4]))
    with pytest.raises(ValueError, match="shape"):
        plan_pressures(row_robot, BLUE, inlet=np.array([0, 1]))


def test_csv_and_json_carry_coordinates_sizes_pressures_and_lines(row_robot, tmp_path):
    plan = plan_pressures(row_robot, PURPLE)
    with write_csv(plan, tmp_path / "p.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["voxel", "x", "y", "z", "rest_size_cm", "strain", "pressure_kpa", "action", "inlet",
                             "over_max", "beyond_peak"]
    assert [int(r["x"]) for r in rows] == list(range(6)) and {r["y"] for r in rows} == {"0"}
    assert [float(r["rest_size_cm"]) for r in rows] == pytest.approx(SIZES_CM)
    assert [float(r["pressure_kpa"]) for r in rows] == pytest.approx(plan.pressure / 1e3, rel=1e-5)
    assert [r["action"] for r in rows] == list(plan.action)
    assert [int(r["inlet"]) for r in rows] == list(plan.inlet)
    assert [int(r["beyond_peak"]) for r in rows] == [0, 0, 0, 0, 1, 1]

    document = json.loads(write_json(plan, tmp_path / "p.json").read_text())
    assert document["membrane"]["name"] == PURPLE.name and "22 psi" in document["membrane"]["source"]
    assert document["membrane"]["peak_strain"] == pytest.approx(0.5)
    assert document["summary"] == plan.summary()
    assert document["actions"] == action_meanings(plan.voxel_size)
    assert {v["action"] for v in document["voxels"]} <= set(document["actions"])
    assert [v["pressure_kpa"] for v in document["voxels"]] == pytest.approx(plan.pressure / 1e3)
    assert [line["inlet"] for line in document["inlets"]] == [1, 2, 3, 4]


def test_json_is_strict_without_a_pressure_peak(row_robot, tmp_path):
    """nu = 0 has no peak; the file says null rather than the non-JSON Infinity."""
    plan = plan_pressures(row_robot, replace(BLUE, poisson_ratio=0.0))

    def refuse(constant):
        raise ValueError(constant)
    document = json.loads(write_json(plan, tmp_path / "p.json").read_text(), parse_constant=refuse)
    assert document["membrane"]["peak_strain"] is None and document["membrane"]["peak_pressure_kpa"] is None


def test_membrane_is_frozen():
    with pytest.raises(AttributeError):
        BLUE.wall_thickness = 1.0
    assert isinstance(BLUE, Membrane)

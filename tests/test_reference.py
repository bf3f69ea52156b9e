import pytest

from mjshift.reference import DEFAULT_PATH, load_reference
from mjshift.units import CM


def test_reference_cases_ship_with_the_package_and_match_the_file():
    assert DEFAULT_PATH.is_file() and DEFAULT_PATH.parent.name == "data"
    cases = load_reference()
    assert len(cases) == 11
    wave = next(c for c in cases if c.name == "quadruped, phases x/6, DtFrac 0.9")
    assert wave.displacement == pytest.approx(4.8659)
    assert wave.physics.mujoco.timestep == pytest.approx(4.5296e-4, rel=1e-4)
    assert wave.robot.phase.max() == pytest.approx(5 / 6)
    grown = [c for c in cases if "top layer" in c.name]
    assert len(grown) == 3
    assert grown[0].robot.rest_size.max() == 2 * CM and grown[0].physics.actuation.min_scale == 0.25

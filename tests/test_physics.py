from dataclasses import replace
import math

import mujoco
import pytest

from mjshift.mjcf import build_spec
from mjshift.physics import BIG, CONTROL_RECOVERY, PRETRAIN, SHAPE_RECOVERY, MujocoLattice
from mjshift.structure import damage


def test_presets_carry_the_papers_numbers():
    assert PRETRAIN.voxel_mass == pytest.approx(1.0)
    assert PRETRAIN.spring_stiffness == pytest.approx(1e5)
    assert PRETRAIN.global_damping == pytest.approx(0.01 * 2 * math.sqrt(1e5))
    assert PRETRAIN.beam_timestep == pytest.approx(4.5296e-4, rel=1e-4)
    assert SHAPE_RECOVERY.beam_timestep == pytest.approx(1.50988e-4, rel=1e-4)
    assert PRETRAIN.actuation.min_scale == 0.1 and CONTROL_RECOVERY.actuation.min_scale == 0.25
    assert SHAPE_RECOVERY.actuation.min_scale == 0.25 and BIG == PRETRAIN
    assert PRETRAIN.actuation.amplitude == pytest.approx(0.01 * 14.4714242553 * 0.01)


def test_integrator_option_reaches_the_model():
    body = damage("three_quarter_body")
    implicit = replace(PRETRAIN, mujoco=replace(PRETRAIN.mujoco, integrator="implicitfast"))
    assert build_spec(body, implicit).compile().opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert build_spec(body, PRETRAIN).compile().opt.integrator == mujoco.mjtIntegrator.mjINT_EULER


@pytest.mark.parametrize("field, value", [("integrator", "rk4"), ("bracing", "none"), ("timestep", 0.0)])
def test_bad_lattice_settings_are_refused(field, value):
    with pytest.raises(ValueError, match=field):
        MujocoLattice(**{field: value})


def test_the_package_and_its_evolution_layer_load_without_mujoco():
    import subprocess
    import sys

    code = "import sys, mjshift, mjshift.evolve; print('mujoco' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"

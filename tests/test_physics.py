from dataclasses import asdict, replace
import json
import math

import mujoco
import pytest

from mjshift.mjcf import build_spec
from mjshift.physics import (
    BIG,
    CONTROL_RECOVERY,
    PRESETS,
    PRETRAIN,
    SHAPE_RECOVERY,
    MujocoPhysics,
    physics_from_dict,
)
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
        MujocoPhysics(**{field: value})


def test_the_package_and_its_evolution_layer_load_without_mujoco():
    import subprocess
    import sys

    code = "import sys, mjshift, mjshift.evolve; print('mujoco' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


VARIANT = replace(
    SHAPE_RECOVERY, duration=0.6, gravity=9.8,
    mujoco=replace(SHAPE_RECOVERY.mujoco, timestep=2e-4, integrator="implicitfast", solver_iterations=7,
                   body_diagonals=True),
    actuation=replace(SHAPE_RECOVERY.actuation, min_scale=0.3),
    beam=replace(SHAPE_RECOVERY.beam, dt_frac=0.5),
)
"""A variant made with replace(), changing a float, a string, an int and a bool in the nested sections."""


@pytest.mark.parametrize("name", [*PRESETS, "variant"])
def test_physics_round_trips_through_asdict_and_json_as_campaign_json_records_it(name):
    physics = VARIANT if name == "variant" else PRESETS[name]
    recorded = json.loads(json.dumps({"preset": name, **asdict(physics)}))
    restored = physics_from_dict(recorded)
    assert restored == physics and type(restored.mujoco) is MujocoPhysics
    assert restored.mujoco.timestep == physics.mujoco.timestep and restored.beam == physics.beam
    assert physics_from_dict(asdict(physics)) == physics


def test_the_variant_differs_from_its_preset_after_the_round_trip():
    assert physics_from_dict(asdict(VARIANT)) != SHAPE_RECOVERY
    assert physics_from_dict(asdict(VARIANT)).mujoco.integrator == "implicitfast"


def test_integers_are_accepted_for_float_fields():
    data = asdict(PRETRAIN)
    data["duration"], data["material"]["youngs_modulus"] = 2, 10000000
    restored = physics_from_dict(data)
    assert restored.duration == 2.0 and type(restored.duration) is float
    assert restored == replace(PRETRAIN, duration=2.0)


def _edited(edit):
    data = asdict(PRETRAIN)
    edit(data)
    return data


@pytest.mark.parametrize("edit, message", [
    (lambda d: d.update(speed=1.0), "unknown physics key 'speed'"),
    (lambda d: d["mujoco"].update(stiffness=1.0), "unknown physics key 'mujoco.stiffness'"),
    (lambda d: d["beam"].pop("dt_frac"), "physics key 'beam.dt_frac' is missing"),
    (lambda d: d.pop("actuation"), "physics key 'actuation' is missing"),
    (lambda d: d["mujoco"].update(timestep="fast"), "physics key 'mujoco.timestep' must be float, got 'fast'"),
    (lambda d: d["mujoco"].update(solver_iterations=4.0), "'mujoco.solver_iterations' must be int"),
    (lambda d: d["mujoco"].update(relative_damping=1), "'mujoco.relative_damping' must be bool"),
    (lambda d: d["material"].update(density=True), "'material.density' must be float"),
    (lambda d: d.update(damping=0.5), "physics key 'damping' must be a mapping"),
    (lambda d: d["mujoco"].update(bracing="none"), "MujocoPhysics.bracing must be one of"),
])
def test_bad_recorded_physics_is_refused_naming_the_key(edit, message):
    with pytest.raises(ValueError, match=message) as error:
        physics_from_dict(_edited(edit))
    assert "\n" not in str(error.value)


def test_a_non_mapping_is_refused():
    with pytest.raises(ValueError, match="physics must be a mapping"):
        physics_from_dict(["pretrain"])


def test_a_record_older_than_the_added_fields_reads_as_the_physics_it_ran():
    """A recorded physics without the fields of ADDED_FIELDS takes the values that reproduce it, not a refusal."""
    from dataclasses import asdict

    from mjshift.physics import ADDED_FIELDS, LEGACY_PRESETS, PRETRAIN, physics_from_dict

    old = asdict(LEGACY_PRESETS["pretrain"])
    for name in ADDED_FIELDS["mujoco"]:
        del old["mujoco"][name]
    restored = physics_from_dict(old)
    for name, value in ADDED_FIELDS["mujoco"].items():
        assert getattr(restored.mujoco, name) == value
    assert restored == LEGACY_PRESETS["pretrain"] != PRETRAIN  # the behaviour before the fields, not today's


def test_the_floor_is_derived_once_for_both_engines():
    """Floor stiffness and damping follow E, L and ColDampingZ in MuJoCo's solref and in the beam model alike."""
    from dataclasses import replace

    from mjshift import mjcf
    from mjshift.physics import Damping, Material
    from mjshift.simulate.beam import BeamConstants

    assert PRETRAIN.floor_stiffness == 2e5 and PRETRAIN.floor_damping == pytest.approx(505.964, abs=1e-3)
    soft = replace(PRETRAIN, material=replace(Material(), youngs_modulus=5e6), damping=replace(Damping(), collision=0.4))
    assert soft.floor_stiffness == 1e5 and soft.floor_damping == pytest.approx(0.4 * 2 * (soft.voxel_mass * 5e4) ** 0.5)
    for physics in (PRETRAIN, soft):
        constants = BeamConstants.from_physics(physics)
        assert (constants.floor_stiffness, constants.floor_damping) == (physics.floor_stiffness, physics.floor_damping)
        m = physics.voxel_mass
        assert mjcf.contact_solref(physics) == (-physics.floor_stiffness / m, -physics.floor_damping / m)


def test_a_record_with_the_floor_as_separate_settings_loads_when_they_match_the_derivation():
    old = asdict(PRETRAIN)
    old["mujoco"].update(contact_stiffness=2e5, contact_damping_ratio=0.8)  # as every older record holds them
    assert physics_from_dict(old) == PRETRAIN
    old["mujoco"]["contact_stiffness"] = 3e5
    with pytest.raises(ValueError, match=r"physics key 'mujoco.contact_stiffness' = 300000.0 differs from its "
                                         r"derivation 2 E L = 200000.0.*set that instead") as error:
        physics_from_dict(old)
    assert "\n" not in str(error.value)


def test_any_field_can_be_set_by_its_dotted_name_with_its_type_checked():
    from mjshift.physics import setting_names, with_setting

    assert "mujoco.timestep" in setting_names() and "duration" in setting_names()
    assert with_setting(PRETRAIN, "mujoco.timestep", "4e-4") == replace(PRETRAIN, mujoco=replace(PRETRAIN.mujoco, timestep=4e-4))
    assert with_setting(PRETRAIN, "duration", 2).duration == 2.0
    assert with_setting(PRETRAIN, "mujoco.cone", "elliptic").mujoco.cone == "elliptic"
    assert with_setting(PRETRAIN, "mujoco.self_collision", "True").mujoco.self_collision is True
    assert with_setting(PRETRAIN, "mujoco.solver_iterations", "6").mujoco.solver_iterations == 6
    for name in setting_names():  # every field takes its own value back
        section, _, leaf = name.rpartition(".")
        value = getattr(getattr(PRETRAIN, section) if section else PRETRAIN, leaf)
        assert with_setting(PRETRAIN, name, value) == PRETRAIN


@pytest.mark.parametrize("name, value, message", [
    ("mujoco.tstep", "1", r"unknown physics setting 'mujoco.tstep'; choose one of: mujoco.integrator, "),
    ("speed", "1", r"unknown physics setting 'speed'; choose one of: voxel_size, gravity, duration"),
    ("mujoco.timestep", "fast", "physics setting mujoco.timestep must be float, got 'fast'"),
    ("mujoco.timestep", "nan", "must be a finite number"),
    ("mujoco.timestep", "-1", "MujocoPhysics.timestep must be positive"),
    ("mujoco.relative_damping", "yes", "must be true or false"),
    ("mujoco.solver_iterations", "2.5", "must be int"),
    ("voxel_size", "0", "Physics voxel_size must be positive"),
    ("damping.collision", "-0.1", "Physics damping.collision must be >= 0"),
    ("actuation.max_scale", "0.05", "max_scale must be >= min_scale"),
])
def test_a_bad_setting_is_refused_with_one_line(name, value, message):
    from mjshift.physics import with_setting

    with pytest.raises(ValueError, match=message) as error:
        with_setting(PRETRAIN, name, value)
    assert "\n" not in str(error.value)


def test_settings_that_need_each_other_apply_together():
    """cone "pyramidal" is refused alone (the default's friction damping needs an elliptic cone) and accepted with
    friction_damping 0, through with_settings, mujoco_variant and a campaign preset's physics_settings alike."""
    from mjshift.campaign import preset
    from mjshift.errors import ConfigurationError
    from mjshift.physics import PRETRAIN
    from mjshift.settings import mujoco_variant, with_setting, with_settings

    with pytest.raises(ConfigurationError, match="only with cone='elliptic'"):
        with_setting(PRETRAIN, "mujoco.cone", "pyramidal")
    both = with_settings(PRETRAIN, [("mujoco.cone", "pyramidal"), ("mujoco.friction_damping", "0")])
    assert (both.mujoco.cone, both.mujoco.friction_damping) == ("pyramidal", 0.0)
    assert mujoco_variant("default:cone=pyramidal,friction_damping=0") == both.mujoco
    campaign = preset("smoke", physics_settings=(("mujoco.cone", "pyramidal"), ("mujoco.friction_damping", "0")))
    assert campaign.physics("shape").mujoco.cone == "pyramidal"
    with pytest.raises(ConfigurationError, match="only with cone='elliptic'"):
        preset("smoke", physics_settings=(("mujoco.cone", "pyramidal"),))


def test_spring_stiffness_follows_the_axial_and_diagonal_multiples_of_e_l():
    from dataclasses import replace

    import numpy as np

    from mjshift import mjcf
    from mjshift.lattice import AXIAL, springs
    from mjshift.structure import QUADRUPED

    lattice = springs(QUADRUPED)
    physics = replace(PRETRAIN, mujoco=replace(PRETRAIN.mujoco, axial_stiffness=0.6, diagonal_stiffness=0.45))
    k = mjcf.spring_stiffness(lattice, physics)
    np.testing.assert_allclose(k[lattice.kind == AXIAL], 6e4, rtol=1e-12)
    np.testing.assert_allclose(k[lattice.kind != AXIAL], 4.5e4, rtol=1e-12)
    assert (lattice.kind == AXIAL).any() and (lattice.kind != AXIAL).any()
    with pytest.raises(ValueError, match="axial_stiffness must be positive"):
        replace(PRETRAIN.mujoco, axial_stiffness=0.0)


def test_the_settings_parsing_lives_in_mjshift_settings_and_the_old_names_reach_it():
    from mjshift import physics, settings
    from mjshift.errors import ConfigurationError

    for name in ("setting_names", "with_setting", "with_settings", "setting_value", "lattice_variant"):
        assert getattr(physics, name) is getattr(settings, name)
    assert settings.parse_setting_argument(" shape:duration =2") == ("shape:duration", "2")
    with pytest.raises(ConfigurationError, match=r"--set takes \[KIND:\]FIELD=VALUE"):
        settings.parse_setting_argument("mujoco.timestep")


def test_the_mujoco_settings_keep_their_old_names_as_aliases():
    """MujocoLattice, LATTICES and lattice_variant are the deprecated names of MujocoPhysics, MUJOCO_PRESETS and
    mujoco_variant: the same objects."""
    from mjshift import physics, settings

    assert physics.MujocoLattice is physics.MujocoPhysics and physics.LATTICES is physics.MUJOCO_PRESETS
    assert physics.lattice_variant is settings.lattice_variant is settings.mujoco_variant
    assert physics.Physics().mujoco == physics.MujocoLattice() == physics.MUJOCO_PRESETS["default"]
    assert settings.mujoco_variant("soft_floor") == physics.SOFT_FLOOR


@pytest.mark.parametrize("text, message", [
    ("hard_floor", "unknown MuJoCo preset 'hard_floor'; choose one of: default, voxelyze_floor, soft_floor"),
    ("default:timestep", "MuJoCo change 'timestep' in 'default:timestep' needs FIELD=VALUE"),
    ("default:timestep=-1", "MuJoCo variant 'default:timestep=-1': physics setting mujoco.timestep='-1': "
                            "MujocoPhysics.timestep must be positive"),
])
def test_a_bad_mujoco_variant_is_refused_with_one_line(text, message):
    from mjshift.errors import ConfigurationError
    from mjshift.settings import mujoco_variant

    with pytest.raises(ConfigurationError) as error:
        mujoco_variant(text)
    assert str(error.value).startswith(message) and "\n" not in str(error.value)

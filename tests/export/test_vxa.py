from dataclasses import replace
import re
from xml.etree import ElementTree

import numpy as np
import pytest

from mjshift.export.vxa import VxaError, parse_vxa, py2_str, read_vxa, vxa_text, write_vxa
from mjshift.physics import PRESETS, PRETRAIN, SHAPE_RECOVERY
from mjshift.robot import Robot
from mjshift.structure import QUADRUPED, damage
from mjshift.units import CM


def random_robot(structure, seed=0):
    rng = np.random.default_rng(seed)
    return Robot(structure, rng.uniform(0.25, 2.0, structure.n_voxels) * CM, rng.uniform(-1, 1, structure.n_voxels))


@pytest.fixture(scope="module")
def shape_robot():
    return random_robot(damage("three_legs"))


@pytest.fixture(scope="module")
def shape_text(shape_robot):
    return vxa_text(shape_robot, SHAPE_RECOVERY)


def value(root, path):
    return root.find(path).text


def layers(root, tag):
    return [layer.text for layer in root.find(f"VXC/Structure/{tag}").findall("Layer")]


@pytest.mark.parametrize("preset", list(PRESETS))
def test_round_trip_gives_the_same_robot_and_physics(preset):
    physics = PRESETS[preset]
    robot = random_robot(damage("two_diagonal_legs"), seed=len(preset))
    design = parse_vxa(vxa_text(robot, physics), base=physics)
    assert design.robot.structure == robot.structure
    np.testing.assert_allclose(design.robot.rest_size, robot.rest_size, rtol=1e-11)  # 12 significant digits
    np.testing.assert_allclose(design.robot.phase, robot.phase, rtol=1e-11, atol=1e-12)
    assert design.physics == physics


def test_round_trip_of_variant_physics():
    physics = replace(PRETRAIN, duration=2.2, gravity=3.7,
                      material=replace(PRETRAIN.material, youngs_modulus=3e6, friction_static=0.7),
                      actuation=replace(PRETRAIN.actuation, frequency=2.5, amplitude=1e-3, start_time=0.6,
                                        growth_time=0.3),
                      beam=replace(PRETRAIN.beam, dt_frac=0.5))
    assert parse_vxa(vxa_text(Robot(QUADRUPED), physics)).physics == physics


def test_tags_and_values_are_those_of_the_original(shape_text):
    root = ElementTree.fromstring(shape_text)
    assert shape_text.startswith('<?xml version="1.0" encoding="ISO-8859-1"?>\n<VXA Version="1.0">')
    expected = {
        "Simulator/Integration/Integrator": "0", "Simulator/Integration/DtFrac": "0.3",
        "Simulator/Damping/BondDampingZ": "1.0", "Simulator/Damping/ColDampingZ": "0.8",
        "Simulator/Damping/SlowDampingZ": "0.01",
        "Simulator/Collisions/SelfColEnabled": "1", "Simulator/Collisions/ColSystem": "3",
        "Simulator/Collisions/CollisionHorizon": "2",
        "Simulator/Features/FluidDampEnabled": "0", "Simulator/Features/PoissonKickBackEnabled": "0",
        "Simulator/Features/EnforceLatticeEnabled": "0",
        "Simulator/StopCondition/StopConditionType": "2", "Simulator/StopCondition/StopConditionValue": "4.4",
        "Simulator/StopCondition/InitCmTime": "0.4", "Simulator/StopCondition/ActuationStartTime": "0",
        "Simulator/MinTempFact": "0.25",
        "Environment/Fixed_Regions/NumFixed": "0",
        "Environment/Gravity/GravEnabled": "1", "Environment/Gravity/GravAcc": "-9.81",
        "Environment/Gravity/FloorEnabled": "1", "Environment/Gravity/FloorSlope": "0.0",
        "Environment/Thermal/TempEnabled": "1", "Environment/Thermal/TempBase": "25",
        "Environment/Thermal/VaryTempEnabled": "1", "Environment/Thermal/TempPeriod": "0.2",
        "Environment/GrowthAmplitude": "1",
        "VXC/Lattice/Lattice_Dim": "0.01",
        "VXC/Structure/X_Voxels": "6.0", "VXC/Structure/Y_Voxels": "6.0", "VXC/Structure/Z_Voxels": "5.0",
    }
    for path, text in expected.items():
        assert value(root, path) == text, path
    # the original writes 39.4714242553, and so does PRETRAIN's exact amplitude
    assert value(root, "Environment/Thermal/TempAmp") == "39.4714242553"  # the original writes this
    assert root.find("VXC").get("Version") == "0.93"
    assert root.find("VXC/Structure").get("Compression") == "ASCII_READABLE"
    palette = root.find("VXC/Palette").findall("Material")
    assert [m.get("ID") for m in palette] == [str(i) for i in range(1, 10)]
    base = palette[-1]
    assert value(base, "Name") == "Base"
    mechanical = {child.tag: child.text for child in base.find("Mechanical")}
    assert mechanical == {"MatModel": "0", "Elastic_Mod": "10000000.0", "Plastic_Mod": "0", "Yield_Stress": "0",
                          "FailModel": "0", "Fail_Stress": "0", "Fail_Strain": "0", "Density": "1000000.0",
                          "Poissons_Ratio": "0.35", "CTE": "0.01", "uStatic": "1.0", "uDynamic": "0.5"}


def test_data_layers_are_z_major_with_x_fastest():
    half_leg = damage("half_leg")  # the lower half of leg x{4,5}, y{0,1} is cut
    root = ElementTree.fromstring(vxa_text(Robot(half_leg), PRETRAIN))
    data = layers(root, "Data")
    assert len(data) == 5
    assert data[0] == "990000" "990000" "000000" "000000" "990099" "990099"
    assert data[1] == "990099" "990099" "000000" "000000" "990099" "990099"
    assert data[2] == data[3] == data[4] == "9" * 36


def test_float_layers_are_python2_strings_with_trailing_commas(shape_robot, shape_text):
    root = ElementTree.fromstring(shape_text)
    structure = shape_robot.structure
    phase = structure.to_grid(shape_robot.phase)
    growth = structure.to_grid(shape_robot.rest_size / CM - 1)
    for tag, grid in (("PhaseOffset", phase), ("InitialVoxelSize", growth)):
        texts = layers(root, tag)
        assert len(texts) == 5
        for z, text in enumerate(texts):
            assert text.endswith(", ")
            tokens = text.split(", ")[:-1]
            assert len(tokens) == 36
            for position, token in enumerate(tokens):
                x, y = position % 6, position // 6
                assert token == (py2_str(grid[x, y, z]) if structure.occupied[x, y, z] else "0")


def test_nominal_robot_is_written_as_the_pretraining_scripts_did():
    root = ElementTree.fromstring(vxa_text(Robot(QUADRUPED, phase=QUADRUPED.coords[:, 0] / 6), PRETRAIN))
    assert value(root, "Environment/GrowthAmplitude") == "0"
    assert root.find("VXC/Structure/InitialVoxelSize") is None
    assert value(root, "Simulator/MinTempFact") == "0.1" and value(root, "Simulator/Integration/DtFrac") == "0.9"
    big = ElementTree.fromstring(vxa_text(Robot(QUADRUPED, np.full(140, 2 * CM)), PRETRAIN))
    assert value(big, "Environment/GrowthAmplitude") == "1"
    assert set(layers(big, "InitialVoxelSize")[4].split(", ")[:-1]) == {"1.0"}  # BIG: s = 1, b = 2 cm


def test_py2_str():
    assert [py2_str(v) for v in (0.1, 1e7, 1 / 3, -0.25, 1e-5, 5, 0.3, 1e16)] == [
        "0.1", "10000000.0", "0.333333333333", "-0.25", "1e-05", "5.0", "0.3", "1e+16"]


def test_minimum_size_clamp_on_import():
    """Voxelyze reads b = max(MinTempFact, 1 + s) L: an s below -0.75 gives the 0.25 cm floor."""
    robot = Robot(QUADRUPED, np.full(140, 0.5 * CM))
    text = vxa_text(robot, SHAPE_RECOVERY).replace("-0.5, ", "-0.9, ", 1)
    rest = parse_vxa(text, base=SHAPE_RECOVERY).robot.rest_size
    assert rest[0] == pytest.approx(0.25 * CM) and rest[1] == pytest.approx(0.5 * CM)


@pytest.mark.parametrize("growth", ["<GrowthAmplitude>0</GrowthAmplitude>", ""])
def test_missing_optional_fields_mean_nominal_size_and_zero_phase(shape_text, growth):
    """No PhaseOffset: phase 0. GrowthAmplitude 0 or absent (Voxelyze's default 0): InitialVoxelSize is ignored."""
    text = re.sub(r"<PhaseOffset>.*?</PhaseOffset>", "", shape_text, flags=re.S)
    text = text.replace("<GrowthAmplitude>1</GrowthAmplitude>", growth)
    robot = parse_vxa(text).robot
    assert np.all(robot.phase == 0) and np.all(robot.rest_size == CM)


def test_gravity_off():
    text = vxa_text(Robot(QUADRUPED), PRETRAIN).replace("<GravEnabled>1<", "<GravEnabled>0<")
    assert parse_vxa(text).physics == replace(PRETRAIN, gravity=0.0)


def test_write_and_read_file(shape_robot, tmp_path):
    path = write_vxa(shape_robot, SHAPE_RECOVERY, tmp_path / "sub" / "tucker.vxa", fitness_file="out.xml")
    design = read_vxa(path, base=SHAPE_RECOVERY)
    assert design.robot.structure.name == "tucker" and design.robot.structure == shape_robot.structure
    assert design.physics == SHAPE_RECOVERY
    assert "<FitnessFileName>out.xml</FitnessFileName>" in path.read_text()


def _replace_tag(text, tag, content):
    new, count = re.subn(rf"<{tag}>.*?</{tag}>", f"<{tag}>{content}</{tag}>", text, count=1, flags=re.S)
    assert count == 1
    return new


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("<DtFrac>0.3</DtFrac>", ""), r"missing <DtFrac>"),
    (lambda t: _replace_tag(t, "InitCmTime", "soon"), r"<InitCmTime> .* must be a number, got 'soon'"),
    (lambda t: t.replace("<Layer><![CDATA[000000", "<Layer><![CDATA[00000", 1),
     r"<Data> layer z=0 has 35 cells, expected X_Voxels \* Y_Voxels = 36"),
    (lambda t: t.replace("<Layer><![CDATA[000000", "<Layer><![CDATA[0x0000", 1), r"material digit .* 'x'"),
    (lambda t: re.sub(r"(<PhaseOffset>\s*<Layer><!\[CDATA\[)0, ", r"\1zero, ", t), r"<PhaseOffset> layer z=0, "
     r"value 0 \(x=0, y=0\) is not a number: 'zero'"),
    (lambda t: re.sub(r"(<InitialVoxelSize>\s*<Layer><!\[CDATA\[)0, ", r"\1", t),
     r"<InitialVoxelSize> layer z=0 has 35 values"),
    (lambda t: re.sub(r"<Layer>[^\n]*</Layer>\s*</Data>", "</Data>", t), r"<Data> has 4 <Layer> elements"),
    (lambda t: t.replace("<GrowthAmplitude>1<", "<GrowthAmplitude>2<"), r"<GrowthAmplitude> is 2"),
    (lambda t: t.replace("<Integrator>0<", "<Integrator>1<"), r"<Integrator> is 1; mjshift models only 0"),
    (lambda t: t.replace("<FloorSlope>0.0<", "<FloorSlope>0.1<"), r"<FloorSlope> is 0.1"),
    (lambda t: t.replace("ASCII_READABLE", "ZLIB"), r'Compression="ZLIB"'),
    (lambda t: t.replace("<Layer><![CDATA[000000", "<Layer><![CDATA[300000", 1), r"materials \[3, 9\]"),
    (lambda t: t.replace("<Z_Voxels>5.0<", "<Z_Voxels>4.5<"), r"<Z_Voxels> must be a positive whole number"),
    (lambda t: t.replace('Material ID="9"', 'Material ID="19"'), r"material 9, which the <Palette> does not define"),
    (lambda t: t.replace("<Lattice_Dim>0.01<", "<Lattice_Dim>0<"), r"<Lattice_Dim> must be positive"),
    (lambda t: t.replace("<VaryTempEnabled>1<", "<VaryTempEnabled>0<"), r"<VaryTempEnabled> is 0"),
    (lambda t: _replace_tag(t, "TempPeriod", "inf"), r"<TempPeriod> .* must be finite"),
    (lambda t: t.replace("</VXA>", ""), r"not well-formed XML"),
    (lambda t: t.replace("<VXA Version", "<VXB Version").replace("</VXA>", "</VXB>"), r"root element must be <VXA>"),
])
def test_bad_files_name_the_problem(edit, message):
    robot = random_robot(damage("three_legs"))  # layer z=0 starts with an empty cell (leg x{0,1} y{0,1} cut)
    text = edit(vxa_text(robot, SHAPE_RECOVERY))
    with pytest.raises(VxaError, match=message):
        parse_vxa(text)


def test_disconnected_or_out_of_range_content_is_refused(shape_text):
    empty_top = re.sub(r"(<Data>(?:\s*<Layer>.*?</Layer>){2})\s*<Layer>[^\n]*</Layer>",
                       r"\1<Layer><![CDATA[" + "0" * 36 + "]]></Layer>", shape_text, count=1, flags=re.S)
    with pytest.raises(VxaError, match="<Data>: .*not face-connected"):
        parse_vxa(empty_top)
    big_phase = re.sub(r"(<Layer><!\[CDATA\[)[^,]*,(?=[^\n]*\]\]></Layer>\s*</PhaseOffset>)", r"\g<1>3.5,",
                       shape_text)  # the first voxel of the full top layer
    with pytest.raises(VxaError, match="phase must lie in"):
        parse_vxa(big_phase)


def test_physics_that_voxelyze_cannot_express_is_refused(shape_robot):
    act = SHAPE_RECOVERY.actuation
    with pytest.raises(VxaError, match="InitCmTime / 2"):
        vxa_text(shape_robot, replace(SHAPE_RECOVERY, actuation=replace(act, growth_time=0.1)))
    with pytest.raises(VxaError, match="caps voxel scales"):
        vxa_text(shape_robot, replace(SHAPE_RECOVERY, actuation=replace(act, max_scale=2.5)))
    with pytest.raises(VxaError, match="below MinTempFact"):
        vxa_text(shape_robot, replace(SHAPE_RECOVERY, actuation=replace(act, min_scale=0.5)))


def test_the_old_import_path_gives_the_same_format():
    from mjshift.export import vxa
    from mjshift.records import vxa as old

    assert all(getattr(old, name) is getattr(vxa, name) for name in old.__all__)

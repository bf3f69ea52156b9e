"""The exported MuJoCo scenes: models/ (one folder per body) and a champion's scene with drive.py and drive.json."""

from dataclasses import replace
import filecmp
import importlib.util
from pathlib import Path

import mujoco
import numpy as np
import pytest

from mjshift.cli import main, parser
from mjshift.export import drive_program
from mjshift.export.driven import program_source
from mjshift.structure.springs import AXIAL, springs
from mjshift.mjcf import add_voxel_drives, build_spec, drive_amplitudes
from mjshift.physics import PRETRAIN, SHAPE_RECOVERY
from mjshift.records.champion import champion_from_robot, save_champion
from mjshift.robot import Robot
from mjshift.simulate.mujoco import evaluate
from mjshift.structure import DAMAGES, QUADRUPED, damage
from mjshift.units import CM

REPO = Path(__file__).resolve().parents[1]
BODIES = ["quadruped", *DAMAGES]
STRUCTURES = {"quadruped": QUADRUPED, **DAMAGES}


def x_wave(structure):
    return structure.coords[:, 0] / 6.0


def test_export_mjcf_regenerates_the_committed_models(tmp_path, capsys):
    assert main(["export-mjcf", "--out", str(tmp_path)]) == 0
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*.xml"))
    assert written == sorted(Path(body) / name for body in BODIES for name in (f"{body}.xml", "scene.xml"))
    committed = REPO / "models"
    assert sorted(p.relative_to(committed) for p in committed.rglob("*.xml")) == written, (
        "models/ holds other .xml files than a fresh export: run `mjshift export-mjcf --out models/`")
    for rel in written:
        assert filecmp.cmp(tmp_path / rel, committed / rel, shallow=False), (
            f"models/{rel} is stale: run `mjshift export-mjcf --out models/`")
    assert str(Path("quadruped") / "scene.xml") in capsys.readouterr().out


def axial_lengths(model, data, structure):
    n = int((springs(structure).kind == AXIAL).sum())  # springs come first, axial ones first among them
    return data.ten_length[:n].copy()


@pytest.mark.parametrize("body", BODIES)
def test_every_scene_loads_and_its_actuators_pulse_the_voxels(body):
    structure = STRUCTURES[body]
    model = mujoco.MjModel.from_xml_path(str(REPO / "models" / body / "scene.xml"))
    assert model.nu == structure.n_voxels == model.nbody - 1
    np.testing.assert_array_equal(model.actuator_ctrlrange, [[-1.0, 1.0]] * model.nu)
    lengths = {}
    for control in (-1.0, 0.0, 1.0):  # every voxel held shrunk, at rest, grown
        data = mujoco.MjData(model)
        data.ctrl[:] = control
        mujoco.mj_step(model, data, nstep=400)
        lengths[control] = axial_lengths(model, data, structure)
    amplitude = PRETRAIN.actuation.amplitude
    for control in (-1.0, 1.0):  # the face springs settle one drive amplitude longer or shorter
        change = (lengths[control] - lengths[0.0]).mean() / (control * amplitude)
        assert change == pytest.approx(1.0, abs=0.05), (body, control)
    # the paper's drive, an x-wave: voxel sizes and positions move against the undriven body
    driven, still = mujoco.MjData(model), mujoco.MjData(model)
    phase = x_wave(structure)
    for _ in range(300):
        driven.ctrl[:] = np.sin(2 * np.pi * (PRETRAIN.actuation.frequency * driven.time + phase))
        mujoco.mj_step(model, driven)
        mujoco.mj_step(model, still)
    assert np.isfinite(driven.qpos).all()
    assert np.abs(axial_lengths(model, driven, structure) - axial_lengths(model, still, structure)).max() > 0.3e-3
    assert np.abs(driven.xpos - still.xpos).max() > 0.1e-3


@pytest.mark.parametrize("axial", [1.0, 0.6])
def test_voxel_drives_give_exactly_the_forces_of_mjshifts_rest_lengths(axial):
    """Control c_i must pull the springs as mjshift's rewritten rest lengths g (s_i + s_j) / 2 do, s = b + c xi A,
    whatever the axial springs' stiffness."""
    structure = damage("half_body")
    rng = np.random.default_rng(5)
    robot = Robot(structure, rng.uniform(0.3, 1.8, structure.n_voxels) * CM)
    physics = replace(SHAPE_RECOVERY, mujoco=replace(SHAPE_RECOVERY.mujoco, axial_stiffness=axial))
    driven = build_spec(structure, physics, robot)
    add_voxel_drives(driven, structure, physics, robot)
    driven = driven.compile()
    plain = build_spec(structure, physics, robot).compile()
    lattice = springs(structure)
    control = rng.uniform(-1.0, 1.0, structure.n_voxels)
    qpos = rng.normal(0.0, 1e-3, plain.nq)
    scale = robot.rest_size + control * drive_amplitudes(structure, physics, robot)
    plain.tendon_lengthspring[:len(lattice)] = lattice.rest_lengths(scale)[:, None]
    forces = []
    for model, ctrl in ((plain, None), (driven, control)):
        data = mujoco.MjData(model)
        data.qpos[:] = qpos
        if ctrl is not None:
            data.ctrl[:] = ctrl
        mujoco.mj_forward(model, data)
        forces.append(data.qfrc_passive + data.qfrc_actuator)
    np.testing.assert_allclose(forces[1], forces[0], rtol=0, atol=1e-9 * np.abs(forces[0]).max())


@pytest.fixture(scope="module")
def champion_export(tmp_path_factory):
    """A shape-recovery champion of the legless body (random rest sizes, the x-wave), exported with drive.py."""
    root = tmp_path_factory.mktemp("champion")
    structure = damage("all_legs")
    rng = np.random.default_rng(0)
    robot = Robot(structure, rng.uniform(0.5, 1.6, structure.n_voxels) * CM, x_wave(structure))  # walks 1.66 cm
    physics = replace(SHAPE_RECOVERY, duration=1.4)
    metadata = dict(experiment="recovery", scenario="all_legs", option="shape", controller=0, generation=3,
                    physics="shape", seed=1, code_version="test", genome={})
    fitness = evaluate([robot], physics, nthread=1)[0].displacement
    path = save_champion(root / "champion.npz", champion_from_robot(robot, fitness, metadata, physics))
    return path, root / "out", robot, physics, fitness


def load_drive_script(path: Path):
    spec = importlib.util.spec_from_file_location("drive", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_champion_export_writes_a_scene_that_drive_py_walks_as_mjshift_does(champion_export, capsys):
    path, out, robot, physics, fitness = champion_export
    assert main(["export-mjcf", str(path), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert sorted(p.name for p in out.iterdir()) == ["all_legs.xml", "drive.json", "drive.py", "scene.xml"]
    assert f"python3 {out / 'drive.py'}" in printed and str(out / "drive.json") in printed
    assert (out / "drive.py").read_bytes() == program_source() == Path(drive_program.__file__).read_bytes()
    model = mujoco.MjModel.from_xml_path(str(out / "scene.xml"))
    np.testing.assert_allclose(model.geom_size[[model.geom(f"v{i}_sphere").id for i in range(robot.n_voxels)], 0],
                               0.5 * robot.rest_size, rtol=1e-5)  # the rest sizes
    drive = load_drive_script(out / "drive.py")  # headless: the viewer is only opened by main()
    driver = drive.Driver()
    assert driver.data.time == pytest.approx(physics.actuation.start_time)
    com_start = driver.data.xpos[1:].mean(axis=0).copy()
    nstep = round((physics.duration - physics.actuation.start_time) / driver.model.opt.timestep)
    driver.step(nstep - 1)  # mjshift's scales lag one step; the rest keyframe is its state at the drive start
    moved = np.linalg.norm(driver.data.xpos[1:].mean(axis=0) - com_start) / physics.voxel_size
    assert moved == pytest.approx(fitness, rel=0.01)


def test_the_packaged_drive_program_drives_an_export_as_the_copy_beside_it_does(champion_export, capsys):
    """mjshift.export.drive_program, imported from the package and pointed at the exported files, steps the scene
    exactly as the exported drive.py does, and its values are the robot's."""
    path, out, robot, physics, fitness = champion_export
    assert main(["export-mjcf", str(path), "--out", str(out)]) == 0
    capsys.readouterr()
    data = drive_program.read_data(out / "drive.json")
    np.testing.assert_array_equal(data.phase, robot.phase)  # every voxel of the legless body is driven
    np.testing.assert_array_equal(data.amplitude, drive_amplitudes(robot.structure, physics, robot))
    assert (data.key, data.frequency, data.bound) == ("rest", physics.actuation.frequency, None)
    packaged = drive_program.Driver(out / "scene.xml", data)
    copied = load_drive_script(out / "drive.py").Driver()
    for driver in (packaged, copied):
        driver.step(50)
    np.testing.assert_array_equal(packaged.data.qpos, copied.data.qpos)
    assert packaged.data.time == copied.data.time > physics.actuation.start_time


def test_the_drive_program_names_the_scene_that_scenes_are_written_to():
    from mjshift.export import driven, scene

    assert drive_program.SCENE_FILE == scene.SCENE_FILE == "scene.xml"
    assert drive_program.DATA_FILE == driven.DATA_FILE == "drive.json" and driven.PROGRAM_FILE == "drive.py"


def test_export_mjcf_refuses_a_bad_output_folder_in_one_line(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    for out in (blocker, blocker / "models"):
        assert main(["export-mjcf", "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("mjshift export-mjcf: --out") and err.count("\n") == 1
    assert main(["export-mjcf", str(tmp_path / "missing.npz"), "--out", str(tmp_path / "out")]) == 2
    assert "does not exist" in capsys.readouterr().err and not (tmp_path / "out").exists()


@pytest.mark.parametrize("command, shown", [("export-mjcf", "(default: pretrain)"), ("export", "(default: purple)")])
def test_help_shows_defaults(command, shown, capsys):
    with pytest.raises(SystemExit):
        parser().parse_args([command, "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert shown in text and "(default: None)" not in text


def test_scene_writers_still_import_from_mjcf():
    from mjshift import mjcf
    from mjshift.export import scene

    assert (mjcf.write_scene, mjcf.write_paper_models, mjcf.REST_KEY) == (scene.write_scene, scene.write_paper_models,
                                                                          scene.REST_KEY)
    with pytest.raises(AttributeError):
        mjcf.write_drive_script

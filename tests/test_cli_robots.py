"""The robot commands on files: simulate and render a champion or a .vxa design, render a whole campaign, and every
refusal (one line on stderr, status 2, no traceback, nothing simulated or written)."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from mjshift import render
from mjshift.cli import main, parser
from mjshift.export.vxa import write_vxa
from mjshift.physics import PRETRAIN
from mjshift.records.champion import champion_from_robot, save_champion
from mjshift.records.layout import RunKey
from mjshift.robot import Robot
from mjshift.simulate import mujoco
from mjshift.structure import Structure, damage

SHORT = replace(PRETRAIN, duration=0.6)
TINY = ["--width", "32", "--height", "32", "--fps", "10"]
METADATA = dict(experiment="recovery", scenario="three_quarter_body", option="shape", controller=0, generation=3,
                physics="pretrain", seed=0, code_version="test", genome={})


def walker(shift: float = 0.0) -> Robot:
    body = damage("three_quarter_body")
    return Robot(body, phase=body.coords[:, 0] / 6 - shift)


def write_champion(path, robot, key=RunKey.recovery("three_quarter_body", "shape", 0), fitness=None,
                   physics=SHORT):
    """A champion file of robot; its recorded fitness is its own displacement unless given."""
    if fitness is None:
        fitness = mujoco.evaluate([robot], physics, nthread=1)[0].displacement
    metadata = {**METADATA, "experiment": key.experiment, "scenario": key.scenario, "option": key.option,
                "controller": key.controller}
    path.parent.mkdir(parents=True, exist_ok=True)
    return save_champion(path, champion_from_robot(robot, fitness, metadata, physics=physics))


@pytest.fixture
def champion(tmp_path):
    return write_champion(tmp_path / "champion.npz", walker())


@pytest.fixture
def campaign(tmp_path):
    """Three champions: two shape recoveries of one scenario (fitness 1 and 2 cm) and a control recovery."""
    directory = tmp_path / "campaign"
    for c, (option, fitness) in enumerate([("shape", 1.0), ("shape", 2.0), ("control", 0.5)]):
        key = RunKey.recovery("three_quarter_body", option, c)
        write_champion(key.champion_path(directory), walker(0.3 * c), key, fitness)
    (directory / RunKey.recovery("three_quarter_body", "shape", 7).path).mkdir(parents=True)  # unfinished run
    return directory


@pytest.fixture
def gl():
    try:
        render.choose_backend()
    except render.RenderError as error:
        pytest.skip(str(error))


@pytest.fixture
def nothing_simulated(monkeypatch):
    """Fails the test if any robot is simulated."""
    def refuse(*args, **kwargs):
        raise AssertionError("simulated although the command should have been refused")

    monkeypatch.setattr(mujoco, "simulate", refuse)
    monkeypatch.setattr(render, "simulate", refuse)


# -- simulate ---------------------------------------------------------------------------------------------------

def test_simulate_a_champion_prints_its_recorded_fitness_and_the_same_displacement(champion, capsys):
    assert main(["simulate", str(champion)]) == 0
    out = capsys.readouterr().out
    recorded = mujoco.evaluate([walker()], SHORT, nthread=1)[0].displacement
    assert out.startswith("champion.npz (recovery/three_quarter_body/shape/controller_0), 35 voxels:")
    assert f"recorded fitness {recorded:.3f} cm, re-simulated displacement {recorded:.3f} cm" in out


def test_a_confirmed_champion_says_its_fitness_is_the_confirmed_one(tmp_path, capsys):
    """A transfer-aware run's fitness is the reference-confirmed value, which may be below MuJoCo's displacement."""
    metadata = {**METADATA, "transfer_aware": 2, "transfer_penalty": 1.0}
    path = save_champion(tmp_path / "confirmed.npz", champion_from_robot(walker(), 0.5, metadata, physics=SHORT))
    assert main(["simulate", str(path)]) == 0
    out = capsys.readouterr().out
    assert "recorded confirmed fitness 0.500 cm, re-simulated displacement" in out
    assert "the reference's displacement r, less the penalty times MuJoCo's overshoot" in out


def test_simulate_a_vxa_design_uses_its_physics(tmp_path, capsys):
    design = write_vxa(walker(), SHORT, tmp_path / "walker.vxa")
    assert main(["simulate", str(design)]) == 0
    out = capsys.readouterr().out
    expected = mujoco.evaluate([walker()], SHORT, nthread=1)[0].displacement
    assert out.startswith("walker.vxa, 35 voxels: displacement") and f"{expected:.3f} cm" in out
    assert "recorded" not in out


def test_simulate_an_old_champion_notes_its_preset_physics(tmp_path, capsys):
    old = write_champion(tmp_path / "champion.npz", walker(), fitness=1.0, physics=None)
    assert main(["simulate", str(old)]) == 0
    assert "predates champions that record their physics" in capsys.readouterr().out


def test_a_single_voxel_robot_simulates(tmp_path, capsys):
    cell = np.zeros((6, 6, 5), bool)
    cell[2, 3, 0] = True
    design = write_vxa(Robot(Structure(cell, "one"), phase=[0.25]), SHORT, tmp_path / "one.vxa")
    assert main(["simulate", str(design)]) == 0
    assert "one.vxa, 1 voxel: displacement" in capsys.readouterr().out


@pytest.mark.parametrize("option", [["--structure", "half_leg"], ["--phase", "zeros"], ["--rest-size", "1"],
                                    ["--physics", "shape"], ["--seed", "3"]])
@pytest.mark.parametrize("command", ["simulate", "render"])
def test_pattern_options_beside_a_design_are_refused(command, option, champion, capsys, nothing_simulated, refused):
    out = ["--out", str(champion.parent / "v.gif")] if command == "render" else []
    line = refused([command, str(champion), *option, *out], capsys)
    assert line.startswith(f"mjshift {command}: {option[0]} cannot be combined with the design")
    assert not (champion.parent / "v.gif").exists()


@pytest.mark.parametrize("name, message", [("missing.npz", "does not exist"), ("notes.txt", "is not a design"),
                                           ("folder", "is a folder")])
def test_a_design_that_is_not_one_is_refused(tmp_path, capsys, nothing_simulated, name, message, refused):
    (tmp_path / "notes.txt").write_text("hello")
    (tmp_path / "folder").mkdir()
    assert message in refused(["simulate", str(tmp_path / name)], capsys)


def test_rest_size_is_checked_in_cm(capsys, nothing_simulated, refused):
    assert refused(["simulate", "--rest-size", "5"], capsys).endswith(
        "argument --rest-size: must lie in [0.25, 2] cm, got 5 cm")
    assert "must be finite" in refused(["simulate", "--rest-size", "nan"], capsys)


# -- render one robot -------------------------------------------------------------------------------------------

def test_render_a_champion_names_the_file_in_the_caption(champion, tmp_path, capsys, monkeypatch, gl):
    captions = []
    original = render.render_run
    def spy(robot, physics, settings, caption=""):
        captions.append(caption)
        return original(robot, physics, settings, caption)

    monkeypatch.setattr(render, "render_run", spy)
    video = tmp_path / "v.gif"
    assert main(["render", str(champion), "--out", str(video), *TINY]) == 0
    assert video.stat().st_size > 100
    assert captions == ["champion.npz (recovery/three_quarter_body/shape/controller_0)"]
    out = capsys.readouterr().out
    assert out.startswith(captions[0]) and "recorded fitness" in out and "re-simulated displacement" in out


def test_render_a_vxa_design_with_stills(tmp_path, capsys, gl):
    design = write_vxa(walker(), SHORT, tmp_path / "walker.vxa")
    assert main(["render", str(design), "--stills", str(tmp_path / "stills"), *TINY]) == 0
    assert sorted(p.name for p in (tmp_path / "stills").iterdir()) == ["first.png", "last.png", "middle.png"]
    assert capsys.readouterr().out.startswith("walker.vxa: ")


def test_the_stills_are_written_when_the_video_cannot_be(champion, tmp_path, capsys, monkeypatch, gl, refused):
    def broken(frames, path, fps):
        raise render.RenderError(f"could not write {path}: disk full")

    monkeypatch.setattr(render, "write_video", broken)
    stills = tmp_path / "stills"
    line = refused(["render", str(champion), "--out", str(tmp_path / "v.gif"), "--stills", str(stills), *TINY],
                   capsys)
    assert "disk full" in line and f"the stills are in {stills}" in line
    assert len(list(stills.iterdir())) == 3


@pytest.mark.parametrize("arguments, message", [
    (["--out", "{tmp}/v.avi"], "unknown video format '.avi'"),
    (["--out", "{tmp}/v"], "unknown video format"),
    (["--out", "{tmp}/missing/v.gif"], "does not exist; create it first"),
    (["--out", "{tmp}/file.txt/v.gif"], "is not a folder"),
    (["--out", "{tmp}"], "is a folder"),
    (["--out", "/proc/v.gif"], "is not writable"),
    (["--stills", "{tmp}/missing/stills"], "does not exist"),
    (["--out", "{tmp}/v.gif", "--best"], "--best picks champions of a campaign"),
    ([], "nothing to write"),
    (["--fps", "-1", "--out", "{tmp}/v.gif"], "argument --fps: must lie in (0, 240]"),
    (["--fps", "0", "--out", "{tmp}/v.gif"], "argument --fps: must lie in (0, 240]"),
    (["--fps", "nan", "--out", "{tmp}/v.gif"], "argument --fps: must be finite"),
    (["--fps", "inf", "--out", "{tmp}/v.gif"], "argument --fps: must be finite"),
    (["--width", "15", "--out", "{tmp}/v.gif"], "argument --width: must lie in [16, 4096]"),
    (["--height", "8", "--out", "{tmp}/v.gif"], "argument --height: must lie in [16, 4096]"),
    (["--width", "wide", "--out", "{tmp}/v.gif"], "argument --width: must be an integer"),
])
def test_render_refuses_before_any_work(tmp_path, capsys, nothing_simulated, arguments, message, refused):
    if "/proc/" in " ".join(arguments) and not Path("/proc").is_dir():
        pytest.skip("no /proc here")
    (tmp_path / "file.txt").write_text("")
    before = sorted(tmp_path.rglob("*"))
    line = refused(["render", "--structure", "three_quarter_body",
                    *[a.format(tmp=tmp_path) for a in arguments]], capsys)
    assert message in line
    assert sorted(tmp_path.rglob("*")) == before


def test_mp4_without_ffmpeg_is_refused_before_any_work(tmp_path, capsys, monkeypatch, nothing_simulated, refused):
    monkeypatch.setattr(render, "ffmpeg_path", lambda: None)
    line = refused(["render", "--out", str(tmp_path / "v.mp4")], capsys)
    assert "writing MP4 needs ffmpeg" in line and "or ask for a .gif" in line


# -- render a campaign ------------------------------------------------------------------------------------------

def videos(folder) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.suffix in (".mp4", ".gif"))


def test_render_a_campaign_writes_a_video_per_champion_and_a_contact_sheet(campaign, tmp_path, capsys, gl):
    from PIL import Image

    out = tmp_path / "videos"
    assert main(["render", str(campaign), "--out", str(out), *TINY]) == 0
    suffix = ".mp4" if render.ffmpeg_path() else ".gif"
    assert videos(out) == [f"recovery-three_quarter_body-{run}{suffix}" for run in
                           ("control-controller_2", "shape-controller_0", "shape-controller_1")]
    sheet = Image.open(out / "contact_sheet.png")
    assert sheet.width >= 2 * 32 and sheet.height >= 2 * 32  # 2 x 2 grid of 32-pixel stills with labels
    stills = sorted(p.name for p in out.glob("recovery-*.png"))
    assert stills == [name.rsplit(".", 1)[0] + ".png" for name in videos(out)]  # one still per video
    assert Image.open(out / stills[0]).size == (32, 32)  # the last frame at --width x --height
    captured = capsys.readouterr()
    assert "recovery/three_quarter_body/shape/controller_1" in captured.out and "contact sheet" in captured.out
    assert "3/3" in captured.err  # the progress bar


def test_render_best_keeps_one_champion_per_scenario_and_option(campaign, tmp_path, capsys, gl):
    out = tmp_path / "best"
    assert main(["render", str(campaign), "--out", str(out), "--best", "--no-progress", *TINY]) == 0
    assert [name.rsplit(".", 1)[0] for name in videos(out)] == [
        "recovery-three_quarter_body-control-controller_2", "recovery-three_quarter_body-shape-controller_1"]
    assert (out / "contact_sheet.png").is_file()


def test_a_campaign_falls_back_to_gif_without_ffmpeg(campaign, tmp_path, capsys, monkeypatch, gl):
    monkeypatch.setattr(render, "ffmpeg_path", lambda: None)
    out = tmp_path / "gifs"
    assert main(["render", str(campaign), "--out", str(out), "--best", "--no-progress", *TINY]) == 0
    assert all(name.endswith(".gif") for name in videos(out)) and len(videos(out)) == 2
    assert "writing GIF videos" in capsys.readouterr().out


def test_a_campaign_whose_videos_fail_still_gets_its_contact_sheet(
        campaign, tmp_path, capsys, monkeypatch, gl, refused,
):
    def broken(frames, path, fps):
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(render, "write_video", broken)
    out = tmp_path / "videos"
    line = refused(["render", str(campaign), "--out", str(out), "--no-progress", *TINY], capsys)
    assert line.startswith("mjshift render: 3 of 3 videos could not be written") and "contact sheet" in line
    assert (out / "contact_sheet.png").is_file()


@pytest.mark.parametrize("arguments, message", [
    ([], "needs --out FOLDER"),
    (["--out", "{tmp}/v.mp4"], "--out is a folder"),
    (["--out", "{tmp}/missing/videos"], "does not exist; create it first"),
    (["--out", "{tmp}/file.txt"], "exists and is not a folder"),
    (["--out", "{tmp}/videos", "--stills", "{tmp}/stills"], "--stills is for one robot"),
    (["--out", "{tmp}/videos", "--phase", "zeros"], "--phase cannot be combined with the campaign directory"),
])
def test_render_a_campaign_refuses_before_any_work(campaign, tmp_path, capsys, nothing_simulated, arguments,
                                                   message, refused):
    (tmp_path / "file.txt").write_text("")
    before = sorted(tmp_path.rglob("*"))
    line = refused(["render", str(campaign), *[a.format(tmp=tmp_path) for a in arguments]], capsys)
    assert message in line
    assert sorted(tmp_path.rglob("*")) == before


def test_a_campaign_without_champions_is_refused(tmp_path, capsys, nothing_simulated, refused):
    (tmp_path / "empty" / "pretrain" / "run_0").mkdir(parents=True)
    (tmp_path / "empty" / "pretrain" / "run_0" / "log.csv").write_text("generation\n")
    line = refused(["render", str(tmp_path / "empty"), "--out", str(tmp_path / "videos")], capsys)
    assert "holds no champions" in line and not (tmp_path / "videos").exists()


# -- crosscheck and help ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("arguments, message", [(["--robots", "0"], "argument --robots: must be >= 1"),
                                                (["--robots", "-3"], "argument --robots: must be >= 1"),
                                                (["--nthread", "-1"], "argument --nthread: must be >= 0"),
                                                (["--csv", "{tmp}/missing/c.csv"], "does not exist")])
def test_crosscheck_refuses_before_any_work(
        tmp_path, capsys, monkeypatch, nothing_simulated, arguments, message, refused,
):
    from mjshift.simulate import beam

    monkeypatch.setattr(beam, "evaluate", lambda *a, **k: pytest.fail("simulated"))
    assert message in refused(["crosscheck", *[a.format(tmp=tmp_path) for a in arguments]], capsys)


def test_crosscheck_reports_progress_per_engine_and_the_numbers_do_not_change():
    from mjshift.crosscheck import crosscheck, random_controllers

    robots = random_controllers(damage("three_quarter_body"), 2, np.random.default_rng(0))
    calls = []
    with_bar = crosscheck(robots, SHORT, nthread=1, progress=lambda engine, n: calls.append((engine, n)))
    assert calls == [("beam", 0), ("beam", 2), ("mujoco", 0), ("mujoco", 2)]
    assert with_bar == crosscheck(robots, SHORT, nthread=1)


def test_crosscheck_shows_a_progress_bar(capsys, monkeypatch):
    import mjshift.cli.robots as cli

    monkeypatch.setitem(cli.PRESETS, "short", SHORT)
    assert main(["crosscheck", "--structure", "three_quarter_body", "--robots", "2", "--physics", "short"]) == 0
    err = capsys.readouterr().err
    assert "beam model" in err and "MuJoCo" in err and "4/4" in err


def test_crosscheck_on_mujoco_warp_compares_warp_with_the_beam_model(tmp_path, capsys, monkeypatch):
    """--engine warp (the gpu extra; Warp's CPU device here): Warp's column is MuJoCo C's to float32 precision
    (tests/simulate/test_warp.py's 1e-3), the beam model's is the same as beside MuJoCo C."""
    pytest.importorskip("mujoco_warp", reason="the gpu extra (mujoco-warp) is not installed")
    import csv

    import mjshift.cli.robots as cli
    from mjshift.crosscheck import crosscheck, random_controllers

    physics = replace(PRETRAIN, duration=0.45)
    monkeypatch.setitem(cli.PRESETS, "short", physics)
    path = tmp_path / "check.csv"
    assert main(["crosscheck", "--structure", "three_quarter_body", "--robots", "2", "--physics", "short",
                 "--engine", "warp", "--csv", str(path), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "MuJoCo Warp (cm)" in out and "median transfer (beam / MuJoCo Warp)" in out
    rows = list(csv.DictReader(path.open()))
    in_c = crosscheck(random_controllers(damage("three_quarter_body"), 2, np.random.default_rng(0)), physics,
                      nthread=1)
    assert [row["engine"] for row in rows] == ["warp", "warp"] and in_c.engine == "mujoco"
    for row, expected in zip(rows, in_c.rows):
        assert float(row["beam_cm"]) == pytest.approx(expected.beam.displacement, rel=1e-5)  # 6 digits written
        assert expected.mujoco.displacement > 0.01
        assert float(row["mujoco_cm"]) == pytest.approx(expected.mujoco.displacement, rel=1e-3)


def test_every_option_of_the_robot_commands_has_help_and_shows_its_default():
    commands = parser()._subparsers._group_actions[0].choices
    for name in ("simulate", "gaits", "render", "crosscheck"):
        command = commands[name]
        for action in command._actions:
            assert action.help, f"{name} {action.option_strings or action.dest} has no help"
        text = command.format_help()
        assert "(default: 0)" in text, name  # --nthread or --seed
    assert "(default: 480)" in commands["render"].format_help()
    assert "(default: None)" not in commands["render"].format_help()


def test_simulate_in_the_reference_engine(tmp_path, capsys):
    """--engine beam simulates the design in the beam model: its displacement, not MuJoCo's."""
    from mjshift.simulate import beam

    design = write_vxa(walker(), SHORT, tmp_path / "walker.vxa")
    assert main(["simulate", str(design), "--engine", "beam"]) == 0
    out = capsys.readouterr().out
    reference = beam.evaluate([walker()], SHORT)[0].displacement
    ours = mujoco.evaluate([walker()], SHORT, nthread=1)[0].displacement
    assert f"{reference:.3f} cm" in out and f"{reference:.3f}" != f"{ours:.3f}"


def test_simulate_on_mujoco_warp(tmp_path, capsys):
    """--engine warp (the gpu extra; Warp's CPU device here): the CPU engine's displacement to float32 precision."""
    pytest.importorskip("mujoco_warp", reason="the gpu extra (mujoco-warp) is not installed")
    design = write_vxa(walker(), SHORT, tmp_path / "walker.vxa")
    assert main(["simulate", str(design), "--engine", "warp"]) == 0
    out = capsys.readouterr().out
    shown = float(out.split("displacement")[1].split()[0])
    assert shown == pytest.approx(mujoco.evaluate([walker()], SHORT, nthread=1)[0].displacement, rel=1e-3, abs=2e-3)

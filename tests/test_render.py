"""Offscreen rendering on the CPU (EGL through Mesa, or OSMesa): a few frames, a GIF, an MP4, stills."""

from dataclasses import replace
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from mjshift.cli import main
from mjshift.physics import PRETRAIN
from mjshift.errors import ConfigurationError
from mjshift.render import (BACKENDS, LEGENDS, MIN_LEGEND_WIDTH, RenderSettings, choose_backend, color_scale,
                            contact_sheet, frame_status, render_frames, render_robot, voxel_colors, write_video)
from mjshift.robot import Robot
from mjshift.simulate.mujoco import simulate
from mjshift.structure import damage
from mjshift.units import CM

SHORT = replace(PRETRAIN, duration=0.5)
SMALL = RenderSettings(width=96, height=72)


@pytest.fixture(scope="module")
def frames():
    body = damage("three_quarter_body")
    robot = Robot(body, rest_size=np.full(body.n_voxels, 1.2 * CM), phase=body.coords[:, 0] / 6)
    (outcome,), trajectory = simulate([robot], SHORT, nthread=1, record_every=400)
    return robot, trajectory, render_frames(robot, trajectory, SHORT, SMALL, caption="test")


def test_a_backend_is_found():
    assert choose_backend() in BACKENDS or os.environ.get("MUJOCO_GL")


def test_frames_show_the_robot(frames):
    robot, trajectory, images = frames
    assert images.shape == (len(trajectory.time), 72, 96, 3) and images.dtype == np.uint8
    body = images[:, 20:, :, :].astype(float)  # below the caption bar
    assert body.std() > 10  # not a blank image
    assert not np.array_equal(images[0], images[-1])  # the robot grows and moves


def test_spheres_and_boxes_differ(frames):
    robot, trajectory, boxes = frames
    spheres = render_frames(robot, trajectory, SHORT, replace(SMALL, shape="sphere"))
    assert not np.array_equal(boxes[-1], spheres[-1])
    with pytest.raises(ValueError, match="shape"):
        render_frames(robot, trajectory, SHORT, replace(SMALL, shape="cone"))


def test_colors_by_phase_and_rest_size():
    body = damage("half_body")
    robot = Robot(body, rest_size=np.linspace(0.25, 2, body.n_voxels) * CM, phase=np.linspace(-1, 1, body.n_voxels))
    by_size = voxel_colors(robot, "rest_size")
    assert by_size[-1, 0] > by_size[0, 0] and by_size[-1, 2] < by_size[0, 2]  # red large, blue small
    np.testing.assert_allclose(voxel_colors(robot, "phase")[0], voxel_colors(robot, "phase")[-1])  # cyclic
    with pytest.raises(ValueError, match="color_by"):
        voxel_colors(robot, "age")


def test_gif_and_mp4(frames, tmp_path):
    images = frames[2]
    gif = write_video(images, tmp_path / "robot.gif", fps=10)
    assert gif.stat().st_size > 1000
    if shutil.which("ffmpeg"):
        mp4 = write_video(images, tmp_path / "robot.mp4", fps=10)
        assert mp4.stat().st_size > 1000


def test_cli_render_writes_video_and_stills(tmp_path, capsys):
    code = main(["render", "--structure", "three_quarter_body", "--out", str(tmp_path / "v.gif"),
                 "--stills", str(tmp_path / "stills"), "--width", "64", "--height", "48", "--fps", "5"])
    assert code == 0
    assert (tmp_path / "v.gif").exists()
    assert sorted(p.name for p in (tmp_path / "stills").iterdir()) == ["first.png", "last.png", "middle.png"]
    assert "displacement" in capsys.readouterr().out


def test_unknown_backend_gives_a_clear_error():
    code = "from mjshift.render import choose_backend\ntry:\n    choose_backend()\nexcept Exception as e:\n    print(e)"
    env = dict(os.environ, MUJOCO_GL="glx", DISPLAY="")  # a valid name that cannot work headless
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert "no offscreen OpenGL back-end works here" in out.stdout
    assert "libosmesa6" in out.stdout


def test_a_beam_model_trajectory_renders_too():
    from mjshift.simulate import beam

    body = damage("three_quarter_body")
    robot = Robot(body, phase=body.coords[:, 0] / 6)
    trajectory = beam.simulate([robot], SHORT, record_every=500)
    images = render_frames(robot, trajectory, SHORT, SMALL)
    assert images.shape[0] == len(trajectory.time) and images[:, 20:].std() > 10


@pytest.mark.parametrize("field, value", [("fps", 0), ("fps", -1.0), ("fps", float("nan")), ("fps", float("inf")),
                                          ("width", 15), ("height", 0), ("width", 32.5)])
def test_settings_refuse_frame_rates_and_sizes_that_cannot_render(field, value):
    with pytest.raises(ConfigurationError, match=field):
        replace(SMALL, **{field: value})


def test_the_stills_are_written_before_the_video(tmp_path):
    body = damage("three_quarter_body")
    with pytest.raises(Exception, match="unknown video format"):
        render_robot(Robot(body), SHORT, video=tmp_path / "v.avi", stills=tmp_path / "stills",
                     settings=RenderSettings(width=32, height=32, fps=10))
    assert len(list((tmp_path / "stills").iterdir())) == 3


def test_contact_sheet_puts_labelled_stills_in_a_grid(frames, tmp_path):
    from PIL import Image

    images = frames[2]
    path = contact_sheet([images[0], images[-1], images[-1]], ["a\n1 cm", "b\n2 cm", "c\n3 cm"], tmp_path / "s.png")
    sheet = np.asarray(Image.open(path))
    assert sheet.shape[0] > 2 * 72 and sheet.shape[1] >= 2 * 96  # 2 x 2 cells, each a still above two text lines
    with pytest.raises(ValueError, match="label"):
        contact_sheet([images[0]], [], tmp_path / "t.png")


# -- the caption and the colour key (issue 26 item 8) -------------------------------------------------------------

@pytest.fixture(scope="module")
def walk():
    """A 0.5 s run recorded every 77 steps: its frames include the start state's neighbours and the end state
    (1001 = 13 x 77), so the last frame's displacement is the fitness."""
    body = damage("three_quarter_body")
    robot = Robot(body, rest_size=np.full(body.n_voxels, 1.2 * CM), phase=body.coords[:, 0] / 6)
    (outcome,), trajectory = simulate([robot], SHORT, nthread=1, record_every=77)
    return robot, outcome, trajectory


def test_the_caption_shows_the_displacement_so_far_with_a_space_and_units(walk):
    robot, outcome, trajectory = walk
    statuses = [frame_status(t, positions, SHORT, outcome)
                for t, positions in zip(trajectory.time, trajectory.positions[0])]
    assert statuses[0] == "t = 0.00 s  drive starts at 0.40 s"
    assert trajectory.time[-1] == pytest.approx(0.5005) and statuses[-1] == (
        f"t = 0.50 s  displacement {outcome.displacement:.2f} cm")  # the end state: the fitness
    moving = [status for t, status in zip(trajectory.time, statuses) if t > SHORT.actuation.start_time]
    assert all("  displacement " in status and status.endswith(" cm") for status in moving)
    assert len(set(moving)) > 1  # so far, frame by frame, not the final value on every frame
    assert frame_status(0.3, trajectory.positions[0][-1], SHORT, None) == "t = 0.30 s"
    failed = type(outcome).failed("spring strain above 0.5")
    assert frame_status(0.45, trajectory.positions[0][-1], SHORT, failed) == "t = 0.45 s  diverged"


def _dark_columns(band: np.ndarray) -> np.ndarray:
    """Column indices of a caption band (rows, width, 3) where any pixel is dark (text)."""
    return np.flatnonzero((band.min(axis=2) < 128).any(axis=0))


def test_a_frame_has_its_caption_lines_and_a_colour_key(walk):
    robot, outcome, trajectory = walk
    settings = RenderSettings(width=320, height=240)
    images = {by: render_frames(robot, trajectory, SHORT, replace(settings, color_by=by), caption="a robot",
                                outcome=outcome) for by in LEGENDS}
    last = images["phase"][-1]
    # the caption bar: white, two lines of dark text, the second with a gap of two font sizes between its fields
    size = round(240 / 26)
    line = size + 4
    bar = last[:line * 2 + 2 * max(2, size // 4)]
    assert (bar.reshape(-1, 3) == 255).all(axis=1).mean() > 0.8
    pad = max(2, size // 4)
    first, second = last[pad:pad + line], last[pad + line:pad + 2 * line]
    assert len(_dark_columns(first)) > 0 and len(_dark_columns(second)) > len(_dark_columns(first))
    gaps = np.diff(_dark_columns(second))
    assert gaps.max() >= 2 * size  # "t = 0.50 s", then "displacement 0.xx cm" a clear gap after it
    # the key: the colour bar's end colours, exactly, in the bottom left quarter; another key for rest sizes
    for by, frames in images.items():
        title, low, high, _ = LEGENDS[by]
        corner = frames[-1][120:, :160].reshape(-1, 3)
        for value in (low, high):
            expected = (255 * color_scale(np.array([value]), by)[0, :3]).round().astype(np.uint8)
            assert (corner == expected).all(axis=1).sum() >= 6, (by, value)
    assert not np.array_equal(images["phase"][-1][200:], images["rest_size"][-1][200:])
    narrow = render_frames(robot, trajectory, SHORT, RenderSettings(width=MIN_LEGEND_WIDTH - 1, height=120),
                           caption="a robot", outcome=outcome)[-1]
    low_colour = (255 * color_scale(np.array([0.0]), "phase")[0, :3]).round().astype(np.uint8)
    assert (narrow[60:, :80].reshape(-1, 3) == low_colour).all(axis=1).sum() == 0  # no key on a narrow frame


def test_render_run_draws_each_frame_at_its_own_displacement(tmp_path):
    from mjshift.render import render_run

    body = damage("three_quarter_body")
    robot = Robot(body, phase=body.coords[:, 0] / 6)
    rendering = render_run(robot, SHORT, RenderSettings(width=240, height=120, fps=10), caption="x-wave")
    assert rendering.outcome.displacement > 0
    bars = rendering.frames[:, :24]
    assert not np.array_equal(bars[-1], bars[-2])  # the caption changes from frame to frame (time, displacement)

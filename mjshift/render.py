"""Offscreen video and still images of simulated robots.

The frames are the very trajectory the fitness is computed from: ``simulate()`` records every
``record_every``-th state of the same run that returns the Outcome, at the same timestep and schedule.

Back-end: MuJoCo's offscreen OpenGL. ``MUJOCO_GL`` is honoured if set; otherwise EGL is tried first (GPU hosts,
or Mesa's software EGL), then OSMesa (``apt-get install libosmesa6``). Each candidate is probed once in a child
process, so a broken driver cannot poison this one; if none works a RenderError says what to install.
"""

from __future__ import annotations

from dataclasses import dataclass
import functools
import importlib
import io
import math
import os
from pathlib import Path
import shutil
import subprocess
import sys
import tempfile

import mujoco
import numpy as np

from mjshift import mjcf
from mjshift.fitness import displacement, steps_after
from mjshift.physics import Physics
from mjshift.records.atomic import atomic_write, output_directory, writable_file
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE, Robot
from mjshift.simulate.mujoco import compiled, simulate
from mjshift.simulate.outcome import Outcome, Trajectory
from mjshift.errors import ConfigurationError, MjshiftError
from mjshift.units import CM

BACKENDS = ("egl", "osmesa")
"""Offscreen OpenGL back-ends, in the order they are tried."""

_PROBE = """
import mujoco
model = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size="1" type="sphere"/></worldbody></mujoco>')
renderer = mujoco.Renderer(model, 8, 8)
renderer.update_scene(mujoco.MjData(model))
renderer.render()
renderer.close()
"""


VISUAL_FILL = 0.94
"""Drawn voxels are this fraction of their size, leaving a thin gap that shows the lattice."""
MIN_IMAGE_SIZE = 16
"""Smallest image width and height, pixels."""
VIDEO_FORMATS = (".mp4", ".gif")
"""Video file suffixes write_video can write (MP4 needs ffmpeg)."""


class RenderError(MjshiftError, RuntimeError):
    """No offscreen OpenGL back-end works on this machine, or a video cannot be written."""


@functools.lru_cache(maxsize=1)
def choose_backend() -> str:
    """Finds a working offscreen back-end, sets PYOPENGL_PLATFORM to it and returns its name."""
    requested = os.environ.get("MUJOCO_GL", "").lower()
    candidates = (requested,) if requested else BACKENDS
    failures = []
    for name in candidates:
        env = dict(os.environ, MUJOCO_GL=name, PYOPENGL_PLATFORM=name)
        probe = subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True, text=True, timeout=120)
        if probe.returncode == 0:
            if "OpenGL" in sys.modules and os.environ.get("PYOPENGL_PLATFORM", name) != name:
                raise RenderError(f"PyOpenGL was already loaded for another platform; set MUJOCO_GL={name} "
                                  f"and PYOPENGL_PLATFORM={name} before starting Python")
            os.environ["PYOPENGL_PLATFORM"] = name
            return name
        failures.append(f"{name}: {(probe.stderr.strip().splitlines() or ['failed'])[-1]}")
    raise RenderError(
        "no offscreen OpenGL back-end works here (" + "; ".join(failures) + "). On a GPU host install the "
        "driver's EGL (libegl1); on a CPU-only machine `apt-get install libegl-mesa0` or `libosmesa6`, "
        "or set MUJOCO_GL to a back-end that works.")


@dataclass(frozen=True)
class RenderSettings:
    """How frames look."""

    width: int = 480  # pixels
    height: int = 360  # pixels
    fps: float = 30.0  # frames per simulated second (the video plays in real time)
    shape: str = "box"  # voxels drawn as "box" or "sphere", scaled by their instantaneous size
    color_by: str = "phase"  # "phase" (cyclic hue) or "rest_size" (blue small, red large)
    distance: float = 0.28  # camera distance from the centre of mass, m
    elevation: float = -25.0  # degrees
    azimuth: float = 135.0  # degrees

    def __post_init__(self):
        for name in ("width", "height"):
            value = getattr(self, name)
            if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < MIN_IMAGE_SIZE:
                raise ConfigurationError(f"{name} must be an integer >= {MIN_IMAGE_SIZE} pixels, got {value!r}")
        if not (isinstance(self.fps, (int, float)) and math.isfinite(self.fps) and self.fps > 0):
            raise ConfigurationError(f"fps must be a finite number > 0 frames per simulated second, got {self.fps!r}")


def color_scale(values: np.ndarray, color_by: str) -> np.ndarray:
    """(n, 4) RGBA of n values: phase offsets, cycles (a cyclic hue: 0 and 1 cycle are the same colour), or rest
    sizes, m (blue at MIN_REST_SIZE to red at MAX_REST_SIZE)."""
    values = np.asarray(values, dtype=float)
    if color_by == "phase":
        hue = np.mod(values, 1.0)
        rgb = 0.5 + 0.5 * np.cos(2 * np.pi * (hue[:, None] - np.array([0.0, 1 / 3, 2 / 3])))
    elif color_by == "rest_size":
        t = (values - MIN_REST_SIZE) / (MAX_REST_SIZE - MIN_REST_SIZE)
        rgb = np.stack([t, 0.35 * np.ones_like(t), 1.0 - t], axis=1)
    else:
        raise ValueError(f"color_by must be 'phase' or 'rest_size', got {color_by!r}")
    return np.concatenate([0.15 + 0.8 * rgb, np.ones((len(rgb), 1))], axis=1)


def voxel_colors(robot: Robot, color_by: str) -> np.ndarray:
    """(n_voxels, 4) RGBA: hue from the phase offset (cyclic), or blue-to-red from the rest size (color_scale)."""
    if color_by not in LEGENDS:
        raise ValueError(f"color_by must be 'phase' or 'rest_size', got {color_by!r}")
    return color_scale(robot.phase if color_by == "phase" else robot.rest_size, color_by)


LEGENDS = {
    "phase": ("colour: phase offset", 0.0, 1.0, ((0.0, "0"), (0.5, "0.5"), (1.0, "1 cycle"))),
    "rest_size": ("colour: rest size", MIN_REST_SIZE, MAX_REST_SIZE,
                  ((MIN_REST_SIZE, f"{MIN_REST_SIZE / CM:g}"), (CM, "1"), (MAX_REST_SIZE, f"{MAX_REST_SIZE / CM:g} cm"))),
}
"""The colour key drawn on each frame, per RenderSettings.color_by: (title, lowest value, highest value, ticks as
(value, label)); phases in cycles, rest sizes in m."""
MIN_LEGEND_WIDTH = 200
"""Frames narrower than this (pixels) get one caption line (time and displacement) and no colour key."""


def frame_status(t: float, positions: np.ndarray, physics: Physics, outcome: Outcome | None) -> str:
    """What a frame's caption says of the run at time t: the displacement so far, as the fitness measures it.

    Args:
      t: the frame's time, s (a whole number of timesteps).
      positions: (n_voxels, 3) voxel centres at t, m.
      physics: the run's physics (timestep, drive start, voxel size).
      outcome: the run's Outcome (its com_start is the fitness's start state); None: the time only.

    Returns:
      "t = 2.35 s" followed, two spaces apart, by "displacement 3.21 cm" (|CM(t) - CM(start state)| / L) from
      the start state on, "drive starts at 0.40 s" before it, or "diverged" for a run that diverged.
    """
    text = f"t = {t:.2f} s"
    if outcome is None:
        return text
    if outcome.diverged:
        return f"{text}  diverged"
    dt = physics.mujoco.timestep
    start_step = steps_after(physics.actuation.start_time, dt)
    if round(t / dt) < start_step:
        return f"{text}  drive starts at {physics.actuation.start_time:.2f} s"
    so_far = displacement(np.asarray(outcome.com_start), np.asarray(positions).mean(axis=0), physics.voxel_size)
    return f"{text}  displacement {so_far:.2f} cm"


def render_frames(robot: Robot, trajectory: Trajectory, physics: Physics, settings: RenderSettings = RenderSettings(),
                  caption: str = "", outcome: Outcome | None = None) -> np.ndarray:
    """Draws each frame of a recorded trajectory of one robot, with a caption and a colour key.

    The caption bar on top holds ``caption`` (its own line) and the frame's time and, given the run's outcome,
    its displacement so far (frame_status); the key at the bottom left names what the colours mean (LEGENDS).
    Frames narrower than MIN_LEGEND_WIDTH get the time and displacement line only.

    Args:
      robot: the robot (for colours).
      trajectory: a one-robot Trajectory, positions (1, nframe, n_voxels, 3), from either engine.
      physics: the physics it was simulated with (selects the model).
      settings: image size, voxel shape, colours and camera.
      caption: text drawn on every frame, e.g. the robot's name.
      outcome: the Outcome of the run the trajectory was recorded from (its start state): each frame from the
        drive's start on shows the displacement so far; None: the time only.

    Returns:
      (nframe, height, width, 3) uint8 images.
    """
    if settings.shape not in ("box", "sphere"):
        raise ValueError(f"shape must be 'box' or 'sphere', got {settings.shape!r}")
    choose_backend()
    model = _copy(compiled(robot.structure, physics)[0])
    voxel_geoms = np.arange(model.ngeom)[mjcf.voxel_geoms(physics)[0]]
    model.geom_type[voxel_geoms] = mujoco.mjtGeom.mjGEOM_BOX if settings.shape == "box" else mujoco.mjtGeom.mjGEOM_SPHERE
    model.geom_rgba[voxel_geoms] = voxel_colors(robot, settings.color_by)
    model.vis.headlight.ambient[:] = 0.45
    model.vis.headlight.diffuse[:] = 0.55
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, settings.width)
    model.vis.global_.offheight = max(model.vis.global_.offheight, settings.height)
    data = mujoco.MjData(model)
    camera = mujoco.MjvCamera()
    camera.distance, camera.elevation, camera.azimuth = settings.distance, settings.elevation, settings.azimuth
    origin = model.body_pos[1:]
    frames = []
    with _Offscreen(model, settings.width, settings.height) as screen:
        for t, positions, scales in zip(trajectory.time, trajectory.positions[0], trajectory.scales[0]):
            data.qpos[:] = (positions - origin).ravel()
            model.geom_size[voxel_geoms, :] = VISUAL_FILL * 0.5 * scales[:, None]
            mujoco.mj_kinematics(model, data)
            camera.lookat[:] = positions.mean(axis=0)
            image = screen.render(data, camera)
            frames.append(_annotate(image, caption, frame_status(t, positions, physics, outcome), settings.color_by))
    return np.stack(frames)


class _Offscreen:
    """An offscreen OpenGL context of the chosen back-end, with MuJoCo's scene and render context."""

    def __init__(self, model: mujoco.MjModel, width: int, height: int):
        name = choose_backend()
        self._gl = importlib.import_module(f"mujoco.{name}").GLContext(width, height)
        self._gl.make_current()
        self._model = model
        self._scene = mujoco.MjvScene(model, maxgeom=10_000)
        self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self._viewport = mujoco.MjrRect(0, 0, width, height)
        self._option = mujoco.MjvOption()
        self._option.sitegroup[:] = 0  # voxel centre sites
        self._option.flags[mujoco.mjtVisFlag.mjVIS_TENDON] = 0  # the springs
        self._pixels = np.zeros((height, width, 3), dtype=np.uint8)

    def render(self, data: mujoco.MjData, camera: mujoco.MjvCamera) -> np.ndarray:
        """(height, width, 3) uint8 image of data seen by camera."""
        mujoco.mjv_updateScene(self._model, data, self._option, None, camera, mujoco.mjtCatBit.mjCAT_ALL,
                               self._scene)
        mujoco.mjr_render(self._viewport, self._scene, self._context)
        mujoco.mjr_readPixels(self._pixels, None, self._viewport, self._context)
        return np.flipud(self._pixels).copy()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._context.free()
        self._gl.free()


def _copy(model: mujoco.MjModel) -> mujoco.MjModel:
    import copy

    return copy.deepcopy(model)


@functools.lru_cache(maxsize=8)
def _font(size: int):
    """Pillow's default font at size pixels (its scalable font where FreeType is present, else its bitmap font)."""
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except (TypeError, ValueError, ImportError, OSError):  # an old Pillow, or no FreeType: the fixed bitmap font
        return ImageFont.load_default()


def _draw_fields(draw, xy: tuple[int, int], text: str, font, gap: int) -> None:
    """Draws text's fields (separated by two spaces) one after another, gap pixels apart: the space between them
    does not depend on the font's width of a space."""
    x, y = xy
    for field in text.split("  "):
        draw.text((x, y), field, fill=(0, 0, 0), font=font)
        x += int(math.ceil(draw.textlength(field, font=font))) + gap


def _annotate(image: np.ndarray, caption: str, status: str, color_by: str) -> np.ndarray:
    """The frame with a white caption bar on top (caption, then status) and the colour key at the bottom left."""
    from PIL import Image, ImageDraw

    picture = Image.fromarray(image)
    draw = ImageDraw.Draw(picture)
    width, height = picture.size
    roomy = width >= MIN_LEGEND_WIDTH
    size = max(8, min(16, round(height / 26)))
    font, line, pad = _font(size), size + 4, max(2, size // 4)
    if not roomy:  # one short line: "t = 0.80 s  1.17 cm"
        status = status.replace("displacement ", "").replace("drive starts at ", "drive at ")
    lines = [caption, status] if caption and roomy else [status]
    draw.rectangle([0, 0, width, pad * 2 + line * len(lines)], fill=(255, 255, 255))
    for i, text in enumerate(lines):
        _draw_fields(draw, (pad * 2, pad + i * line), text, font, gap=2 * size if roomy else size)
    if roomy:
        _draw_legend(picture, draw, color_by, font, size, pad)
    return np.asarray(picture)


def _draw_legend(picture, draw, color_by: str, font, size: int, pad: int) -> None:
    """The colour key in the bottom left corner: its title, a colour bar over the values, and the tick labels."""
    from PIL import Image

    title, low, high, ticks = LEGENDS[color_by]
    width, height = picture.size
    bar_width, bar_height = max(60, width // 4), max(6, size * 2 // 3)

    def centred(label: str) -> float:  # a label's number is centred on its tick; a unit after it runs on
        return draw.textlength(label.split(" ")[0], font=font) / 2

    before = math.ceil(centred(ticks[0][1]))  # the first label's overhang left of the bar
    after = math.ceil(draw.textlength(ticks[-1][1], font=font) - centred(ticks[-1][1]))  # the last one's, right
    box_width = max(before + bar_width + after, math.ceil(draw.textlength(title, font=font))) + 4 * pad
    box_height = 3 * pad + 2 * (size + 4) + bar_height
    left, top = pad, height - pad - box_height
    draw.rectangle([left, top, left + box_width, top + box_height], fill=(255, 255, 255))
    draw.text((left + 2 * pad, top + pad), title, fill=(0, 0, 0), font=font)
    x0, y0 = left + 2 * pad + before, top + pad + size + 5
    rgba = color_scale(np.linspace(low, high, bar_width), color_by)
    strip = np.repeat((255 * rgba[None, :, :3]).round().astype(np.uint8), bar_height, axis=0)
    picture.paste(Image.fromarray(strip), (x0, y0))
    for value, label in ticks:
        x = x0 + round((value - low) / (high - low) * (bar_width - 1))
        draw.line([x, y0 + bar_height, x, y0 + bar_height + 2], fill=(0, 0, 0))
        draw.text((x - centred(label), y0 + bar_height + 2), label, fill=(0, 0, 0), font=font)


def ffmpeg_path() -> str | None:
    """The ffmpeg program mediapy will run to write MP4 (its configured name, looked up on PATH), or None."""
    import mediapy

    name = getattr(getattr(mediapy, "_config", None), "ffmpeg_name_or_path", "ffmpeg")
    return shutil.which(name)


def check_video_path(path: str | Path) -> Path:
    """Checks, before any work, that a video can be written at path: a known suffix, an existing writable
    folder, not a folder itself, and ffmpeg for MP4.

    Raises:
      RenderError: one line naming the path and what to do.
    """
    path = Path(path)
    if path.is_dir():
        raise RenderError(f"{path} is a folder; give a video file name ending in .mp4 or .gif")
    if path.suffix.lower() not in VIDEO_FORMATS:
        raise RenderError(f"unknown video format {path.suffix or '(no suffix)'!r} of {path}: use .mp4 or .gif")
    check_writable_folder(path.parent, f"the folder of {path}")
    if path.suffix.lower() == ".mp4" and ffmpeg_path() is None:
        raise RenderError("writing MP4 needs ffmpeg (`apt-get install ffmpeg`); or ask for a .gif")
    return path


def check_output_folder(path: str | Path) -> Path:
    """Checks, before any work, that path is a writable folder or can be made one (its parent exists and is
    writable); creates nothing.

    Raises:
      RenderError: one line naming the path and what to do.
    """
    path = Path(path)
    if path.exists():
        if not path.is_dir():
            raise RenderError(f"{path} exists and is not a folder")
        check_writable_folder(path, str(path))
    else:
        check_writable_folder(path.parent, f"the parent folder of {path}")
    return path


def check_writable_folder(folder: str | Path, what: str) -> None:
    """Raises RenderError unless folder is an existing folder in which a file can be created (tried: a temporary
    file, removed at once; permission bits alone do not tell, e.g. for root or a read-only file system)."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise RenderError(f"{what} ({folder}) is not a folder")
    if not folder.is_dir():
        raise RenderError(f"{what} ({folder}) does not exist; create it first")
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:
        raise RenderError(f"{what} ({folder}) is not writable ({error.strerror})") from None


def write_video(frames: np.ndarray, path: str | Path, fps: float) -> Path:
    """Writes frames as MP4 (needs ffmpeg) or GIF, by the file's suffix.

    Raises:
      RenderError: for another suffix, a missing ffmpeg, or ffmpeg failing to write the file.
    """
    path = Path(path)
    output_directory(path.parent)
    writable_file(path)
    if path.suffix.lower() == ".gif":
        from PIL import Image

        images = [Image.fromarray(f) for f in frames]
        buffer = io.BytesIO()
        images[0].save(buffer, format="GIF", save_all=True, append_images=images[1:], duration=int(1000 / fps),
                       loop=0)
        atomic_write(path, buffer.getvalue())
    elif path.suffix.lower() == ".mp4":
        if ffmpeg_path() is None:
            raise RenderError("writing MP4 needs ffmpeg (`apt-get install ffmpeg`); or ask for a .gif")
        import mediapy

        try:
            mediapy.write_video(path, frames, fps=fps)
        except (RuntimeError, ValueError) as error:  # ffmpeg failed or refused the frames
            raise RenderError(f"could not write {path}: {' '.join(str(error).split())}") from error
    else:
        raise RenderError(f"unknown video format {path.suffix!r}: use .mp4 or .gif")
    return path


def write_png(frame: np.ndarray, path: str | Path) -> Path:
    """Writes one (height, width, 3) uint8 frame as a PNG file (atomically) and returns its path."""
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(frame).save(buffer, format="PNG")
    return atomic_write(Path(path), buffer.getvalue())


def write_stills(frames: np.ndarray, folder: str | Path) -> list[Path]:
    """Writes the first, middle and last frames as first.png, middle.png and last.png in folder (created)."""
    folder = output_directory(Path(folder))
    return [write_png(frames[index], folder / f"{name}.png")
            for name, index in (("first", 0), ("middle", len(frames) // 2), ("last", len(frames) - 1))]


def contact_sheet(images: list[np.ndarray], labels: list[str], path: str | Path, columns: int | None = None) -> Path:
    """Writes one PNG with the images in a grid, each above its label (one or more lines).

    Args:
      images: (height, width, 3) uint8 images, all of one size.
      labels: one text per image, lines separated by newlines.
      path: the PNG file (its folder is created).
      columns: images per row (default: about the square root of their number).

    Raises:
      ValueError: for no images, a label count that differs, or images of different sizes.
    """
    from PIL import Image, ImageDraw

    if not images or len(images) != len(labels):
        raise ValueError(f"need one label per image and at least one image, got {len(images)} and {len(labels)}")
    height, width = images[0].shape[:2]
    if any(image.shape[:2] != (height, width) for image in images):
        raise ValueError("contact sheet images must all have one size")
    columns = columns or math.ceil(math.sqrt(len(images)))
    rows = math.ceil(len(images) / columns)
    measure = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    line_height = 12
    n_lines = max(len(label.split("\n")) for label in labels)
    text_width = max(measure.textlength(line) for label in labels for line in label.split("\n"))
    cell_width, cell_height = max(width, int(text_width) + 8), height + 6 + n_lines * line_height
    sheet = Image.new("RGB", (columns * cell_width, rows * cell_height), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for i, (image, label) in enumerate(zip(images, labels)):
        x, y = (i % columns) * cell_width, (i // columns) * cell_height
        sheet.paste(Image.fromarray(image), (x + (cell_width - width) // 2, y))
        for j, line in enumerate(label.split("\n")):
            draw.text((x + 4, y + height + 3 + j * line_height), line, fill=(0, 0, 0))
    path = Path(path)
    output_directory(path.parent)
    buffer = io.BytesIO()
    sheet.save(buffer, format="PNG")
    return atomic_write(path, buffer.getvalue())


@dataclass(frozen=True, eq=False)
class Rendering:
    """One simulated and rendered run.

    Attributes:
      outcome: the run's Outcome, from the same trajectory as the frames.
      frames: (nframe, height, width, 3) uint8 images.
      fps: the frame rate that plays them in real time (settings.fps rounded to whole timesteps per frame).
    """

    outcome: Outcome
    frames: np.ndarray
    fps: float


def render_run(robot: Robot, physics: Physics, settings: RenderSettings = RenderSettings(),
               caption: str = "") -> Rendering:
    """Simulates a robot in MuJoCo, recording about settings.fps states per simulated second, and draws them.

    Args:
      robot: the robot.
      physics: the physics to simulate it with (the fitness's own).
      settings: image size, frame rate, voxel shape, colours and camera.
      caption: e.g. "all_legs, shape recovery"; each frame adds its time and the displacement so far.

    Raises:
      RenderError: if no offscreen back-end works.
    """
    every = max(1, int(round(1.0 / (settings.fps * physics.mujoco.timestep))))
    (outcome,), trajectory = simulate([robot], physics, nthread=1, record_every=every)
    frames = render_frames(robot, trajectory, physics, settings, caption, outcome)
    return Rendering(outcome, frames, 1.0 / (every * physics.mujoco.timestep))


def render_robot(robot: Robot, physics: Physics, video: str | Path | None = None, stills: str | Path | None = None,
                 settings: RenderSettings = RenderSettings(), caption: str = "") -> tuple[Outcome, np.ndarray]:
    """Simulates a robot, renders it (render_run), and writes a video and/or still images.

    Args:
      robot: the robot.
      physics: the physics to simulate it with (the fitness's own).
      video: an .mp4 or .gif path, or None.
      stills: a folder for PNG images of the first, middle and last frames, or None; written before the
        video, so that they are there even if the video cannot be written.
      settings: image size, frame rate, voxel shape, colours and camera.
      caption: e.g. "all_legs, shape recovery"; each frame adds its time and the displacement so far.

    Returns:
      (outcome, frames): the run's Outcome, from the same trajectory as the frames; (nframe, h, w, 3) uint8.

    Raises:
      RenderError: if no offscreen back-end works, or the video cannot be written (the stills are written then).
    """
    rendering = render_run(robot, physics, settings, caption)
    if stills is not None:
        write_stills(rendering.frames, stills)
    if video is not None:
        write_video(rendering.frames, video, rendering.fps)
    return rendering.outcome, rendering.frames

"""Commands on single robots: simulate, gaits, render, crosscheck.

A robot is either a named pattern (--structure or --body and --damage, --phase, --rest-size, --physics,
--seed) or a design file: a campaign's champion.npz (with the physics its run recorded) or a .vxa file; ``render``
also takes a campaign directory and renders every champion in it. ``simulate --engine`` picks any engine of
mjshift.simulate.ENGINES, ``crosscheck --engine`` the MuJoCo engine (C or Warp) compared with the beam model.
Argument values are checked by argparse types; paths, formats and external programs are checked before any
simulation starts.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path
import sys
import threading
import time

import numpy as np

from mjshift.cli.options import (
    ENGINE_HELP,
    MUJOCO_ENGINE_HELP,
    DefaultsShown,
    UsageError,
    integer,
    nonnegative_int,
    number,
    positive_int,
    require,
    threads,
)
from mjshift.physics import PRESETS, Physics
from mjshift.records.atomic import output_directory
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE, Robot
from mjshift.simulate import ENGINES, LABELS, MUJOCO_ENGINES, evaluator
from mjshift.simulate import require as require_engine
from mjshift.structure import BODIES, DAMAGES, QUADRUPED, Structure, apply_damage, damage, load_body
from mjshift.units import CM

PHASE_PATTERNS = {
    "zeros": lambda structure, rng: np.zeros(structure.n_voxels),
    "x-wave": lambda structure, rng: structure.coords[:, 0] / structure.shape[0],
    "y-wave": lambda structure, rng: structure.coords[:, 1] / structure.shape[1],
    "random": lambda structure, rng: rng.uniform(-1, 1, structure.n_voxels),
}
"""Named controllers: (n_voxels,) phase offsets (cycles) of a Structure's voxels; x-wave is phi = x / nx, the
paper's x / 6 on the quadruped's grid."""
BODY_HELP = (f"the body: one of {', '.join(BODIES)}, or a .vxa / .vxc file (its structure), an .npz holding a "
             "boolean grid 'occupied' indexed [x, y, z] with z up, or a champion file")
DAMAGE_HELP = (f"cut the body: a paper damage ({', '.join(DAMAGES)}; cuts of the 6 x 6 x 5 grid), a box "
               "x0:x1,y0:y1,z0:z1 of cells to remove, or an .npz holding a boolean mask 'remove' of the body's grid")

DESIGN_SUFFIXES = (".npz", ".vxa")
"""A design file is a campaign's champion.npz or a .vxa file."""
MAX_FPS = 240.0
"""Largest --fps: the video plays in real time, and every frame is held in memory until it is written."""
MAX_IMAGE_SIZE = 4096
"""Largest --width / --height, pixels."""
CONTACT_SHEET = "contact_sheet.png"
"""The file name of a rendered campaign's contact sheet."""


# -- argparse types: a bad value exits with status 2 and argparse's usage line, before anything runs -----------

def rest_size_cm(text: str) -> float:
    """--rest-size: a voxel's rest size in cm, within Robot's [MIN_REST_SIZE, MAX_REST_SIZE] (which are in m)."""
    value, low, high = number(text), MIN_REST_SIZE / CM, MAX_REST_SIZE / CM
    if not low - 1e-12 <= value <= high + 1e-12:
        raise argparse.ArgumentTypeError(f"must lie in [{low:g}, {high:g}] cm, got {value:g} cm")
    return value


def frame_rate(text: str) -> float:
    """--fps: frames per simulated second, in (0, MAX_FPS]."""
    value = number(text)
    return require(value, 0 < value <= MAX_FPS, f"lie in (0, {MAX_FPS:g}] frames per second")


def image_size(text: str) -> int:
    """--width / --height: pixels, in [render.MIN_IMAGE_SIZE, MAX_IMAGE_SIZE]."""
    from mjshift.render import MIN_IMAGE_SIZE

    value = integer(text)
    return require(value, MIN_IMAGE_SIZE <= value <= MAX_IMAGE_SIZE,
                   f"lie in [{MIN_IMAGE_SIZE}, {MAX_IMAGE_SIZE}] pixels")


class _PatternOption(argparse.Action):
    """Stores an option of the named pattern and notes that it was given (a design file refuses them)."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        namespace.pattern_options = [*namespace.pattern_options, option_string]


# -- the robot to work on: a named pattern or a design file ---------------------------------------------------

@dataclass(frozen=True)
class _Chosen:
    """The robot a command works on, and how to name it.

    Attributes:
      robot, physics: what to simulate.
      name: the pattern's description, or the file's name (and a champion's run).
      caption: the text drawn on rendered frames.
      fitness: a champion's recorded fitness, cm; None for a pattern or a .vxa file.
      confirmed: whether that fitness was confirmed in the reference (Champion.confirmed).
    """

    robot: Robot
    physics: Physics
    name: str
    caption: str
    fitness: float | None = None
    confirmed: bool = False


def _structure(args) -> Structure:
    """The body of a named pattern: --structure, or --body (default the quadruped) cut by --damage.

    Raises:
      UsageError: for --structure beside --body or --damage.
      BodyError: for a body or damage that cannot be used (mjshift.structure).
    """
    if args.body is None and args.damage is None:
        return QUADRUPED if args.structure == "quadruped" else damage(args.structure)
    if args.structure != "quadruped" or "--structure" in getattr(args, "pattern_options", ()):
        raise UsageError("--structure names one of the paper's bodies; with --body or --damage leave it out "
                         "(--body quadruped --damage one_leg is --structure one_leg)")
    body = load_body(args.body or "quadruped")
    return body if args.damage is None else apply_damage(body, args.damage)


def _robot(args) -> Robot:
    structure = _structure(args)
    rng = np.random.default_rng(args.seed)
    return Robot(structure, rest_size=np.full(structure.n_voxels, args.rest_size * CM),
                 phase=PHASE_PATTERNS[args.phase](structure, rng))


def _run_name(metadata: dict) -> str | None:
    """A champion's run directory in its campaign, e.g. "recovery/one_leg/shape/controller_0", if its metadata
    names one."""
    from mjshift.records.layout import RunKey

    try:
        return str(RunKey(str(metadata["experiment"]), str(metadata["scenario"]), str(metadata["option"]),
                          int(metadata["controller"])).path)
    except (KeyError, TypeError, ValueError):
        return None


def _refuse_pattern_options(args, what: str) -> None:
    if args.pattern_options:
        given = ", ".join(dict.fromkeys(args.pattern_options))
        raise UsageError(f"{given} cannot be combined with {what}: the robot and its physics come from there")


def _load_file(path: Path, takes: str) -> _Chosen:
    """The robot in a champion.npz or .vxa file, with the physics it records (see export.command.load_design);
    ``takes`` says what the command accepts, for the refusal of anything else."""
    from mjshift.export.command import load_design
    from mjshift.records.champion import load_champion

    if path.suffix not in DESIGN_SUFFIXES:
        raise UsageError(f"{path} is not a design: give {takes}")
    if not path.is_file():
        raise UsageError(f"design file {path} does not exist")
    robot, physics = load_design(path, report=print)
    voxels = f"{robot.n_voxels} voxel{'s' if robot.n_voxels != 1 else ''}"
    if path.suffix == ".npz":
        champion = load_champion(path)
        run = _run_name(champion.metadata)
        name = f"{path.name} ({run})" if run else path.name
        return _Chosen(robot, physics, f"{name}, {voxels}", name, champion.fitness, champion.confirmed)
    return _Chosen(robot, physics, f"{path.name}, {voxels}", path.name)


def _chosen(args) -> _Chosen:
    """The robot of args: from args.design if given (refusing pattern options beside it), else the pattern."""
    if args.design is not None:
        path = Path(args.design)
        _refuse_pattern_options(args, f"the design {path}")
        takes = "a campaign's champion .npz or a .vxa file"
        if args.command == "render":
            takes += ", or a campaign directory"
        if path.is_dir():
            raise UsageError(f"{path} is a folder; {args.command} takes {takes}")
        return _load_file(path, takes)
    robot = _robot(args)
    structure = robot.structure
    return _Chosen(robot, PRESETS[args.physics],
                   f"{structure.name} ({structure.n_voxels} voxels), phases {args.phase}, rest size "
                   f"{args.rest_size} cm, physics {args.physics}", f"{structure.name}, phases {args.phase}")


CONFIRMED_NOTE = ("confirmed fitness: the reference's displacement r, less the penalty times MuJoCo's overshoot "
                  "m - r (mjshift.evolve.confirm), so it can be below MuJoCo's re-simulated displacement m")


def _recorded(chosen: _Chosen) -> str:
    if chosen.fitness is None:
        return ""
    kind = "confirmed fitness" if chosen.confirmed else "fitness"
    return f"recorded {kind} {chosen.fitness:.3f} cm, re-simulated "


# -- commands -------------------------------------------------------------------------------------------------

def cmd_simulate(args) -> int:
    chosen = _chosen(args)
    start = time.perf_counter()
    require_engine(args.engine)  # without the gpu extra: one line naming it
    (outcome,) = evaluator(args.engine)([chosen.robot], chosen.physics, nthread=args.nthread)
    wall = time.perf_counter() - start
    if outcome.diverged:
        print(f"{chosen.name}: {_recorded(chosen)}diverged ({outcome.reason})")
        return 1
    dx, dy, dz = np.subtract(outcome.com_end, outcome.com_start) / CM
    print(f"{chosen.name}: {_recorded(chosen)}displacement {outcome.displacement:.3f} cm "
          f"(dx {dx:+.3f}, dy {dy:+.3f}, dz {dz:+.3f}) in {wall:.1f} s")
    if chosen.confirmed:
        print(f"({CONFIRMED_NOTE})")
    return 0


def cmd_gaits(args) -> int:
    """The quadruped and the legless body with synchronous pulsing and the travelling wave (about 10 s)."""
    from mjshift.simulate.mujoco import evaluate

    physics = PRESETS["pretrain"]
    cases = [(QUADRUPED, "zeros"), (QUADRUPED, "x-wave"), (damage("all_legs"), "x-wave")]
    robots = [Robot(s, phase=PHASE_PATTERNS[p](s, None)) for s, p in cases]
    start = time.perf_counter()
    outcomes = evaluate(robots, physics, nthread=args.nthread)
    wall = time.perf_counter() - start
    print(f"{'body':>10} {'phases':>7} {'displacement (cm)':>18}")
    for (structure, pattern), outcome in zip(cases, outcomes):
        value = "diverged" if outcome.diverged else f"{outcome.displacement:.3f}"
        print(f"{structure.name:>10} {pattern:>7} {value:>18}")
    print(f"{len(robots)} robots x {physics.duration} s simulated in {wall:.1f} s")
    return 0


def _settings(args):
    from mjshift.render import RenderSettings

    return RenderSettings(width=args.width, height=args.height, fps=args.fps, shape=args.shape,
                          color_by=args.color_by)


def cmd_render(args) -> int:
    from mjshift import render

    settings = _settings(args)
    if args.design is not None and Path(args.design).is_dir():
        return _render_campaign(Path(args.design), settings, args)
    if args.best:
        raise UsageError("--best picks champions of a campaign: give a campaign directory")
    if args.out is None and args.stills is None:
        raise UsageError("nothing to write: give --out VIDEO (.mp4 or .gif) and/or --stills FOLDER")
    chosen = _chosen(args)
    if args.out is not None:
        render.check_video_path(args.out)
    if args.stills is not None:
        render.check_output_folder(args.stills)
    render.choose_backend()
    try:
        outcome, frames = render.render_robot(chosen.robot, chosen.physics, video=args.out, stills=args.stills,
                                              settings=settings, caption=chosen.caption)
    except (render.RenderError, OSError) as error:  # the video could not be written
        if args.stills is None:
            raise
        raise render.RenderError(f"{' '.join(str(error).split())}; the stills are in {args.stills}") from error
    result = "diverged" if outcome.diverged else f"displacement {outcome.displacement:.3f} cm"
    print(f"{chosen.caption}: {len(frames)} frames -> {args.out or '(no video)'}"
          f"{', stills in ' + args.stills if args.stills else ''}; {_recorded(chosen)}{result}")
    return 0


def _campaign_champions(directory: Path, best: bool) -> dict:
    """{RunKey: Champion} of the finished runs in a campaign directory, in path order; with best, only the
    champion of highest recorded fitness of each (scenario, option)."""
    from mjshift.records.champion import best_of_each_group, campaign_champions

    champions = campaign_champions(directory)
    if not champions:
        raise UsageError(f"{directory} holds no champions: no run of a campaign has finished there "
                         f"(`mjshift campaign {directory}` runs them)")
    return best_of_each_group(champions) if best else champions


def _render_campaign(directory: Path, settings, args) -> int:
    """Every champion (or, with --best, the best of each scenario and option): one video and one still (its last
    frame, PNG) each in args.out, and a contact sheet of their last frames."""
    from tqdm import tqdm

    from mjshift import render

    what = f"the campaign directory {directory}"
    _refuse_pattern_options(args, what)
    if args.stills is not None:
        raise UsageError(f"--stills is for one robot: with {what} the contact sheet in --out holds the stills")
    if args.out is None:
        raise UsageError(f"rendering {what} needs --out FOLDER for its videos and contact sheet")
    out = Path(args.out)
    if out.suffix.lower() in render.VIDEO_FORMATS:
        raise UsageError(f"with {what} --out is a folder for one video per champion, got the video name {out}")
    render.check_output_folder(out)
    champions = _campaign_champions(directory, args.best)
    suffix = ".mp4" if render.ffmpeg_path() is not None else ".gif"
    if suffix == ".gif":
        print("note: no ffmpeg here (`apt-get install ffmpeg` for MP4): writing GIF videos")
    old = sum(not champion.exact_physics for champion in champions.values())
    if old:
        print(f"note: {old} champion files predate champions that record their physics; using their physics "
              f"presets (their campaign may have used another duration)")
    render.choose_backend()
    output_directory(out)
    stills, labels, rows, failures = [], [], [], []
    bar = tqdm(champions.items(), desc="render", unit="champion", file=sys.stderr, disable=args.no_progress)
    for key, champion in bar:
        name = str(key.path)
        video = out / (name.replace("/", "-") + suffix)
        rendering = render.render_run(champion.robot(), champion.physics, settings, caption=name)
        written = video.name
        try:
            render.write_video(rendering.frames, video, rendering.fps)
        except (render.RenderError, OSError) as error:  # its still goes on the contact sheet all the same
            failures.append(f"{video.name}: {' '.join(str(error).split())}")
            written = "(not written)"
        outcome = rendering.outcome
        result = "diverged" if outcome.diverged else f"{outcome.displacement:.2f}"
        stills.append(rendering.frames[-1])
        render.write_png(rendering.frames[-1], video.with_suffix(".png"))
        kind = "confirmed" if champion.confirmed else "recorded"
        labels.append(f"{name}\n{result} cm ({kind} {champion.fitness:.2f} cm)")
        rows.append((name, champion.fitness, result, written))
    bar.close()
    sheet = render.contact_sheet(stills, labels, out / CONTACT_SHEET)
    width = max(len(row[0]) for row in rows)
    print(f"{'run':<{width}} {'recorded (cm)':>13} {'re-simulated (cm)':>17}  video")
    for name, fitness, result, video in rows:
        print(f"{name:<{width}} {fitness:13.2f} {result:>17}  {video}")
    if any(champion.confirmed for champion in champions.values()):
        print(f"recorded: the run's fitness; for transfer-aware runs the {CONFIRMED_NOTE}")
    if failures:
        raise render.RenderError(f"{len(failures)} of {len(rows)} videos could not be written ({failures[0]}); "
                                 f"the contact sheet {sheet} holds every champion's last frame")
    print(f"{len(rows)} champions of {directory} rendered into {out}; contact sheet {sheet}")
    return 0


class _CrosscheckBar:
    """A tqdm bar over a cross-check's simulations (every robot once per engine), redrawn every second so that its
    clock moves while the beam model works through a batch; ``crosscheck(progress=...)`` calls it."""

    def __init__(self, n_robots: int, disable: bool):
        from tqdm import tqdm

        self._bar = tqdm(total=2 * n_robots, unit="sim", file=sys.stderr, disable=disable, desc="crosscheck")
        self._stop = threading.Event()
        self._ticker = None if disable else threading.Thread(target=self._tick, daemon=True)

    def __call__(self, engine: str, n: int) -> None:
        self._bar.set_description(LABELS.get(engine, engine), refresh=False)
        self._bar.update(n)
        self._bar.refresh()

    def _tick(self) -> None:
        while not self._stop.wait(1.0):
            self._bar.refresh()

    def __enter__(self):
        if self._ticker is not None:
            self._ticker.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join()
        self._bar.close()


def _check_csv_path(path: Path) -> None:
    """--csv must name a file in an existing, writable folder (checked before the robots are simulated)."""
    from mjshift.render import RenderError, check_writable_folder

    if path.is_dir():
        raise UsageError(f"--csv {path} is a folder; give a file name")
    try:
        check_writable_folder(path.parent, f"the folder of --csv {path}")
    except RenderError as error:
        raise UsageError(str(error)) from None


def cmd_crosscheck(args) -> int:
    from mjshift.crosscheck import crosscheck, random_controllers, random_shapes, write_csv

    if args.csv:
        _check_csv_path(Path(args.csv))
    require_engine(args.engine)  # without the gpu extra: one line naming it, before the beam model's minutes
    structure = _structure(args)
    rng = np.random.default_rng(args.seed)
    if args.vary == "phase":
        robots = random_controllers(structure, args.robots, rng)
    else:
        robots = random_shapes(structure, args.robots, rng, PHASE_PATTERNS[args.phase](structure, rng))
    start = time.perf_counter()
    with _CrosscheckBar(len(robots), disable=args.no_progress) as bar:
        check = crosscheck(robots, PRESETS[args.physics], nthread=args.nthread, progress=bar, engine=args.engine)
    ours = f"{LABELS[args.engine]} (cm)"
    width = max(12, len(ours))
    print(f"{'robot':>14} {ours:>{width}} {'beam (cm)':>10} {'ratio':>7}")
    for row in check.rows:
        print(f"{row.label:>14} {row.mujoco.fitness:{width}.4g} {row.beam.fitness:10.4g} {row.ratio:7.3f}")
    print(f"{structure.name}, random {args.vary}, physics {args.physics}: {check.summary()} "
          f"({time.perf_counter() - start:.0f} s)")
    if args.csv:
        print(f"written {write_csv(check, args.csv)}")
    return 0


# -- arguments ------------------------------------------------------------------------------------------------

def add_commands(sub) -> None:
    """Adds simulate, gaits, render and crosscheck to the subparsers ``sub``."""
    formatter = DefaultsShown
    gaits = sub.add_parser("gaits", help="simulate the quadruped and the legless body with two fixed controllers",
                           formatter_class=formatter)
    gaits.add_argument("--nthread", type=threads, default=0, help="simulation threads (0: all CPUs)")
    gaits.set_defaults(func=cmd_gaits)

    def add_robot_arguments(command, design_help: str):
        command.add_argument("design", nargs="?", metavar="DESIGN", help=design_help)
        pattern = command.add_argument_group(
            "named pattern", "the robot when no DESIGN is given (refused beside one)")
        pattern.add_argument("--structure", default="quadruped", choices=["quadruped", *DAMAGES],
                             action=_PatternOption, help="the intact quadruped or one of the nine damages")
        pattern.add_argument("--body", metavar="FILE|NAME", action=_PatternOption, help=BODY_HELP)
        pattern.add_argument("--damage", metavar="NAME|FILE|BOX", action=_PatternOption, help=DAMAGE_HELP)
        pattern.add_argument("--phase", default="x-wave", choices=list(PHASE_PATTERNS), action=_PatternOption,
                             help="controller: phase offsets from cell coordinates (x-wave: x / nx, the paper's "
                                  "x / 6)")
        pattern.add_argument("--rest-size", type=rest_size_cm, default=1.0, action=_PatternOption, metavar="CM",
                             help=f"every voxel's rest size, cm, in [{MIN_REST_SIZE / CM:g}, {MAX_REST_SIZE / CM:g}]")
        pattern.add_argument("--physics", default="pretrain", choices=list(PRESETS), action=_PatternOption,
                             help="physics preset")
        pattern.add_argument("--seed", type=nonnegative_int, default=0, action=_PatternOption,
                             help="for --phase random")
        command.set_defaults(pattern_options=[])

    sim = sub.add_parser("simulate", help="simulate one robot: a named pattern, a champion or a .vxa design",
                         formatter_class=formatter)
    add_robot_arguments(sim, "a campaign's champion.npz (prints its recorded fitness too) or a .vxa file: "
                             "simulate that robot with the physics the file records (default: the named pattern)")
    sim.add_argument("--engine", default="mujoco", choices=ENGINES, help=ENGINE_HELP)
    sim.add_argument("--nthread", type=threads, default=0, help="simulation threads (0: all CPUs)")
    sim.set_defaults(func=cmd_simulate)

    render = sub.add_parser("render", help="render one robot, or every champion of a campaign, as videos "
                                           "(MP4 or GIF) and still images", formatter_class=formatter)
    add_robot_arguments(render, "a champion.npz or .vxa file (default: the named pattern); or a campaign "
                                "directory: one video per champion in --out FOLDER, and a contact sheet "
                                f"{CONTACT_SHEET} of their last frames")
    render.add_argument("--out", help="video file, .mp4 (needs ffmpeg) or .gif; for a campaign directory a folder "
                                      "(MP4 videos, or GIF without ffmpeg)")
    render.add_argument("--stills", help="folder for first/middle/last PNG frames (one robot)")
    render.add_argument("--best", action="store_true",
                        help="for a campaign directory: only the best champion of each scenario and option")
    render.add_argument("--width", type=image_size, default=480, metavar="PIXELS", help="image width, pixels")
    render.add_argument("--height", type=image_size, default=360, metavar="PIXELS", help="image height, pixels")
    render.add_argument("--fps", type=frame_rate, default=30.0,
                        help=f"frames per simulated second, in (0, {MAX_FPS:g}]; the video plays in real time")
    render.add_argument("--shape", default="box", choices=["box", "sphere"], help="how voxels are drawn")
    render.add_argument("--color-by", default="phase", choices=["phase", "rest_size"],
                        help="voxel colour: phase offset (cyclic hue) or rest size (blue small, red large)")
    render.add_argument("--no-progress", action="store_true", help="no progress bar over a campaign's champions")
    render.set_defaults(func=cmd_render)

    check = sub.add_parser("crosscheck", help="the same random robots in MuJoCo (C or Warp) and the reference beam "
                                              "model", formatter_class=formatter)
    check.add_argument("--structure", default="quadruped", choices=["quadruped", *DAMAGES],
                       action=_PatternOption, help="the intact quadruped or one of the nine damages")
    check.add_argument("--body", metavar="FILE|NAME", help=BODY_HELP)
    check.add_argument("--damage", metavar="NAME|FILE|BOX", help=DAMAGE_HELP)
    check.set_defaults(pattern_options=[])
    check.add_argument("--vary", default="phase", choices=["phase", "shape"],
                       help="random phase CPPNs, or random rest-size CPPNs with the --phase controller")
    check.add_argument("--phase", default="x-wave", choices=list(PHASE_PATTERNS), help="controller for --vary shape")
    check.add_argument("--robots", type=positive_int, default=10, metavar="N", help="how many random robots (>= 1)")
    check.add_argument("--physics", default="pretrain", choices=list(PRESETS), help="physics preset")
    check.add_argument("--seed", type=nonnegative_int, default=0, help="seed of the random robots")
    check.add_argument("--engine", default="mujoco", choices=MUJOCO_ENGINES, help=MUJOCO_ENGINE_HELP)
    check.add_argument("--nthread", type=threads, default=0, help="MuJoCo threads (0: all CPUs)")
    check.add_argument("--csv", help="also write the table to this CSV file")
    check.add_argument("--no-progress", action="store_true", help="no progress bar")
    check.set_defaults(func=cmd_crosscheck)

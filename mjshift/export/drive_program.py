"""Watch an exported robot in MuJoCo's viewer, driven by its controller.

Run: python3 drive.py   (needs mujoco and numpy; written by `mjshift export-mjcf`, which copies this file
verbatim and writes the robot's values beside it in drive.json)

scene.xml holds the body; each actuator v<i>_size pulses voxel i's springs (control -1..1: as if its size were
the rest size minus or plus the drive amplitude). This program starts from the keyframe that drive.json's "key"
names (the grown body as mjshift has it at t = "start" s, when its drive starts) and sets every control to
sin(2 pi (frequency t + phase)), the paper's drive. It also pulses each voxel's floor sphere (radius half the
voxel's size), which no actuator can, with the bounding radius that mjshift's engine gives it ("bound"), and,
where the scene has voxel-voxel contact, each voxel's collision hull ("hull" times the sphere's radius): with all
of them, the scene moves as mjshift simulated it. ``Driver`` is the whole controller: import this file to step it
without the viewer.

drive.json, an object with exactly these members:

  label      text: what this program drives
  key        text: the scene's keyframe to start from
  start      s: the keyframe's time, when the drive starts
  frequency  Hz: the drive frequency
  phase      (nu,) phase offset of each actuator's voxel, cycles, in actuator order
  amplitude  (nu,) size change of each actuator's voxel at control 1, m
  bound      m: every floor sphere's bounding radius in mjshift's engine, which keeps the value compiled at the
             nominal size while it pulses the radii (MuJoCo finds a sphere-floor contact only while the sphere's
             centre is within this of the floor, so a sphere grown past it touches down late); null: each
             sphere's own radius
  hull       collision hull radius / floor sphere radius (the hulls' bounding radii follow their radii)

A drive.json that does not fit (a missing or unknown member, a number that is not finite, a list of another
length than the scene's actuators) stops the program with one line naming the member.
"""

from __future__ import annotations

import json
import math
import pathlib
import time
from typing import NamedTuple

import mujoco
import numpy as np

SCENE_FILE = "scene.xml"
"""The scene this program drives, beside it."""
DATA_FILE = "drive.json"
"""The robot's values, beside it."""
MAX_DATA_BYTES = 16 * 1024 * 1024
"""The largest drive.json read, bytes."""
HERE = pathlib.Path(__file__).resolve().parent


class DriveDataError(ValueError):
    """A drive.json that this program cannot drive with; the message is one line naming the member."""


class DriveData(NamedTuple):
    """drive.json's values (see the module docstring): label, key, start s, frequency Hz, phase (nu,) cycles,
    amplitude (nu,) m, bound m or None, hull (ratio)."""

    label: str
    key: str
    start: float
    frequency: float
    phase: np.ndarray
    amplitude: np.ndarray
    bound: float | None
    hull: float


def _finite(value, member: str, positive: bool = False) -> float:
    """A JSON number as a finite float (positive: also > 0)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise DriveDataError(f"{DATA_FILE}: {member} must be a finite number, got {value!r}")
    if positive and value <= 0:
        raise DriveDataError(f"{DATA_FILE}: {member} must be > 0, got {value!r}")
    return float(value)


def _finite_list(value, member: str) -> np.ndarray:
    """A JSON list of finite numbers as a (n,) float array."""
    if not isinstance(value, list):
        raise DriveDataError(f"{DATA_FILE}: {member} must be a list of numbers, got {type(value).__name__}")
    return np.array([_finite(v, f"{member}[{n}]") for n, v in enumerate(value)], dtype=float)


def _text(value, member: str) -> str:
    if not isinstance(value, str):
        raise DriveDataError(f"{DATA_FILE}: {member} must be text, got {type(value).__name__}")
    return value


def parse_data(values) -> DriveData:
    """drive.json's object (parsed JSON) as DriveData.

    Raises:
      DriveDataError: for a missing or unknown member, a member of the wrong type, a number that is not finite,
        a frequency or hull that is not > 0, a bound that is neither null nor > 0, or phase and amplitude of
        different lengths.
    """
    if not isinstance(values, dict):
        raise DriveDataError(f"{DATA_FILE} must hold a JSON object, got {type(values).__name__}")
    members = list(DriveData._fields)
    missing = [m for m in members if m not in values]
    unknown = sorted(str(m) for m in values if m not in members)
    if missing or unknown:
        raise DriveDataError(f"{DATA_FILE}: missing members {missing}, unknown members {unknown}; "
                             f"it must have exactly {members}")
    phase, amplitude = _finite_list(values["phase"], "phase"), _finite_list(values["amplitude"], "amplitude")
    if phase.shape != amplitude.shape:
        raise DriveDataError(f"{DATA_FILE}: phase has {phase.size} values and amplitude {amplitude.size}; "
                             "they must have one per actuator each")
    bound = values["bound"]
    return DriveData(
        label=_text(values["label"], "label"), key=_text(values["key"], "key"),
        start=_finite(values["start"], "start"), frequency=_finite(values["frequency"], "frequency", positive=True),
        phase=phase, amplitude=amplitude, bound=None if bound is None else _finite(bound, "bound", positive=True),
        hull=_finite(values["hull"], "hull", positive=True))


def read_data(path: str | pathlib.Path = HERE / DATA_FILE) -> DriveData:
    """Reads and checks drive.json (parse_data).

    Raises:
      DriveDataError: for a file that is not a regular file, is larger than MAX_DATA_BYTES, is not JSON, or does
        not fit (parse_data).
      OSError: for a file that cannot be read.
    """
    path = pathlib.Path(path)
    if not path.is_file():
        raise DriveDataError(f"{path} is missing or not a regular file: export-mjcf writes it beside this program")
    if path.stat().st_size > MAX_DATA_BYTES:
        raise DriveDataError(f"{path} is larger than {MAX_DATA_BYTES} bytes")
    try:
        values = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, ValueError) as error:
        raise DriveDataError(f"{path} is not JSON: {' '.join(str(error).split())}") from None
    except RecursionError:
        raise DriveDataError(f"{path} is nested too deeply") from None
    return parse_data(values)


class Driver:
    """The scene at its keyframe, and the drive that steps it.

    Args:
      scene: the scene file (default: scene.xml beside this program).
      data: the robot's values, a DriveData or the path of a drive.json (default: drive.json beside this program).

    Raises:
      DriveDataError: if the values do not fit (read_data), the scene has no keyframe of that name, or phase and
        amplitude do not have one value per actuator.
    """

    def __init__(self, scene: str | pathlib.Path = HERE / SCENE_FILE,
                 data: DriveData | str | pathlib.Path = HERE / DATA_FILE):
        self.drive = data if isinstance(data, DriveData) else read_data(data)
        self.model = mujoco.MjModel.from_xml_path(str(scene))
        self.data = mujoco.MjData(self.model)
        key = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_KEY, self.drive.key)
        if key < 0:
            raise DriveDataError(f"{DATA_FILE}: key {self.drive.key!r} names no keyframe of {scene}")
        if self.drive.phase.shape != (self.model.nu,):
            raise DriveDataError(f"{DATA_FILE}: phase and amplitude have {self.drive.phase.size} values each, but "
                                 f"{scene} has {self.model.nu} actuators")
        mujoco.mj_resetDataKeyframe(self.model, self.data, key)
        mujoco.mj_forward(self.model, self.data)  # positions of the keyframe (reset leaves them stale)
        names = [self.model.actuator(a).name.removesuffix("_size") for a in range(self.model.nu)]
        self.spheres = np.array([self.model.geom(name + "_sphere").id for name in names])
        self.rest_radius = self.model.geom_size[self.spheres, 0].copy()
        hulls = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, name + "_hull") for name in names]
        self.hulls = np.array(hulls) if min(hulls, default=-1) >= 0 else None  # None: no voxel-voxel contact

    def control(self, t: float) -> np.ndarray:
        """(nu,) controls at time t, s."""
        return np.sin(2.0 * np.pi * (self.drive.frequency * t + self.drive.phase))

    def step(self, nstep: int = 1) -> None:
        """Advances nstep timesteps, setting the controls and the sphere radii before each."""
        model, data, drive = self.model, self.data, self.drive
        for _ in range(nstep):
            data.ctrl[:] = self.control(data.time)
            model.geom_size[self.spheres, 0] = self.rest_radius + 0.5 * drive.amplitude * data.ctrl
            model.geom_rbound[self.spheres] = model.geom_size[self.spheres, 0] if drive.bound is None else drive.bound
            if self.hulls is not None:
                model.geom_size[self.hulls, 0] = drive.hull * model.geom_size[self.spheres, 0]
                model.geom_rbound[self.hulls] = model.geom_size[self.hulls, 0]
            mujoco.mj_step(model, data)


def main() -> None:
    """Opens the scene in MuJoCo's viewer and drives it in real time until the window closes; a drive.json that
    does not fit ends the program with its one-line message (status 1)."""
    try:
        driver = Driver()
    except DriveDataError as error:
        raise SystemExit(f"drive.py: {error}") from None
    import mujoco.viewer

    nstep = max(1, round(1 / 60 / driver.model.opt.timestep))  # steps per drawn frame, at 60 frames per second
    with mujoco.viewer.launch_passive(driver.model, driver.data) as viewer:
        while viewer.is_running():
            started = time.perf_counter()
            with viewer.lock():
                driver.step(nstep)
            viewer.sync()
            time.sleep(max(0.0, nstep * driver.model.opt.timestep - (time.perf_counter() - started)))


if __name__ == "__main__":
    main()

"""Fixtures shared across the test folders: the smoke campaign (run once per session, used by the campaign and
report tests) and another process that holds a directory lock.

The gpu extra's tests (MuJoCo Warp: tests/simulate/test_warp*.py, tests/campaign/test_warp_campaign.py and a few
beside the CPU engine's) are skipped, with the reason, where mujoco-warp is not installed, so that
``pip install -e ".[test]" && pytest`` passes on a CPU machine. Where the extra is installed on purpose (CI),
``MJSHIFT_REQUIRE_GPU_EXTRA=1`` makes its absence stop the session instead of skipping them.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from mjshift.campaign import SMOKE, run_campaign

REQUIRE_GPU_EXTRA = "MJSHIFT_REQUIRE_GPU_EXTRA"
"""Environment variable: "1" where the gpu extra must be installed (its tests may not be skipped for want of it)."""


def pytest_sessionstart(session):
    if os.environ.get(REQUIRE_GPU_EXTRA) == "1":
        try:
            import mujoco_warp  # noqa: F401
            import warp  # noqa: F401
        except ImportError as error:
            raise pytest.UsageError(f"{REQUIRE_GPU_EXTRA}=1 but the gpu extra cannot be imported ({error}): install "
                                    'it (pip install -e ".[gpu]") or unset the variable to skip its tests') from None

ROOT = Path(__file__).resolve().parents[1]
HOLDER = """
import sys, time
from mjshift.records import DirectoryLock
DirectoryLock(sys.argv[1]).acquire()
print("locked", flush=True)
time.sleep(120)
"""


@pytest.fixture
def lock_holder():
    """hold(directory) -> Popen: a separate Python process that has taken DirectoryLock(directory) and sleeps; it
    is killed and waited for when the test ends."""
    processes = []

    def hold(directory):
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
        process = subprocess.Popen([sys.executable, "-c", HOLDER, str(directory)], stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT)
        processes.append(process)
        line = process.stdout.readline()  # "" if it died first
        assert line == "locked\n", process.communicate(timeout=30)[1]
        return process

    try:
        yield hold
    finally:
        for process in processes:
            if process.poll() is None:
                process.kill()
            process.wait(timeout=30)
            process.stdout.close()
            process.stderr.close()


@pytest.fixture(scope="session")
def smoke(tmp_path_factory):
    """The whole SMOKE campaign (56 runs: every scenario, all three options, 2 controllers), run once."""
    directory = tmp_path_factory.mktemp("smoke")
    lines = []
    summary = run_campaign(directory, SMOKE, nthread=2, report=lines.append)
    return directory, summary, lines


@pytest.fixture
def refused():
    """refused(argv, capsys, status=2) -> str: runs `mjshift argv` that must be refused with one line on stderr
    (argparse's own refusals: its usage, then one line), the status and no traceback; returns that line."""
    from mjshift.cli import main

    def run(argv, capsys, status: int = 2) -> str:
        try:
            code = main(argv)
        except SystemExit as exit:  # an argparse type refused a value
            code = exit.code
            err = capsys.readouterr().err
            assert err.startswith("usage: ")
            err = err.splitlines()[-1] + "\n"
        else:
            err = capsys.readouterr().err
        assert code == status
        assert "Traceback" not in err and err.count("\n") == 1, err
        return err.strip()

    return run


# A MuJoCo or numpy release may move a displacement in its last digits (mujoco 4.0.1 -> 4.1.0 moved the old
# champion's 11.437879475777871 cm to ...866: 5e-16 relative); a change of the physics or of the code that drives
# it moves one far more than this.
RELEASE_RTOL = 1e-9


def recorded_libraries(code_version: str) -> dict[str, str]:
    """The library versions that a code_version (campaign.json, champion metadata) names, e.g.
    "0.1.0+git.49ad716 (mujoco 4.0.1, numpy 2.4.6)" -> {"mujoco": "4.0.1", "numpy": "2.4.6"}; {} for a record
    that names none (mjshift 0.1.0 wrote "0.1.0+git.e285c9b-dirty")."""
    import re

    found = re.search(r"\(([^()]*)\)\s*$", code_version)
    if found is None:
        return {}
    return dict(part.strip().split(" ", 1) for part in found.group(1).split(",") if " " in part.strip())


def installed_libraries(names) -> dict[str, str]:
    """The installed versions of the named libraries, as code_version() writes them (``module.__version__``)."""
    import importlib

    return {name: getattr(importlib.import_module(name), "__version__", "unknown") for name in names}


@pytest.fixture
def same_displacement():
    """check(actual, recorded, code_version) -> bool: asserts that a displacement re-simulated now equals the one a
    record holds: bit for bit where the installed libraries are those the record names (True returned), else to
    RELEASE_RTOL relative (False returned). A record that names no libraries is never compared bit for bit."""

    def check(actual: float, recorded: float, code_version: str) -> bool:
        libraries = recorded_libraries(code_version)
        if libraries and installed_libraries(libraries) == libraries:
            assert actual == recorded, f"{actual!r} != {recorded!r} under the recorded {libraries}"
            return True
        assert actual == pytest.approx(recorded, rel=RELEASE_RTOL), (
            f"{actual!r} differs from {recorded!r} by more than a release moves it (recorded under {code_version!r}, "
            f"installed {installed_libraries(libraries or ('mujoco', 'numpy'))})")
        return False

    return check


def voxcad_text(grid) -> str:
    """A .vxa file of a (nx, ny, nz) bool grid as VoxCAD saves a design (its VXC section: lattice, palette,
    structure; the simulator sections left out), one material, one <Layer> per z of one digit per cell, x fastest."""
    nx, ny, nz = grid.shape
    layers = "\n".join("      <Layer><![CDATA[" + "".join("1" if grid[x, y, z] else "0" for y in range(ny)
                                                          for x in range(nx)) + "]]></Layer>" for z in range(nz))
    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<VXA Version="1.0">
  <VXC Version="0.93">
    <Lattice><Lattice_Dim>0.01</Lattice_Dim></Lattice>
    <Palette>
      <Material ID="1"><MatType>0</MatType><Name>Active_+</Name></Material>
    </Palette>
    <Structure Compression="ASCII_READABLE">
      <X_Voxels>{nx}</X_Voxels>
      <Y_Voxels>{ny}</Y_Voxels>
      <Z_Voxels>{nz}</Z_Voxels>
      <Data>
{layers}
      </Data>
    </Structure>
  </VXC>
</VXA>
"""


@pytest.fixture(scope="session")
def vxa_body():
    """write(path, grid) -> path: writes ``voxcad_text(grid)`` to path (a user's body made in VoxCAD)."""

    def write(path, grid):
        path = Path(path)
        path.write_text(voxcad_text(grid), encoding="iso-8859-1")
        return path

    return write

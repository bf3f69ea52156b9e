"""Files and values from elsewhere, made hostile: no code runs, nothing is written through a link or outside its
directory, no user file is replaced, nothing hangs or reads without bound, and every refusal is one line with
status 2 (issue 25).

Most cases are one row of CASES: a setup that builds the hostile input in a temporary directory and returns the
command line, the text the one-line refusal must contain, and a check that nothing was written or harmed. The
command runs in-process (``mjshift.cli.main``); only the exported drive.py runs in a subprocess.
"""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
import threading
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from mjshift.cli import main
from mjshift.physics import PRETRAIN
from mjshift.records.champion import champion_from_robot, save_champion
from mjshift.robot import Robot
from mjshift.structure import QUADRUPED

ROOT = Path(__file__).resolve().parents[1]
HOSTILE = [
    'x"""\nimport os; os.system("touch PWNED")\nr"""',
    "x'''\nimport os; os.system('touch PWNED')\n'''",
    '"); import os; os.system("touch PWNED"); ("',
    "</mujoco><!-- --> & \" ' <x>",
    "line\r\nbreak\\N{BULLET}\\x00{key}{0}%s",
    "NUL\x00byte",
]
"""Strings that would run code or break a file if pasted raw into Python source or XML."""


def hostile_champion(directory: Path, text: str, name: str = "champion.npz") -> Path:
    """A champion file of the quadruped whose every metadata string holds ``text``."""
    robot = Robot(QUADRUPED, np.full(QUADRUPED.n_voxels, 0.01), QUADRUPED.coords[:, 0] / 6.0)
    metadata = dict(experiment=text, scenario=text, option=text, controller=0, generation=1, physics=text, seed=1,
                    code_version=text, genome={"note": text}, engine=text, **{text: text})
    champion = champion_from_robot(robot, 1.0, metadata, replace(PRETRAIN, duration=0.5))
    directory.mkdir(parents=True, exist_ok=True)
    return save_champion(directory / name, champion)


# -- 1. nothing from data enters a generated program or file as source -------------------------------------------

@pytest.mark.parametrize("text", HOSTILE, ids=range(len(HOSTILE)))
def test_an_exported_drive_script_runs_no_code_from_the_champion(tmp_path, capsys, text):
    path = hostile_champion(tmp_path / "in", text)
    out = tmp_path / "out"
    assert main(["export-mjcf", str(path), "--out", str(out)]) == 0, capsys.readouterr().err
    for xml in out.glob("*.xml"):
        ET.parse(xml)  # well-formed
    probe = ("import importlib.util, sys\n"
             "spec = importlib.util.spec_from_file_location('drive', sys.argv[1])\n"
             "module = importlib.util.module_from_spec(spec)\n"
             "spec.loader.exec_module(module)\n"
             "print(ascii(module.LABEL))\n"
             "module.Driver().step(2)\n")
    done = subprocess.run([sys.executable, "-c", probe, str(out / "drive.py")], cwd=tmp_path, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert not (tmp_path / "PWNED").exists() and not (ROOT / "PWNED").exists()
    assert eval(done.stdout.strip()) == (f"the champion {path} ({text!r}, {QUADRUPED.n_voxels} voxels, 1.00 cm)")
    compile((out / "drive.py").read_text(), "drive.py", "exec")  # the file is one Python program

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


# -- 2. no write through a symbolic link or outside the directory ------------------------------------------------

CAMPAIGN = ["--preset", "smoke", "--scenarios", "three_quarter_body", "--options", "shape", "--no-progress"]
"""A 4-run campaign (about 5 s): pretraining, two shape recoveries of one body, one size-effect run."""
RUN = "recovery/three_quarter_body/shape/controller_0"


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A finished 4-run campaign, made once; cases copy it (``campaign_copy``)."""
    directory = tmp_path_factory.mktemp("finished") / "c"
    with io.StringIO() as sink:
        from contextlib import redirect_stderr, redirect_stdout
        with redirect_stdout(sink), redirect_stderr(sink):
            assert main(["campaign", str(directory), *CAMPAIGN]) == 0, sink.getvalue()
    return directory


@pytest.fixture
def campaign_copy(finished, tmp_path):
    import shutil

    copy = tmp_path / "c"
    shutil.copytree(finished, copy, symlinks=True)
    return copy


def victim(tmp_path: Path, text: str = "precious user data\n" * 200) -> Path:
    """A user's file outside the campaign that nothing may change."""
    path = tmp_path / "victim.txt"
    path.write_text(text)
    return path


def unchanged(path: Path, text: str = "precious user data\n" * 200) -> bool:
    return path.read_text() == text


def one_line(argv, capsys) -> tuple[int, str]:
    """(status, stderr) of ``mjshift argv``; stderr must be one line without a traceback."""
    code = main(argv)
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1, err
    return code, err.strip()


def test_a_lock_file_symlinked_to_a_user_file_is_refused_and_the_file_kept(tmp_path, capsys):
    directory = tmp_path / "c"
    directory.mkdir()
    target = victim(tmp_path)
    os.symlink(target, directory / ".mjshift.lock")
    code, err = one_line(["campaign", str(directory), *CAMPAIGN], capsys)
    assert code == 2 and "is not an mjshift lock file (a symbolic link)" in err and unchanged(target)


def test_a_lock_file_hard_linked_to_a_user_file_is_refused_and_the_file_kept(tmp_path, capsys):
    directory = tmp_path / "c"
    directory.mkdir()
    target = victim(tmp_path)
    os.link(target, directory / ".mjshift.lock")
    code, err = one_line(["campaign", str(directory), *CAMPAIGN], capsys)
    assert code == 2 and "is not an mjshift lock file (it has 2 hard links)" in err and unchanged(target)


def test_a_lock_file_holding_other_data_is_refused_and_kept(tmp_path, capsys):
    directory = tmp_path / "c"
    directory.mkdir()
    (directory / ".mjshift.lock").write_text("my notes")
    code, err = one_line(["campaign", str(directory), *CAMPAIGN], capsys)
    assert code == 2 and "is not an mjshift lock file (it holds other data)" in err
    assert (directory / ".mjshift.lock").read_text() == "my notes"


def test_a_symlinked_log_is_not_truncated_on_resume(campaign_copy, tmp_path, capsys):
    run = campaign_copy / RUN
    (run / "champion.npz").unlink()  # the run is resumed from its checkpoint, which truncates its log
    target = victim(tmp_path)
    (run / "log.csv").unlink()
    os.symlink(target, run / "log.csv")
    code, err = one_line(["campaign", str(campaign_copy), *CAMPAIGN], capsys)
    assert code == 2 and f"refusing to truncate {run / 'log.csv'}: it is a symbolic link" in err
    assert unchanged(target)


@pytest.mark.parametrize("name", ["curves.csv", f"{RUN}/champion.npz", f"{RUN}/checkpoint.npz"])
def test_a_symlinked_record_is_refused_not_written_through(campaign_copy, tmp_path, capsys, name):
    if name != "curves.csv":
        for made in ("champion.npz", "checkpoint.npz", "log.csv"):  # the run starts again, writing these
            (campaign_copy / RUN / made).unlink()
    target = victim(tmp_path)
    (campaign_copy / name).unlink(missing_ok=True)
    absent = tmp_path / "absent"  # an .npz symlinked to a file that exists is read first, and refused as no npz
    os.symlink(absent if name.endswith(".npz") else target, campaign_copy / name)
    code, err = one_line(["campaign", str(campaign_copy), *CAMPAIGN], capsys)
    assert code == 2 and f"refusing to write {campaign_copy / name}: it is a symbolic link" in err
    assert unchanged(target) and not absent.exists()


def test_a_symlinked_run_folder_is_refused(campaign_copy, tmp_path, capsys):
    import shutil

    elsewhere = tmp_path / "elsewhere"
    shutil.move(campaign_copy / RUN, elsewhere)
    (elsewhere / "champion.npz").unlink()
    os.symlink(elsewhere, campaign_copy / RUN)
    before = sorted(p.name for p in elsewhere.iterdir())
    code, err = one_line(["campaign", str(campaign_copy), *CAMPAIGN], capsys)
    assert code == 2 and f"refusing to write in {campaign_copy / RUN}: it is a symbolic link" in err
    assert sorted(p.name for p in elsewhere.iterdir()) == before


def test_a_symlinked_report_folder_is_refused(campaign_copy, tmp_path, capsys):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    os.symlink(elsewhere, campaign_copy / "report")
    code, err = one_line(["report", str(campaign_copy), "--resamples", "50"], capsys)
    assert code == 2 and f"refusing to write in {campaign_copy / 'report'}: it is a symbolic link" in err
    assert list(elsewhere.iterdir()) == []


# -- 3. user files are not replaced --------------------------------------------------------------------------------

def test_a_campaign_into_a_non_empty_folder_that_is_not_a_campaign_is_refused(tmp_path, capsys):
    directory = tmp_path / "mine"
    directory.mkdir()
    (directory / "curves.csv").write_text("my own table\n")
    code, err = one_line(["campaign", str(directory), *CAMPAIGN], capsys)
    assert code == 2 and err == (f"mjshift campaign: {directory} is not empty (1 entries, e.g. 'curves.csv') and holds "
                                 "no campaign.json, so it is not a campaign: give a new or empty directory")
    assert sorted(p.name for p in directory.iterdir()) == [".mjshift.lock", "curves.csv"]
    assert (directory / "curves.csv").read_text() == "my own table\n"


@pytest.mark.parametrize("command", [["campaign", "", *CAMPAIGN], ["transfer", ""], ["report", ""], ["campaign", " "]])
def test_an_empty_directory_argument_is_refused(tmp_path, capsys, monkeypatch, command):
    monkeypatch.chdir(tmp_path)
    code, err = one_line(command, capsys)
    assert code == 2 and "the campaign directory is empty text" in err
    assert list(tmp_path.iterdir()) == []


def test_export_onto_its_own_design_is_refused(tmp_path, capsys):
    from mjshift.records.vxa import write_vxa

    robot = Robot(QUADRUPED, np.full(QUADRUPED.n_voxels, 0.01), QUADRUPED.coords[:, 0] / 6.0)
    design = write_vxa(robot, PRETRAIN, tmp_path / "x" / "design.vxa")
    before = design.read_bytes()
    code, err = one_line(["export", str(design), "--out", str(tmp_path / "x")], capsys)
    assert code == 2 and err == (f"mjshift export: --out {tmp_path / 'x'} would replace the design {design} itself; "
                                 "give another output folder")
    assert design.read_bytes() == before

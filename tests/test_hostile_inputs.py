"""Files and values from elsewhere, made hostile: no code runs, nothing is written through a link or outside its
directory, no user file is replaced, nothing hangs or reads without bound, and every refusal is one line with
status 2 (issue 25).

Most cases are one row of CASES: a setup that builds the hostile input in a temporary directory and returns the
command line, the text the one-line refusal must contain, and a check that nothing was written or harmed. The
command runs in-process (``mjshift.cli.main``); only the exported drive.py (reading drive.json) runs in a
subprocess.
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
from mjshift.export.driven import program_source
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
             "print(ascii(module.read_data().label))\n"
             "module.Driver().step(2)\n")
    done = subprocess.run([sys.executable, "-c", probe, str(out / "drive.py")], cwd=tmp_path, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert not (tmp_path / "PWNED").exists() and not (ROOT / "PWNED").exists()
    assert eval(done.stdout.strip()) == (f"the champion {path} ({text!r}, {QUADRUPED.n_voxels} voxels, 1.00 cm)")
    assert (out / "drive.py").read_bytes() == program_source()  # the program is the packaged one, verbatim
    assert json.loads((out / "drive.json").read_text())["label"] == eval(done.stdout.strip())  # the text is data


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


@pytest.mark.parametrize("command, inside", [
    (["campaign", "{}", *CAMPAIGN], "pretrain"),  # an existing run folder
    (["campaign", "{}", *CAMPAIGN, "--plan"], "recovery/three_quarter_body"),
    (["campaign", "{}", *CAMPAIGN], "new/deeper"),  # a folder that does not exist yet
    (["demo", "--out", "{}", "--no-progress"], "pretrain"),
    (["demo", "--out", "{}", "--no-progress"], "../link"),  # outside it, a symbolic link to one of its run folders
    (["transfer", "{}"], "pretrain"),
    (["report", "{}"], "pretrain/run_0"),
])
def test_a_campaign_inside_another_campaign_is_refused(campaign_copy, tmp_path, capsys, command, inside):
    """Issue 26 item 7: `mjshift demo --out runs/demo/pretrain` started a new campaign inside runs/demo; now it and
    every command given a campaign directory inside one stop in one line, status 2, before printing or writing."""
    (tmp_path / "link").symlink_to(campaign_copy / "pretrain" / "run_0", target_is_directory=True)
    before = sorted(str(p) for p in tmp_path.rglob("*"))
    directory = tmp_path / "link" if inside == "../link" else campaign_copy / inside
    code = main([part.format(directory) for part in command])
    captured = capsys.readouterr()
    assert code == 2 and captured.out == "" and captured.err.count("\n") == 1 and "Traceback" not in captured.err
    outer = campaign_copy.resolve() if inside == "../link" else campaign_copy  # a link: named as resolved
    assert captured.err == (f"mjshift {command[0]}: {directory} is inside the campaign {outer} (it holds "
                            f"campaign.json), whose folders are its runs': give {outer} itself, or a directory "
                            "outside it\n")
    assert sorted(str(p) for p in tmp_path.rglob("*")) == before  # nothing written, not even a lock file


def test_export_onto_its_own_design_is_refused(tmp_path, capsys):
    from mjshift.export.vxa import write_vxa

    robot = Robot(QUADRUPED, np.full(QUADRUPED.n_voxels, 0.01), QUADRUPED.coords[:, 0] / 6.0)
    design = write_vxa(robot, PRETRAIN, tmp_path / "x" / "design.vxa")
    before = design.read_bytes()
    code, err = one_line(["export", str(design), "--out", str(tmp_path / "x")], capsys)
    assert code == 2 and err == (f"mjshift export: --out {tmp_path / 'x'} would replace the design {design} itself; "
                                 "give another output folder")
    assert design.read_bytes() == before


# -- 4, 5. physics that cannot run, unbounded reads, bad data: one line and status 2 each ------------------------

def champion_file(path: Path, physics_edit=None, metadata_json: str | None = None, **arrays) -> Path:
    """A champion file as save_champion writes it, with its physics values edited by ``physics_edit(dict)``, its
    metadata_json replaced, or arrays replaced; written by hand, so nothing checks it on the way out."""
    good = hostile_champion(path.parent / "good", "quadruped")
    with np.load(good) as data:
        contents = {name: data[name] for name in data.files}
    metadata = json.loads(str(contents["metadata_json"]))
    if physics_edit is not None:
        physics_edit(metadata["physics_values"])
    contents["metadata_json"] = np.str_(metadata_json if metadata_json is not None else json.dumps(metadata))
    contents.update(arrays)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, **contents)
    return path


def forged_shape(path: Path, name: str = "rest_size", shape=(10**12,)) -> Path:
    """``path``, an npz, with the header of one array rewritten to declare ``shape`` (its data left as it is)."""
    with zipfile.ZipFile(path) as archive:
        members = {info.filename: archive.read(info) for info in archive.infolist()}
    data = members[f"{name}.npy"]
    header_length = int.from_bytes(data[8:10], "little")
    header = repr({"descr": "<f8", "fortran_order": False, "shape": shape}).encode()
    header = header + b" " * (header_length - len(header) - 1) + b"\n"
    members[f"{name}.npy"] = data[:10] + header + data[10 + header_length:]
    with zipfile.ZipFile(path, "w") as archive:
        for member, payload in members.items():
            archive.writestr(member, payload)
    return path


def vxa_file(path: Path, edit) -> Path:
    from mjshift.export.vxa import vxa_text

    robot = Robot(QUADRUPED, np.full(QUADRUPED.n_voxels, 0.01), QUADRUPED.coords[:, 0] / 6.0)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(edit(vxa_text(robot, PRETRAIN)), encoding="iso-8859-1")
    return path


def tag(name: str, value: str):
    """An edit of a .vxa text that sets the first <name> element to value."""
    import re

    return lambda text: re.sub(f"<{name}>[^<]*</{name}>", f"<{name}>{value}</{name}>", text, count=1)


def nested(depth: int) -> str:
    return "[" * depth + "]" * depth


def physics_set(section: str, name: str, value):
    def edit(values):
        (values if section is None else values[section])[name] = value
    return edit


def export_mjcf(champion) -> callable:
    """A setup: ``champion(tmp)`` makes a file; the command exports it."""
    return lambda t, copy: ["export-mjcf", str(champion(t / "champion.npz")), "--out", str(t / "out")]


def export_vxa(edit) -> callable:
    return lambda t, copy: ["export", str(vxa_file(t / "design.vxa", edit)), "--out", str(t / "out")]


def campaign_set(setting: str) -> callable:
    return lambda t, copy: ["campaign", str(t / "new"), *CAMPAIGN, "--set", setting]


def special_champion(make) -> callable:
    def setup(t, copy):
        make(t / "champion.npz")
        return ["export-mjcf", str(t / "champion.npz"), "--out", str(t / "out")]
    return setup


def resume_with_checkpoint(make) -> callable:
    """A setup: the campaign copy's run RUN unfinished, its checkpoint replaced by ``make(path)``."""
    def setup(t, copy):
        directory = copy()
        (directory / RUN / "champion.npz").unlink()
        (directory / RUN / "checkpoint.npz").unlink()
        make(directory / RUN / "checkpoint.npz")
        return ["campaign", str(directory), *CAMPAIGN]
    return setup


def forged_checkpoint(path: Path) -> None:
    import shutil

    shutil.copy(path.parent / ".." / "controller_1" / "checkpoint.npz", path)
    forged_shape(path, "phase")


def forged_fitness(value: float = 1e300, log: bool = False, cache: bool = False) -> callable:
    """A setup: the campaign copy's run RUN unfinished, its checkpoint's champion given fitness ``value`` (or, with
    ``cache``, one fitness cache value) and its sha256 recomputed, as a forger would; with ``log``, the log's row
    of that individual edited to match."""
    from mjshift.evolve.checkpoint import _digest

    def setup(t, copy):
        directory = copy()
        run = directory / RUN
        (run / "champion.npz").unlink()
        with np.load(run / "checkpoint.npz") as data:
            arrays = {name: data[name] for name in data.files}
        document = json.loads(str(arrays["state_json"]))
        state = document["state"]
        if cache:
            values = arrays["cache_values"].copy()
            values[0] = value
            arrays["cache_values"] = values
        else:
            champion = next(i for i in state["individuals"] if i["id"] == state["champion_id"])
            old = champion["fitness"]
            champion["fitness"] = value
            arrays["state_json"] = np.array(json.dumps(document))
            if log:
                lines = (run / "log.csv").read_text().splitlines(keepends=True)
                for k, line in enumerate(lines):
                    cells = line.split(",")
                    if cells[1] == str(champion["id"]) and cells[5] == repr(old):
                        cells[5] = repr(value)
                        lines[k] = ",".join(cells)
                (run / "log.csv").write_text("".join(lines))
                document["log_bytes"] = (run / "log.csv").stat().st_size
                arrays["state_json"] = np.array(json.dumps(document))
        arrays["sha256"] = np.array(_digest(arrays))
        np.savez(run / "checkpoint.npz", **arrays)
        return ["campaign", str(directory), *CAMPAIGN]
    return setup


def forged_champion(t, copy) -> list[str]:
    """A setup: the campaign copy's champion of RUN rewritten with fitness 1e300 (a valid file, as a forger or
    another tool would write it)."""
    from mjshift.records.champion import load_champion

    directory = copy()
    path = directory / RUN / "champion.npz"
    save_champion(path, replace(load_champion(path), fitness=1e300))
    return ["campaign", str(directory), *CAMPAIGN]


def campaign_json(edit) -> callable:
    """A setup: the campaign copy's campaign.json edited (``edit(text) -> text``); then `transfer` reads it."""
    def setup(t, copy):
        directory = copy()
        path = directory / "campaign.json"
        path.write_text(edit(path.read_text()))
        return ["transfer", str(directory)]
    return setup


def report_with_curves(data: bytes) -> callable:
    def setup(t, copy):
        directory = copy()
        (directory / "curves.csv").write_bytes(data)
        return ["report", str(directory), "--resamples", "50"]
    return setup


CASES = {
    # physics that cannot run, from --set (campaign: before anything is written)
    "set timestep 1e-300": (campaign_set("mujoco.timestep=1e-300"), "more than the 1e+08 a simulation may take"),
    "set timestep above the stable bound": (campaign_set("mujoco.timestep=6e-4"),
                                            "is above the stable bound 0.00055 s of the euler integrator"),
    "set duration 0.3": (campaign_set("duration=0.3"), "must exceed the drive start actuation.start_time 0.4 s"),
    "set duration 1e308": (campaign_set("duration=1e308"), "more than the 1e+08 a simulation may take"),
    "set duration inf": (campaign_set("duration=inf"), "must be a finite number"),
    "set frequency 1e308": (campaign_set("actuation.frequency=1e308"), "fewer than 10"),
    "set solver_iterations 1e11": (campaign_set("mujoco.solver_iterations=100000000000"), "in 1..10000"),
    "set solver_iterations -1": (campaign_set("mujoco.solver_iterations=-1"), "in 1..10000"),
    "set youngs_modulus 1e300": (campaign_set("material.youngs_modulus=1e300"), "must lie in [1000, 1e+12] Pa"),
    "set voxel_size 1e-300": (campaign_set("voxel_size=1e-300"), "must lie in [0.0001, 1] m"),
    # champion files
    "champion timestep 1e-300": (export_mjcf(lambda p: champion_file(p, physics_set("mujoco", "timestep", 1e-300))),
                                 "its physics cannot be read"),
    "champion solver_iterations -1": (
        export_mjcf(lambda p: champion_file(p, physics_set("mujoco", "solver_iterations", -1))), "in 1..10000"),
    "champion voxel_size inf": (export_mjcf(lambda p: champion_file(p, physics_set(None, "voxel_size", float("inf")))),
                                "voxel_size must be a finite number"),
    "champion duration Infinity": (
        export_mjcf(lambda p: champion_file(p, physics_set(None, "duration", float("inf")))), "must be a finite number"),
    "champion duration 1e308": (export_mjcf(lambda p: champion_file(p, physics_set(None, "duration", 1e308))),
                                "more than the 1e+08"),
    "champion youngs_modulus 1e300": (
        export_mjcf(lambda p: champion_file(p, physics_set("material", "youngs_modulus", 1e300))), "must lie in"),
    "champion metadata nested 100000 deep": (export_mjcf(lambda p: champion_file(p, metadata_json=nested(100_000))),
                                             "nested too deeply"),
    "champion declares shape 1e12": (export_mjcf(lambda p: forged_shape(champion_file(p))), "declare more than"),
    "champion is a plain .npy": (special_champion(lambda p: p.write_bytes(_npy())), "a single .npy array"),
    "champion is a FIFO": (special_champion(os.mkfifo), "it is a FIFO"),
    "champion symlinked to /dev/zero": (special_champion(lambda p: os.symlink("/dev/zero", p)), "it is a device"),
    "champion symlinked to /etc/passwd": (special_champion(lambda p: os.symlink("/etc/passwd", p)),
                                          "not an .npz archive (no zip header)"),
    # .vxa designs
    "vxa StopConditionValue 1e300": (export_vxa(tag("StopConditionValue", "1e300")), "more than the 1e+08"),
    "vxa DtFrac 1e-300": (export_vxa(tag("DtFrac", "1e-300")), "beam model timestep"),
    "vxa Elastic_Mod 1e300": (export_vxa(lambda text: text.replace("<Elastic_Mod>10000000.0</Elastic_Mod>",
                                                                   "<Elastic_Mod>1e300</Elastic_Mod>")),
                              "must lie in [1000, 1e+12] Pa"),
    "vxa X_Voxels 1e6": (export_vxa(tag("X_Voxels", "1e6")), "at most 64"),
    "vxa X_Voxels 1e300": (export_vxa(tag("X_Voxels", "1e300")), "at most 64"),
    "vxa Data non-ASCII digit": (export_vxa(lambda text: text.replace("<Layer><![CDATA[9", "<Layer><![CDATA[\u00b2", 1)),
                                 "must hold one material digit per cell"),
    "export --duration 1e308": (lambda t, copy: export_vxa(lambda text: text)(t, copy) + ["--duration", "1e308"],
                                "more than the 1e+08"),
    # checkpoints on resume
    "checkpoint is a FIFO": (resume_with_checkpoint(os.mkfifo), "it is a FIFO"),
    "checkpoint symlinked to /dev/zero": (resume_with_checkpoint(lambda p: os.symlink("/dev/zero", p)),
                                          "it is a device"),
    "checkpoint declares shape 1e12": (resume_with_checkpoint(forged_checkpoint), "declare more than"),
    "checkpoint forged to fitness 1e300, digest recomputed": (
        forged_fitness(), "does not agree with its run's log"),
    "checkpoint and log forged to fitness 1e300": (
        forged_fitness(log=True), "has fitness 1e+300, outside the [-1e+07, 3.4641e+12] its evaluation can give"),
    "checkpoint fitness cache forged to 1e300": (
        forged_fitness(cache=True), "its fitness cache holds 1e+300 for phenotype"),
    "champion forged to fitness 1e300 in a finished run": (
        forged_champion, "records fitness 1e+300, but its run's log"),
    # campaign.json
    "campaign.json nested 100000 deep": (campaign_json(lambda text: nested(100_000)), "nested too deeply"),
    "campaign.json timestep 1e-300": (campaign_json(lambda text: text.replace('"timestep": 0.0005', '"timestep": 1e-300')),
                                      "more than the 1e+08"),
    # report
    "binary curves.csv": (report_with_curves(bytes(range(256)) * 4), "is not a text table"),
    "curves.csv with NUL": (report_with_curves(b"experiment,scenario\x00,option\n"), "curves.csv: missing columns"),
    # a campaign directory inside a campaign (issue 26 item 7; more cases in
    # test_a_campaign_inside_another_campaign_is_refused)
    "campaign inside a campaign's run folder": (lambda t, copy: ["campaign", str(copy() / "pretrain"), *CAMPAIGN],
                                                "is inside the campaign"),
    "demo --out inside a campaign": (lambda t, copy: ["demo", "--out", str(copy() / "recovery"), "--no-progress"],
                                     "is inside the campaign"),
    # arguments
    "simulate --seed -1": (lambda t, copy: ["simulate", "--phase", "random", "--seed", "-1"], "must be >= 0, got -1"),
}


def _npy() -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, np.zeros(3))
    return buffer.getvalue()


@pytest.mark.parametrize("case", list(CASES))
def test_a_hostile_input_is_one_line_with_status_2(case, finished, tmp_path, capsys, refused):
    import shutil
    import time

    setup, message = CASES[case]

    def copy():
        shutil.copytree(finished, tmp_path / "c", symlinks=True)
        return tmp_path / "c"

    argv = setup(tmp_path, copy)
    before = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*"))
    result = {}
    worker = threading.Thread(target=lambda: result.update(line=_refusal(refused, argv, capsys)), daemon=True)
    start = time.perf_counter()
    worker.start()
    worker.join(timeout=10)
    assert not worker.is_alive(), f"{case}: still running after 10 s"
    assert message in result["line"], result["line"]
    assert time.perf_counter() - start < 10
    after = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*"))
    assert [p for p in after if p not in before and not p.endswith(".mjshift.lock")] == [], "wrote files"


def _refusal(refused, argv, capsys) -> str:
    try:
        return refused(argv, capsys)
    except BaseException as error:  # noqa: BLE001 - reported by the test
        return f"error {type(error).__name__}: {error}"


# -- 6. outcomes said clearly ------------------------------------------------------------------------------------

def test_a_full_disk_names_the_file_and_leaves_no_empty_one(campaign_copy, capsys, monkeypatch):
    def full_disk(descriptor):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full_disk)
    code = main(["report", str(campaign_copy), "--resamples", "50"])
    err = capsys.readouterr().err  # the stages as they start, then the refusal
    assert "Traceback" not in err and code == 2
    assert err.splitlines()[-1] == f"mjshift report: No space left on device: {campaign_copy / 'report' / 'results.csv'}"
    assert list((campaign_copy / "report").iterdir()) == []


def test_an_action_just_out_of_range_is_named_exactly():
    import mjshift.control as mc
    from mjshift.control import ControlError

    env = mc.make("quadruped", physics=replace(PRETRAIN, duration=0.5))
    env.reset()
    action = np.zeros(env.action_spec().shape)
    action[0] = 1.0000000001
    with pytest.raises(ControlError, match=r"voxel 0 is 1\.0000000001$"):
        env.step(action)


DIVERGED = "every robot diverged (-1e+07 cm is the failed-evaluation fitness)"


def test_a_campaign_where_every_robot_diverged_says_so_and_exits_2(tmp_path, capsys):
    import time

    from mjshift.records.champion import load_champion

    directory = tmp_path / "c"
    argv = ["campaign", str(directory), *CAMPAIGN, "--set", "mujoco.divergence_strain=1e-9"]
    start = time.perf_counter()
    code = main(argv)
    out, err = capsys.readouterr()
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1, err
    assert err.startswith(f"mjshift campaign: every run of {directory} diverged entirely (4 of 4): no robot could be "
                          "simulated") and err.strip().endswith("check the physics (--set mujoco.divergence_strain=1e-09)")
    said = [line for line in out.splitlines() if DIVERGED in line]
    assert len(said) == 4 and all(line.endswith("its champion is marked diverged") for line in said), out
    assert "best -1e+07" not in out
    for path in ("pretrain/run_0", RUN, "size_effect/big/run_0"):
        champion = load_champion(directory / path / "champion.npz")
        assert champion.fitness == -1e7 and champion.metadata["diverged"] is True
    assert time.perf_counter() - start < 10
    code, err = one_line(argv, capsys)  # finished: every run skipped, still refused
    assert code == 2 and "diverged entirely (4 of 4)" in err
    # the report shows the runs as diverged, not as -1e7 cm in means
    assert main(["report", str(directory), "--resamples", "50"]) == 0
    capsys.readouterr()
    text = (directory / "report" / "report.md").read_text()
    assert "4 of them diverged entirely" in text and "every robot diverged in runs 0-1" in text
    assert "-10000000" not in text and "e+07" not in text.replace("-1e+07 cm", "")
    assert "Every recovery run diverged entirely (see What is missing): none is in a statistic." in text
    assert "Every enlarged-quadruped run diverged entirely" in text
    assert not (directory / "report" / "results.csv").exists()  # no table of zeros (issue 26 item 6)


def test_a_campaign_where_some_runs_diverged_counts_them_and_leaves_them_out_of_the_means(tmp_path, capsys):
    directory = tmp_path / "c"
    code = main(["campaign", str(directory), *CAMPAIGN, "--set", "shape:mujoco.divergence_strain=1e-9"])
    out, err = capsys.readouterr()
    assert code == 0 and err == "", err
    assert sum(DIVERGED in line for line in out.splitlines()) == 2
    assert ("2 of 4 runs diverged entirely: check the physics (--set shape:mujoco.divergence_strain=1e-09) before "
            "using these champions") in out
    table = out[out.index("best (cm)") - 50:].splitlines()
    assert any(row.split() == ["three_quarter_body", "shape", "2", "-", "-", "2"] for row in table), table
    assert any(row.split()[:3] == ["intact", "pretrain", "1"] and row.split()[-1] == "0" for row in table), table
    curves = (directory / "curves.csv").read_text().splitlines()
    assert curves[0] == "experiment,scenario,option,controller,generation,best_fitness,relative"  # format unchanged
    from mjshift.report.load import load_campaign

    campaign = load_campaign(directory)
    assert [run.key.controller for run in campaign.diverged] == [0, 1]
    assert campaign.cell("recovery", "three_quarter_body", "shape") == []


def test_mujoco_warnings_are_counted_not_printed(tmp_path, capfd, monkeypatch):
    """A spring damping that MuJoCo's explicit integration cannot hold: every simulation ends in a warning (bad
    QACC), which MuJoCo itself would print to stderr (two lines each) and append to MUJOCO_LOG.TXT in the working
    directory."""
    monkeypatch.chdir(tmp_path)
    code = main(["campaign", str(tmp_path / "c"), *CAMPAIGN, "--set", "mujoco.spring_damping_ratio=50"])
    out, err = capfd.readouterr()  # file descriptors: MuJoCo prints from C
    assert code == 2 and err.count("\n") == 1 and "diverged entirely (4 of 4)" in err, err
    assert "WARNING" not in err + out
    warned = [line for line in out.splitlines() if "MuJoCo warned" in line]
    assert len(warned) == 4 and all("times (Nan, Inf or huge value in QACC)" in line and DIVERGED in line
                                    for line in warned), out
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


def test_a_diverging_control_task_prints_no_mujoco_warning(tmp_path, capfd, caplog, monkeypatch):
    """dm-control's own handler would log each warning ("WARNING:absl:Nan, Inf or huge value in QACC ...")."""
    import mujoco

    import mjshift.control as mc

    monkeypatch.chdir(tmp_path)
    physics = replace(PRETRAIN, duration=0.5, mujoco=replace(PRETRAIN.mujoco, spring_damping_ratio=50.0))
    env = mc.make("quadruped", physics=physics)
    env.reset()
    handler = mujoco.get_mju_user_warning()  # dm-control's, installed on its import
    step = env.step(np.zeros(env.action_spec().shape))
    while not step.last():
        step = env.step(np.zeros(env.action_spec().shape))
    out, err = capfd.readouterr()
    assert env.task.diverged and "mjWARN_BADQACC" in env.task.reason
    assert "WARNING" not in out + err and not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert not [record for record in caplog.records if "QACC" in record.getMessage()]
    assert mujoco.get_mju_user_warning() is handler  # the handler before is back


@pytest.mark.parametrize("design", ['"garbage"', '{"runs": "x"}', '{"runs": ["../../etc"]}'])
def test_a_campaign_json_with_a_garbled_design_is_refused_by_campaign_as_by_transfer(campaign_copy, capsys, design):
    path = campaign_copy / "campaign.json"
    record = json.loads(path.read_text())
    record["design"] = json.loads(design)
    path.write_text(json.dumps(record))
    for command in (["campaign", str(campaign_copy), *CAMPAIGN], ["transfer", str(campaign_copy)]):
        code, err = one_line(command, capsys)
        assert code == 2 and "design.runs" in err, err

"""A campaign on a user's body: a 10 x 4 x 3 tray made in VoxCAD (a .vxa file) with two user damages, a box and an
.npz mask, runs end to end (pretraining, control and shape recovery with two controllers, the size effect), and
its report, transfer table, render and exports are made; its champions re-simulate exactly from their files; it
resumes from campaign.json alone; bad bodies and damages are one line with status 2 and nothing written; campaigns
recorded before bodies were data read as the quadruped with the paper's damages (issue 29)."""

from __future__ import annotations

import hashlib
import json
import shutil
from dataclasses import replace

import numpy as np
import pytest

from mjshift.campaign import PRESETS, SMOKE, STUDY, load_champion
from mjshift.campaign.design import design
from mjshift.campaign.runner import configuration, recorded_bodies
from mjshift.records.compat import with_added_preset_fields
from mjshift.cli import main
from mjshift.records.layout import runs_on_disk
from mjshift.simulate.mujoco import evaluate
from mjshift.structure import DAMAGES, QUADRUPED, apply_damage, load_body
from mjshift.structure.bodies import body_record
from mjshift.structure.damage import damage_record

OPTIONS = ["--preset", "smoke", "--options", "control", "shape", "--no-progress", "--nthread", "2"]
"""Smoke sizes (population 3, 2 + 1 generations, 0.6 s simulations), two options, the preset's 2 controllers."""


def tray_grid() -> np.ndarray:
    """(10, 4, 3) bool: a tray, hollow on top, 104 voxels."""
    grid = np.ones((10, 4, 3), dtype=bool)
    grid[1:9, 1:3, 2] = False
    return grid


@pytest.fixture(scope="module")
def user_campaign(tmp_path_factory, vxa_body):
    """(campaign directory, its files' folder, the printed output): the tray, damaged by the box 0:2,0:4,0:1 (the
    lower layer of its back end) and by front-foot.npz (the lower layer of its front end): 10 runs, about 15 s."""
    files = tmp_path_factory.mktemp("user_files")
    body = vxa_body(files / "tray.vxa", tray_grid())
    remove = np.zeros((10, 4, 3), bool)
    remove[8:10, :, 0] = True
    np.savez(files / "front-foot.npz", remove=remove)
    directory = tmp_path_factory.mktemp("user_campaign") / "tray"
    from mjshift.cli import main as run

    status = run(["campaign", str(directory), "--body", str(body), "--damage", "0:2,0:4,0:1",
                  str(files / "front-foot.npz"), *OPTIONS])
    assert status == 0
    return directory, files


def test_the_campaign_ran_every_run_on_the_users_body(user_campaign):
    directory, files = user_campaign
    keys = [str(key.path) for key in runs_on_disk(directory)]
    assert len(keys) == 10 and "recovery/front_foot/shape/controller_1" in keys
    record = json.loads((directory / "campaign.json").read_text())
    preset = record["configuration"]["preset"]
    tray = load_body(str(files / "tray.vxa"))
    assert preset["body"] == body_record(tray) == {"name": "tray", "shape": [10, 4, 3], "occupied": "0 91 8 2 8 11"}
    assert preset["scenarios"] == ["box_0_2_0_4_0_1", "front_foot"]
    assert preset["damages"]["front_foot"] == {"removed": "8 2 8 2 8 2 8 2 80"}
    pretrained = load_champion(directory / "pretrain/run_0/champion.npz")
    assert pretrained.occupied.shape == (10, 4, 3) and np.array_equal(pretrained.occupied, tray_grid())
    # the grid is not square: the second controller is the first turned half a turn (a quarter would not fit)
    damaged = apply_damage(tray, str(files / "front-foot.npz"))
    shape = load_champion(directory / "recovery/front_foot/shape/controller_1/champion.npz")
    assert shape.metadata["quarter_turns"] == 2
    np.testing.assert_array_equal(shape.phase, np.where(damaged.occupied, np.rot90(pretrained.phase, 2), 0.0))


def test_a_champion_larger_than_the_papers_grid_re_simulates_exactly_from_its_file(user_campaign):
    directory, _ = user_campaign
    champions = [load_champion(key.champion_path(directory)) for key in runs_on_disk(directory)]
    outcomes = [evaluate([champion.robot()], champion.physics, nthread=1)[0] for champion in champions]
    assert [outcome.displacement for outcome in outcomes] == [champion.fitness for champion in champions]


def test_it_resumes_from_its_record_alone(user_campaign, tmp_path, capsys):
    """Without the user's files: a copy resumes (nothing to do), and a run removed from it is run again from
    campaign.json to the same champion, bit for bit; another body is refused with a hint."""
    directory, _ = user_campaign
    copy = tmp_path / "copy"
    shutil.copytree(directory, copy)
    run = "recovery/front_foot/shape/controller_1"
    shutil.rmtree(copy / run)
    assert main(["campaign", str(copy), *OPTIONS]) == 0
    assert "1 runs done now, 9 already done" in capsys.readouterr().out
    again, first = load_champion(copy / run / "champion.npz"), load_champion(directory / run / "champion.npz")
    assert again.fitness == first.fitness and np.array_equal(again.phase, first.phase)
    assert np.array_equal(again.rest_size, first.rest_size)
    body, damages = recorded_bodies(copy)
    assert body.name == "tray" and [d.name for d in damages] == ["box_0_2_0_4_0_1", "front_foot"]
    assert main(["campaign", str(copy), *OPTIONS, "--body", "worm", "--damage", "0:2,:,:"]) == 2
    err = capsys.readouterr().err
    assert "another configuration" in err and "it ran the body 'tray' and its damages" in err


def test_its_report_transfer_table_render_and_exports_are_made(user_campaign, tmp_path, capsys):
    from mjshift.render import RenderError, choose_backend

    directory, _ = user_campaign
    assert main(["transfer", str(directory), "--no-progress", "--nthread", "2"]) == 0
    assert "10 champions: median transfer" in capsys.readouterr().out
    assert (directory / "transfer.csv").is_file()
    assert main(["report", str(directory), "--resamples", "100"]) == 0
    report = (directory / "report" / "report.md").read_text()
    assert "| box_0_2_0_4_0_1 | 2 | 2 |" in report and "| front_foot | 2 | 2 |" in report
    assert (directory / "report" / "transfer_summary.csv").is_file()
    assert (directory / "report" / "shapes" / "front_foot.png").is_file()
    champion = directory / "recovery/front_foot/shape/controller_0/champion.npz"
    assert main(["export", str(champion), "--out", str(tmp_path / "hardware")]) == 0
    assert (tmp_path / "hardware" / "design.vxa").is_file() and (tmp_path / "hardware" / "grouped.vxa").is_file()
    assert main(["export-mjcf", str(champion), "--out", str(tmp_path / "mjcf")]) == 0
    assert (tmp_path / "mjcf" / "scene.xml").is_file() and (tmp_path / "mjcf" / "drive.py").is_file()
    capsys.readouterr()
    try:
        choose_backend()
    except RenderError as error:
        pytest.skip(f"no offscreen rendering here: {error}")
    videos = tmp_path / "videos"
    assert main(["render", str(directory), "--best", "--out", str(videos), "--no-progress", "--width", "96",
                 "--height", "72", "--fps", "5"]) == 0
    assert "6 champions of" in capsys.readouterr().out and (videos / "contact_sheet.png").is_file()


def test_bad_bodies_and_damages_end_in_one_line_and_write_nothing(tmp_path, capsys, refused, vxa_body):
    body = str(vxa_body(tmp_path / "tray.vxa", tray_grid()))
    pieces = np.zeros((6, 4, 3), bool)
    pieces[0:2] = pieces[3:6] = True
    np.savez(tmp_path / "empty.npz", occupied=np.zeros((4, 4, 3), bool))
    np.savez(tmp_path / "pieces.npz", occupied=pieces)
    np.savez(tmp_path / "huge.npz", occupied=np.ones((64, 64, 8), bool))
    np.savez(tmp_path / "everything.npz", remove=np.ones((10, 4, 3), bool))
    nan = tmp_path / "nan.vxa"
    nan.write_text((tmp_path / "tray.vxa").read_text().replace("<Y_Voxels>4", "<Y_Voxels>nan"))
    directory = tmp_path / "campaign"
    cases = [
        (["--body", str(tmp_path / "empty.npz"), "--damage", "0:1,0:1,0:1"], "has no voxels"),
        (["--body", str(tmp_path / "pieces.npz"), "--damage", "0:1,0:1,0:1"], "2 pieces of 36, 24 voxels"),
        (["--body", str(nan), "--damage", "0:1,0:1,0:1"], "<Y_Voxels> (at Structure/Y_Voxels) must be finite, got 'nan'"),
        (["--body", str(tmp_path / "huge.npz"), "--damage", "0:1,0:1,0:1"], "32768 voxels is more than a body"),
        (["--body", body, "--damage", str(tmp_path / "everything.npz")], "removes every voxel of the body 'tray'"),
        (["--body", body, "--damage", "0:10,0:4,0:3"], "removes every voxel of the body 'tray' (104)"),
        (["--body", body, "--damage", "4:6,:,:"], "leaves the body 'tray' in 2 pieces of 42, 42 voxels"),
        (["--body", body], "give its damages with --damage"),
        (["--body", body, "--damage", "one_leg"], "cut of the quadruped's 6 x 6 x 5 grid"),
        (["--body", body, "--damage", "0:2,:,0:1", "0:2,:,0:1"], "damages must have distinct names"),
        (["--body", body, "--damage", "0:2,:,0:1", "--controllers", "3"], "n_controllers must lie in 1..2 (2 half"),
        (["--damage", "one_leg", "--scenarios", "all_legs"], "--scenarios and --damage both choose"),
        (["--body", "octopus", "--damage", "0:1,0:1,0:1"], "unknown body 'octopus'"),
    ]
    for argv, message in cases:
        line = refused(["campaign", str(directory), "--preset", "smoke", *argv], capsys)
        assert message in line, (argv, line)
        assert not directory.exists(), argv


# -- campaigns recorded before bodies and damages were data -------------------------------------------------------

DESIGN_DIGESTS = {"smoke": (56, "7c4010c558dc387e"), "demo": (3, "97e29a0d21f31d90"),
                  "quick": (76, "e86b16486118fc4c"), "study": (222, "c78d1c7ce52acd99"),
                  "paper": (370, "94334bb661e354ba")}
"""Per preset: runs, and the sha256 (first 16 hex digits) of one line per run "path seed pretrain_run quarter_turns
n_voxels sha1(occupied)[:8]", computed by the code before issue 29 (commit 77eb7c7)."""


def test_the_presets_runs_seeds_turns_and_bodies_are_unchanged():
    for name, preset in PRESETS.items():
        lines = [f"{s.path} {s.seed(preset.seed)} {s.pretrain_run} {s.quarter_turns} {s.structure.n_voxels} "
                 f"{hashlib.sha1(s.structure.occupied.tobytes()).hexdigest()[:8]}" for s in design(preset)]
        assert (len(lines), hashlib.sha256("\n".join(lines).encode()).hexdigest()[:16]) == DESIGN_DIGESTS[name]


def test_a_record_without_body_or_damages_reads_as_the_quadruped_and_the_papers_damages():
    """A campaign.json written before issue 29 (a running study's among them) has no preset.body or
    preset.damages: it compares equal to the same preset now, so it resumes unchanged."""
    for preset in (STUDY, SMOKE, replace(SMOKE, scenarios=("one_leg", "all_legs"))):
        now = configuration(preset)
        before = json.loads(json.dumps(now))
        del before["preset"]["body"], before["preset"]["damages"]
        assert with_added_preset_fields(before) == now
        assert now["preset"]["body"] == body_record(QUADRUPED)
        assert now["preset"]["damages"] == {name: damage_record(QUADRUPED, DAMAGES[name]) for name in preset.scenarios}

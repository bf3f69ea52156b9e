import argparse
import csv
from dataclasses import replace
import json

import numpy as np
import pytest

from mjshift.cli.models import add_export_arguments, cli_export
from mjshift.export import command
from mjshift.export.command import design_output_folder, export_design
from mjshift.export.output import ExportError
from mjshift.export.pressure import BLUE
from mjshift.export.transfer import TransferRefused
from mjshift.export.vxa import read_vxa, write_vxa
from mjshift.physics import SHAPE_RECOVERY
from mjshift.robot import Robot
from mjshift.structure import damage
from mjshift.units import CM

SHORT = replace(SHAPE_RECOVERY, duration=0.7, beam=replace(SHAPE_RECOVERY.beam, dt_frac=0.9))
FILES = ["design.vxa", "design_pressures.csv", "design_pressures.json", "grouped.vxa", "grouped_pressures.csv",
         "grouped_pressures.json"]


@pytest.fixture(scope="module")
def robot():
    body = damage("three_legs")
    rng = np.random.default_rng(11)
    return Robot(body, rng.uniform(0.25, 2.0, body.n_voxels) * CM, body.coords[:, 0] / 6, label="tucker")


def test_export_writes_design_and_grouped_files(robot, tmp_path):
    report = export_design(robot, SHORT, tmp_path, membrane=BLUE, inlet_count=44, threshold=0.0, nthread=1)
    assert [p.name for p in report.files] == FILES and all(p.exists() for p in report.files)
    assert report.check.passed and report.grouping.n_inlets == 1
    assert read_vxa(tmp_path / "design.vxa", base=SHORT).robot.structure == robot.structure
    grouped = read_vxa(tmp_path / "grouped.vxa", base=SHORT).robot
    np.testing.assert_allclose(grouped.rest_size, report.grouping.robot.rest_size, rtol=1e-11)
    with (tmp_path / "grouped_pressures.csv").open() as f:
        rows = list(csv.DictReader(f))
    on_line = [r for r in rows if r["inlet"] == "1"]
    assert len(on_line) == 44 and len({r["pressure_kpa"] for r in on_line}) == 1
    design = json.loads((tmp_path / "design_pressures.json").read_text())
    assert design["membrane"]["name"] == BLUE.name and len(design["voxels"]) == robot.n_voxels
    text = report.summary()
    assert "transfer ratio" in text and "cost of grouping" in text and "inlet 1: 44 voxels" in text
    # one vocabulary: the grouping and the grouped design's pressures count the same voxels with the same words
    counts = report.grouped_plan.counts()
    assert counts["inflate"] == 44 and counts["atmospheric"] == robot.n_voxels - 44 and counts["deflate"] == 0
    both = f"{counts['atmospheric']} atmospheric, {counts['deflate']} to deflate"
    grouping_line, grouped_plan_line = [line for line in text.splitlines() if line.startswith("grouped: ")]
    assert both in grouping_line and both in grouped_plan_line and "on 1 inlet," in grouped_plan_line
    assert "punctured (nominal)" not in text and "air line(s)" not in text
    legend = [line for line in text.splitlines() if line.startswith("actions: ")]
    assert legend == ["actions: inflate = larger than the nominal 1 cm: on an inlet, held at the pressure given; "
                      "atmospheric = the nominal 1 cm: on no inlet, punctured (pierced, open to the air), resting at "
                      "1 cm; deflate = designed below 1 cm: no pressure holds it there, so it is punctured too and "
                      "rests at 1 cm"]
    assert json.loads((tmp_path / "grouped_pressures.json").read_text())["actions"]["atmospheric"].startswith(
        "the nominal 1 cm: on no inlet, punctured")


def test_refused_export_writes_nothing(robot, tmp_path):
    out = tmp_path / "out"
    with pytest.raises(TransferRefused, match="export refused"):
        export_design(robot, SHORT, out, threshold=1e6, n_inlets=0, nthread=1)
    assert not out.exists()
    forced = export_design(robot, SHORT, out, threshold=1e6, n_inlets=0, force=True, nthread=1)
    assert not forced.check.passed and forced.grouping is None
    assert [p.name for p in forced.files] == FILES[:3]
    with pytest.raises(ValueError, match="n_inlets"):
        export_design(robot, SHORT, out, n_inlets=-1)


def test_cli_entry_point(robot, tmp_path, capsys):
    source = write_vxa(robot, SHORT, tmp_path / "tucker.vxa")
    parser = argparse.ArgumentParser()
    add_export_arguments(parser)
    args = parser.parse_args([str(source), "--out", str(tmp_path / "a"), "--membrane", "blue", "--inlets", "2",
                              "--max-pressure", "2", "--threshold", "0", "--nthread", "1"])
    assert cli_export(args) == 0
    captured = capsys.readouterr()
    printed = captured.out
    assert "transfer ratio" in printed and "above the 2 kPa maximum" in printed and "inlet 2:" in printed
    stages = [line.split(": ", 1)[1] for line in captured.err.splitlines()]  # progress, one line per stage
    assert stages[0].startswith("cross-check") and stages[2].startswith("grouped onto 2 inlet") and stages[-1] == "done"
    refused = parser.parse_args([str(source), "--out", str(tmp_path / "b"), "--threshold", "1e6", "--inlets", "0",
                                 "--duration", "0.5", "--nthread", "1"])
    assert cli_export(refused) == 2
    assert "export refused" in capsys.readouterr().err and not (tmp_path / "b").exists()


def test_the_output_folder_is_checked_before_any_work(robot, tmp_path):
    design = write_vxa(robot, SHORT, tmp_path / "design.vxa")
    assert design_output_folder(design, tmp_path / "new" / "out") == tmp_path / "new" / "out"
    with pytest.raises(ExportError, match="would replace the design"):
        design_output_folder(design, tmp_path)
    with pytest.raises(ExportError, match="is a file; give a folder"):
        design_output_folder(tmp_path / "other.vxa", design)


def test_the_command_line_names_moved_to_the_cli_still_import_from_here():
    assert (command.add_export_arguments, command.cli_export) == (add_export_arguments, cli_export)
    with pytest.raises(AttributeError):
        command.no_such_name

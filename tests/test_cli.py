from dataclasses import replace

import pytest

from mjshift.cli import main
from mjshift.physics import PRETRAIN


def test_simulate_prints_the_displacement(capsys):
    assert main(["simulate", "--structure", "three_quarter_body", "--phase", "x-wave"]) == 0
    out = capsys.readouterr().out
    assert "three_quarter_body (35 voxels)" in out and "displacement" in out


def test_bad_arguments_are_refused_with_a_message(capsys):
    with pytest.raises(SystemExit) as exit:
        main(["simulate", "--rest-size", "5"])
    assert exit.value.code == 2
    assert capsys.readouterr().err.splitlines()[-1].endswith("--rest-size: must lie in [0.25, 2] cm, got 5 cm")


def test_crosscheck_prints_a_table_and_writes_csv(tmp_path, capsys, monkeypatch):
    import mjshift.cli.robots as cli

    monkeypatch.setitem(cli.PRESETS, "short", replace(PRETRAIN, duration=0.6))
    code = main(["crosscheck", "--structure", "three_quarter_body", "--robots", "3", "--physics", "short",
                 "--csv", str(tmp_path / "c.csv")])
    assert code == 0
    out = capsys.readouterr().out
    assert "Spearman" in out and "controller 2" in out
    assert (tmp_path / "c.csv").read_text().count("\n") == 4


def test_report_command_on_a_synthetic_campaign(tmp_path, capsys):
    from mjshift.report.synthetic import example_finals, write_synthetic_campaign

    campaign = write_synthetic_campaign(tmp_path / "c", example_finals(3), n_controllers=3, n_pretrain=2,
                                        generations={"pretrain": 3, "recovery": 2, "size_effect": 3},
                                        big_finals=[0.6, 0.7])
    assert main(["report", str(campaign), "--resamples", "50"]) == 0
    assert (campaign / "report" / "report.md").exists()
    assert "report" in capsys.readouterr().out


def test_export_command_writes_pressures_and_vxa(tmp_path, capsys):
    import numpy as np

    from mjshift.export.vxa import write_vxa
    from mjshift.physics import SHAPE_RECOVERY
    from mjshift.robot import Robot
    from mjshift.structure import damage
    from mjshift.units import CM

    body = damage("three_quarter_body")
    robot = Robot(body, rest_size=np.where(body.coords[:, 2] == 4, 1.6 * CM, CM), phase=body.coords[:, 0] / 6)
    design = write_vxa(robot, SHAPE_RECOVERY, tmp_path / "design.vxa")
    code = main(["export", str(design), "--out", str(tmp_path / "out"), "--duration", "0.6", "--force",
                 "--inlets", "0"])
    assert code == 0
    written = {p.name for p in (tmp_path / "out").iterdir()}
    assert {"design.vxa", "design_pressures.csv", "design_pressures.json"} <= written

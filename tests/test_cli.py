from dataclasses import replace
import filecmp
from pathlib import Path

from mjshift.cli import main
from mjshift.physics import PRETRAIN

REPO = Path(__file__).resolve().parents[1]


def test_export_mjcf_regenerates_the_committed_models(tmp_path, capsys):
    assert main(["export-mjcf", "--out", str(tmp_path)]) == 0
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*.xml"))
    assert len(written) == 10
    committed = REPO / "models"
    for rel in written:
        assert filecmp.cmp(tmp_path / rel, committed / rel, shallow=False), (
            f"models/{rel} is stale: run `mjshift export-mjcf --out models/`")
    assert "quadruped.xml" in capsys.readouterr().out


def test_simulate_prints_the_displacement(capsys):
    assert main(["simulate", "--structure", "three_quarter_body", "--phase", "x-wave"]) == 0
    out = capsys.readouterr().out
    assert "three_quarter_body (35 voxels)" in out and "displacement" in out


def test_bad_arguments_are_refused_with_a_message(capsys):
    assert main(["simulate", "--rest-size", "5"]) == 2
    assert "rest_size must lie in" in capsys.readouterr().err


def test_crosscheck_prints_a_table_and_writes_csv(tmp_path, capsys, monkeypatch):
    import mjshift.cli as cli

    monkeypatch.setitem(cli.PRESETS, "short", replace(PRETRAIN, duration=0.6))
    code = main(["crosscheck", "--structure", "three_quarter_body", "--robots", "3", "--physics", "short",
                 "--csv", str(tmp_path / "c.csv")])
    assert code == 0
    out = capsys.readouterr().out
    assert "Spearman" in out and "controller 2" in out
    assert (tmp_path / "c.csv").read_text().count("\n") == 4

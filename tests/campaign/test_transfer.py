"""transfer.csv: every champion of a real tiny campaign in MuJoCo and in the reference beam model, resumed, checked."""

import json
import math
import shutil
from dataclasses import replace

import numpy as np
import pytest

import mjshift.campaign.transfer as transfer_module
from mjshift.campaign import load_champion, run_campaign, save_champion
from mjshift.campaign.presets import preset
from mjshift.campaign.runner import open_campaign
from mjshift.campaign.transfer import transfer_campaign
from mjshift.records.transfer_table import relative_performance
from mjshift.records.layout import TRANSFER_FILE, RunKey
from mjshift.records.transfer_table import (
    COLUMNS,
    TransferError,
    TransferRow,
    TransferTable,
    champion_digest,
    read_transfer,
)
from mjshift.cli import main
from mjshift.simulate import beam, mujoco

PRESET = preset("smoke", scenarios=("all_legs",), options=("control", "shape"), n_controllers=1, size_effect_runs=1)
"""Four runs: pretrain/run_0, recovery/all_legs/{control,shape}/controller_0 and size_effect/big/run_0; 0.6 s."""
RUNS = ["pretrain/run_0", "recovery/all_legs/control/controller_0", "recovery/all_legs/shape/controller_0",
        "size_effect/big/run_0"]


def quiet(line):
    pass


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    directory = tmp_path_factory.mktemp("tiny") / "campaign"
    run_campaign(directory, PRESET, nthread=1, report=quiet)
    return directory


@pytest.fixture(scope="module")
def transferred(campaign, tmp_path_factory):
    """A copy of the campaign with its transfer.csv, and the lines transfer_campaign reported."""
    directory = tmp_path_factory.mktemp("transferred") / "campaign"
    shutil.copytree(campaign, directory)
    lines = []
    table = transfer_campaign(directory, nthread=1, report=lines.append)
    return directory, table, lines


@pytest.fixture
def copy(transferred, tmp_path):
    """A fresh copy of the transferred campaign, for tests that change it."""
    shutil.copytree(transferred[0], tmp_path / "campaign")
    return tmp_path / "campaign"


class Spy:
    """Counts the robots each engine simulates (and can interrupt the n-th MuJoCo call)."""

    def __init__(self, monkeypatch, interrupt_at=None):
        self.mujoco, self.beam, self.calls = [], [], 0
        real_mujoco, real_beam = mujoco.evaluate, beam.evaluate

        def mujoco_spy(robots, physics, nthread=0):
            self.calls += 1
            if self.calls == interrupt_at:
                raise KeyboardInterrupt
            self.mujoco += list(robots)
            return real_mujoco(robots, physics, nthread=nthread)

        def beam_spy(robots, physics, **kwargs):
            self.beam += list(robots)
            return real_beam(robots, physics, **kwargs)

        monkeypatch.setattr(mujoco, "evaluate", mujoco_spy)
        monkeypatch.setattr(beam, "evaluate", beam_spy)


def test_every_champion_gets_a_row_with_both_engines_at_the_recorded_physics(transferred):
    directory, table, lines = transferred
    assert [row.run for row in table.rows] == RUNS
    assert lines == [f"transfer: 4 champions simulated now, 0 unchanged since the last call; written "
                     f"{directory / TRANSFER_FILE}"]
    record = json.loads((directory / "campaign.json").read_text())
    for row in table.rows:
        champion = load_champion(directory / row.run / "champion.npz")
        kind = {"pretrain": "pretrain", "size_effect": "big"}.get(row.experiment, row.option)
        assert row.option == kind and record["configuration"]["physics"][kind]["duration"] == 0.6
        assert (row.experiment, row.scenario, row.controller) == (
            champion.metadata["experiment"], champion.metadata["scenario"], champion.metadata["controller"])
        assert row.champion_cm == champion.fitness > 0
        assert row.mujoco_cm == pytest.approx(champion.fitness, abs=1e-9)  # the engine has not changed
        assert not row.mujoco_diverged and not row.reference_diverged
        assert row.reference_cm > 0 and row.reference_cm != row.mujoco_cm
        assert row.transfer == pytest.approx(row.reference_cm / row.mujoco_cm, rel=1e-12)
        assert row.champion_digest == champion_digest(directory / row.run / "champion.npz")
        # the reference ran with this preset's physics for the run's kind (0.6 s, not the presets' 4.4 s)
        (expected,) = beam.evaluate([champion.robot()], PRESET.physics(kind))
        assert row.reference_cm == expected.displacement
    assert read_transfer(directory / TRANSFER_FILE) == table


def test_the_file_has_the_documented_columns_and_reads_back_bit_for_bit(transferred):
    directory, table, _ = transferred
    lines = (directory / TRANSFER_FILE).read_text().splitlines()
    assert lines[0] == ",".join(COLUMNS) and len(lines) == 1 + len(RUNS)
    first = dict(zip(COLUMNS, lines[1].split(",")))
    assert first["run"] == "pretrain/run_0" and first["mujoco_diverged"] == "false"
    assert float(first["reference_cm"]) == table.rows[0].reference_cm
    assert not list(directory.glob("*.tmp")) and not list(directory.glob(".*.tmp"))


def test_a_second_call_simulates_nothing_and_rewrites_the_same_table(copy, monkeypatch):
    before = (copy / TRANSFER_FILE).read_bytes()
    spy = Spy(monkeypatch)
    lines = []
    table = transfer_campaign(copy, report=lines.append)
    assert (spy.mujoco, spy.beam) == ([], [])
    assert lines[-1].startswith("transfer: 0 champions simulated now, 4 unchanged")
    assert [row.run for row in table.rows] == RUNS
    assert (copy / TRANSFER_FILE).read_bytes() == before


def test_a_deleted_row_is_recomputed_alone(copy, transferred, monkeypatch):
    path = copy / TRANSFER_FILE
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(lines[:2] + lines[3:]))  # drop recovery/all_legs/control/controller_0
    assert [row.run for row in read_transfer(path).rows] == [RUNS[0], *RUNS[2:]]
    spy = Spy(monkeypatch)
    table = transfer_campaign(copy, report=quiet)
    assert len(spy.mujoco) == len(spy.beam) == 1
    assert spy.mujoco[0].structure.name == "all_legs"
    assert table == transferred[1]
    assert path.read_bytes() == (transferred[0] / TRANSFER_FILE).read_bytes()


def test_a_changed_champion_is_recomputed_and_its_stored_fitness_kept(copy, transferred, monkeypatch):
    run = "recovery/all_legs/control/controller_0"
    file = copy / run / "champion.npz"
    champion = load_champion(file)
    save_champion(file, replace(champion, phase=np.where(champion.occupied, champion.phase + 0.25, 0.0)))
    spy = Spy(monkeypatch)
    table = transfer_campaign(copy, report=quiet)
    assert len(spy.mujoco) == len(spy.beam) == 1
    old = {row.run: row for row in transferred[1].rows}
    new = {row.run: row for row in table.rows}
    assert [r for r in RUNS if new[r] != old[r]] == [run]
    changed = new[run]
    assert changed.champion_digest == champion_digest(file) != old[run].champion_digest
    assert changed.champion_cm == champion.fitness  # the fitness the file stores, not the new simulation
    (expected,) = mujoco.evaluate([load_champion(file).robot()], PRESET.physics("control"))
    assert changed.mujoco_cm == expected.displacement != pytest.approx(champion.fitness, abs=1e-6)


def test_ctrl_c_leaves_the_rows_done_so_far_and_a_later_call_finishes(copy, transferred, monkeypatch):
    (copy / TRANSFER_FILE).unlink()
    spy = Spy(monkeypatch, interrupt_at=3)
    with pytest.raises(KeyboardInterrupt):
        transfer_campaign(copy, report=quiet, chunk_size=1)
    partial = read_transfer(copy / TRANSFER_FILE)
    assert len(partial.rows) == 2 and all(row in transferred[1].rows for row in partial.rows)
    monkeypatch.undo()
    spy = Spy(monkeypatch)
    assert transfer_campaign(copy, report=quiet) == transferred[1]
    assert len(spy.mujoco) == 2


def test_an_unreadable_champion_is_skipped_with_a_note_and_a_vanished_one_dropped(copy):
    (copy / RUNS[2] / "champion.npz").write_bytes(b"not an npz file")
    (copy / RUNS[3] / "champion.npz").unlink()
    lines = []
    table = transfer_campaign(copy, report=lines.append)
    assert [row.run for row in table.rows] == RUNS[:2]
    assert lines[0].startswith(f"skipped {copy / RUNS[2] / 'champion.npz'}: ")
    assert "not a readable champion file" in lines[0] and "\n" not in lines[0]
    assert [row.run for row in read_transfer(copy / TRANSFER_FILE).rows] == RUNS[:2]


@pytest.mark.parametrize("edit, message", [
    (lambda lines: lines[:2] + ["garbled,row\n"] + lines[3:], r"transfer.csv, line 3: expected 13 fields, got 2"),
    (lambda lines: ["run,transfer\n"] + lines[1:], r"transfer.csv, line 1: expected the header"),
    (lambda lines: lines[:1] + [lines[1].replace(",false,", ",maybe,", 1)] + lines[2:],
     r"line 2: mujoco_diverged must be true or false, got 'maybe'"),
    (lambda lines: lines[:1] + [lines[1].replace("pretrain,intact", "recovery,intact", 1)] + lines[2:],
     r"line 2: experiment, scenario, option and controller do not match run pretrain/run_0"),
    (lambda lines: lines + lines[1:2], r"line 6: run pretrain/run_0 appears twice"),
    (lambda lines: lines[:1] + [lines[1].replace(",mujoco\n", ",bullet\n")] + lines[2:],
     r"line 2: engine must be one of mujoco, warp, got 'bullet'"),
])
def test_a_corrupt_transfer_csv_is_refused_naming_file_and_line(copy, edit, message):
    path = copy / TRANSFER_FILE
    path.write_text("".join(edit(path.read_text().splitlines(keepends=True))))
    with pytest.raises(TransferError, match=message):
        read_transfer(path)
    with pytest.raises(TransferError, match=message):
        transfer_campaign(copy, report=quiet)


def test_a_file_written_before_the_engine_column_reads_as_mujoco_and_is_kept(copy, transferred, monkeypatch):
    from mjshift.records.transfer_table import OLD_COLUMNS

    path = copy / TRANSFER_FILE
    lines = path.read_text().splitlines()
    assert lines[0] == ",".join(OLD_COLUMNS) + ",engine" and all(line.endswith(",mujoco") for line in lines[1:])
    path.write_text("".join(line.rpartition(",")[0] + "\n" for line in lines))  # the file as 0.1 wrote it
    assert read_transfer(path) == transferred[1]
    spy = Spy(monkeypatch)
    assert transfer_campaign(copy, report=quiet) == transferred[1]  # a MuJoCo C campaign: every row still holds
    assert (spy.mujoco, spy.beam) == ([], [])
    assert path.read_bytes() == (transferred[0] / TRANSFER_FILE).read_bytes()  # rewritten with the column


def test_the_recorded_engine_decides_and_rows_of_another_engine_are_recomputed(copy, transferred, monkeypatch):
    """A campaign recorded as evolved in Warp is transferred through mjshift.simulate.warp's evaluate (a stand-in
    that counts the robots and runs MuJoCo C, so no Warp is needed here), and --engine mujoco goes back."""
    import mjshift.simulate.warp as warp_module

    record = json.loads((copy / "campaign.json").read_text())
    record["configuration"]["preset"]["engine"] = "warp"
    (copy / "campaign.json").write_text(json.dumps(record))
    in_warp, in_c = [], mujoco.evaluate

    def warp_stand_in(robots, physics, nthread=0):
        in_warp.extend(robots)
        return in_c(robots, physics, nthread=1)

    monkeypatch.setattr(warp_module, "_IMPORT_ERROR", None)
    monkeypatch.setattr(warp_module, "evaluate", warp_stand_in)
    spy = Spy(monkeypatch)
    lines = []
    table = transfer_campaign(copy, report=lines.append)
    assert len(in_warp) == len(spy.beam) == len(RUNS) and spy.mujoco == []  # every row was MuJoCo C's
    assert lines[-1].startswith("transfer: 4 champions simulated now (in MuJoCo Warp and the beam model), 0 unchanged")
    assert [row.engine for row in table.rows] == ["warp"] * len(RUNS)
    assert [replace(row, engine="mujoco") for row in table.rows] == list(transferred[1].rows)
    assert read_transfer(copy / TRANSFER_FILE) == table
    in_warp.clear()
    assert transfer_campaign(copy, report=quiet) == table and in_warp == []  # resumes in the recorded engine
    assert transfer_campaign(copy, engine="mujoco", report=quiet) == transferred[1]
    assert len(spy.mujoco) == len(RUNS) and in_warp == []
    with pytest.raises(ValueError, match="engine must be one of mujoco, warp, got 'beam'"):
        transfer_campaign(copy, engine="beam")


def test_relative_performance_pairs_each_recovery_run_with_its_pretraining_champion(transferred):
    directory, table, _ = transferred
    rows = {row.run: row for row in table.rows}
    relatives = relative_performance(table, n_pretrain=1)
    assert [r.run for r in relatives] == RUNS[1:3]
    for relative in relatives:
        row, paired = rows[relative.run], rows["pretrain/run_0"]
        assert relative.pretrain_run == "pretrain/run_0"
        assert relative.reference == pytest.approx(row.reference_cm / paired.reference_cm, rel=1e-12)
        # in MuJoCo it is the campaign's own relative performance (curves.csv: champion / paired champion)
        assert relative.mujoco == pytest.approx(row.champion_cm / paired.champion_cm, rel=1e-9)


def _row(run, mujoco_cm, reference_cm, diverged=False):
    key = RunKey.parse(run)
    ratio = math.nan if diverged or mujoco_cm == 0 else reference_cm / mujoco_cm
    return TransferRow(run, *key, champion_cm=mujoco_cm, mujoco_cm=mujoco_cm,
                       reference_cm=math.nan if diverged else reference_cm, transfer=ratio, mujoco_diverged=False,
                       reference_diverged=diverged, champion_digest="0123456789abcdef")


def test_pairing_uses_c_modulo_n_pretrain_and_nan_without_a_usable_partner():
    table = TransferTable((
        _row("pretrain/run_0", 10.0, 5.0), _row("pretrain/run_1", 20.0, 0.0),
        _row("recovery/one_leg/shape/controller_2", 8.0, 4.0),   # pairs with run 0
        _row("recovery/one_leg/shape/controller_3", 8.0, 4.0),   # pairs with run 1: reference 0 cm there
        _row("recovery/one_leg/control/controller_5", 8.0, 4.0),  # pairs with run 1
    ))
    relatives = {r.run: r for r in relative_performance(table, n_pretrain=2)}
    shape2, shape3 = relatives["recovery/one_leg/shape/controller_2"], relatives["recovery/one_leg/shape/controller_3"]
    assert (shape2.pretrain_run, shape2.mujoco, shape2.reference) == ("pretrain/run_0", 0.8, 0.8)
    assert (shape3.pretrain_run, shape3.mujoco) == ("pretrain/run_1", 0.4) and math.isnan(shape3.reference)
    assert relatives["recovery/one_leg/control/controller_5"].pretrain_run == "pretrain/run_1"
    assert [r.run for r in relative_performance(TransferTable(table.rows[2:]), 2)] == list(relatives)
    assert all(math.isnan(r.mujoco) for r in relative_performance(TransferTable(table.rows[2:]), 2))
    with pytest.raises(ValueError, match="n_pretrain must be at least 1"):
        relative_performance(table, 0)


def test_table_statistics_and_summary_on_known_ratios():
    ratios = [1.0, 0.9, 0.6, 0.3]
    rows = [_row(f"recovery/all_legs/shape/controller_{i}", 10.0, 10.0 * r) for i, r in enumerate(ratios)]
    rows += [_row("recovery/all_legs/control/controller_0", 10.0, 2.0, diverged=True),
             _row("recovery/all_legs/control/controller_1", 10.0, 2.0)]
    table = TransferTable(tuple(rows))
    assert table.median == pytest.approx(0.6) and table.min == pytest.approx(0.2)
    assert table.fraction_at_least(0.8) == pytest.approx(2 / 6)  # the diverged row counts as not reaching it
    kinds = table.by_kind()
    shape, control = kinds[("recovery", "all_legs", "shape")], kinds[("recovery", "all_legs", "control")]
    assert (shape.runs, shape.with_ratio, shape.median, shape.min) == (4, 4, pytest.approx(0.75), pytest.approx(0.3))
    assert (control.runs, control.with_ratio, control.median) == (2, 1, pytest.approx(0.2))
    assert table.summary() == ("6 champions: median transfer 0.6, min 0.2; 2 (33%) at least 0.8, 2 below 0.5; "
                               "1 without a ratio (a diverged engine or no MuJoCo motion)")
    assert "all_legs    shape     4     0.75      0.3" in table.kind_table()
    empty = TransferTable(())
    assert math.isnan(empty.median) and math.isnan(empty.fraction_at_least(0.8))
    assert empty.summary() == "no champions in the table"


def test_missing_directories_records_and_champions_are_refused(tmp_path):
    with pytest.raises(TransferError, match="does not exist"):
        transfer_campaign(tmp_path / "nowhere")
    (tmp_path / "bare").mkdir()
    with pytest.raises(TransferError, match="not a campaign directory: no campaign.json"):
        transfer_campaign(tmp_path / "bare")
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "campaign.json").write_text('{"design": {}}')
    with pytest.raises(TransferError, match="not a readable campaign record"):
        transfer_campaign(tmp_path / "bad")
    open_campaign(tmp_path / "new", PRESET, "test")
    with pytest.raises(TransferError, match="has no champions yet: no run of its campaign has finished"):
        transfer_campaign(tmp_path / "new")
    assert not (tmp_path / "new" / TRANSFER_FILE).exists()


def test_the_cli_prints_the_summary_and_refuses_in_one_line(copy, tmp_path, capsys):
    assert main(["transfer", str(copy), "--nthread", "1"]) == 0
    out = capsys.readouterr().out
    assert "transfer: 0 champions simulated now, 4 unchanged" in out
    assert "4 champions: median transfer" in out and "recovery             all_legs    shape     1" in out
    open_campaign(tmp_path / "new", PRESET, "test")
    (tmp_path / "bare").mkdir()
    for directory, message in ((tmp_path / "nowhere", "does not exist"),
                               (tmp_path / "bare", "no campaign.json"),
                               (tmp_path / "new", "has no champions yet")):
        assert main(["transfer", str(directory)]) == 2
        captured = capsys.readouterr()
        assert captured.err.startswith(f"mjshift transfer: {directory}") and message in captured.err
        assert captured.err.count("\n") == 1 and "Traceback" not in captured.err and captured.out == ""


def test_the_cli_exits_130_on_ctrl_c_with_one_line(copy, capsys, monkeypatch):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(transfer_module, "transfer_campaign", interrupted)
    assert main(["transfer", str(copy)]) == 130
    err = capsys.readouterr().err
    assert err.startswith("interrupted: ") and "transfer.csv holds the rows done so far" in err
    assert err.count("\n") == 1


def test_a_campaign_directory_in_use_is_refused_by_the_library_and_the_cli(tmp_path, lock_holder, capsys):
    from mjshift.records import LockError

    open_campaign(tmp_path / "busy", PRESET, "test")
    holder = lock_holder(tmp_path / "busy")
    with pytest.raises(LockError, match=f"in use by process {holder.pid} "):
        transfer_campaign(tmp_path / "busy")
    assert main(["transfer", str(tmp_path / "busy")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"mjshift transfer: {tmp_path / 'busy'} is in use by process {holder.pid} ")
    assert err.count("\n") == 1 and "wait for it to finish or stop it" in err
    assert not (tmp_path / "busy" / TRANSFER_FILE).exists()

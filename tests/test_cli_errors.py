"""The campaign commands (demo, campaign, presets, report, transfer) as a user meets them: every refusal is one line
on stderr with status 2 and no traceback, before anything is measured, simulated or written; Ctrl-C at start-up
is one line with 130; the plan's hours come from a measurement here; every option has help and its default."""

import argparse
import importlib
import io
import shutil
import time
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import replace

import pytest

from mjshift.campaign import DEMO, PRESETS, SMOKE
from mjshift.campaign.design import FALLBACK_SPEED, Speed, measure_speed
from mjshift.campaign.runner import open_campaign
from mjshift.cli import main, parser

ARGS = ["--preset", "smoke", "--scenarios", "three_quarter_body", "--options", "shape", "--no-progress"]
"""A 4-run campaign: pretraining, two shape recoveries of one body, one size-effect run (about 5 s)."""
COMMANDS = ("demo", "campaign", "presets", "report", "transfer")
DESIGN = importlib.import_module("mjshift.campaign.design")  # the module (mjshift.campaign.design is the function)


@pytest.fixture
def no_measurement(monkeypatch):
    """Fails the test if the machine's speed is measured (refusals come first; a finished campaign skips it)."""
    monkeypatch.setattr(DESIGN, "measure_speed", lambda *a, **k: pytest.fail("measured the speed"))


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A finished campaign made by the command line, and what it printed."""
    directory = tmp_path_factory.mktemp("finished") / "c"
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        assert main(["campaign", str(directory), *ARGS]) == 0, err.getvalue()
    return directory, out.getvalue()


# -- report -----------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("contents, message", [
    (None, "does not exist"),
    ([], "is not a campaign directory: no campaign.json"),
    (["notes.txt"], "is not a campaign directory: no campaign.json"),
])
def test_report_on_a_directory_without_a_campaign(tmp_path, capsys, contents, message, refused):
    directory = tmp_path / "d"
    if contents is not None:
        directory.mkdir()
        for name in contents:
            (directory / name).write_text("not a campaign")
    assert refused(["report", str(directory)], capsys) == f"mjshift report: {directory} {message}"
    assert not (directory / "report").exists()


def test_report_onto_an_existing_file_is_refused_before_anything_is_read(tmp_path, capsys, refused):
    (tmp_path / "taken").write_text("mine")
    line = refused(["report", str(tmp_path / "missing"), "--out", str(tmp_path / "taken")], capsys)
    assert line == f"mjshift report: {tmp_path / 'taken'} is a file; the report is a folder of files: give --out a " \
                   "folder (new or existing)"
    assert (tmp_path / "taken").read_text() == "mine"


@pytest.mark.parametrize("option, value, message", [
    ("--alpha", "2", "must lie strictly between 0 and 1, got 2"),
    ("--alpha", "0", "must lie strictly between 0 and 1, got 0"),
    ("--alpha", "nan", "must be finite, got 'nan'"),
    ("--resamples", "0", "must be >= 1, got 0"),
    ("--seed", "-1", "must be >= 0, got -1"),
])
def test_report_values_are_checked_by_argparse(tmp_path, capsys, option, value, message, refused):
    line = refused(["report", str(tmp_path), option, value], capsys)
    assert line == f"mjshift report: error: argument {option}: {message}"


# -- campaign, demo, transfer: values -------------------------------------------------------------------------

@pytest.mark.parametrize("argv", [["campaign", "DIR"], ["demo", "--out", "DIR"], ["transfer", "DIR"]])
def test_a_negative_thread_count_is_refused(tmp_path, capsys, argv, refused):
    argv = [str(tmp_path / "c") if a == "DIR" else a for a in argv]
    line = refused([*argv, "--nthread", "-3"], capsys)
    assert line.endswith("error: argument --nthread: must be >= 0 (0: all CPUs), got -3")
    assert not (tmp_path / "c").exists()


@pytest.mark.parametrize("extra, message", [
    (["--controllers", "0"], "mjshift campaign: error: argument --controllers: must be >= 1, got 0"),
    (["--controllers", "9"], "mjshift campaign: n_controllers must lie in 1..4 (4 quarter-turns of each of the 1 "
                             "pretraining runs), got 9"),
    (["--transfer-aware", "-1"], "mjshift campaign: transfer_aware must lie in 0..4 (population + immigrants: the "
                                 "new robots of a generation), got -1"),
    (["--transfer-aware", "99"], "mjshift campaign: transfer_aware must lie in 0..4 (population + immigrants: the "
                                 "new robots of a generation), got 99"),
    (["--transfer-penalty", "-1"], "mjshift campaign: error: argument --transfer-penalty: must be >= 0, got -1"),
    (["--chunk-size", "0", "--backend", "dask"], "mjshift campaign: error: argument --chunk-size: must be >= 1, got 0"),
    (["--connect-timeout", "0"], "mjshift campaign: error: argument --connect-timeout: must be > 0, got 0"),
    (["--set", "mujoco.timestep"], "mjshift campaign: --set takes [KIND:]FIELD=VALUE, e.g. mujoco.timestep=4e-4; got "
                                   "'mujoco.timestep'"),
])
def test_campaign_values_are_refused_in_one_line(tmp_path, capsys, no_measurement, extra, message, refused):
    assert refused(["campaign", str(tmp_path / "c"), "--preset", "smoke", *extra], capsys) == message
    assert not (tmp_path / "c").exists()


@pytest.mark.parametrize("extra, named", [
    (["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler only applies"),
    (["--chunk-size", "4"], "--chunk-size only applies"),
    (["--scheduler", "tcp://127.0.0.1:8786", "--chunk-size", "4"], "--scheduler and --chunk-size only apply"),
])
@pytest.mark.parametrize("plan", [[], ["--plan"]])
def test_dask_options_without_the_dask_backend_are_refused(
        tmp_path, capsys, no_measurement, extra, named, plan, refused,
):
    line = refused(["campaign", str(tmp_path / "c"), *ARGS, *extra, *plan], capsys)
    assert line.startswith(f"mjshift campaign: {named} with --backend dask (evaluations run here otherwise)")
    assert not (tmp_path / "c").exists()


def test_a_scheduler_that_is_down_is_one_line_naming_it_within_the_timeout(tmp_path, capsys, no_measurement, refused):
    pytest.importorskip("distributed")
    start = time.perf_counter()
    line = refused(["campaign", str(tmp_path / "c"), *ARGS, "--backend", "dask", "--scheduler", "tcp://127.0.0.1:1",
                    "--connect-timeout", "1"], capsys)
    assert time.perf_counter() - start < 20
    assert line == ("mjshift campaign: no Dask scheduler answered at tcp://127.0.0.1:1 within 1 s: start one there "
                    "(`dask scheduler`, then `dask worker tcp://127.0.0.1:1` where the work should run) or check the "
                    "address")
    assert not (tmp_path / "c").exists()
    line = refused(["campaign", str(tmp_path / "c"), *ARGS, "--backend", "dask", "--scheduler", "nohost"], capsys)
    assert line.startswith("mjshift campaign: 'nohost' is not a Dask scheduler address (") and "tcp://HOST:8786" in line


# -- campaign directories -------------------------------------------------------------------------------------

def test_a_campaign_on_a_file_is_refused(tmp_path, capsys, no_measurement, refused):
    (tmp_path / "f").write_text("mine")
    assert refused(["campaign", str(tmp_path / "f"), *ARGS], capsys) == (
        f"mjshift campaign: {tmp_path / 'f'} is a file, not a campaign directory: give a directory (a new one starts "
        "a campaign, an existing one is resumed)")
    assert (tmp_path / "f").read_text() == "mine"


def test_another_configuration_names_the_decisive_differences_first(tmp_path, capsys, no_measurement):
    directory = tmp_path / "c"
    open_campaign(directory, DEMO, "test")
    before = (directory / "campaign.json").read_bytes()
    assert main(["campaign", str(directory), *ARGS]) == 2
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert captured.out == "" and "Traceback" not in captured.err
    assert lines[0].startswith(f"mjshift campaign: {directory} holds a campaign with another configuration (preset "
                               "'demo' there, 'smoke' now; ")
    assert lines[0].endswith("refusing to mix runs: use a new directory, or the settings it was made with")
    assert lines[1:4] == ["  preset.name: 'demo' there, 'smoke' now",
                          "  preset.scenarios: ['all_legs'] there, ['three_quarter_body'] now",
                          "  preset.options: ['control', 'shape'] there, ['shape'] now"]
    assert len(lines) == 7 and lines[-1].startswith("  and ") and lines[-1].endswith(f"see {directory}/campaign.json")
    assert all("(absent)" not in line for line in lines)
    assert (directory / "campaign.json").read_bytes() == before


def test_a_physics_difference_is_named_after_the_setting_that_made_it(tmp_path, capsys, no_measurement):
    directory = tmp_path / "c"
    open_campaign(directory, replace(SMOKE, scenarios=("three_quarter_body",), options=("shape",)), "test")
    assert main(["campaign", str(directory), *ARGS, "--set", "mujoco.timestep=4e-4"]) == 2
    lines = capsys.readouterr().err.splitlines()
    assert lines[1] == "  preset.physics_settings: [] there, [['mujoco.timestep', 0.0004]] now"
    assert lines[2] == "  physics.pretrain.mujoco.timestep: 0.0005 there, 0.0004 now"


def test_a_garbled_run_log_is_named(finished, tmp_path, capsys, no_measurement, refused):
    directory = tmp_path / "c"
    shutil.copytree(finished[0], directory)
    log = directory / "recovery/three_quarter_body/shape/controller_1/log.csv"
    log.write_bytes(b"gen,id,fitness\nxx,1,2\n\xff\x00")
    line = refused(["campaign", str(directory), *ARGS], capsys)
    assert line.startswith(f"mjshift campaign: {log} is not a readable run log (")
    assert line.endswith(f"move that run's folder {log.parent} away to run it again")


def test_ctrl_c_during_start_up_is_one_line_and_130(tmp_path, capsys, monkeypatch, refused):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(DESIGN, "measure_speed", interrupted)
    line = refused(["campaign", str(tmp_path / "c"), *ARGS], capsys, status=130)
    assert line == "mjshift campaign: interrupted before the campaign started; nothing was run"
    assert not (tmp_path / "c").exists()
    assert refused(["demo", "--out", str(tmp_path / "d"), "--no-progress"], capsys, status=130) == (
        "mjshift demo: interrupted before the campaign started; nothing was run")


# -- the estimate -----------------------------------------------------------------------------------------------

def test_the_plan_is_priced_here_unless_nothing_runs_here(finished, capsys, monkeypatch):
    directory, printed = finished
    assert "s per voxel-step, measured here just now (" in printed and "stored" not in printed
    measured = []
    monkeypatch.setattr(DESIGN, "measure_speed", lambda preset, nthread=0: measured.append(preset.name) or Speed(
        1e-6, "measured here just now (test)", 1e-7, "the compiled reference measured here just now (test)"))
    assert main(["campaign", str(directory), *ARGS]) == 0  # finished: nothing is measured
    out = capsys.readouterr().out
    assert "stored, measured on a 2-core machine with one core busy elsewhere; every run is done already" in out
    assert measured == []
    assert main(["campaign", str(directory.parent / "new"), *ARGS, "--plan"]) == 0  # not inside the campaign
    assert "(MuJoCo at 1e-06 s per voxel-step, measured here just now (test); " in capsys.readouterr().out
    assert main(["presets"]) == 0
    out = capsys.readouterr().out
    assert out.count("measured here just now (test)") == 2 * len(PRESETS) - 1  # smoke confirms nothing
    assert measured == ["smoke", "quick"]  # once for the plan, once for every preset


def test_the_speed_is_measured_in_well_under_two_seconds():
    start = time.perf_counter()
    speed = measure_speed(SMOKE, nthread=2)
    assert time.perf_counter() - start < 2.0
    assert 1e-9 < speed.seconds_per_voxel_step < 1e-3
    assert speed.source.startswith("measured here just now (2 quadrupeds on 2 threads: ")
    confirming = measure_speed(DEMO, nthread=2)  # its confirmations are timed too, on the path that runs them
    assert confirming.reference_source.startswith("the compiled reference measured here just now (2 quadrupeds: ")
    assert 1e-10 < confirming.reference_seconds_per_voxel_step < 1e-3


def test_the_estimate_scales_with_the_speed():
    from mjshift.campaign.design import cost_table, estimate

    twice = Speed(2 * FALLBACK_SPEED.seconds_per_voxel_step, "measured here just now (test)",
                  2 * FALLBACK_SPEED.reference_seconds_per_voxel_step, "twice the stored (test)")
    assert estimate(DEMO, twice)[-1].hours == pytest.approx(2 * estimate(DEMO)[-1].hours)
    assert "(MuJoCo at 1.8e-06 s per voxel-step, measured here just now (test); " in cost_table(DEMO, twice)


# -- help -------------------------------------------------------------------------------------------------------

def test_every_option_has_help_and_shows_its_default():
    commands = next(a for a in parser()._actions if isinstance(a, argparse._SubParsersAction)).choices
    for name in COMMANDS:
        command = commands[name]
        for action in command._actions:
            assert action.help, f"mjshift {name} {action.option_strings or action.dest} has no help"
        text = command.format_help()
        for action in command._actions:
            if action.option_strings and action.default not in (None, False, argparse.SUPPRESS):
                assert f"(default: {action.default})" in " ".join(text.split()), (name, action.dest)
    assert "about 5 minutes" not in parser().format_help()


# -- the report's best_shapes.png -------------------------------------------------------------------------------

@pytest.mark.parametrize("n_scenarios", [1, 2, 9])
def test_the_best_shapes_title_clears_the_panel_titles(tmp_path, monkeypatch, n_scenarios):
    """The figure title sits above every panel's two-line title (a demo campaign has one panel)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from mjshift.report import shapes
    from mjshift.report.load import load_campaign
    from mjshift.report.synthetic import example_finals, write_synthetic_campaign

    finals = example_finals(3)
    keep = list(dict.fromkeys(scenario for scenario, _ in finals))[:n_scenarios]
    campaign = write_synthetic_campaign(tmp_path / "c", {k: v for k, v in finals.items() if k[0] in keep},
                                        n_controllers=3, n_pretrain=2, big_finals=[0.6],
                                        generations={"pretrain": 3, "recovery": 2, "size_effect": 3})
    figures = {}

    def keep_figure(figure, stem):
        figures[stem.name] = figure
        return []

    monkeypatch.setattr(shapes, "save_figure", keep_figure)
    shapes.best_shapes_figures(load_campaign(campaign), tmp_path / "report")
    figure = figures["best_shapes"]
    renderer = FigureCanvasAgg(figure).get_renderer()
    figure.draw(renderer)
    title = figure._suptitle.get_window_extent(renderer)
    panels = [axes for axes in figure.axes if axes.get_title()]
    assert len(panels) == n_scenarios
    assert all(title.y0 > axes.title.get_window_extent(renderer).y1 for axes in panels)

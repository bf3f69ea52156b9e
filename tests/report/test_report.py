"""The report on synthetic campaigns with a known answer: tables, figures, partial and smoke-sized campaigns."""

import csv
from dataclasses import replace
import json
from math import comb

import numpy as np
import pytest

from mjshift.report import example_finals, report_main, write_synthetic_campaign
from mjshift.report.load import load_campaign
from mjshift.report.tables import recovery_records, recovery_rows
from mjshift.structure import DAMAGES

GENERATIONS = {"pretrain": 6, "recovery": 5, "size_effect": 6}
N = 8
RESAMPLES = 200
FIGURES = ["recovery", "size_effect", "best_shapes"] + [f"shapes/{scenario}" for scenario in DAMAGES]


def _read_csv(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


@pytest.fixture(scope="module")
def full_report(tmp_path_factory):
    """The paper's answer: shape beats control in every scenario but two_adjacent_legs (equal there); the enlarged
    quadruped moves as far as the original (40-47 cm, mean 43.5), and shape after the all-legs cut (1.5-1.57 of the
    paired champion's, 60-74 cm) beats both."""
    finals = example_finals(N)
    finals[("all_legs", "shape")] = list(1.5 + 0.01 * np.arange(N))
    path = write_synthetic_campaign(tmp_path_factory.mktemp("full"), finals, n_controllers=N, n_pretrain=N,
                                    generations=GENERATIONS, big_finals=[1.0] * N)
    return report_main(path, n_resamples=RESAMPLES)


def test_results_table_has_the_known_winners_u_and_corrected_p(full_report):
    rows = {row["scenario"]: row for row in _read_csv(full_report.out_dir / "results.csv")}
    assert list(rows) == list(DAMAGES)
    for scenario, row in rows.items():
        assert (row["n_shape"], row["n_control"]) == (str(N), str(N))
        if scenario == "two_adjacent_legs":
            assert float(row["u_shape"]) == N * N / 2
            assert float(row["p_bonferroni"]) == 1.0
            assert row["winner"] == "neither"
        else:
            assert float(row["u_shape"]) == N * N
            assert float(row["p_bonferroni"]) == pytest.approx(9 * 2 / comb(2 * N, N), rel=1e-5)
            assert float(row["rank_biserial"]) == 1.0
            assert row["winner"] == "shape"
        shape_low = {"two_adjacent_legs": 0.7, "all_legs": 1.5}.get(scenario, 0.9)
        assert float(row["mean_shape"]) == pytest.approx(shape_low + 0.01 * (N - 1) / 2, abs=1e-6)
        control_low = 0.7 if scenario == "two_adjacent_legs" else 0.5
        assert float(row["hodges_lehmann_shift"]) == pytest.approx(shape_low - control_low, abs=1e-6)
        assert float(row["ci_low_shape"]) <= float(row["mean_shape"]) <= float(row["ci_high_shape"])
    markdown = (full_report.out_dir / "results.md").read_text()
    assert markdown.count("| shape |") == 8 and markdown.count("| neither |") == 1
    assert "Bonferroni x9" in markdown


def test_size_effect_table(full_report):
    rows = {row["label"]: row for row in _read_csv(full_report.out_dir / "size_effect.csv")}
    original, big = rows["original quadruped (control)"], rows["enlarged quadruped (control)"]
    assert float(original["mean_cm"]) == float(big["mean_cm"]) == pytest.approx(40 + (N - 1) / 2)
    assert rows["enlarged quadruped (control) vs original quadruped (control)"]["winner"] == "neither"
    for other in ("enlarged", "original"):
        test = rows[f"all_legs cut (shape) vs {other} quadruped (control)"]
        assert float(test["u"]) == N * N and test["winner"] == "all_legs cut (shape)"
    # no ties with the original's 40-47 cm: the exact p, times 3 comparisons
    exact = rows["all_legs cut (shape) vs original quadruped (control)"]["p_bonferroni"]
    assert float(exact) == pytest.approx(3 * 2 / comb(2 * N, N), rel=1e-5)


def test_every_figure_is_written_as_png_and_svg(full_report):
    for stem in FIGURES:
        png = full_report.out_dir / f"{stem}.png"
        svg = full_report.out_dir / f"{stem}.svg"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000, stem
        assert b"<svg" in svg.read_bytes()[:1000] and svg.stat().st_size > 5000, stem
        assert png in full_report.files and svg in full_report.files
    text = (full_report.out_dir / "report.md").read_text()
    assert "Nothing: every expected run reached its last generation." in text
    assert full_report.missing == () and "campaign complete" in full_report.summary()


def test_a_figure_drawn_again_is_the_same_file(full_report, tmp_path):
    from mjshift.report.figures import size_effect_figure

    campaign = load_campaign(full_report.out_dir.parent)
    written = [size_effect_figure(campaign, tmp_path / name / "size_effect", n_resamples=RESAMPLES)
               for name in ("first", "second")]
    for first, second in zip(*written):
        assert first.read_bytes() == second.read_bytes(), first.name


def test_same_seed_same_numbers(full_report):
    campaign = load_campaign(full_report.out_dir.parent)
    first = recovery_records(recovery_rows(campaign, n_resamples=RESAMPLES, seed=3))
    assert first == recovery_records(recovery_rows(campaign, n_resamples=RESAMPLES, seed=3))


def test_partial_campaign_reports_what_is_missing(tmp_path):
    """Control runs of half_leg absent, one shape run of one_leg stopped early, no size-effect runs."""
    finals = example_finals(4)
    finals[("half_leg", "control")] = []
    stop_at = {("recovery", "one_leg", "shape", 3): 1}
    path = write_synthetic_campaign(tmp_path / "partial", finals, n_controllers=4, n_pretrain=4,
                                    generations=GENERATIONS, big_finals=[], n_size_effect=4, stop_at=stop_at)
    report = report_main(path, tmp_path / "out", n_resamples=RESAMPLES)
    assert "recovery/half_leg/control: 0 of 4 runs present (missing 0-3)" in report.missing
    assert "recovery/one_leg/shape: run 3 at generation 1 of 5" in report.missing
    assert "size_effect/intact/big: 0 of 4 runs present (missing 0-3)" in report.missing
    rows = {row["scenario"]: row for row in _read_csv(tmp_path / "out" / "results.csv")}
    half_leg = rows["half_leg"]
    assert (half_leg["n_control"], half_leg["mean_control"], half_leg["u_shape"], half_leg["winner"]) == (
        "0", "n/a", "n/a", "n/a")
    assert rows["one_leg"]["n_shape"] == "4"
    text = (tmp_path / "out" / "report.md").read_text()
    assert "- recovery/half_leg/control: 0 of 4 runs present (missing 0-3)" in text
    assert "| half_leg | 4 | 0 | " in text
    for stem in ("recovery", "best_shapes"):
        assert (tmp_path / "out" / f"{stem}.png").stat().st_size > 0
    # the size-effect runs the design asks for have not logged: one line instead of a table of zeros and n/a
    assert "## Size effect" in text and "No enlarged-quadruped run has logged a generation yet" in text
    assert "![size effect]" not in text and "| original quadruped (control) |" not in text
    assert not any((tmp_path / "out" / name).exists() for name in ("size_effect.png", "size_effect.csv"))


def test_smoke_sized_campaign_with_one_run_per_cell(tmp_path):
    """Two scenarios, one controller each, one generation: every CI is n/a, nothing crashes."""
    finals = {("all_legs", "shape"): [0.8], ("all_legs", "control"): [0.4],
              ("one_leg", "shape"): [0.6], ("one_leg", "control"): [0.6]}
    path = write_synthetic_campaign(tmp_path / "smoke", finals, n_controllers=1, n_pretrain=1, preset="smoke",
                                    generations={"pretrain": 1, "recovery": 1, "size_effect": 1}, big_finals=[1.0])
    report = report_main(path, n_resamples=RESAMPLES)
    assert report.missing == ()
    rows = {row["scenario"]: row for row in _read_csv(report.out_dir / "results.csv")}
    assert list(rows) == ["all_legs", "one_leg"]
    assert rows["all_legs"]["ci_low_shape"] == "n/a" and rows["all_legs"]["winner"] == "neither"
    assert float(rows["all_legs"]["p_bonferroni"]) == 1.0  # p = 1 with one run each, times 2 scenarios, capped
    results = (report.out_dir / "results.md").read_text()
    assert "Bonferroni x2" in results and "| 0.800 (one run: no CI) |" in results and "[n/a]" not in results
    assert (report.out_dir / "shapes" / "one_leg.svg").stat().st_size > 0


def test_the_header_names_the_code_that_finished_the_champions_when_it_changed(tmp_path):
    """A campaign resumed under later code: the report names each code version and how many champions it
    finished; where every champion was finished by the code that started it, the header says nothing more."""
    from mjshift.records.champion import load_champion, save_champion
    from mjshift.records.layout import RunKey

    finals = {("all_legs", "shape"): [0.8], ("all_legs", "control"): [0.4]}
    path = write_synthetic_campaign(tmp_path / "resumed", finals, n_controllers=1, n_pretrain=1, preset="smoke",
                                    generations={"pretrain": 1, "recovery": 1, "size_effect": 1}, big_finals=[1.0])
    header = (report_main(path, n_resamples=RESAMPLES).out_dir / "report.md").read_text().splitlines()[2]
    assert "champions finished by" not in header
    file = RunKey.recovery("all_legs", "shape", 0).champion_path(path)
    champion = load_champion(file)
    save_champion(file, replace(champion, metadata={**champion.metadata, "code_version": "0.2.0 (later)"}))
    header = (report_main(path, n_resamples=RESAMPLES).out_dir / "report.md").read_text().splitlines()[2]
    assert " when it started; champions finished by synthetic (3), 0.2.0 (later) (1);" in header


def test_campaign_before_any_run(tmp_path):
    path = tmp_path / "fresh"
    path.mkdir()
    design = {"scenarios": ["all_legs"], "options": ["shape", "control"], "n_pretrain": 2, "n_controllers": 2,
              "generations": {"pretrain": 3, "recovery": 3, "size_effect": 3}}
    (path / "campaign.json").write_text(json.dumps({"preset": "smoke", "config": {}, "code_version": "0",
                                                    "design": design}))
    report = report_main(path, n_resamples=RESAMPLES)
    assert "no curves.csv yet: no run has logged a generation" in report.missing
    assert "recovery/all_legs/shape: no scored runs, no picture" in report.missing
    text = (report.out_dir / "report.md").read_text().split("## Best shape per scenario")[0]
    assert "No recovery run has logged a generation yet (see What is missing)." in text
    assert "| all_legs | 0 | 0 |" not in text and "n/a" not in text.split("## What is missing")[1]
    for name in ("results.md", "results.csv", "recovery.png", "size_effect.md", "size_effect.png",
                 "best_shapes.png"):
        assert not (report.out_dir / name).exists(), name
    assert not [path.name for path in report.files if path.stem in ("results", "recovery", "size_effect")]


def _titles(monkeypatch):
    """The figure titles ci_title gives while a report is written, in order (recovery, then size effect)."""
    from mjshift.report import figures

    titles, original = [], figures.ci_title
    monkeypatch.setattr(figures, "ci_title", lambda *args, **kwargs: titles.append(original(*args, **kwargs))
                        or titles[-1])
    return titles


def test_a_demo_sized_campaign_leaves_out_what_it_did_not_run(tmp_path, monkeypatch):
    """The demo's design: one scenario, one run per option, one pretraining run, no size-effect runs. Its report
    has no size-effect section (no "0 | n/a" rows), no size-effect files (an earlier report's are removed), and its
    figure says it has no CI instead of claiming 99 % CIs."""
    finals = {("all_legs", "shape"): [1.2], ("all_legs", "control"): [0.9]}
    path = write_synthetic_campaign(tmp_path / "demo", finals, n_controllers=1, n_pretrain=1, preset="demo",
                                    generations={"pretrain": 3, "recovery": 2, "size_effect": 0}, big_finals=[])
    out = tmp_path / "demo" / "report"
    out.mkdir()
    for name in ("size_effect.png", "size_effect.svg", "size_effect.csv", "size_effect.md"):
        (out / name).write_text("an earlier report's")
    titles = _titles(monkeypatch)
    report = report_main(path, n_resamples=RESAMPLES)
    text = (out / "report.md").read_text().split("## Best shape per scenario")[0]  # the sections before shapes
    assert report.missing == () and "Size effect" not in text and "size_effect" not in text
    assert "| 0 |" not in text and "n/a" not in text.split("## What is missing")[1]
    assert "| all_legs | 1 | 1 | 1.200 (one run: no CI) | 0.900 (one run: no CI) |" in text
    assert not any((out / name).exists() for name in ("size_effect.png", "size_effect.svg", "size_effect.csv",
                                                       "size_effect.md"))
    assert titles == ["Relative displacement, no CI (one run) (demo)"]
    assert (out / "recovery.png").stat().st_size > 0


def test_figure_titles_and_legends_say_where_there_is_no_ci(monkeypatch, tmp_path):
    from matplotlib.figure import Figure

    from mjshift.report.figures import ci_title, plot_band

    assert ci_title("relative displacement", [8, 8], "paper") == "Mean relative displacement with 99% CIs (paper)"
    assert ci_title("relative displacement", [1, 0, 1], "demo") == "Relative displacement, no CI (one run) (demo)"
    assert ci_title("displacement", [1, 3], "quick", prefix="Size effect: ") == (
        "Size effect: mean displacement with 99% CIs where n > 1 (quick)")
    assert ci_title("displacement", [1], "demo", prefix="Size effect: ") == (
        "Size effect: displacement, no CI (one run) (demo)")
    campaign = load_campaign(write_synthetic_campaign(
        tmp_path / "c", {("all_legs", "shape"): [1.2, 1.3], ("all_legs", "control"): [0.9]}, n_controllers=2,
        n_pretrain=1, generations={"pretrain": 2, "recovery": 2, "size_effect": 2}, big_finals=[1.0]))
    axes = Figure().subplots()
    assert plot_band(axes, campaign.cell("recovery", "all_legs", "control"), "relative", "blue", "control", 50, 0) == 1
    assert plot_band(axes, campaign.cell("recovery", "all_legs", "shape"), "relative", "red", "shape", 50, 0) == 2
    assert plot_band(axes, [], "relative", "red", "none", 50, 0) == 0
    assert axes.get_legend_handles_labels()[1] == ["control (n = 1, no CI)", "shape (n = 2)"]
    titles = _titles(monkeypatch)
    report_main(campaign.path, n_resamples=RESAMPLES)
    assert titles == ["Mean relative displacement with 99% CIs where n > 1 (synthetic)",
                      "Size effect: mean displacement with 99% CIs where n > 1 (synthetic)"]
    # the size-effect table: its one-run groups and the Bonferroni family of the comparisons it has
    size = (campaign.path / "report" / "size_effect.md").read_text()
    assert "| enlarged quadruped (control) | 1 |" in size and "(one run: no CI)" in size
    assert "Bonferroni x3" in size

"""The report's "The paper's claims" section: verdicts on synthetic campaigns with a known answer (shape ahead,
equal, reversed, runs missing), the Bonferroni factor, the reference read from transfer.csv, the diversity of
the champions' genes, and the section in report.md of the smoke campaign and of a committed transfer campaign."""

import csv
import dataclasses
import math
from math import comb
from pathlib import Path

import numpy as np
import pytest

from mjshift.records.transfer_table import relative_performance
from mjshift.records.champion import load_champion, save_champion
from mjshift.records.campaign_file import read_record, write_record
from mjshift.records.layout import TRANSFER_FILE
from mjshift.records.transfer_table import TransferRow, TransferTable, read_transfer, write_transfer
from mjshift.report import example_finals, report_main, write_synthetic_campaign
from mjshift.report.claims import (
    CONFIRMED, CONTRADICTED, CSV_FILE, HOLDS, NOT_MEASURED, NOT_SIGNIFICANT, REFERENCE, TITLE, VERDICTS, Diversity,
    all_claims, claim_diverse_shapes, claim_legless_surpasses_predamage, claim_no_size_effect,
    claim_shape_beats_control, claims_section, diversity_rows, mujoco_samples, phase_distance,
    random_phase_distance, reference_samples,
)
from mjshift.report.load import champion_path, load_campaign
from mjshift.structure import DAMAGES

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "experiments/results/transfer/confirmed_k2_penalty1_default_seed2032"
GENERATIONS = {"pretrain": 3, "recovery": 2, "size_effect": 3}
N = 8
RESAMPLES = 200


def _campaign(path, finals, n=N, big=(1.0,) * N, n_pretrain=N):
    write_synthetic_campaign(path, finals, n_controllers=n, n_pretrain=n_pretrain, generations=GENERATIONS,
                             big_finals=list(big))
    return load_campaign(path)


def _finals(shape, control, n=N, scenarios=tuple(DAMAGES)):
    steps = 0.01 * np.arange(n)
    finals = {}
    for scenario in scenarios:
        finals[(scenario, "shape")] = list(shape + steps)
        finals[(scenario, "control")] = list(control + steps)
    return finals


def _by_engine(claims, number, scope=None):
    return {claim.engine: claim for claim in claims
            if claim.number == number and (scope is None or claim.scope == scope)}


# --- claim 1: shape vs control per scenario -----------------------------------------------------------------


@pytest.mark.parametrize("shape, control, verdict", [(0.9, 0.5, HOLDS), (0.7, 0.7, NOT_SIGNIFICANT),
                                                     (0.5, 0.9, CONTRADICTED)])
def test_shape_ahead_equal_and_reversed_give_their_verdicts(tmp_path, shape, control, verdict):
    campaign = _campaign(tmp_path, _finals(shape, control))
    summary, *rows = claim_shape_beats_control(mujoco_samples(campaign), campaign.design.scenarios,
                                               n_resamples=RESAMPLES)
    assert summary.scope == "all scenarios" and summary.verdict == verdict
    assert [row.scope for row in rows] == list(DAMAGES)
    for row in rows:
        assert row.verdict == verdict and row.n == (N, N) and row.bonferroni == 9
        assert row.effect == pytest.approx(shape - control, abs=1e-9)
        if verdict == NOT_SIGNIFICANT:
            assert row.p == 1.0 and row.rank_biserial == 0.0
        else:
            assert row.p == pytest.approx(9 * 2 / comb(2 * N, N), rel=1e-6)
            assert row.ci_low <= row.effect <= row.ci_high
            assert row.rank_biserial == (1.0 if verdict == HOLDS else -1.0)


def test_most_of_the_nine_and_never_worse(tmp_path):
    """Eight scenarios ahead and one tie holds; one scenario reversed contradicts "never worse"."""
    finals = example_finals(N)
    campaign = _campaign(tmp_path / "most", finals)
    summary, *rows = claim_shape_beats_control(mujoco_samples(campaign), campaign.design.scenarios,
                                               n_resamples=RESAMPLES)
    assert summary.verdict == HOLDS and summary.effect == 8
    assert {row.scope: row.verdict for row in rows}["two_adjacent_legs"] == NOT_SIGNIFICANT
    finals[("half_body", "shape")], finals[("half_body", "control")] = (finals[("half_body", "control")],
                                                                      finals[("half_body", "shape")])
    campaign = _campaign(tmp_path / "one_reversed", finals)
    summary, *rows = claim_shape_beats_control(mujoco_samples(campaign), campaign.design.scenarios,
                                               n_resamples=RESAMPLES)
    assert {row.scope: row.verdict for row in rows}["half_body"] == CONTRADICTED
    assert summary.verdict == CONTRADICTED and "control ahead in 1" in summary.note
    finals = _finals(0.9, 0.5, scenarios=tuple(DAMAGES)[:4]) | _finals(0.7, 0.7, scenarios=tuple(DAMAGES)[4:])
    campaign = _campaign(tmp_path / "four", finals)
    summary, *_ = claim_shape_beats_control(mujoco_samples(campaign), campaign.design.scenarios,
                                            n_resamples=RESAMPLES)
    assert summary.verdict == NOT_SIGNIFICANT and summary.effect == 4  # 4 of 9 is not most


def test_the_bonferroni_factor_is_the_number_of_scenarios(tmp_path):
    """5 vs 5 completely separated: p = 2 / C(10, 5) = 0.0079 < 0.01 alone, 0.071 after x9."""
    n = 5
    campaign = _campaign(tmp_path, _finals(0.9, 0.5, n=n), n=n, big=(), n_pretrain=n)
    samples = mujoco_samples(campaign)
    _, *nine = claim_shape_beats_control(samples, campaign.design.scenarios, n_resamples=RESAMPLES)
    raw = 2 / comb(2 * n, n)
    assert raw < 0.01
    for row in nine:
        assert row.p == pytest.approx(9 * raw, rel=1e-6) and row.verdict == NOT_SIGNIFICANT
        assert "cannot decide" in row.note and "Bonferroni x9" in row.note
    summary, one = claim_shape_beats_control(samples, ("all_legs",), n_resamples=RESAMPLES)
    assert one.p == pytest.approx(raw, rel=1e-6) and one.verdict == HOLDS and one.bonferroni == 1
    assert summary.verdict == HOLDS  # one of one scenario


def test_missing_runs_are_not_measured(tmp_path):
    finals = _finals(0.9, 0.5)
    del finals[("one_leg", "control")]
    finals[("half_leg", "shape")] = []
    del finals[("all_legs", "shape")]
    campaign = _campaign(tmp_path, finals, big=())
    claims, _, _ = all_claims(campaign, n_resamples=RESAMPLES)
    mujoco = [claim for claim in claims if claim.engine == "MuJoCo"]
    per_scenario = {claim.scope: claim for claim in mujoco if claim.number == 1}
    for scenario in ("one_leg", "half_leg", "all_legs"):
        assert per_scenario[scenario].verdict == NOT_MEASURED and "no runs of" in per_scenario[scenario].note
    assert per_scenario["three_legs"].verdict == HOLDS
    assert per_scenario["all scenarios"].verdict == HOLDS and per_scenario["all scenarios"].n == (6,)  # 6 of 9
    assert _by_engine(claims, 2)["MuJoCo"].verdict == NOT_MEASURED
    assert _by_engine(claims, 3)["MuJoCo"].verdict == NOT_MEASURED
    for claim in claims:  # no transfer.csv: nothing in the reference
        assert claim.verdict in VERDICTS
        if claim.engine == REFERENCE:
            assert claim.verdict == NOT_MEASURED and "no transfer.csv" in claim.note


def test_no_run_at_all_is_not_measured_everywhere(tmp_path):
    campaign = _campaign(tmp_path, {(s, o): [] for s in DAMAGES for o in ("shape", "control")}, big=())
    claims, diversities, _ = all_claims(campaign, n_resamples=RESAMPLES)
    assert {claim.verdict for claim in claims if claim.scope == "all scenarios" or claim.number > 1} == {
        NOT_MEASURED}
    assert all(row.n_shape == row.n_control == 0 for row in diversities)


# --- claims 2 and 3 -----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("legless, verdict", [(1.5, HOLDS), (0.5, CONTRADICTED), (None, NOT_SIGNIFICANT)])
def test_the_legless_body_surpasses_predamage_speed(tmp_path, legless, verdict):
    finals = _finals(0.9, 0.5, scenarios=("all_legs",))
    finals[("all_legs", "shape")] = ([0.9, 1.1] * (N // 2) if legless is None
                                     else list(legless + 0.01 * np.arange(N)))
    claim = claim_legless_surpasses_predamage(mujoco_samples(_campaign(tmp_path, finals)), n_resamples=RESAMPLES)
    assert claim.verdict == verdict and claim.n == (N,) and claim.bonferroni == 1
    assert claim.effect == pytest.approx(np.mean(finals[("all_legs", "shape")]), abs=1e-6)
    assert claim.ci_low <= claim.effect <= claim.ci_high
    if verdict == HOLDS:
        assert claim.p == pytest.approx(0.5 ** N)  # one-sided, every value above 1


@pytest.mark.parametrize("big, verdict", [((1.0,) * N, HOLDS), ((1.5,) * N, CONTRADICTED),
                                          ((0.6,) * N, CONTRADICTED), ((1.0,), NOT_SIGNIFICANT)])
def test_the_size_effect_needs_an_interval_inside_the_margin_to_hold(tmp_path, big, verdict):
    """Pretraining ends at 40-47 cm (mean 43.5); an enlarged run at relative r ends at 43.5 r cm."""
    campaign = _campaign(tmp_path, _finals(0.9, 0.5, scenarios=("all_legs",)), big=big)
    claim = claim_no_size_effect(mujoco_samples(campaign), n_resamples=RESAMPLES)
    assert claim.verdict == verdict and claim.n == (len(big), N)
    assert claim.effect == pytest.approx(big[0] - 1, abs=1e-6)
    if verdict == NOT_SIGNIFICANT:
        assert "does not show there is none" in claim.note and math.isnan(claim.ci_low)
    if verdict == HOLDS:
        assert -0.1 <= claim.ci_low <= 0 <= claim.ci_high <= 0.1


def test_a_size_effect_of_three_against_three_cannot_decide(tmp_path):
    campaign = _campaign(tmp_path, _finals(0.9, 0.5, n=3, scenarios=("all_legs",)), n=3, big=(1.6, 1.7, 1.8),
                         n_pretrain=3)
    claim = claim_no_size_effect(mujoco_samples(campaign), n_resamples=RESAMPLES)
    assert claim.verdict == NOT_SIGNIFICANT and claim.p == pytest.approx(0.1)
    assert "smallest p this test can give is 0.1" in claim.note


# --- the reference ------------------------------------------------------------------------------------------------


def _write_transfer(campaign, reference_relative):
    """transfer.csv with every predamage champion at 10 cm in the reference and recovery run (s, o, c) at
    10 * reference_relative[(s, o)][c] cm; MuJoCo columns from the champions."""
    rows = []
    for key, run in campaign.runs.items():
        experiment, scenario, option, controller = key
        champion = load_champion(champion_path(campaign.path, key))
        relative = 1.0 if experiment != "recovery" else float(reference_relative[(scenario, option)][controller])
        reference = 10.0 * relative
        fitness = float(champion.fitness)
        rows.append(TransferRow(str(run.key.path), experiment, scenario, option, controller, fitness, fitness,
                                reference, reference / fitness, False, False, "0" * 16))
    write_transfer(Path(campaign.path) / TRANSFER_FILE, TransferTable(tuple(rows)))


def test_the_reference_verdicts_come_from_transfer_csv(tmp_path):
    """MuJoCo says shape ahead everywhere, the reference says the opposite: each engine keeps its own verdict."""
    campaign = _campaign(tmp_path, _finals(0.9, 0.5), big=(1.0,) * N)
    _write_transfer(campaign, _finals(0.5, 0.9))
    claims, _, sources = all_claims(campaign, n_resamples=RESAMPLES)
    assert [samples.engine for samples in sources] == [REFERENCE, "MuJoCo"]
    summary = _by_engine(claims, 1, "all scenarios")
    assert summary[REFERENCE].verdict == CONTRADICTED and summary["MuJoCo"].verdict == HOLDS
    row = _by_engine(claims, 1, "all_legs")
    assert row[REFERENCE].effect == pytest.approx(-0.4, abs=1e-9)
    assert row[REFERENCE].ci_low <= -0.4 <= row[REFERENCE].ci_high
    relatives = relative_performance(read_transfer(Path(campaign.path) / TRANSFER_FILE), N)
    expected = [r.reference for r in relatives if (r.scenario, r.option) == ("all_legs", "shape")]
    assert _by_engine(claims, 2)[REFERENCE].effect == pytest.approx(np.mean(expected))
    in_mujoco = [r.mujoco for r in relatives if (r.scenario, r.option) == ("all_legs", "shape")]
    assert _by_engine(claims, 2)["MuJoCo"].effect == pytest.approx(np.mean(in_mujoco))  # transfer.csv's mujoco_cm
    assert "mujoco_cm" in sources[1].source
    size = _by_engine(claims, 3)
    assert size[REFERENCE].n == (N, N) and size[REFERENCE].effect == pytest.approx(0.0)  # all at 10 cm
    assert size[REFERENCE].verdict == HOLDS


def test_a_confirmed_campaign_without_transfer_csv_calls_its_numbers_confirmed_fitness(tmp_path):
    """curves.csv of a confirmed campaign holds confirmed fitness, not MuJoCo displacements: labelled so."""
    campaign = _campaign(tmp_path, _finals(0.9, 0.5, scenarios=("all_legs",)), big=())
    record = read_record(tmp_path)
    record["configuration"] = {"preset": {"transfer_aware": 2}}
    write_record(tmp_path, record)
    claims, _, sources = all_claims(campaign, n_resamples=RESAMPLES)
    assert [samples.engine for samples in sources] == [REFERENCE, CONFIRMED]
    assert "not a MuJoCo displacement" in sources[1].source
    assert _by_engine(claims, 1, "all_legs")[CONFIRMED].verdict == HOLDS
    assert "MuJoCo" not in {claim.engine for claim in claims}
    header = report_main(campaign.path, tmp_path / "report", n_resamples=RESAMPLES).files[0].read_text()
    assert "each fitness is the confirmed fitness it selected on" in header


def test_a_reference_value_missing_is_left_out_and_said(tmp_path):
    campaign = _campaign(tmp_path, _finals(0.9, 0.5, scenarios=("all_legs",)), big=())
    reference = _finals(0.9, 0.5, scenarios=("all_legs",))
    reference[("all_legs", "shape")][0] = math.nan
    _write_transfer(campaign, reference)
    samples = reference_samples(campaign, read_transfer(Path(campaign.path) / TRANSFER_FILE))
    assert len(samples.group("all_legs", "shape")) == N - 1 and samples.left_out == 1
    assert "1 champions without a reference value" in samples.source


# --- claim 4: diversity -------------------------------------------------------------------------------------


def test_the_phase_distance_ignores_a_common_shift_and_random_genes_score_one():
    rng = np.random.default_rng(1)
    a = rng.random(100)
    assert phase_distance(a, np.mod(a + 0.37, 1.0)) == pytest.approx(0.0, abs=1e-12)
    assert phase_distance(a, a - 3.0) == pytest.approx(0.0, abs=1e-12)  # whole cycles
    b = rng.random(100)
    assert 0.15 < phase_distance(a, b) < 0.25
    assert random_phase_distance(100) == pytest.approx(phase_distance(a, b), rel=0.2)


def _set_genes(campaign, shape_sizes, control_phases):
    """Rewrites every recovery champion: shape champion c gets shape_sizes(c, occupied), control champion c
    control_phases(c, occupied)."""
    for key in campaign.runs:
        experiment, _, option, controller = key
        if experiment != "recovery":
            continue
        path = champion_path(campaign.path, key)
        champion = load_champion(path)
        occupied = champion.occupied
        if option == "shape":
            champion = dataclasses.replace(champion, rest_size=np.where(occupied, shape_sizes(controller, occupied), 0))
        else:
            champion = dataclasses.replace(champion, phase=np.where(occupied, control_phases(controller, occupied), 0))
        save_champion(path, champion)


def test_diverse_shapes_converged_control_holds_and_the_reverse_is_contradicted(tmp_path):
    rng = np.random.default_rng(2)
    base = rng.random((6, 6, 5))
    random_sizes = lambda c, occupied: rng.uniform(0.0025, 0.02, occupied.shape)  # noqa: E731
    random_phases = lambda c, occupied: rng.random(occupied.shape)  # noqa: E731
    one_gait = lambda c, occupied: np.mod(base + 0.1 * c, 1.0)  # noqa: E731  the same gait, shifted
    one_shape = lambda c, occupied: np.full(occupied.shape, 0.015)  # noqa: E731

    campaign = _campaign(tmp_path / "diverse", _finals(0.9, 0.5, n=4), n=4, n_pretrain=4)
    _set_genes(campaign, random_sizes, one_gait)
    rows, unreadable = diversity_rows(campaign)
    assert unreadable == 0 and [row.scenario for row in rows] == list(DAMAGES)
    for row in rows:
        assert (row.n_shape, row.n_control) == (4, 4)
        assert 0.8 < row.shape < 1.2 and row.control == pytest.approx(0.0, abs=1e-9)
    claim = claim_diverse_shapes(rows, n_resamples=RESAMPLES)
    assert claim.verdict == HOLDS and claim.n == (9,) and claim.p == pytest.approx(0.5 ** 9)

    campaign = _campaign(tmp_path / "reversed", _finals(0.9, 0.5, n=4), n=4, n_pretrain=4)
    _set_genes(campaign, one_shape, random_phases)
    rows, _ = diversity_rows(campaign)
    assert all(row.shape == 0.0 and 0.8 < row.control < 1.2 for row in rows)
    assert claim_diverse_shapes(rows, n_resamples=RESAMPLES).verdict == CONTRADICTED


def test_diversity_equal_or_unmeasured():
    equal = [Diversity(s, 4, 4, 1.0 + 0.01 * i * (-1) ** i, 1.0) for i, s in enumerate(DAMAGES)]
    assert claim_diverse_shapes(equal, n_resamples=RESAMPLES).verdict == NOT_SIGNIFICANT
    few = [Diversity(s, 1, 4, math.nan, 0.5) for s in DAMAGES]
    claim = claim_diverse_shapes(few, n_resamples=RESAMPLES)
    assert claim.verdict == NOT_MEASURED and claim.n == (0,)
    three = [Diversity(s, 4, 4, 1.0, 0.2) for s in tuple(DAMAGES)[:3]]
    claim = claim_diverse_shapes(three, n_resamples=RESAMPLES)
    assert claim.verdict == NOT_SIGNIFICANT and "cannot decide" in claim.note  # 3 scenarios: p >= 1/8


# --- the section in report.md -------------------------------------------------------------------------------


def _section(report):
    text = (report.out_dir / "report.md").read_text()
    assert text.count(TITLE) == 1
    return text[text.index(TITLE):]


def _claims_csv(report):
    with open(report.out_dir / CSV_FILE, newline="") as file:
        return list(csv.DictReader(file))


def test_the_section_is_in_the_report_of_a_synthetic_campaign(tmp_path):
    finals = example_finals(N)
    finals[("all_legs", "shape")] = list(1.5 + 0.01 * np.arange(N))
    path = write_synthetic_campaign(tmp_path / "c", finals, n_controllers=N, n_pretrain=N, generations=GENERATIONS,
                                    big_finals=[1.0] * N)
    report = report_main(path, tmp_path / "report", n_resamples=RESAMPLES)
    section = _section(report)
    assert report.out_dir / CSV_FILE in report.files
    assert section.splitlines()[2].startswith("Scale: population unknown (the paper: 50); 3 predamage and 2 "
                                              "postdamage generations (the paper: 1500 and 500); 8 controllers")
    assert "| 1. all scenarios | MuJoCo |" in section and "**holds**" in section
    assert "| 1. all scenarios | reference |" in section and "**not measured**" in section
    rows = _claims_csv(report)
    mujoco = {(row["claim"], row["scope"]): row for row in rows if row["row"] == "claim" and row["engine"] == "MuJoCo"}
    assert mujoco[("1", "all scenarios")]["verdict"] == HOLDS
    assert mujoco[("2", "all_legs, shape")]["verdict"] == HOLDS
    assert mujoco[("3", "intact quadruped, 2x vs 1x")]["verdict"] == HOLDS
    assert mujoco[("1", "two_adjacent_legs")]["verdict"] == NOT_SIGNIFICANT
    assert float(mujoco[("1", "half_leg")]["p_bonferroni"]) == pytest.approx(9 * 2 / comb(2 * N, N), rel=1e-5)
    assert {row["verdict"] for row in rows if row["row"] == "claim"} <= set(VERDICTS)
    assert len([row for row in rows if row["row"] == "diversity"]) == 9


def test_the_section_is_in_the_report_of_the_smoke_campaign(smoke, tmp_path):
    report = report_main(smoke[0], tmp_path / "report", n_resamples=RESAMPLES)
    section = _section(report)
    assert "population 3 (the paper: 50)" in section.splitlines()[2]
    assert "2 controllers per scenario and option" in section
    rows = [row for row in _claims_csv(report) if row["row"] == "claim"]
    assert {row["verdict"] for row in rows} <= set(VERDICTS)
    assert all(row["verdict"] == NOT_MEASURED for row in rows if row["engine"] == REFERENCE)  # no transfer.csv
    mujoco = {(row["claim"], row["scope"]): row for row in rows if row["engine"] == "MuJoCo"}
    assert mujoco[("1", "half_leg")]["n"] == "2 vs 2" and "cannot decide" in mujoco[("1", "half_leg")]["note"]
    assert mujoco[("1", "all scenarios")]["verdict"] == NOT_SIGNIFICANT  # 2 vs 2 cannot reach alpha
    assert mujoco[("3", "intact quadruped, 2x vs 1x")]["n"] == "1 vs 1"
    diversity = [row for row in _claims_csv(report) if row["row"] == "diversity"]
    assert all(row["n"] == "2 vs 2" and float(row["shape_diversity"]) >= 0 for row in diversity)


def test_the_section_is_in_the_report_of_a_committed_transfer_campaign(tmp_path):
    report = report_main(COMMITTED, tmp_path / "report", n_resamples=RESAMPLES)
    section = _section(report)
    assert "population 8 (the paper: 50); 20 predamage and 7 postdamage generations" in section
    assert "1 controller per scenario and option" in section
    rows = [row for row in _claims_csv(report) if row["row"] == "claim"]
    reference = {row["scope"]: row for row in rows if row["engine"] == REFERENCE and row["claim"] == "1"}
    relatives = relative_performance(read_transfer(COMMITTED / TRANSFER_FILE), 2)
    for scenario in DAMAGES:
        shape, control = (next(r.reference for r in relatives if (r.scenario, r.option) == (scenario, option))
                          for option in ("shape", "control"))
        assert float(reference[scenario]["effect"]) == pytest.approx(shape - control, rel=1e-5)
        assert reference[scenario]["verdict"] == NOT_SIGNIFICANT and reference[scenario]["n"] == "1 vs 1"
    assert reference["all scenarios"]["verdict"] == NOT_SIGNIFICANT
    size = [row for row in rows if row["claim"] == "3"]
    assert [row["verdict"] for row in size] == [NOT_MEASURED, NOT_MEASURED]  # no size-effect runs
    assert "no scenario has two champions of an option" in section


@pytest.mark.parametrize("directory", sorted(path.parent.name for path in COMMITTED.parent.glob("*/transfer.csv")))
def test_every_committed_transfer_campaign_gets_a_verdict_in_the_reference(directory, tmp_path):
    """Both engines are measured from transfer.csv, also in older campaigns without curves.csv."""
    campaign = load_campaign(COMMITTED.parent / directory)
    markdown, files = claims_section(campaign, tmp_path, n_resamples=RESAMPLES)
    claims, _, _ = all_claims(campaign, n_resamples=RESAMPLES)
    assert markdown.startswith(TITLE) and files == [tmp_path / CSV_FILE]
    assert {claim.verdict for claim in claims} <= set(VERDICTS)
    assert _by_engine(claims, 1, "all scenarios")[REFERENCE].verdict != NOT_MEASURED
    assert _by_engine(claims, 1, "all scenarios")["MuJoCo"].verdict != NOT_MEASURED

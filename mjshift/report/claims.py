"""The report's "The paper's claims" section: each claim of Kriegman et al. (RSS 2019), the test that decides it
at this campaign's scale, and the verdict, in the reference beam model (primary) and in MuJoCo (beside it).

The four claims (paper, Results):
  1. shapeshifting with the predamage controller kept recovers more than controller readaptation, "often better
     and never worse", significantly in most of the nine damage scenarios;
  2. after the all-legs cut, shape recovery surpasses the intact quadruped's predamage speed (relative > 1);
  3. the isometrically 2x-enlarged quadruped moves no faster than the original ("no significant difference");
  4. shape recovery finds diverse strategies where controller readaptation converges on one.

Each claim is one function that returns Claim records (frozen); ``claims_markdown`` renders them and
``claims_section`` is what report_main adds to report.md (and claims.csv). Samples per engine:
  reference  from transfer.csv (``mjshift transfer``): a recovery run's relative displacement is its reference_cm
             over its paired predamage champion's reference_cm (mjshift.records.transfer_table.relative_performance);
             the size-effect claim compares reference_cm of the size_effect and pretrain rows;
  MuJoCo     from transfer.csv too, its mujoco_cm column (the champions re-simulated in the campaign's MuJoCo
             engine), paired the same way; without transfer.csv, from curves.csv as the recovery and size-effect
             tables have it: each run's final relative displacement and best fitness, which is a MuJoCo
             displacement only in MuJoCo-only evolution (a confirmed campaign's is its confirmed fitness,
             mjshift.evolve.confirm, and is labelled CONFIRMED, not MuJoCo).
Claim 4 reads the champions' genes (champion.npz), which are the same in both engines.

Verdicts are exactly VERDICTS: "holds" (significant in the claim's direction, alpha after Bonferroni),
"not significant at this scale", "contradicted" (significant in the opposite direction), "not measured" (the
campaign lacks the runs). For claim 3, which asserts no difference, "holds" needs more than a non-significant
test: the CI of the difference must lie within +/- EQUIVALENCE_MARGIN of the original's speed.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from scipy import stats

from mjshift.records.transfer_table import relative_performance
from mjshift.records.campaign_file import CampaignFileError, read_record, recorded_engine
from mjshift.records.champion import ChampionError, load_champion
from mjshift.records.layout import TRANSFER_FILE
from mjshift.records.transfer_table import TransferError, TransferTable, read_transfer
from mjshift.report.load import Campaign, champion_path, confirmations
from mjshift.report.stats import ALPHA, CONFIDENCE, N_RESAMPLES, compare, mean_ci
from mjshift.report.tables import CONTROL, NOT_AVAILABLE, SIZE_SCENARIO, TREATMENT, write_csv
from mjshift.robot import MAX_REST_SIZE, MIN_REST_SIZE
from mjshift.simulate import LABELS

TITLE = "## The paper's claims"
CSV_FILE = "claims.csv"
HOLDS, NOT_SIGNIFICANT, CONTRADICTED, NOT_MEASURED = (
    "holds", "not significant at this scale", "contradicted", "not measured")
VERDICTS = (HOLDS, NOT_SIGNIFICANT, CONTRADICTED, NOT_MEASURED)
REFERENCE = "reference"
CONFIRMED = "confirmed fitness"
"""The engine label of curves.csv's numbers in a confirmed campaign without transfer.csv."""
EQUIVALENCE_MARGIN = 0.10
"""Claim 3 holds only if the CI of (enlarged mean / original mean - 1) lies within +/- this (this study's choice;
the paper gives no margin, only a non-significant test)."""
PAPER = {"population": 50, "pretrain": 1500, "recovery": 500, "controllers": 20}
"""The paper's scale: population 50, 1500 predamage and 500 postdamage generations, 20 controllers per scenario
and option (the original code: 5 pretraining runs x 4 quarter-turns)."""
TEXT = {
    1: ("Shape recovery (the predamage controller kept, the resting sizes evolved) recovers more of the predamage "
        "displacement than controller readaptation, significantly in most of the nine damage scenarios and worse "
        "in none (the paper: 20 vs 20 runs per scenario, rank-sum test with Bonferroni correction for nine, "
        "alpha 0.01; \"often better and never worse\")."),
    2: ("After the all-legs cut, shape recovery surpasses the intact quadruped's predamage speed: relative "
        "displacement above 1 (the paper: \"higher than one\"; the legless robots moved significantly faster "
        "than the original quadrupeds, whose predamage displacement was 37-46 cm)."),
    3: ("Enlarging the quadruped isometrically 2x (8x the volume, the same actuation amplitude) does not change "
        "its speed (the paper: \"no significant difference in speed (at the 0.01 level) between the enlarged and "
        "original quadruped\")."),
    4: ("Shape recovery finds diverse strategies (regrown legs, contraction, splay) where controller "
        "readaptation converges on one (the paper: e.g. crawling, the only strategy control found after the "
        "all-legs cut)."),
}


@dataclass(frozen=True)
class Claim:
    """One claim's verdict in one engine.

    Attributes:
      number: the claim, 1-4 (TEXT[number] states it).
      scope: what the row covers: "all scenarios", a scenario name, "intact quadruped", ...
      engine: "reference", the MuJoCo engine's label, or "champion genes" (claim 4: the same in both).
      test: the test, in words.
      n: sample sizes, e.g. (12, 12) for shape vs control; (9,) for nine scenarios.
      effect_name: what effect is, with its unit.
      effect, ci_low, ci_high: the effect and its CONFIDENCE bootstrap interval (NaN where none).
      rank_biserial: rank-biserial r of a two-sample test (NaN for other tests).
      p: the p-value after Bonferroni (NaN where no test ran); bonferroni: the factor applied.
      verdict: one of VERDICTS.
      note: one line on what limits or qualifies the verdict ("" if nothing).
    """

    number: int
    scope: str
    engine: str
    test: str
    n: tuple[int, ...]
    effect_name: str
    effect: float
    ci_low: float
    ci_high: float
    rank_biserial: float
    p: float
    bonferroni: int
    verdict: str
    note: str = ""

    @property
    def text(self) -> str:
        """The claim in one sentence, with the paper's numbers."""
        return TEXT[self.number]


@dataclass(frozen=True)
class Samples:
    """The numbers claims 1-3 test, from one engine.

    Attributes:
      engine: "reference" or the MuJoCo engine's label.
      relative: {(scenario, option): recovery runs' final relative displacement}, NaN removed.
      pretrain_cm, big_cm: final displacement of the predamage and enlarged (size-effect) runs, cm.
      source: where the numbers come from, in words.
      absent: why there are none (e.g. no transfer.csv), "" when there are.
      left_out: runs without a value in this engine (diverged, or a paired champion without one).
    """

    engine: str
    relative: dict[tuple[str, str], np.ndarray]
    pretrain_cm: np.ndarray
    big_cm: np.ndarray
    source: str
    absent: str = ""
    left_out: int = 0

    def group(self, scenario: str, option: str) -> np.ndarray:
        """The relative displacements of one cell (empty if none)."""
        return self.relative.get((scenario, option), np.zeros(0))


@dataclass(frozen=True)
class Diversity:
    """How different a scenario's champions are from each other, per option (claim 4).

    Attributes:
      scenario: the damage.
      n_shape, n_control: champions read.
      shape: mean pairwise distance of the shape champions' rest-size grids over the damaged body's voxels,
        as a fraction of that of independent uniform sizes in [0.25, 2] cm (1 = as diverse as random; NaN with
        fewer than two champions).
      control: the same for the control champions' phase grids: circular distance in cycles, minimised over a
        common phase shift (a gait started later is the same gait), as a fraction of that of uniform random
        phases (the same minimisation).
    """

    scenario: str
    n_shape: int
    n_control: int
    shape: float
    control: float


# --- samples -------------------------------------------------------------------------------------------------


def _clean(values) -> np.ndarray:
    values = np.asarray(values, dtype=float).ravel()
    return values[np.isfinite(values)]


def _mujoco_label(campaign: Campaign) -> str:
    try:
        return LABELS[recorded_engine(read_record(campaign.path))]
    except (CampaignFileError, KeyError):
        return LABELS["mujoco"]


def mujoco_samples(campaign: Campaign, table: TransferTable | None = None) -> Samples:
    """Claims 1-3's numbers in the campaign's MuJoCo engine: from transfer.csv's mujoco_cm when there is a
    ``table``, else as the recovery and size-effect tables have them (curves.csv, final generation), labelled
    CONFIRMED when the campaign's evolution was confirmed (those are not MuJoCo displacements)."""
    if table is not None:
        engines = {row.engine for row in table.rows}
        label = LABELS[engines.pop()] if len(engines) == 1 else _mujoco_label(campaign)
        return _transfer_samples(campaign, table, "mujoco", label)

    def finals(experiment, scenario, option, column):
        return _clean([getattr(run, column)[-1] for run in campaign.cell(experiment, scenario, option)])

    relative = {(scenario, option): finals("recovery", scenario, option, "relative")
                for scenario in campaign.design.scenarios for option in (TREATMENT, CONTROL)}
    absent = "" if campaign.runs else "; ".join(campaign.problems) or "no runs in curves.csv"
    confirmed = confirmations(campaign) > 0
    fitness = ("the confirmed fitness it evolved on, not a MuJoCo displacement" if confirmed else
               "the fitness it evolved on")
    return Samples(CONFIRMED if confirmed else _mujoco_label(campaign), relative,
                   finals("pretrain", "intact", "pretrain", "best_fitness"),
                   finals("size_effect", "intact", "big", "best_fitness"),
                   f"each run's final best fitness in curves.csv ({fitness}) and its relative displacement there, "
                   "as in the recovery table", absent)


def read_table(campaign: Campaign) -> tuple[TransferTable | None, str]:
    """(transfer.csv's table, "") or (None, why there is none)."""
    path = Path(campaign.path) / TRANSFER_FILE
    if not path.is_file():
        return None, f"no {TRANSFER_FILE} (run `mjshift transfer {campaign.path}`)"
    try:
        return read_transfer(path), ""
    except TransferError as error:
        return None, f"{TRANSFER_FILE} cannot be read ({error})"


def reference_samples(campaign: Campaign, table: TransferTable | None, absent: str = "") -> Samples:
    """Claims 1-3's numbers in the reference beam model, from transfer.csv; empty with ``absent`` when there is
    no table. A recovery run's relative displacement is reference over reference (relative_performance)."""
    if table is None:
        return Samples(REFERENCE, {}, np.zeros(0), np.zeros(0), TRANSFER_FILE, absent or f"no {TRANSFER_FILE}")
    return _transfer_samples(campaign, table, "reference", REFERENCE)


def _transfer_samples(campaign: Campaign, table: TransferTable, column: str, engine: str) -> Samples:
    """Claims 1-3's numbers from one engine's column of transfer.csv: ``column`` "reference" (reference_cm) or
    "mujoco" (mujoco_cm); a recovery run's relative displacement is its value over its paired predamage
    champion's in the same column (relative_performance)."""
    source = (f"{TRANSFER_FILE}: a recovery champion's {column}_cm / its paired predamage champion's {column}_cm; "
              f"{column}_cm of the predamage and enlarged champions")
    n_pretrain = campaign.design.n_pretrain or 1 + max(
        (row.controller for row in table.rows if row.experiment == "pretrain"), default=0)
    rows = relative_performance(table, n_pretrain)
    relative = {(scenario, option): _clean([getattr(r, column) for r in rows
                                            if (r.scenario, r.option) == (scenario, option)])
                for scenario in campaign.design.scenarios for option in (TREATMENT, CONTROL)}
    left_out = sum(1 for r in rows if r.option in (TREATMENT, CONTROL) and not math.isfinite(getattr(r, column)))

    def displacement(experiment):
        values = [getattr(row, f"{column}_cm") for row in table.rows if row.experiment == experiment]
        return _clean(values), len(values) - len(_clean(values))

    pretrain, pretrain_out = displacement("pretrain")
    big, big_out = displacement("size_effect")
    left_out += pretrain_out + big_out
    if left_out:
        source += (f" ({left_out} champions without a {column} value, or whose paired champion has none, "
                   "left out)")
    return Samples(engine, relative, pretrain, big, source, "", left_out)


# --- small statistics ------------------------------------------------------------------------------------------


def bootstrap_ci(samples: tuple[np.ndarray, ...], statistic, n_resamples: int = N_RESAMPLES, seed: int = 0,
                 confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Percentile bootstrap interval of statistic(*samples), each sample resampled on its own.

    Args:
      samples: 1-D arrays.
      statistic: f(*resampled) where each resampled array is (n_resamples, n_i); returns (n_resamples,).

    Returns:
      (low, high); NaN if any sample has fewer than two values.
    """
    if any(len(sample) < 2 for sample in samples):
        return math.nan, math.nan
    rng = np.random.default_rng(seed)
    resampled = [sample[rng.integers(0, len(sample), (n_resamples, len(sample)))] for sample in samples]
    values = statistic(*resampled)
    tail = 100 * (1 - confidence) / 2
    low, high = np.percentile(values, [tail, 100 - tail])
    return float(low), float(high)


def signed_rank(differences: np.ndarray) -> tuple[float, float]:
    """One-sided Wilcoxon signed-rank p-values (greater, less) of differences against 0; (1, 1) if all are 0."""
    if len(differences) == 0:
        return math.nan, math.nan
    if np.all(differences == 0):
        return 1.0, 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return (float(stats.wilcoxon(differences, alternative="greater").pvalue),
                float(stats.wilcoxon(differences, alternative="less").pvalue))


def smallest_p_rank_sum(n_a: int, n_b: int) -> float:
    """The smallest two-sided Mann-Whitney p that samples of these sizes can give (completely separated)."""
    if n_a == 0 or n_b == 0:
        return math.nan
    return float(stats.mannwhitneyu(np.arange(n_a) + n_b, np.arange(n_b), alternative="two-sided").pvalue)


def _reach_note(smallest: float, factor: int, alpha: float) -> str:
    """A note when the test cannot reach alpha at this n, whatever the data."""
    if math.isnan(smallest) or min(1.0, smallest * factor) < alpha:
        return ""
    return (f"at this n the smallest p this test can give is {min(1.0, smallest * factor):.3g}"
            f"{f' after Bonferroni x{factor}' if factor > 1 else ''}, not below alpha {alpha:g}: it cannot decide")


def _join(*notes: str) -> str:
    return "; ".join(note for note in notes if note)


def _verdict_from_winner(winner: str, claimed: str) -> str:
    if winner == "n/a":
        return NOT_MEASURED
    if winner == "neither":
        return NOT_SIGNIFICANT
    return HOLDS if winner == claimed else CONTRADICTED


def _directional_verdict(p_for: float, p_against: float, alpha: float) -> str:
    if math.isnan(p_for):
        return NOT_MEASURED
    if p_for < alpha:
        return HOLDS
    return CONTRADICTED if p_against < alpha else NOT_SIGNIFICANT


def _not_measured(number: int, scope: str, engine: str, test: str, effect_name: str, why: str, n=(),
                  factor: int = 1) -> Claim:
    return Claim(number, scope, engine, test, tuple(n), effect_name, math.nan, math.nan, math.nan, math.nan,
                 math.nan, factor, NOT_MEASURED, why)


# --- the claims ---------------------------------------------------------------------------------------------


CLAIM1_TEST = "two-sided Mann-Whitney U, shape vs control"
CLAIM1_EFFECT = "mean relative displacement, shape - control"


def claim_shape_beats_control(samples: Samples, scenarios, alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
                              seed: int = 0) -> tuple[Claim, ...]:
    """Claim 1: per scenario, shape vs control relative displacement, Bonferroni-corrected over the scenarios.

    Args:
      samples: one engine's numbers.
      scenarios: the design's scenarios (the Bonferroni family; the paper: nine).

    Returns:
      (summary, one Claim per scenario): the summary holds when shape is significantly ahead in more than half of
      the scenarios and behind in none, is contradicted when control is significantly ahead in any, and is not
      measured when no scenario has runs of both options.
    """
    scenarios = tuple(scenarios)
    factor = max(1, len(scenarios))
    test = f"{CLAIM1_TEST}, Bonferroni x{factor}"
    rows = []
    for scenario in scenarios:
        shape, control = samples.group(scenario, TREATMENT), samples.group(scenario, CONTROL)
        if samples.absent:
            rows.append(_not_measured(1, scenario, samples.engine, test, CLAIM1_EFFECT, samples.absent,
                                      (0, 0), factor))
            continue
        comparison = compare(shape, control, (TREATMENT, CONTROL), factor, alpha)
        low, high = bootstrap_ci((shape, control), lambda a, b: a.mean(axis=1) - b.mean(axis=1), n_resamples, seed)
        difference = float(shape.mean() - control.mean()) if len(shape) and len(control) else math.nan
        verdict = _verdict_from_winner(comparison.winner, TREATMENT)
        note = ("no runs of " + " and ".join(o for o, s in ((TREATMENT, shape), (CONTROL, control)) if not len(s))
                if verdict == NOT_MEASURED else _reach_note(smallest_p_rank_sum(len(shape), len(control)), factor,
                                                            alpha))
        rows.append(Claim(1, scenario, samples.engine, test, (len(shape), len(control)), CLAIM1_EFFECT, difference,
                          low, high, comparison.rank_biserial, comparison.p_corrected, factor, verdict, note))
    count = {verdict: sum(row.verdict == verdict for row in rows) for verdict in VERDICTS}
    ahead, behind = count[HOLDS], count[CONTRADICTED]
    measured = len(rows) - count[NOT_MEASURED]
    if measured == 0:
        verdict = NOT_MEASURED
    elif behind:
        verdict = CONTRADICTED
    else:
        verdict = HOLDS if ahead > len(scenarios) / 2 else NOT_SIGNIFICANT
    note = (f"shape significantly ahead in {ahead} of {len(scenarios)} scenarios, control ahead in {behind}, "
            f"neither in {count[NOT_SIGNIFICANT]}, not measured in {count[NOT_MEASURED]}")
    undecidable = [row for row in rows if row.verdict != NOT_MEASURED and "cannot decide" in row.note]
    if measured and len(undecidable) == measured:
        note += "; at these n no scenario's test can reach alpha"
    if samples.absent:
        note = samples.absent
    summary = Claim(1, "all scenarios", samples.engine, f"per scenario (below): {test}",
                    (measured,), "scenarios with shape significantly ahead", float(ahead) if measured else math.nan,
                    math.nan, math.nan, math.nan, math.nan, factor, verdict, note)
    return (summary, *rows)


def claim_legless_surpasses_predamage(samples: Samples, alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
                                      seed: int = 0) -> Claim:
    """Claim 2: after the all-legs cut, shape recovery's relative displacement is above 1.

    One-sided Wilcoxon signed-rank test of relative - 1 > 0 (contradicted when the test of < 0 is significant);
    effect: the mean relative displacement with its bootstrap CI.
    """
    test, effect_name = "one-sided Wilcoxon signed-rank, relative > 1", "mean relative displacement"
    scope = f"{SIZE_SCENARIO}, shape"
    values = samples.group(SIZE_SCENARIO, TREATMENT)
    if samples.absent or len(values) == 0:
        return _not_measured(2, scope, samples.engine, test, effect_name,
                             samples.absent or f"no {SIZE_SCENARIO} shape runs", (len(values),))
    greater, less = signed_rank(values - 1.0)
    summary = mean_ci(values, n_resamples=n_resamples, seed=seed)
    verdict = _directional_verdict(greater, less, alpha)
    note = _reach_note(0.5 ** len(values), 1, alpha)
    if verdict == CONTRADICTED:
        note = _join(note, f"significantly below 1 (one-sided p {less:.3g})")
    return Claim(2, scope, samples.engine, test, (len(values),), effect_name, summary.mean, summary.low,
                 summary.high, math.nan, greater, 1, verdict, note)


def claim_no_size_effect(samples: Samples, alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
                         seed: int = 0) -> Claim:
    """Claim 3: the enlarged quadruped's displacement equals the original's.

    Two-sided Mann-Whitney U of the size-effect runs against the predamage champions. A significant difference
    contradicts the claim; a non-significant one shows no difference only if the CI of (enlarged mean /
    original mean - 1) lies within +/- EQUIVALENCE_MARGIN (then "holds"), else "not significant at this scale".
    """
    test = "two-sided Mann-Whitney U, enlarged vs original displacement"
    effect_name = "enlarged mean / original mean - 1"
    scope = "intact quadruped, 2x vs 1x"
    big, original = samples.big_cm, samples.pretrain_cm
    if samples.absent or len(big) == 0 or len(original) == 0:
        missing = " and ".join(name for name, values in (("size-effect", big), ("predamage", original))
                               if not len(values))
        return _not_measured(3, scope, samples.engine, test, effect_name, samples.absent or f"no {missing} runs",
                             (len(big), len(original)))
    comparison = compare(big, original, ("enlarged", "original"), 1, alpha)
    ratio = float(big.mean() / original.mean() - 1)
    low, high = bootstrap_ci((big, original), lambda a, b: a.mean(axis=1) / b.mean(axis=1) - 1, n_resamples, seed)
    if comparison.winner != "neither":
        verdict = CONTRADICTED
        note = f"the {comparison.winner} quadruped is significantly faster"
    elif not math.isnan(low) and -EQUIVALENCE_MARGIN <= low and high <= EQUIVALENCE_MARGIN:
        verdict = HOLDS
        note = f"not significant, and the CI lies within +/-{EQUIVALENCE_MARGIN:.0%}"
    else:
        verdict = NOT_SIGNIFICANT
        span = "no CI (fewer than two runs)" if math.isnan(low) else f"the CI [{low:+.0%}, {high:+.0%}]"
        note = (f"no significant difference, which does not show there is none: {span} is not within "
                f"+/-{EQUIVALENCE_MARGIN:.0%}")
    note = _join(note, _reach_note(smallest_p_rank_sum(len(big), len(original)), 1, alpha))
    return Claim(3, scope, samples.engine, test, (len(big), len(original)), effect_name, ratio, low, high,
                 comparison.rank_biserial, comparison.p_corrected, 1, verdict, note)


_BASELINE_PAIRS = 400
"""Pairs of uniform random phase grids that estimate the phase distance of random controllers."""


def phase_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Mean circular distance (cycles, in [0, 0.5]) of two phase vectors, minimised over a common shift.

    The sum of circular distances is piecewise linear in the shift with its minima at the differences
    themselves, so those are the shifts tried.
    """
    difference = np.mod(np.asarray(a, float) - np.asarray(b, float), 1.0)
    shifted = np.mod(difference[None, :] - difference[:, None] + 0.5, 1.0) - 0.5
    return float(np.abs(shifted).mean(axis=1).min())


def random_phase_distance(n_voxels: int, seed: int = 0) -> float:
    """phase_distance of uniform random phase vectors of n_voxels, averaged over _BASELINE_PAIRS pairs."""
    rng = np.random.default_rng(seed)
    return float(np.mean([phase_distance(rng.random(n_voxels), rng.random(n_voxels))
                          for _ in range(_BASELINE_PAIRS)]))


RANDOM_SIZE_DISTANCE = (MAX_REST_SIZE - MIN_REST_SIZE) / 3
"""Mean |a - b| of two independent uniform rest sizes in [MIN_REST_SIZE, MAX_REST_SIZE], m."""


def _mean_pairwise(vectors: list[np.ndarray], distance) -> float:
    pairs = [distance(vectors[i], vectors[j]) for i in range(len(vectors)) for j in range(i + 1, len(vectors))]
    return float(np.mean(pairs)) if pairs else math.nan


def diversity_rows(campaign: Campaign) -> tuple[list[Diversity], int]:
    """Per design scenario, the diversity of its shape champions' rest sizes and its control champions' phases.

    Returns:
      (rows, unreadable): one Diversity per scenario, and the number of champion files that could not be read
      (left out).
    """
    rows, unreadable, baselines = [], 0, {}
    for scenario in campaign.design.scenarios:
        genes = {}
        for option, gene in ((TREATMENT, "rest_size"), (CONTROL, "phase")):
            vectors = []
            for run in campaign.cell("recovery", scenario, option):
                try:
                    champion = load_champion(champion_path(campaign.path, run.key))
                except ChampionError:
                    unreadable += 1
                    continue
                vectors.append(getattr(champion, gene)[champion.occupied])
            genes[option] = [v for v in vectors if len(v) == len(vectors[0])] if vectors else []
        shape = _mean_pairwise(genes[TREATMENT], lambda a, b: float(np.abs(a - b).mean())) / RANDOM_SIZE_DISTANCE
        control = math.nan
        if len(genes[CONTROL]) >= 2:
            n_voxels = len(genes[CONTROL][0])
            if n_voxels not in baselines:
                baselines[n_voxels] = random_phase_distance(n_voxels)
            control = _mean_pairwise(genes[CONTROL], phase_distance) / baselines[n_voxels]
        rows.append(Diversity(scenario, len(genes[TREATMENT]), len(genes[CONTROL]), shape, control))
    return rows, unreadable


GENES = "champion genes"


def claim_diverse_shapes(diversities: list[Diversity], alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
                         seed: int = 0) -> Claim:
    """Claim 4: shape champions differ more among themselves than control champions do.

    Over the scenarios with at least two champions of each option: a one-sided Wilcoxon signed-rank test of
    (shape diversity - control diversity) > 0 across scenarios (contradicted when < 0 is significant); effect:
    the mean difference with its bootstrap CI over scenarios. Diversity is of genes, each normalised by random
    genes (Diversity), not of the gaits they make.
    """
    test = "one-sided Wilcoxon signed-rank over scenarios, shape diversity > control diversity"
    effect_name = "mean (shape - control) normalised diversity"
    measured = [row for row in diversities if not (math.isnan(row.shape) or math.isnan(row.control))]
    if not measured:
        return _not_measured(4, "all scenarios", GENES, test, effect_name,
                             "no scenario with two champions of each option", (0,))
    differences = np.array([row.shape - row.control for row in measured])
    greater, less = signed_rank(differences)
    low, high = bootstrap_ci((differences,), lambda d: d.mean(axis=1), n_resamples, seed)
    verdict = _directional_verdict(greater, less, alpha)
    note = f"shape more diverse in {int(np.sum(differences > 0))} of {len(measured)} scenarios"
    note = _join(note, _reach_note(0.5 ** len(measured), 1, alpha))
    if verdict == CONTRADICTED:
        note = _join(note, f"control significantly more diverse (one-sided p {less:.3g})")
    return Claim(4, "all scenarios", GENES, test, (len(measured),), effect_name, float(differences.mean()), low,
                 high, math.nan, greater, 1, verdict, note)


# --- the section -------------------------------------------------------------------------------------------------


def scale_lines(campaign: Campaign) -> list[str]:
    """The campaign's scale against the paper's, from campaign.json: population, generations, controllers."""
    design = campaign.design
    try:
        configuration = read_record(campaign.path).get("configuration", {})
    except CampaignFileError:
        configuration = {}
    preset = configuration.get("preset", {}) if isinstance(configuration, dict) else {}
    preset = preset if isinstance(preset, dict) else {}
    population = preset.get("population", "unknown")
    generations = design.generations
    found = [len(campaign.cell("recovery", s, o)) for s in design.scenarios for o in (TREATMENT, CONTROL)]
    present = f"{min(found)}-{max(found)}" if found and min(found) != max(found) else str(found[0] if found else 0)
    confirmed = confirmations(campaign)
    controllers = design.n_controllers if design.n_controllers is not None else "unknown"
    return [
        (f"Scale: population {population} (the paper: {PAPER['population']}); "
         f"{generations.get('pretrain', 'unknown')} predamage and {generations.get('recovery', 'unknown')} "
         f"postdamage generations (the paper: {PAPER['pretrain']} and {PAPER['recovery']}); "
         f"{controllers} controller{'' if controllers == 1 else 's'} per scenario and option "
         f"({design.n_pretrain if design.n_pretrain is not None else 'unknown'} pretraining runs; runs found per "
         f"scenario and option: {present}) (the paper: {PAPER['controllers']}, 5 pretraining runs x 4 "
         f"quarter-turns); {design.size_effect_runs if design.size_effect_runs is not None else 'unknown'} "
         f"size-effect runs (the paper does not say how many); {len(design.scenarios)} scenarios (the paper: 9)"
         + (f"; evolution confirmed in the reference ({confirmed} robots per generation)." if confirmed else ".")),
    ]


def _number(value: float, form: str = "{:.3g}") -> str:
    return NOT_AVAILABLE if math.isnan(value) else form.format(value)


def _effect(claim: Claim) -> str:
    form = "{:+.0%}" if claim.number == 3 else ("{:.0f}" if claim.number == 1 and claim.scope == "all scenarios"
                                                 else "{:.3f}")
    text = _number(claim.effect, form)
    if not math.isnan(claim.ci_low):
        text += f" [{form.format(claim.ci_low)}, {form.format(claim.ci_high)}]"
    return text


def _row(cells) -> str:
    return "| " + " | ".join(cells) + " |"


def _n(claim: Claim) -> str:
    return " vs ".join(str(n) for n in claim.n) or "0"


def claims_markdown(claims: list[Claim], diversities: list[Diversity], scale: list[str], sources: list[Samples],
                    alpha: float = ALPHA) -> str:
    """The section: scale, the claims, the verdict table, claim 1 per scenario, claim 4 per scenario."""
    lines = [TITLE, "", *scale, ""]
    lines += [f"{number}. {text}" for number, text in TEXT.items()]
    lines += ["", "Numbers: " + "; ".join(f"{s.engine}: {s.absent or s.source}" for s in sources) + ".", "",
              (f"Verdicts at alpha = {alpha:g} after Bonferroni: \"{HOLDS}\" (significant in the claim's direction), "
               f"\"{NOT_SIGNIFICANT}\", \"{CONTRADICTED}\" (significant in the opposite direction), \"{NOT_MEASURED}\" "
               f"(the campaign lacks the runs). Claim 3 asserts no difference, so it holds only if the test is not "
               f"significant and the CI of the difference lies within +/-{EQUIVALENCE_MARGIN:.0%} of the original's "
               f"speed (a margin chosen here, not the paper's). CIs: {CONFIDENCE:.0%} percentile bootstrap."),
              ""]
    summaries = [claim for claim in claims if claim.number != 1 or claim.scope == "all scenarios"]
    lines += [_row(["claim", "engine", "test", "n", "effect [99% CI]", "p (Bonferroni)", "verdict", "note"]),
              _row(["---"] * 8)]
    for claim in summaries:
        p = _number(claim.p) + (f" (x{claim.bonferroni})" if not math.isnan(claim.p) else "")
        lines.append(_row([f"{claim.number}. {claim.scope}", claim.engine, claim.test, _n(claim),
                           f"{claim.effect_name}: {_effect(claim)}", p, f"**{claim.verdict}**", claim.note]))
    per_scenario = [claim for claim in claims if claim.number == 1 and claim.scope != "all scenarios"]
    engines = list(dict.fromkeys(claim.engine for claim in per_scenario))
    if per_scenario:
        factor = per_scenario[0].bonferroni
        lines += ["", f"Claim 1 per scenario: n shape vs control, {CLAIM1_EFFECT} [99% CI], rank-biserial r, "
                      f"p after Bonferroni x{factor}, verdict:", ""]
        header = ["scenario"]
        for engine in engines:
            header += [f"n ({engine})", f"shape - control ({engine})", f"r ({engine})", f"p ({engine})",
                       f"verdict ({engine})"]
        lines += [_row(header), _row(["---"] * len(header))]
        for scenario in dict.fromkeys(claim.scope for claim in per_scenario):
            row = [scenario]
            for engine in engines:
                claim = next(c for c in per_scenario if (c.scope, c.engine) == (scenario, engine))
                row += [_n(claim), _effect(claim), _number(claim.rank_biserial, "{:+.2f}"), _number(claim.p),
                        claim.verdict]
            lines.append(_row(row))
    if not any(math.isfinite(row.shape) or math.isfinite(row.control) for row in diversities):
        lines += ["", "Claim 4 per scenario: no scenario has two champions of an option, so no diversity to show."]
    else:
        lines += ["", ("Claim 4 per scenario: diversity of the champions' genes, the mean pairwise distance as a "
                       "fraction of that of random genes (1: as different as random, 0: all the same): shape, the "
                       "rest sizes; control, the phases up to a common shift. A proxy for diverse strategies, "
                       "not a classification of gaits:"), "",
                  _row(["scenario", "n shape", "n control", "shape diversity", "control diversity"]),
                  _row(["---"] * 5)]
        for row in diversities:
            lines.append(_row([row.scenario, str(row.n_shape), str(row.n_control), _number(row.shape, "{:.3f}"),
                               _number(row.control, "{:.3f}")]))
    return "\n".join(lines) + "\n"


def claim_records(claims: list[Claim], diversities: list[Diversity]) -> list[dict[str, object]]:
    """claims.csv's rows: one per Claim (row "claim"), then one per scenario's diversity (row "diversity")."""
    records = [{"row": "claim", "claim": claim.number, "scope": claim.scope, "engine": claim.engine,
                "verdict": claim.verdict, "test": claim.test, "n": " vs ".join(map(str, claim.n)),
                "effect_name": claim.effect_name, "effect": claim.effect, "ci_low": claim.ci_low,
                "ci_high": claim.ci_high, "rank_biserial": claim.rank_biserial, "p_bonferroni": claim.p,
                "bonferroni": claim.bonferroni, "note": claim.note, "text": claim.text} for claim in claims]
    records += [{"row": "diversity", "claim": 4, "scope": row.scenario, "engine": GENES,
                 "n": f"{row.n_shape} vs {row.n_control}", "shape_diversity": row.shape,
                 "control_diversity": row.control} for row in diversities]
    return records


def all_claims(campaign: Campaign, alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
               seed: int = 0) -> tuple[list[Claim], list[Diversity], list[Samples]]:
    """Every claim in the reference (first) and in MuJoCo, and claim 4 once.

    Returns:
      (claims, diversities, samples): the Claims in the order rendered, claim 4's per-scenario diversity, and the
      two engines' samples (reference first).
    """
    table, absent = read_table(campaign)
    sources = [reference_samples(campaign, table, absent), mujoco_samples(campaign, table)]
    claims = []
    for number in (1, 2, 3):
        for samples in sources:
            if number == 1:
                claims += claim_shape_beats_control(samples, campaign.design.scenarios, alpha, n_resamples, seed)
            elif number == 2:
                claims.append(claim_legless_surpasses_predamage(samples, alpha, n_resamples, seed))
            else:
                claims.append(claim_no_size_effect(samples, alpha, n_resamples, seed))
    diversities, unreadable = diversity_rows(campaign)
    claim = claim_diverse_shapes(diversities, alpha, n_resamples, seed)
    if unreadable:
        claim = replace(claim, note=_join(claim.note, f"{unreadable} champion files unreadable, left out"))
    claims.append(claim)
    return claims, diversities, sources


def claims_section(campaign: Campaign, out_dir: Path, alpha: float = ALPHA, n_resamples: int = N_RESAMPLES,
                   seed: int = 0) -> tuple[str, list[Path]]:
    """The report's section "The paper's claims" and claims.csv.

    Returns:
      (markdown, [out_dir / claims.csv]).
    """
    claims, diversities, sources = all_claims(campaign, alpha, n_resamples, seed)
    path = write_csv(claim_records(claims, diversities), Path(out_dir) / CSV_FILE)
    return claims_markdown(claims, diversities, scale_lines(campaign), sources, alpha), [path]

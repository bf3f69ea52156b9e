"""Transfer-aware runs: the top new phenotypes of each generation confirmed in a reference, the bound on the others,
exact resume, the fingerprint, and the same numbers on every backend (fake evaluators, no simulation)."""

import hashlib
import io
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pytest

from mjshift.evolve import (
    Afpo,
    AfpoConfig,
    CheckpointError,
    Confirmation,
    DaskBackend,
    Encoding,
    LocalBackend,
    ProgressBar,
    confirmed_fitness,
    evaluate_confirmed,
    load_checkpoint,
    run,
    save_checkpoint,
    tall_top,
    travelling_wave,
)
from mjshift.evolve import loop as loop_module
from mjshift.evolve.checkpoint import Checkpoint
from mjshift.evolve.loop import CHECKPOINT_NAME, describe_run
from mjshift.fitness import WORST_FITNESS

AFPO = Afpo(AfpoConfig(population=6), Encoding("phase", grid_shape=(4, 4, 3)))
GENERATIONS = 5
TOP = 2

# The log of run(AFPO, travelling_wave, 5, seed=7) without confirmation, and the fingerprint written before
# confirmation existed. numpy's vectorised exp and sin differ in the last bit between CPUs (AVX2 / AVX-512), so the
# log is compared by value (unconfirmed_log_matches) rather than by its bytes.
UNCONFIRMED_LOG = Path(__file__).parent / "data" / "unconfirmed_log_seed7.csv"
UNCONFIRMED_DESCRIPTION_SHA256 = "aeac6f9bc0fb45d831a02a33ea90f36e0fcb50b9741c7e3d84e0f0add68bdaf1"


def doubtful_wave(phenotypes):
    """A stand-in reference: travelling_wave times a factor in [0.5, 1.5) fixed by the phenotype, so it confirms
    some robots (reference above main) and demotes others."""
    main = travelling_wave(phenotypes)
    return [m * (0.5 + int(p.key[:8], 16) / 2**32) for m, p in zip(main, phenotypes)]


def nan_reference(phenotypes):
    """A reference in which every robot fails."""
    return [float("nan")] * len(phenotypes)


@dataclass
class Spy:
    """Calls ``function`` and records each batch it was given."""

    function: object
    batches: list = field(default_factory=list, repr=False)

    def __call__(self, phenotypes):
        self.batches.append(list(phenotypes))
        return self.function(phenotypes)


def log_bytes(run_dir):
    return (Path(run_dir) / "log.csv").read_bytes()


def unconfirmed_log_matches(run_dir) -> bool:
    """Whether run_dir's log.csv is UNCONFIRMED_LOG: the same rows, integers and names exactly, fitnesses to 1e-12
    relative; the phenotype column (a hash of the CPPN's float output) is left out."""
    def rows(path):
        lines = Path(path).read_text().splitlines()
        header = lines[0].split(",")
        return header, [dict(zip(header, line.split(","))) for line in lines[1:]]
    header, expected = rows(UNCONFIRMED_LOG)
    got_header, got = rows(Path(run_dir) / "log.csv")
    if got_header != header or len(got) != len(expected):
        return False
    for a, b in zip(got, expected):
        if any(a[key] != b[key] for key in header if key not in ("fitness", "phenotype")):
            return False
        if not np.isclose(float(a["fitness"]), float(b["fitness"]), rtol=1e-12, atol=0.0):
            return False
    return True


def confirm():
    return Confirmation(doubtful_wave, top=TOP)


@pytest.fixture(scope="module")
def confirmed_run(tmp_path_factory):
    """An uninterrupted confirmed run with spies: (run_dir, result, statuses, main spy, reference spy)."""
    run_dir = tmp_path_factory.mktemp("confirmed")
    main, reference = Spy(travelling_wave), Spy(doubtful_wave)
    statuses = []
    result = run(AFPO, main, GENERATIONS, seed=7, run_dir=run_dir, confirm=Confirmation(reference, top=TOP),
                 hooks=[statuses.append])
    return run_dir, result, statuses, main, reference


def new_individuals(statuses):
    """Per generation: the individuals created in it (ids from the previous state's next_id on)."""
    first = 0
    per_generation = []
    for status in statuses:
        per_generation.append([i for i in status.state.ranked if i.id >= first])
        first = status.state.next_id
    return per_generation


def test_the_rule_on_a_hand_made_generation():
    main = np.array([5.0, 3.0, 9.0, WORST_FITNESS, 7.0, 9.0])
    chosen = Confirmation(doubtful_wave, top=2).chosen(main)
    assert chosen.tolist() == [2, 5]  # the two 9s, in order
    fitness = confirmed_fitness(main, chosen, np.array([4.0, float("nan")]))
    below = np.nextafter(4.0, -np.inf)
    assert fitness.tolist() == [below, 3.0, 4.0, WORST_FITNESS, below, WORST_FITNESS]
    # every confirmed robot failed in the reference: nothing of the generation is trusted
    failed = confirmed_fitness(main, chosen, np.array([WORST_FITNESS, float("inf")]))
    assert failed.tolist() == [WORST_FITNESS] * 6
    # diverged robots are never sent, top larger than the generation confirms all valid ones
    assert Confirmation(doubtful_wave, top=9).chosen(main).tolist() == [2, 5, 4, 0, 1]
    assert Confirmation(doubtful_wave, top=1).chosen(np.full(3, WORST_FITNESS)).tolist() == []
    assert confirmed_fitness(main, np.zeros(0, int), np.zeros(0)).tolist() == main.tolist()
    # a reference above the main fitness confirms the main value
    assert confirmed_fitness(np.array([1.0, 2.0]), np.array([1]), np.array([5.0])).tolist() == [1.0, 2.0]


def test_the_overshoot_penalty_charges_what_the_main_model_promised_beyond_the_reference():
    main = np.array([9.0, 6.0, 2.0, 1.0])
    chosen = np.array([0, 1, 2])
    reference = np.array([5.0, 7.0, WORST_FITNESS])
    fitness = confirmed_fitness(main, chosen, reference, overshoot=1.0)
    # 9 promised, 5 held: 5 - 4 = 1; a reference above main costs nothing; a failed one stays the worst
    assert fitness[:3].tolist() == [1.0, 6.0, WORST_FITNESS]
    assert fitness[3] == 1.0  # unconfirmed: min(main, just below the best confirmed 6)
    half = confirmed_fitness(main, chosen, reference, overshoot=0.5)
    assert half[:3].tolist() == [3.0, 6.0, WORST_FITNESS]
    assert confirmed_fitness(main, chosen, reference, overshoot=0.0).tolist() == \
        confirmed_fitness(main, chosen, reference).tolist()
    # never below the worst fitness, however large the excess
    assert confirmed_fitness(np.array([1e9]), np.array([0]), np.array([0.0]), overshoot=1.0).tolist() == [WORST_FITNESS]


def test_widening_confirms_the_next_best_while_none_of_the_confirmed_holds():
    main = np.array([10.0, 8.0, WORST_FITNESS, 6.0, 4.0, 2.0])
    reference = {0: 4.0, 1: 3.0, 3: 3.5, 4: 1.0, 5: float("nan")}  # index 3 keeps 0.58 of its main fitness
    calls = []

    def evaluate(batch):
        calls.append(batch.tolist())
        return [reference[i] for i in batch]

    chosen, values = Confirmation(doubtful_wave, top=2, hold=0.5).confirm(main, evaluate)
    assert calls == [[0, 1], [3, 4]] and chosen.tolist() == [0, 1, 3, 4] and values.tolist() == [4.0, 3.0, 3.5, 1.0]
    assert confirmed_fitness(main, chosen, values, 1.0)[3] == 1.0  # 2 x 3.5 - 6, the best: the others bound below it
    calls.clear()
    chosen, _ = Confirmation(doubtful_wave, top=2).confirm(main, evaluate)  # no hold: the top two alone
    assert calls == [[0, 1]] and chosen.tolist() == [0, 1]
    calls.clear()
    chosen, _ = Confirmation(doubtful_wave, top=2, hold=0.6).confirm(main, evaluate)  # none holds: every valid one,
    assert calls == [[0, 1], [3, 4], [5]] and chosen.tolist() == [0, 1, 3, 4, 5]  # a failed reference never holds
    calls.clear()
    assert Confirmation(doubtful_wave, top=2, hold=0.4).confirm(main, evaluate)[0].tolist() == [0, 1]  # 4 >= 0.4 x 10
    assert Confirmation(doubtful_wave, top=2, hold=1.0).holds(np.array([2.0, 2.0]), np.array([2.0, 1.99])).tolist() \
        == [True, False]
    calls.clear()
    assert Confirmation(doubtful_wave, top=2, hold=0.5).confirm(np.full(2, WORST_FITNESS), evaluate)[0].size == 0
    assert calls == []
    with pytest.raises(ValueError, match="one fitness per confirmed phenotype, 2; got 1"):
        Confirmation(doubtful_wave, top=2).confirm(main, lambda batch: [1.0])


def halved_wave(phenotypes):
    """A reference in which every robot keeps half of its travelling_wave fitness."""
    return [0.5 * m for m in travelling_wave(phenotypes)]


@pytest.mark.parametrize("hold, widened", [(0.4, False), (0.6, True)])
def test_a_widened_run_confirms_every_valid_new_robot_while_none_holds(hold, widened):
    main, reference = Spy(travelling_wave), Spy(halved_wave)
    statuses = []
    result = run(AFPO, main, 2, seed=7, confirm=Confirmation(reference, top=TOP, overshoot=1.0, hold=hold),
                 hooks=[statuses.append])
    for batch, status in zip(main.batches, statuses):
        valid = sum(1 for v in travelling_wave(batch) if v > WORST_FITNESS)
        assert status.reference_evaluations == (valid if widened else TOP)
    assert [len(b) for b in reference.batches] == [n for s in statuses
                                                  for n in ([TOP] * (s.reference_evaluations // TOP)
                                                            + [s.reference_evaluations % TOP] * bool(
                                                                s.reference_evaluations % TOP))]
    assert result.reference_evaluations == sum(s.reference_evaluations for s in statuses)
    text = describe_run(AFPO, main, 7, Confirmation(reference, top=TOP, overshoot=1.0, hold=hold))
    assert text.endswith(f", top=2, overshoot=1.0, hold={hold!r})")


def test_bad_confirmations_are_refused_with_one_line():
    for top in (0, -1, 1.5, True, "2"):
        with pytest.raises(ValueError, match=r"top must be a positive number of phenotypes to confirm, got"):
            Confirmation(doubtful_wave, top=top)
    with pytest.raises(TypeError, match="reference must be callable, got int"):
        Confirmation(3, top=1)
    for overshoot in (-0.5, float("nan"), float("inf"), True):
        with pytest.raises(ValueError, match="overshoot must be a finite penalty >= 0, got"):
            Confirmation(doubtful_wave, top=1, overshoot=overshoot)
    for hold in (-0.1, 1.5, float("nan"), True):
        with pytest.raises(ValueError, match=r"hold must be a share of the main fitness in \[0, 1\], got"):
            Confirmation(doubtful_wave, top=1, hold=hold)
    with pytest.raises(ValueError, match=r"one fitness per confirmed phenotype, shape \(2,\); got \(1,\)"):
        confirmed_fitness(np.ones(3), np.array([0, 1]), np.ones(1))
    with pytest.raises(TypeError, match="confirm must be a Confirmation or None, got int"):
        run(AFPO, travelling_wave, 1, seed=0, confirm=2)


def test_the_reference_sees_only_the_top_new_phenotypes_of_each_generation(confirmed_run):
    _, result, statuses, main, reference = confirmed_run
    assert len(main.batches) == len(reference.batches) == GENERATIONS + 1  # one batch each per generation
    for batch, confirmed in zip(main.batches, reference.batches):
        values = np.array(travelling_wave(batch))
        expected = [batch[i].key for i in np.argsort(-values, kind="stable")[:TOP]]
        assert [p.key for p in confirmed] == expected
    assert [s.reference_evaluations for s in statuses] == [len(b) for b in reference.batches]
    assert statuses[-1].total_reference_evaluations == result.reference_evaluations == TOP * (GENERATIONS + 1)
    assert result.evaluations == sum(len(b) for b in main.batches)
    assert load_checkpoint(confirmed_run[0] / CHECKPOINT_NAME).reference_evaluations == result.reference_evaluations


def test_confirmed_fitness_is_the_minimum_and_no_unconfirmed_robot_beats_its_generations_best(confirmed_run):
    _, _, statuses, main, reference = confirmed_run
    demoted = promoted_capped = 0
    for individuals, batch, confirmed in zip(new_individuals(statuses), main.batches, reference.batches):
        fresh = {p.key for p in batch}
        confirmed_keys = {p.key for p in confirmed}
        best = max(min(travelling_wave([p])[0], doubtful_wave([p])[0]) for p in confirmed)
        for individual in individuals:
            if individual.phenotype.key not in fresh:
                continue  # a cache hit keeps the value of its first evaluation
            m = travelling_wave([individual.phenotype])[0]
            if individual.phenotype.key in confirmed_keys:
                r = doubtful_wave([individual.phenotype])[0]
                assert individual.fitness == min(m, r)
                demoted += r < m
            else:
                assert individual.fitness == min(m, np.nextafter(best, -np.inf)) < best
                promoted_capped += m >= best
    assert demoted > 0 and promoted_capped > 0  # both parts of the rule were exercised


def test_the_champion_was_always_confirmed(confirmed_run):
    _, result, statuses, _, reference = confirmed_run
    confirmed_keys = {p.key for batch in reference.batches for p in batch}
    for status in statuses:
        champion = status.champion
        assert champion.phenotype.key in confirmed_keys
        assert champion.fitness == min(travelling_wave([champion.phenotype])[0],
                                       doubtful_wave([champion.phenotype])[0])
    assert result.champion == statuses[-1].champion


def test_without_confirmation_the_log_and_fingerprint_are_what_they_were(confirmed_run, tmp_path):
    result = run(AFPO, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path, confirm=None)
    assert unconfirmed_log_matches(tmp_path)
    assert hashlib.sha256(describe_run(AFPO, travelling_wave, 7).encode()).hexdigest() == \
        UNCONFIRMED_DESCRIPTION_SHA256
    assert result.reference_evaluations == 0
    assert log_bytes(tmp_path) != log_bytes(confirmed_run[0])
    text = describe_run(AFPO, travelling_wave, 7, confirm())
    assert text == describe_run(AFPO, travelling_wave, 7) + \
        f"\nconfirm=Confirmation(reference={doubtful_wave.__module__}.doubtful_wave, top=2)"
    assert describe_run(AFPO, travelling_wave, 7, replace(confirm(), hold=0.0)) == text  # runs made before widening


def test_a_checkpoint_written_before_reference_counts_existed_resumes(tmp_path):
    run(AFPO, travelling_wave, 2, seed=7, run_dir=tmp_path)
    checkpoint = load_checkpoint(tmp_path / CHECKPOINT_NAME)
    fields = ("fingerprint", "configuration", "state", "rng_state", "cache", "log_bytes", "evaluations")
    older = Checkpoint(*(getattr(checkpoint, name) for name in fields))  # built as the code before the field did
    save_checkpoint(tmp_path / CHECKPOINT_NAME, older)
    assert load_checkpoint(tmp_path / CHECKPOINT_NAME).reference_evaluations == 0
    run(AFPO, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    uninterrupted = tmp_path / "uninterrupted"
    run(AFPO, travelling_wave, GENERATIONS, seed=7, run_dir=uninterrupted)
    assert log_bytes(tmp_path) == log_bytes(uninterrupted)


class Interrupted(Exception):
    """Stands in for the process being killed."""


class DieOnReference:
    """A local backend that raises instead of running the reference's n-th batch (backends are not fingerprinted,
    so the run resumes with a plain one)."""

    def __init__(self, n: int, reference=doubtful_wave):
        self.n, self.calls, self.reference = n, 0, reference

    def evaluate(self, evaluate, phenotypes):
        if evaluate is self.reference:
            self.calls += 1
            if self.calls == self.n:
                raise Interrupted
        return LocalBackend().evaluate(evaluate, phenotypes)


@pytest.mark.parametrize("where", ["checkpoint", "reference"])
def test_an_interrupted_confirmed_run_resumes_to_the_same_bytes(confirmed_run, tmp_path, monkeypatch, where):
    backend = None
    if where == "checkpoint":  # killed after generation 3 was logged, before it was checkpointed
        real_save = loop_module.save_checkpoint

        def save_or_die(path, checkpoint):
            if checkpoint.generation == 3:
                raise Interrupted
            real_save(path, checkpoint)

        monkeypatch.setattr(loop_module, "save_checkpoint", save_or_die)
    else:  # killed while the reference confirms generation 2, after its main evaluation
        backend = DieOnReference(3)
    with pytest.raises(Interrupted):
        run(AFPO, travelling_wave, GENERATIONS, seed=7, backend=backend, run_dir=tmp_path, confirm=confirm())
    monkeypatch.undo()
    assert load_checkpoint(tmp_path / CHECKPOINT_NAME).generation == (2 if where == "checkpoint" else 1)
    result = run(AFPO, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path, confirm=confirm())
    _, uninterrupted, *_ = confirmed_run
    assert log_bytes(tmp_path) == log_bytes(confirmed_run[0])
    assert result.state == uninterrupted.state and result.evaluations == uninterrupted.evaluations
    assert result.reference_evaluations == uninterrupted.reference_evaluations
    assert load_checkpoint(tmp_path / CHECKPOINT_NAME).cache == load_checkpoint(confirmed_run[0] / CHECKPOINT_NAME).cache


def test_a_run_interrupted_while_it_widens_resumes_to_the_same_bytes(tmp_path):
    widened = Confirmation(halved_wave, top=TOP, overshoot=1.0, hold=0.6)  # every generation widens to all
    uninterrupted = run(AFPO, travelling_wave, 3, seed=7, run_dir=tmp_path / "whole", confirm=widened)
    with pytest.raises(Interrupted):  # the random start's third batch of confirmations
        run(AFPO, travelling_wave, 3, seed=7, backend=DieOnReference(3, halved_wave), run_dir=tmp_path / "cut",
            confirm=widened)
    resumed = run(AFPO, travelling_wave, 3, seed=7, run_dir=tmp_path / "cut", confirm=widened)
    assert log_bytes(tmp_path / "cut") == log_bytes(tmp_path / "whole")
    assert resumed.state == uninterrupted.state and resumed.reference_evaluations == uninterrupted.reference_evaluations


def test_a_run_with_another_confirmation_is_refused(tmp_path):
    run(AFPO, travelling_wave, 1, seed=7, run_dir=tmp_path, confirm=confirm())
    for other in (None, Confirmation(doubtful_wave, top=3), Confirmation(nan_reference, top=TOP),
                  replace(confirm(), overshoot=1.0), replace(confirm(), hold=0.5)):
        with pytest.raises(CheckpointError, match="another configuration"):
            run(AFPO, travelling_wave, 2, seed=7, run_dir=tmp_path, confirm=other)
    run(AFPO, travelling_wave, 2, seed=7, run_dir=tmp_path, confirm=confirm())  # the same one resumes


def test_a_reference_that_fails_everything_leaves_the_worst_fitness():
    statuses = []
    result = run(AFPO, travelling_wave, 2, seed=7, confirm=Confirmation(nan_reference, top=1),
                 hooks=[statuses.append])
    for individuals in new_individuals(statuses):
        assert all(i.fitness == WORST_FITNESS for i in individuals)
    assert result.champion.fitness == WORST_FITNESS and result.reference_evaluations == 3


def test_the_cache_and_failed_main_evaluations_cost_no_reference():
    phenotypes = [c.phenotype for c in AFPO.ask(AFPO.init(), np.random.default_rng(0))]
    reference = Spy(doubtful_wave)

    def main_with_a_failure(batch):
        values = travelling_wave(batch)
        return [float("nan") if p.key == phenotypes[0].key else v for p, v in zip(batch, values)]

    cache = {}
    fitness, evaluated, confirmed = evaluate_confirmed(phenotypes + phenotypes[:2], main_with_a_failure,
                                                       Confirmation(reference, top=9), LocalBackend(), cache)
    assert (evaluated, confirmed, len(cache)) == (6, 5, 6)
    assert phenotypes[0].key not in {p.key for p in reference.batches[0]} and fitness[0] == WORST_FITNESS
    again, evaluated, confirmed = evaluate_confirmed(phenotypes[::-1], main_with_a_failure,
                                                     Confirmation(reference, top=9), LocalBackend(), cache)
    assert (evaluated, confirmed, len(reference.batches)) == (0, 0, 1)
    np.testing.assert_array_equal(again, fitness[:6][::-1])


def test_the_progress_summary_counts_the_confirmations():
    out = io.StringIO()
    result = run(AFPO, travelling_wave, 2, seed=7, confirm=confirm(), hooks=[ProgressBar(file=out, disable=True)])
    assert out.getvalue().strip().endswith(f", {result.reference_evaluations} confirmed in the reference")


def test_dask_in_chunks_gives_the_same_confirmed_run(confirmed_run, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=":0") \
            as cluster, distributed.Client(cluster) as client:
        result = run(AFPO, travelling_wave, GENERATIONS, seed=7, backend=DaskBackend(client, chunk_size=1),
                     run_dir=tmp_path, confirm=confirm())
    assert log_bytes(tmp_path) == log_bytes(confirmed_run[0])
    assert result.state == confirmed_run[1].state
    assert result.reference_evaluations == confirmed_run[1].reference_evaluations


def test_dask_worker_processes_give_the_same_confirmed_run(tmp_path):
    """Two worker processes (module-level mjshift functions, which they can import): phase and rest size evolve,
    travelling_wave is the main fitness and tall_top the reference."""
    distributed = pytest.importorskip("distributed")
    afpo = Afpo(AfpoConfig(population=4), Encoding("both", grid_shape=(3, 3, 2)))
    check = Confirmation(tall_top, top=2)
    local = run(afpo, travelling_wave, 3, seed=5, run_dir=tmp_path / "local", confirm=check)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                                  silence_logs=50) as cluster, distributed.Client(cluster) as client:
        dask = run(afpo, travelling_wave, 3, seed=5, backend=DaskBackend(client, chunk_size=1),
                   run_dir=tmp_path / "dask", confirm=check)
    assert log_bytes(tmp_path / "dask") == log_bytes(tmp_path / "local")
    assert dask.state == local.state and dask.reference_evaluations == local.reference_evaluations == 2 * 4

"""A seeded evolution run: ask, evaluate (through a fitness cache and a backend), tell; log; checkpoint; resume.

With a run directory, every generation first appends its rows to ``log.csv`` (fsync), then atomically replaces
``checkpoint.npz`` (mjshift.evolve.checkpoint), which records the log's length at that moment. On resume the log
is cut back to that length, so rows of a generation that was logged but not checkpointed (or half written) are
dropped and that generation is run again from the checkpointed RNG state: the resumed run writes the same bytes an
uninterrupted one would. A checkpoint of generation -1 (before the random start) is written first, so a log never
exists without one. The ``checkpoint.pkl`` of an older release (a pickle, which can run code when loaded) is
refused, never read. A checkpoint whose configuration text an older release wrote resumes where
mjshift.records.compat.same_configuration finds it the same run.

A checkpoint must also agree with the log it vouches for before anything is cut or run (``check_against_log``):
the log's last rows are exactly the rows of the checkpoint's generation (its selection pool: ids, ages,
fitnesses), and the best fitness the log holds is the checkpoint's champion's. An evaluation function with a
``fitness_bounds`` attribute (low, high), as BodyFitness has, also bounds every fitness of the checkpoint and the
log. So an edited checkpoint whose digest was recomputed cannot resume to a champion that the log (and the
curves.csv made from it) does not show.

With ``confirm`` (mjshift.evolve.confirm), each generation's best new phenotypes are also evaluated in a
reference model and evolution runs on the confirmed fitness: transfer-aware evolution. It happens here, once per
generation, not inside the evaluator, so the backend's chunking of a batch cannot change which robots are
confirmed.
"""

from __future__ import annotations

import csv
import functools
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from mjshift.evolve.afpo import Afpo, AfpoState, Individual, clean_fitness
from mjshift.evolve.backends import Backend, LocalBackend
from mjshift.evolve.checkpoint import (
    RESTART,
    Checkpoint,
    CheckpointError,
    fingerprint,
    load_checkpoint,
    save_checkpoint,
)
from mjshift.evolve.confirm import Confirmation, confirmed_fitness
from mjshift.evolve.genome import Encoding
from mjshift.evolve.hooks import GenerationStatus
from mjshift.evolve.runlog import append_rows, generation_rows, logged_fitnesses, read_prefix, truncate_log
from mjshift.records import DirectoryLock
from mjshift.records.compat import _without_added_fields, same_configuration  # noqa: F401  (re-exported)

CHECKPOINT_NAME = "checkpoint.npz"
LEGACY_CHECKPOINT_NAME = "checkpoint.pkl"
"""The pickled checkpoint of releases before checkpoint.npz: refused, never unpickled."""
LOG_NAME = "log.csv"


@dataclass(frozen=True)
class RunResult:
    """The end of a run.

    Attributes:
      state: the final AFPO state.
      evaluations: fitness evaluations run over the whole run (cache hits excluded), resumed parts included.
      reference_evaluations: evaluations of the confirming reference model over the whole run (0 without
        confirmation), resumed parts included.
    """

    state: AfpoState
    evaluations: int
    reference_evaluations: int = 0

    @property
    def champion(self) -> Individual:
        return self.state.champion


def describe_callable(function: Callable) -> str:
    """A stable text naming an evaluation function: module.qualname, partials with their arguments, else repr."""
    if isinstance(function, functools.partial):
        return f"partial({describe_callable(function.func)}, *{function.args!r}, **{function.keywords!r})"
    name = getattr(function, "__qualname__", None)
    if name is not None:
        return f"{function.__module__}.{name}"
    return repr(function)


def describe_run(afpo: Afpo, evaluate: Callable, seed: int, confirm: Confirmation | None = None) -> str:
    """The configuration text a checkpoint's fingerprint is taken of: what determines the run's results.

    The number of generations and the backend are not part of it: a finished run may be extended, and any backend
    gives the same results. A confirmation adds a last line naming its reference and top (and its overshoot
    penalty when not 0); without one the text is what it was before confirmation existed, so older runs resume.
    """
    text = f"afpo={afpo!r}\nevaluate={describe_callable(evaluate)}\nseed={seed!r}"
    if confirm is not None:
        text += f"\nconfirm=Confirmation(reference={describe_callable(confirm.reference)}, top={confirm.top!r}"
        text += f", overshoot={confirm.overshoot!r}" if confirm.overshoot else ""
        text += f", hold={confirm.hold!r})" if confirm.hold else ")"
    return text


def fitness_bounds(evaluate: Callable) -> tuple[float, float] | None:
    """(low, high) of the fitnesses ``evaluate`` can return, from its ``fitness_bounds`` attribute; None when it
    has none (or not a pair of numbers low <= high)."""
    bounds = getattr(evaluate, "fitness_bounds", None)
    try:
        low, high = (float(value) for value in bounds)
    except (TypeError, ValueError):
        return None
    return (low, high) if low <= high else None


def _uncached(phenotypes: Sequence, cache: dict) -> dict:
    """{key: phenotype} of the phenotypes whose key is not in ``cache``, each key once, in first-appearance order."""
    missing = {}
    for phenotype in phenotypes:
        if phenotype.key not in cache:
            missing.setdefault(phenotype.key, phenotype)
    return missing


def evaluate_cached(phenotypes: Sequence, evaluate: Callable, backend: Backend, cache: dict) -> tuple[np.ndarray, int]:
    """Fitnesses of phenotypes, evaluating only those whose key is not in ``cache`` (each once), then adding them.

    Returns:
      ((n,) fitnesses in phenotype order, number of phenotypes actually evaluated).
    """
    missing = _uncached(phenotypes, cache)
    if missing:
        values = backend.evaluate(evaluate, list(missing.values()))
        cache.update(zip(missing, (float(v) for v in values)))
    return np.array([cache[p.key] for p in phenotypes]), len(missing)


def evaluate_confirmed(
    phenotypes: Sequence, evaluate: Callable, confirm: Confirmation, backend: Backend, cache: dict
) -> tuple[np.ndarray, int, int]:
    """Like ``evaluate_cached``, with the new phenotypes' fitness confirmed in the reference.

    The phenotypes not in ``cache`` (each key once, in first-appearance order) are evaluated with ``evaluate``,
    the best ``confirm.top`` of them again with ``confirm.reference`` (both through ``backend``; more, ``top``
    per call, while none holds: ``Confirmation.confirm``), and their
    combined fitness (``confirmed_fitness``) is added to the cache. Nothing is added when an evaluation raises.

    Returns:
      ((n,) fitnesses in phenotype order, main evaluations run, reference evaluations run).
    """
    missing = _uncached(phenotypes, cache)
    confirmed = 0
    if missing:
        new = list(missing.values())
        main = np.array([clean_fitness(v) for v in backend.evaluate(evaluate, new)])
        chosen, reference = confirm.confirm(main, lambda batch: backend.evaluate(confirm.reference,
                                                                                  [new[i] for i in batch]))
        cache.update(zip(missing, (float(v) for v in confirmed_fitness(main, chosen, reference, confirm.overshoot))))
        confirmed = int(chosen.size)
    return np.array([cache[p.key] for p in phenotypes]), len(missing), confirmed


def _check_fits(state: AfpoState, encoding: Encoding, path: Path) -> None:
    """Refuses a checkpointed state whose genomes or grids do not fit the run's encoding (an edited file: the
    fingerprint matched), before AFPO trips over it."""
    for individual in (*state.population, *state.ranked):
        grids = [getattr(individual.phenotype, name) for name in individual.genome.fields]
        if individual.genome.fields != encoding.fields or any(g.shape != encoding.grid_shape for g in grids):
            raise CheckpointError(
                f"{path} does not fit this run: individual {individual.id} has networks for "
                f"{individual.genome.fields}, but the run evolves {encoding.fields} on a {encoding.grid_shape} "
                f"grid; {RESTART}"
            )


def _shown(value: float) -> str:
    return f"{value:.6g}"


def _out_of_bounds(checkpoint: Checkpoint, logged: list[tuple[int, float]],
                   bounds: tuple[float, float]) -> str | None:
    """What in a checkpoint or its log is not a fitness the run's evaluation can give, or None."""
    low, high = bounds
    for individual in (*checkpoint.state.population, *checkpoint.state.ranked):
        if not low <= individual.fitness <= high:
            return f"individual {individual.id} has fitness {_shown(individual.fitness)}"
    for key, value in checkpoint.cache.items():
        if np.isfinite(value) and not low <= value <= high:  # nan and inf count as the worst (clean_fitness)
            return f"its fitness cache holds {_shown(value)} for phenotype {key[:16]}"
    for generation, value in logged:
        if not (np.isfinite(value) and low <= value <= high):
            return f"the log's generation {generation} holds fitness {_shown(value)}"
    return None


def check_against_log(checkpoint: Checkpoint, prefix: bytes, bounds: tuple[float, float] | None = None) -> str | None:
    """Why a checkpoint disagrees with the log it vouches for (its first ``checkpoint.log_bytes`` bytes,
    ``prefix``), or None when they agree.

    They agree when the log's rows end with exactly the rows of the checkpoint's generation (``generation_rows``;
    none before generation 0), the rows before them end with the generation before, the best fitness the log holds
    is the checkpoint champion's, and, with ``bounds`` (low, high), every fitness of the checkpoint's individuals,
    its finite cache values and the log lies in [low, high].
    """
    state = checkpoint.state
    if state.generation < 0:
        return None if not prefix else f"it is of the run's start (no generation yet) but vouches for {len(prefix)} " \
                                       "bytes of log"
    try:
        text = prefix.decode()
        logged = logged_fitnesses(text)
    except (UnicodeDecodeError, ValueError, KeyError, TypeError, csv.Error) as error:
        detail = " ".join(str(error).split())[:120]  # one line, whatever the log holds
        return f"the log's first {len(prefix)} bytes are not a readable log ({type(error).__name__}: {detail})"
    mine = [(int(i.id), i.fitness) for i in state.ranked]
    rows = [(g, f) for g, f in logged if g == state.generation]
    if not rows:
        return f"the log holds no rows of its generation {state.generation}"
    best_logged, best_mine = max(f for _, f in rows), max(f for _, f in mine)
    if best_logged != best_mine:
        return (f"the log's generation {state.generation} has best fitness {_shown(best_logged)}, the checkpoint "
                f"{_shown(best_mine)}")
    expected = generation_rows(state)
    if not text.endswith(expected) or not text[:len(text) - len(expected)].endswith("\n"):
        return f"the log's rows of generation {state.generation} are not the checkpoint's (ids, ages or fitnesses differ)"
    earlier = [g for g, _ in logged[:len(logged) - len(mine)]]
    if (earlier[-1:] or [-1])[0] != state.generation - 1 or len(logged) < len(mine):
        return f"the log's rows before generation {state.generation} do not end with generation {state.generation - 1}"
    champion = state.champion.fitness
    best_ever = max(f for _, f in logged)
    if best_ever != champion:
        return f"its champion has fitness {_shown(champion)}, but the best the log holds is {_shown(best_ever)}"
    if bounds is not None:
        found = _out_of_bounds(checkpoint, logged, bounds)
        if found is not None:
            return f"{found}, outside the [{_shown(bounds[0])}, {_shown(bounds[1])}] its evaluation can give"
    return None


class _RunFiles:
    """The checkpoint and log of one run directory, and the rules for starting or resuming from them."""

    def __init__(self, run_dir: Path, configuration: str):
        self.dir = Path(run_dir)
        self.checkpoint_path = self.dir / CHECKPOINT_NAME
        self.log_path = self.dir / LOG_NAME
        self.configuration = configuration
        self.fingerprint = fingerprint(configuration)

    def resume(self, encoding: Encoding, bounds: tuple[float, float] | None = None) -> Checkpoint | None:
        """The checkpoint to continue from (with the log repaired to match it), or None for a fresh run.

        Raises:
          CheckpointError: for a corrupt checkpoint, one from another configuration or an older release, one
            whose individuals do not fit ``encoding``, one that disagrees with its log (``check_against_log``,
            with ``bounds``), or a log without one. Nothing is cut from the log before these checks pass.
        """
        if not self.checkpoint_path.exists():
            legacy = self.dir / LEGACY_CHECKPOINT_NAME
            if legacy.exists():
                raise CheckpointError(
                    f"{legacy} is from an older mjshift release, in a format that can run code when loaded (a "
                    f"pickle), and is no longer read; finish that run with the release that wrote it, or delete "
                    f"{legacy} and {self.log_path} to restart that run from scratch"
                )
            if self.log_path.exists():
                raise CheckpointError(
                    f"{self.log_path} exists but {self.checkpoint_path} does not; refusing to overwrite the log. "
                    "Use a new run directory or remove the old files."
                )
            return None
        checkpoint = load_checkpoint(self.checkpoint_path)
        if not same_configuration(checkpoint.configuration, self.configuration):
            raise CheckpointError(
                f"{self.checkpoint_path} belongs to a run with another configuration; refusing to resume or "
                f"overwrite it. Use a new run directory.\n"
                f"checkpoint:\n{checkpoint.configuration}\nthis run:\n{self.configuration}"
            )
        _check_fits(checkpoint.state, encoding, self.checkpoint_path)
        try:
            prefix = read_prefix(self.log_path, checkpoint.log_bytes)
        except (OSError, ValueError) as error:
            raise CheckpointError(f"cannot resume from {self.checkpoint_path}: {error}; {RESTART}") from None
        if prefix is not None:  # else truncate_log refuses the log (a link, missing, short) in its own words
            disagreement = check_against_log(checkpoint, prefix, bounds)
            if disagreement is not None:
                raise CheckpointError(
                    f"{self.checkpoint_path} does not agree with its run's log {self.log_path}: {disagreement}; "
                    f"refusing to resume from an edited or mismatched file; {RESTART}")
        try:
            truncate_log(self.log_path, checkpoint.log_bytes)
        except (OSError, ValueError) as error:
            raise CheckpointError(f"cannot resume from {self.checkpoint_path}: {error}") from None
        return checkpoint

    def save(self, state: AfpoState, rng: np.random.Generator, cache: dict, log_bytes: int, evaluations: int,
             reference_evaluations: int = 0):
        checkpoint = Checkpoint(
            self.fingerprint, self.configuration, state, rng.bit_generator.state, dict(cache), log_bytes, evaluations,
            reference_evaluations,
        )
        save_checkpoint(self.checkpoint_path, checkpoint)


def run(
    afpo: Afpo,
    evaluate: Callable,
    generations: int,
    *,
    seed: int,
    backend: Backend | None = None,
    run_dir: Path | None = None,
    hooks: Sequence[Callable[[GenerationStatus], None]] = (),
    confirm: Confirmation | None = None,
) -> RunResult:
    """Evolves from the random start (generation 0) through generation ``generations``.

    Args:
      afpo: the algorithm's static settings.
      evaluate: picklable module-level ``evaluate(list of Phenotype) -> fitnesses``.
      generations: the last generation to run; 0 runs only the random start.
      seed: seeds the run's single ``numpy.random.Generator`` (PCG64).
      backend: where evaluations run; LocalBackend() when None.
      run_dir: where log.csv and checkpoint.npz live; an existing run there is resumed. None keeps nothing.
      hooks: called with a GenerationStatus after each generation, once it is logged and checkpointed.
      confirm: transfer-aware evolution: every generation's ``confirm.top`` best new phenotypes are re-evaluated
        with ``confirm.reference`` (through the same backend) and evolution uses the confirmed fitness, bounded for
        the others (mjshift.evolve.confirm). The cache, the log and the checkpoint hold the combined value. None:
        the main fitness alone.

    Raises:
      CheckpointError: if run_dir holds a corrupt checkpoint, another configuration's, an older release's
        checkpoint.pkl, or a log without a checkpoint.
      LockError: if another process (or another run in this one) is running in run_dir.
    """
    if generations < 0:
        raise ValueError(f"generations must be >= 0, got {generations}")
    if confirm is not None and not isinstance(confirm, Confirmation):
        raise TypeError(f"confirm must be a Confirmation or None, got {type(confirm).__name__}")
    if run_dir is None:
        return _evolve(afpo, evaluate, generations, seed, backend, None, hooks, confirm)
    Path(run_dir).mkdir(parents=True, exist_ok=True)
    with DirectoryLock(run_dir):  # a second process on this run directory is refused with LockError
        return _evolve(afpo, evaluate, generations, seed, backend, run_dir, hooks, confirm)


def _evolve(afpo: Afpo, evaluate: Callable, generations: int, seed: int, backend: Backend | None,
            run_dir: Path | None, hooks: Sequence[Callable[[GenerationStatus], None]],
            confirm: Confirmation | None) -> RunResult:
    """``run``'s generations, once its arguments are checked and its run directory (if any) is locked."""
    backend = LocalBackend() if backend is None else backend
    rng = np.random.default_rng(seed)
    state, cache, evaluations, references = afpo.init(), {}, 0, 0
    files = None
    if run_dir is not None:
        files = _RunFiles(run_dir, describe_run(afpo, evaluate, seed, confirm))
        checkpoint = files.resume(afpo.encoding, fitness_bounds(evaluate))
        if checkpoint is None:
            files.save(state, rng, cache, 0, evaluations, references)
        else:
            state, cache, evaluations = checkpoint.state, dict(checkpoint.cache), checkpoint.evaluations
            references = checkpoint.reference_evaluations
            rng.bit_generator.state = checkpoint.rng_state
    while state.generation < generations:
        start = time.perf_counter()
        candidates = afpo.ask(state, rng)
        phenotypes = [c.phenotype for c in candidates]
        if confirm is None:
            (fitness, evaluated), confirmed = evaluate_cached(phenotypes, evaluate, backend, cache), 0
        else:
            fitness, evaluated, confirmed = evaluate_confirmed(phenotypes, evaluate, confirm, backend, cache)
        state = afpo.tell(state, candidates, fitness, rng)
        evaluations += evaluated
        references += confirmed
        seconds = time.perf_counter() - start
        if files is not None:
            log_bytes = append_rows(files.log_path, generation_rows(state))
            files.save(state, rng, cache, log_bytes, evaluations, references)
        status = GenerationStatus(state.generation, generations, state, evaluated, evaluations, seconds, confirmed,
                                  references)
        for hook in hooks:
            hook(status)
    return RunResult(state, evaluations, references)

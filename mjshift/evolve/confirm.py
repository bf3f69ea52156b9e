"""Transfer-aware evolution: the best new robots of every generation are re-evaluated in a reference model.

After Koos, Mouret and Doncieux, "The transferability approach", IEEE TEVC 2013: a fast model (MuJoCo) ranks
the candidates, a trusted one (the beam model) confirms the best few, and evolution runs on a fitness the
reference agrees with, so it cannot climb on the fast model's artefacts.

    confirm = Confirmation(BodyFitness(body, "phase", physics, "pretrain", engine="beam"), top=2, overshoot=1,
                           hold=0.5)
    result = run(afpo, BodyFitness(body, "phase", physics, "pretrain"), 100, seed=0, confirm=confirm)

The rule, per generation (the random start included), over the phenotypes first evaluated in it (cache hits keep
the value they were given when first evaluated):

1. main fitness m from the main evaluator (nan or infinite counts as WORST_FITNESS);
2. the ``top`` phenotypes with the highest m, ties in evaluation order, among those with m > WORST_FITNESS, are
   evaluated by the reference (r) and get min(m, r) - overshoot * max(0, m - r): a robot is as good as the worse
   of the two models says, less ``overshoot`` times what the main model promised beyond the reference (0 by
   default; 1 gives 2r - m for m > r, so a robot that the main model overrates loses twice its excess and
   evolution is pushed towards robots whose main fitness already holds);
3. with b the best of those confirmed values, every other new phenotype gets min(m, c), c = the largest float
   below b (np.nextafter towards -inf): an unconfirmed robot never ranks above a confirmed one of its own
   generation, so the run's champion has always been confirmed;
4. if every confirmed robot failed in the reference (b = WORST_FITNESS), there is nothing to bound by, and "just
   below b" is no fitness at all: the unconfirmed ones get WORST_FITNESS too. The robots the main model liked
   best did not transfer, so nothing of this generation is trusted above the survivors of earlier ones (which
   were confirmed or bounded the same way); the parents survive and AFPO carries on. Keeping their main fitness
   instead would let an unconfirmed robot become the champion.

Robots whose main simulation failed stay WORST_FITNESS and are never sent to the reference (it could only
confirm the worst value). Without widening, a generation therefore costs at most ``top`` reference evaluations,
fewer when fewer of its new phenotypes are valid.

Widening (``hold`` > 0): a confirmed robot *holds* when the reference gives it at least ``hold`` of its main
fitness (r >= hold * m, a failed reference never holds). Where MuJoCo overrates a whole region of the search
space, the ``top`` robots it likes best are the ones it overrates most, none of them holds, and rule 3 then bounds
every other robot just below a confirmed value that no robot earned: the run ranks on ``top`` robots a generation
and may end on a champion that keeps less than ``hold`` of its displacement. So while none of the robots
confirmed in a generation holds, the next ``top`` by main fitness are confirmed as well, until one holds or every
valid new phenotype has been; rules 2-4 then apply to all of them. A generation in which the first ``top`` hold
costs what it did; one in which none does costs up to one reference evaluation per valid new phenotype.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from mjshift.evolve.afpo import clean_fitness
from mjshift.fitness import WORST_FITNESS


@dataclass(frozen=True)
class Confirmation:
    """Re-evaluate the ``top`` best new phenotypes of every generation with ``reference``.

    Attributes:
      reference: picklable module-level ``reference(list of Phenotype) -> fitnesses``, in the main evaluator's
        units (e.g. a BodyFitness with engine="beam"); run through the run's backend.
      top: how many new phenotypes per generation to confirm, >= 1.
      overshoot: penalty per unit of main fitness above the reference fitness, >= 0 (rule 2).
      hold: the share of its main fitness a confirmed robot must keep in the reference to hold, in [0, 1]; while
        none of a generation's confirmed robots holds, the next ``top`` are confirmed too (widening, in the
        module docstring). 0: only the ``top`` are confirmed.

    Raises:
      ValueError: if top is not a positive integer, overshoot is negative or not finite, or hold is not in
        [0, 1].
      TypeError: if reference is not callable.
    """

    reference: Callable
    top: int
    overshoot: float = 0.0
    hold: float = 0.0

    def __post_init__(self):
        if isinstance(self.top, bool) or not isinstance(self.top, (int, np.integer)) or self.top < 1:
            raise ValueError(f"top must be a positive number of phenotypes to confirm, got {self.top!r}")
        if isinstance(self.overshoot, bool) or not (np.isfinite(self.overshoot) and self.overshoot >= 0):
            raise ValueError(f"overshoot must be a finite penalty >= 0, got {self.overshoot!r}")
        object.__setattr__(self, "overshoot", float(self.overshoot))
        if isinstance(self.hold, bool) or not (np.isfinite(self.hold) and 0 <= self.hold <= 1):
            raise ValueError(f"hold must be a share of the main fitness in [0, 1], got {self.hold!r}")
        object.__setattr__(self, "hold", float(self.hold))
        if not callable(self.reference):
            raise TypeError(f"reference must be callable, got {type(self.reference).__name__}")
        object.__setattr__(self, "top", int(self.top))

    def chosen(self, main: np.ndarray) -> np.ndarray:
        """Indices of the phenotypes to confirm: the ``top`` highest main fitnesses above WORST_FITNESS.

        Args:
          main: (n,) cleaned main fitnesses of the generation's new phenotypes, in evaluation order.

        Returns:
          (k,) int indices into main, k <= top, best first; ties keep evaluation order.
        """
        return ranked(main)[: self.top]

    def holds(self, main: np.ndarray, reference: np.ndarray) -> np.ndarray:
        """Which confirmed robots hold: r >= hold * m, r above WORST_FITNESS.

        Args:
          main: (k,) main fitnesses of confirmed robots; reference: (k,) their reference fitnesses, cleaned
            (``cleaned``: nan or infinite is WORST_FITNESS).

        Returns:
          (k,) bool.
        """
        reference = np.asarray(reference, dtype=float)
        return (reference > WORST_FITNESS) & (reference >= self.hold * np.asarray(main, dtype=float))

    def confirm(self, main: np.ndarray, evaluate: Callable[[np.ndarray], Sequence[float]]
                ) -> tuple[np.ndarray, np.ndarray]:
        """Confirms one generation: the ``top`` best, then, with ``hold``, the next ``top`` at a time while none
        of those confirmed holds.

        Args:
          main: (n,) cleaned main fitnesses of the generation's new phenotypes, in evaluation order.
          evaluate: ``evaluate(indices) -> reference fitnesses`` of main[indices], one call per batch.

        Returns:
          ((k,) indices confirmed, in the order they were confirmed; (k,) their reference fitnesses, cleaned), as
          ``confirmed_fitness`` takes them.
        """
        main = np.asarray(main, dtype=float)
        order = ranked(main)
        chosen, reference = order[:0], np.zeros(0)
        for start in range(0, order.size, self.top):
            batch = order[start:start + self.top]
            values = cleaned(evaluate(batch))
            if values.shape != batch.shape:
                raise ValueError(f"the reference must give one fitness per confirmed phenotype, {batch.size}; "
                                 f"got {values.size}")
            chosen, reference = np.concatenate([chosen, batch]), np.concatenate([reference, values])
            if not self.hold or self.holds(main[batch], values).any():
                break
        return chosen, reference


def cleaned(values) -> np.ndarray:
    """(k,) fitnesses as selection uses them: nan or infinite values become WORST_FITNESS (clean_fitness)."""
    return np.array([clean_fitness(v) for v in np.asarray(values, dtype=float).ravel()])


def ranked(main: np.ndarray) -> np.ndarray:
    """(k,) indices of the main fitnesses above WORST_FITNESS, highest first; ties keep evaluation order."""
    main = np.asarray(main, dtype=float)
    order = np.argsort(-main, kind="stable")
    return order[main[order] > WORST_FITNESS]


def confirmed_fitness(main: np.ndarray, chosen: np.ndarray, reference: np.ndarray,
                      overshoot: float = 0.0) -> np.ndarray:
    """The fitness evolution uses for a generation's new phenotypes (rules 2-4 of the module docstring).

    Args:
      main: (n,) main fitnesses, cleaned (finite; WORST_FITNESS for a failure).
      chosen: (k,) indices of the confirmed phenotypes (Confirmation.confirm).
      reference: (k,) reference fitnesses of main[chosen]; nan or infinite counts as WORST_FITNESS.
      overshoot: penalty per unit of main fitness above the reference (Confirmation.overshoot).

    Returns:
      (n,) fitnesses: min(main, reference) - overshoot * max(0, main - reference) at chosen (never below
      WORST_FITNESS), min(main, just below the best of those) elsewhere, or
      WORST_FITNESS elsewhere when every confirmed one is WORST_FITNESS; main unchanged when k = 0.

    Raises:
      ValueError: if reference does not have one value per chosen index.
    """
    main = np.asarray(main, dtype=float)
    chosen = np.asarray(chosen, dtype=int)
    reference = cleaned(reference)
    if reference.shape != chosen.shape:
        raise ValueError(f"reference must hold one fitness per confirmed phenotype, shape {chosen.shape}; "
                         f"got {reference.shape}")
    if chosen.size == 0:
        return main.copy()
    confirmed = np.minimum(main[chosen], reference)
    if overshoot:
        excess = np.maximum(main[chosen] - reference, 0.0)
        confirmed = np.maximum(confirmed - overshoot * excess, WORST_FITNESS)
    best = confirmed.max()
    bound = np.nextafter(best, -np.inf) if best > WORST_FITNESS else WORST_FITNESS
    fitness = np.minimum(main, bound)
    fitness[chosen] = confirmed
    return fitness


"""Prints the beam model's displacements beside the original Voxelyze binary's (reference-spec section 11).

Runs the eleven measured cases (full 4.4 s each; robots sharing a structure and physics run as one batch) and
prints a markdown table. Takes a few minutes on one core: run with OMP_NUM_THREADS=1.

    python experiments/beam_vs_voxelyze.py
"""

import time

from mjshift.simulate.beam import evaluate
from mjshift.simulate.beam_reference import VOXELYZE_REFERENCE


def main() -> None:
    groups = {}  # physics -> indices of the cases run with it
    for index, case in enumerate(VOXELYZE_REFERENCE):
        groups.setdefault(case.physics(), []).append(index)
    results = [None] * len(VOXELYZE_REFERENCE)
    start = time.perf_counter()
    for physics, indices in groups.items():
        outcomes = evaluate([VOXELYZE_REFERENCE[i].robot() for i in indices], physics)
        for index, outcome in zip(indices, outcomes):
            results[index] = outcome
    print("| case | Voxelyze (cm) | beam model (cm) | difference |")
    print("|---|---|---|---|")
    for case, outcome in zip(VOXELYZE_REFERENCE, results):
        relative = outcome.displacement / case.displacement - 1.0
        print(f"| {case.label} | {case.displacement:.4g} | {outcome.displacement:.4g} | {100 * relative:+.1f} % |")
    print(f"\n{time.perf_counter() - start:.0f} s of wall time")


if __name__ == "__main__":
    main()

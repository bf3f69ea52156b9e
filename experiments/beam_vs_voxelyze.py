"""Prints the beam model's displacements beside the original Voxelyze binary's (reference-spec section 11).

Runs the eleven measured cases of shared/voxelyze-reference.json (full 4.4 s each; cases sharing a physics run
as one batch) and prints a markdown table. Takes about a minute on one core: run with OMP_NUM_THREADS=1.

    python experiments/beam_vs_voxelyze.py
"""

import time

from mjshift.reference import load_reference
from mjshift.simulate.beam import evaluate


def main() -> None:
    cases = load_reference()
    groups = {}  # physics -> indices of the cases run with it
    for index, case in enumerate(cases):
        groups.setdefault(case.physics, []).append(index)
    results = [None] * len(cases)
    start = time.perf_counter()
    for physics, indices in groups.items():
        for index, outcome in zip(indices, evaluate([cases[i].robot for i in indices], physics)):
            results[index] = outcome
    print("| case | Voxelyze (cm) | beam model (cm) | difference |")
    print("|---|---|---|---|")
    for case, outcome in zip(cases, results):
        relative = outcome.displacement / case.displacement - 1.0
        print(f"| {case.name} | {case.displacement:.4g} | {outcome.displacement:.4g} | {100 * relative:+.1f} % |")
    print(f"\n{time.perf_counter() - start:.0f} s of wall time")


if __name__ == "__main__":
    main()

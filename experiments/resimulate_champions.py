"""Each champion file's MuJoCo displacement, re-simulated here to all its digits, beside the MuJoCo release.

    python experiments/resimulate_champions.py experiments/results/study/pretrain/run_1/champion.npz ...

Run under two MuJoCo releases (e.g. in two venvs) to see whether a campaign resumed under a newer release goes on
in the same numbers: the printed displacements must agree digit for digit. The robot and physics are the file's
own (as `mjshift simulate FILE` uses them); one thread, so that the figure does not depend on the machine.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco

from mjshift.records.champion import ChampionError, load_champion
from mjshift.simulate import evaluator


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("champions", nargs="+", type=Path, help="champion.npz files")
    args = parser.parse_args()
    simulate = evaluator("mujoco")
    for path in args.champions:
        try:
            champion = load_champion(path)
        except ChampionError as error:
            raise SystemExit(f"resimulate_champions: {error}") from None
        (outcome,) = simulate([champion.robot()], champion.physics, nthread=1)
        shown = "diverged" if outcome.diverged else repr(outcome.displacement)
        print(f"mujoco {mujoco.__version__}  {path}  {shown} cm  (recorded by {champion.metadata.get('code_version')})")


if __name__ == "__main__":
    main()

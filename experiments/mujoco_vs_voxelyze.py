"""MuJoCo displacements beside the original simulator's (reference-spec section 11), at the same timesteps.

  python experiments/mujoco_vs_voxelyze.py [--reference ../shared/voxelyze-reference.json]
"""

import argparse

from mjshift.reference import DEFAULT_PATH, load_reference
from mjshift.simulate.mujoco import evaluate


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reference", default=DEFAULT_PATH)
    args = parser.parse_args()
    print(f"{'case':58s} {'Voxelyze (cm)':>13} {'MuJoCo (cm)':>12} {'ratio':>7}")
    for case in load_reference(args.reference):
        (outcome,) = evaluate([case.robot], case.physics)
        value = float("nan") if outcome.diverged else outcome.displacement
        print(f"{case.name:58s} {case.displacement:13.4f} {value:12.4f} {value / case.displacement:7.2f}", flush=True)


if __name__ == "__main__":
    main()

"""Export example: pressures of a sample shape and what single-inlet grouping costs in displacement.

Two shapes of the three-legs-cut body (the paper's Fig. "tucker" case), driven by the travelling wave phi = x / 6,
under the shapeshifting physics (SHAPE_RECOVERY, DtFrac 0.3):
  "paper-like": top layer 1.8 cm, the 8 corner-column voxels below it 1.6 cm, all others 0.8 cm, i.e. the 44
                voxels the paper put on its one inlet, the rest contracted;
  "cppn":       rest sizes from one random rest-size CPPN (as evolution's generation 0 draws them), seed 0.
For each: the pre-export cross-check (beam / MuJoCo), the resting pressures for both membranes, and the MuJoCo
displacement of the design against its grouped versions (the paper's rule with 44 voxels, or as many as are
inflated; k-means with 1 and 3 inlets), with punctured voxels at the nominal 1 cm or keeping smaller sizes.

  python experiments/export_example.py [--out experiments/results/export_example] [--no-beam]
"""

import argparse
from pathlib import Path

import numpy as np

from mjshift.crosscheck import random_shapes
from mjshift.export import (BLUE, PURPLE, cluster_inlets, grouping_costs, largest_on_one_inlet, plan_pressures,
                            transfer_check, write_vxa)
from mjshift.export.pressure import write_csv
from mjshift.physics import SHAPE_RECOVERY
from mjshift.robot import Robot
from mjshift.structure import damage
from mjshift.units import CM


def paper_like(body) -> Robot:
    x, y, z = body.coords.T
    corner_column = np.isin(x, (0, 5)) & np.isin(y, (0, 5)) & np.isin(z, (2, 3))
    rest = np.where(z == 4, 1.8, np.where(corner_column, 1.6, 0.8)) * CM
    return Robot(body, rest, x / 6, label="paper-like")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default="experiments/results/export_example")
    parser.add_argument("--no-beam", action="store_true", help="skip the (slow) beam-model cross-check")
    args = parser.parse_args()
    physics = SHAPE_RECOVERY
    body = damage("three_legs")
    cppn = random_shapes(body, 1, np.random.default_rng(0), phase=body.coords[:, 0] / 6)[0]
    designs = [paper_like(body), Robot(body, cppn.rest_size, cppn.phase, label="cppn")]
    out = Path(args.out)
    for robot in designs:
        print(f"== {robot.label}: {body.name}, {robot.n_voxels} voxels, rest sizes {robot.rest_size.min() / CM:.2f}"
              f"-{robot.rest_size.max() / CM:.2f} cm")
        if not args.no_beam:
            print("  " + transfer_check(robot, physics).summary())
        for membrane in (BLUE, PURPLE):
            plan = plan_pressures(robot, membrane)
            print("  " + plan.summary())
            write_csv(plan, out / f"{robot.label}_{membrane.name.split(':')[0]}_pressures.csv")
        write_vxa(robot, physics, out / f"{robot.label}.vxa")
        count = min(44, int(np.sum(robot.rest_size > CM)))  # the paper's 44, if that many voxels are inflated
        groupings = []
        for punctured in ("nominal", "deflated"):
            groupings += [(f"largest {count}, {punctured}", largest_on_one_inlet(robot, count, punctured=punctured)),
                          (f"k-means 1, {punctured}", cluster_inlets(robot, 1, punctured=punctured))]
        groupings += [("k-means 3, nominal", cluster_inlets(robot, 3))]
        costs = grouping_costs([g for _, g in groupings], physics)
        for (name, grouping), cost in zip(groupings, costs):
            plan = plan_pressures(grouping.robot, PURPLE, inlet=grouping.inlet)
            lines = ", ".join(f"{p / 1e3:.2f} kPa x{n}" for _, p, n in plan.inlet_pressures())
            print(f"  {name:22s} {cost.summary()}; purple lines: {lines or 'none'}")
            print(f"  {'':22s} {grouping.summary()}")


if __name__ == "__main__":
    main()

"""A fresh campaign over every scenario and both options, then its transfer to the reference (issue 12's check).

    python experiments/transfer_campaign.py runs/plain_seed2030 --seed 2030            # plain MuJoCo evolution
    python experiments/transfer_campaign.py runs/confirmed_seed2031 --seed 2031 --transfer-aware 1 --transfer-penalty 1
    python experiments/transfer_campaign.py runs/widened_seed2034 --seed 2034 --transfer-aware 2 --transfer-penalty 1 \
        --transfer-hold 0.5                                                                  # today's default
    python experiments/transfer_campaign.py runs/soft_floor_seed2032 --seed 2032 --lattice soft_floor   # 0.1's lattice

(The studies in experiments/results/transfer/ ran lattices that were named differently then; each campaign.json
there records its exact physics, and experiments/results/README.md gives the command, code version and outcome of
each.)

The design is the quick preset's sizes (population 8, 20 predamage and 7 recovery generations) with two
pretraining runs and one controller per scenario and option: 2 + 9 x 2 = 20 champions (``--controllers 2``: each
pretraining run's controller in every scenario and option, 2 + 9 x 2 x 2 = 38). Give it a seed that no
fitting used. Both steps resume: rerun the same command after an interruption. It then prints the transfer table
(mjshift transfer) and the targets: median transfer >= 0.8 and none below 0.5 for plain evolution, median >= 0.9
with transfer-aware evolution.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mjshift.campaign.presets import preset
from mjshift.campaign.runner import run_campaign
from mjshift.campaign.transfer import transfer_campaign
from mjshift.physics import MUJOCO_PRESETS
from mjshift.records.transfer_table import POOR_TRANSFER

def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory", type=Path)
    parser.add_argument("--seed", type=int, required=True, help="campaign seed (use one no fitting used)")
    parser.add_argument("--transfer-aware", type=int, default=0, metavar="K")
    parser.add_argument("--transfer-penalty", type=float, default=0.0, metavar="P",
                        help="with --transfer-aware: penalty per cm MuJoCo promises beyond the beam model")
    parser.add_argument("--transfer-hold", type=float, default=0.0, metavar="H",
                        help="with --transfer-aware: widen a generation's confirmations while none keeps this share")
    parser.add_argument("--lattice", choices=sorted(MUJOCO_PRESETS), default="default")
    parser.add_argument("--set", action="append", default=[], metavar="[KIND:]FIELD=VALUE",
                        help="a physics change, as `mjshift campaign --set` (e.g. mujoco.floor_bounds=true)")
    parser.add_argument("--controllers", type=int, default=1, help="controllers per scenario and option")
    parser.add_argument("--threads", type=int, default=0, help="simulation threads (0: every CPU)")
    parser.add_argument("--progress", action="store_true")
    args = parser.parse_args()
    design = preset("quick", seed=args.seed, n_pretrain=2, n_controllers=args.controllers, size_effect_runs=0,
                    transfer_aware=args.transfer_aware, transfer_penalty=args.transfer_penalty,
                    transfer_hold=args.transfer_hold,
                    lattice=MUJOCO_PRESETS[args.lattice],
                    physics_settings=tuple(tuple(text.split("=", 1)) for text in args.set))
    run_campaign(args.directory, design, nthread=args.threads, progress=args.progress)
    table = transfer_campaign(args.directory, progress=args.progress)
    print(table.summary())
    print(table.kind_table())
    target = 0.9 if args.transfer_aware else 0.8
    poor = sum(1 for ratio in table.ratios if ratio < POOR_TRANSFER)
    print(f"target: median >= {target} ({'met' if table.median >= target else 'not met'}: {table.median:.3f}); "
          f"none below {POOR_TRANSFER} ({'met' if poor == 0 else f'not met: {poor}'})")


if __name__ == "__main__":
    main()

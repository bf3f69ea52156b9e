"""Recovery runs of one scenario under several confirmation settings, and how much of each champion holds.

    python experiments/confirmation_variants.py runs/confirmation_variants \\
        --pretrained experiments/results/study/pretrain/run_1/champion.npz --scenario all_legs --option shape \\
        --turns 0 1 3 --variants 2:1 2:2 4:1 2:1:0.5

Each variant K:P[:H] is the preset's run (``--preset``, default study: its population and recovery generations,
its seed) with ``transfer_aware=K, transfer_penalty=P, transfer_hold=H`` (H 0 unless given); each run keeps the
given predamage controller turned by the given quarter-turns (the campaign's controllers c = 3 x turns + pretraining run, for a three-run pretraining). The
run seeds are the preset's, so ``2:1`` on the study's seed repeats the study's own runs. Runs resume (rerun the
command); their directories are DIRECTORY/K_P[_H]/turns_T. For every champion it prints, and writes to
DIRECTORY/variants.csv, its confirmed fitness, its MuJoCo and reference displacements, transfer = reference /
MuJoCo, the reference evaluations the run made and the run's CPU seconds (this process, summed over its threads;
nan for a run an earlier call made, unless that call's row is kept). Rows of earlier calls for other variants or
turns stay in variants.csv; a run given again replaces its row, keeping its CPU seconds when it was only loaded.

A variant tuned on these controllers must be judged on others: a fresh campaign on a seed no tuning used
(experiments/transfer_campaign.py).
"""

from __future__ import annotations

import argparse
import csv
import io
import time
from pathlib import Path

from mjshift.campaign.design import RunSpec
from mjshift.campaign.presets import preset
from mjshift.campaign.recovery import recover
from mjshift.campaign.runner import code_version
from mjshift.records.atomic import FileRefused, atomic_write
from mjshift.records.champion import CHAMPION_NAME, load_champion
from mjshift.simulate import evaluator
from mjshift.simulate.outcome import transfer

FIELDS = ("variant", "turns", "confirmed_cm", "mujoco_cm", "reference_cm", "transfer", "reference_evaluations",
          "cpu_s")


def variant(text: str) -> tuple[int, float, float]:
    """"K:P" or "K:P:H" -> (K, P, H); H (transfer_hold) defaults to 0."""
    top, penalty, hold = (text.split(":") + ["0", "0"])[:3]
    return int(top), float(penalty), float(hold)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory", type=Path)
    parser.add_argument("--pretrained", type=Path, required=True, help="the predamage champion file")
    parser.add_argument("--pretrain-run", type=int, default=1, help="its pretraining run (names the run seeds)")
    parser.add_argument("--preset", default="study")
    parser.add_argument("--seed", type=int, default=None, help="campaign seed (default: the preset's)")
    parser.add_argument("--scenario", default="all_legs")
    parser.add_argument("--option", default="shape", choices=("control", "shape", "both"))
    parser.add_argument("--turns", type=int, nargs="+", default=[0, 1, 3])
    parser.add_argument("--variants", type=variant, nargs="+", default=[(2, 1.0, 0.0)], metavar="K:P[:H]")
    parser.add_argument("--threads", type=int, default=0)
    args = parser.parse_args()

    predamage = load_champion(args.pretrained)
    table = args.directory / "variants.csv"
    earlier = {}
    if table.is_file() and not table.is_symlink():
        with open(table, newline="") as handle:
            earlier = {(row["variant"], int(row["turns"])): row for row in csv.DictReader(handle)}
    rows = []
    for top, penalty, hold in args.variants:
        changes = {"transfer_aware": top, "transfer_penalty": penalty, "transfer_hold": hold}
        if args.seed is not None:
            changes["seed"] = args.seed
        design = preset(args.preset, **changes)
        body = design.damaged(args.scenario)
        for turns in args.turns:
            index = design.n_pretrain * turns + args.pretrain_run
            spec = RunSpec("recovery", args.scenario, args.option, index, design.recovery_generations,
                           pretrain_run=args.pretrain_run, quarter_turns=turns * design.turn_step, body=body)
            name = f"{top}_{penalty:g}" + (f"_{hold:g}" if hold else "")
            run_dir = args.directory / name / f"turns_{turns}"
            run_dir.mkdir(parents=True, exist_ok=True)
            made = not (run_dir / CHAMPION_NAME).exists()
            start = time.process_time()
            champion = recover(spec, design, run_dir, predamage, nthread=args.threads,
                                code_version=code_version()) if made else \
                load_champion(run_dir / CHAMPION_NAME)
            cpu = time.process_time() - start if made else float("nan")
            robot, physics = champion.robot(), champion.physics
            simulated = evaluator("mujoco")([robot], physics, nthread=args.threads)[0]
            reference = evaluator("beam")([robot], physics)[0]
            key = (name.replace("_", ":"), turns)
            if not made and key in earlier:
                cpu = float(earlier[key]["cpu_s"])
            row = {"variant": key[0], "turns": turns, "confirmed_cm": champion.fitness,
                   "mujoco_cm": simulated.displacement, "reference_cm": reference.displacement,
                   "transfer": transfer(simulated, reference),
                   "reference_evaluations": champion.metadata.get("reference_evaluations", 0), "cpu_s": cpu}
            rows.append(row)
            print("  ".join(f"{field} {value:.4g}" if isinstance(value, float) else f"{field} {value}"
                            for field, value in row.items()), flush=True)
    merged = {**earlier, **{(row["variant"], row["turns"]): row for row in rows}}
    text = io.StringIO(newline="")
    writer = csv.DictWriter(text, FIELDS)
    writer.writeheader()
    writer.writerows(merged[key] for key in sorted(merged, key=lambda key: (key[0], int(key[1]))))
    try:
        atomic_write(table, text.getvalue())
    except FileRefused as error:
        raise SystemExit(f"confirmation_variants: {error}") from None


if __name__ == "__main__":
    main()

"""Commands on campaigns: demo, campaign, presets, report, transfer.

A campaign that is about to run, ``--plan`` and ``presets`` first measure this machine's MuJoCo and reference
speeds (``measure_speed``, about a second) and print the plan with the hours those speeds give; a finished
campaign, the Dask backend and the warp engine (whose speed on a GPU is unmeasured) are priced at the stored
speeds instead, and say so. ``transfer`` re-simulates in the engine the campaign ran, or in ``--engine``.
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

from mjshift.cli.options import (
    CAMPAIGN_ENGINE_HELP,
    MUJOCO_ENGINE_HELP,
    SET_HELP,
    TRANSFER_AWARE_HELP,
    TRANSFER_HOLD_HELP,
    TRANSFER_PENALTY_HELP,
    DefaultsShown,
    UsageError,
    add_mujoco_argument,
    add_run_arguments,
    check_run_arguments,
    nonnegative_float,
    nonnegative_int,
    positive_int,
    probability,
    share,
    threads,
)
from mjshift.campaign.presets import PRESETS
from mjshift.physics import MUJOCO_PRESETS
from mjshift.settings import parse_setting_argument
from mjshift.simulate import MUJOCO_ENGINES
from mjshift.simulate import require as require_engine
from mjshift.structure import BODIES, DAMAGES


def _backend(args):
    from mjshift.evolve import make_backend

    if args.backend == "dask":
        return make_backend("dask", scheduler=args.scheduler, chunk_size=args.chunk_size,
                            connect_timeout=args.connect_timeout)
    return make_backend("local")


def _speed(preset, args, finished: bool = False):
    """The speed the plan is priced at: measured here, now, unless nothing will be simulated here."""
    from mjshift.campaign.design import fallback_speed, measure_speed

    stored = fallback_speed()
    if finished:  # nothing to measure for
        return replace(stored, source=stored.source + "; every run is done already")
    if preset.engine == "warp":  # measure_speed times MuJoCo C; timing Warp would compile its kernels first
        return replace(stored, source=stored.source + "; not measured here for the warp engine")
    if getattr(args, "backend", "local") == "dask":
        return replace(stored, source=stored.source + "; the evaluations run on the Dask cluster")
    return measure_speed(preset, getattr(args, "nthread", 0))


def _run_campaign(directory, preset, args, pretrained=()) -> int:
    from mjshift.campaign import comparison_table, run_campaign
    from mjshift.campaign.design import cost_table, design
    from mjshift.campaign.runner import runs_done

    started = False
    try:
        # start-up: a file, another configuration, a directory in use or an absent scheduler is refused before
        # any plan or measurement
        done = runs_done(directory, preset)
        backend = _backend(args)
        try:
            print(cost_table(preset, _speed(preset, args, finished=done == len(design(preset)))), flush=True)
            start, started = time.perf_counter(), True
            summary = run_campaign(directory, preset, backend=backend, nthread=args.nthread,
                                   progress=not args.no_progress, report=lambda line: print(line, flush=True),
                                   pretrained=pretrained)
        finally:
            backend.close()
    except KeyboardInterrupt:
        if started:
            print(f"mjshift {args.command}: interrupted: every finished generation is checkpointed; run the same "
                  f"command again to resume (partial table in {directory}/curves.csv)", file=sys.stderr)
        else:
            print(f"mjshift {args.command}: interrupted before the campaign started; nothing was run",
                  file=sys.stderr)
        return 130
    print(comparison_table(summary))
    print(f"{summary.ran} runs done now, {summary.skipped} already done, {summary.evaluations} evaluations in "
          f"{time.perf_counter() - start:.0f} s; curves in {directory}/curves.csv")
    return 0


def _mujoco(args):
    """The named MuJoCo settings asked for (--mujoco), or None (the physics presets' own)."""
    return None if args.mujoco is None else MUJOCO_PRESETS[args.mujoco]


def _settings(args) -> tuple[tuple[str, str], ...]:
    """The --set [KIND:]FIELD=VALUE arguments as (target, text) pairs for CampaignPreset.physics_settings
    (mjshift.settings.parse_setting_argument; ConfigurationError for an argument without "=")."""
    return tuple(parse_setting_argument(text) for text in args.set or ())


def _confirmation(directory, args) -> dict:
    """--transfer-aware, --transfer-penalty and --transfer-hold, or what the campaign in ``directory`` recorded
    (mjshift.campaign.runner.resumed_confirmation)."""
    from mjshift.campaign.runner import resumed_confirmation

    return resumed_confirmation(directory, args.transfer_aware, args.transfer_penalty, args.transfer_hold)


DEMO_INTRO = """\
mjshift demo: the paper's experiment in miniature. A quadruped that learned to walk (a released champion,
trained with confirmation in the reference beam model; --train trains one here instead) loses all four legs.
The legless body then recovers for 10 generations in two ways: by re-evolving its controller from scratch
(control), and by keeping the old controller and evolving every voxel's resting size (shape). Every
generation's two best new robots are re-simulated in the reference (the next two too, while none keeps half its
distance there), and evolution runs on the fitness it confirms. "relative" is a champion's displacement
divided by the intact quadruped's: below 1, damage cost speed that recovery did not win back."""


def cmd_demo(args) -> int:
    """The default end-to-end job: recover a released quadruped (or one trained here) from losing its legs, by
    control and by shape, and show how much of each result holds in the reference."""
    from mjshift.campaign import preset
    from mjshift.campaign.pretrained import PretrainedError, released_champions, with_pretrained
    from mjshift.campaign.runner import trained_itself

    check_run_arguments(args)
    chosen = preset("demo", **_confirmation(args.out, args), lattice=_mujoco(args), physics_settings=_settings(args))
    files = ()
    if not args.train and not trained_itself(args.out):  # made with --train, or before demos recovered
        files = released_champions()
        try:
            chosen = with_pretrained(chosen, files)
        except PretrainedError as error:
            raise UsageError(f"{error}; or add --train to train a quadruped here with these settings") from None
    print(DEMO_INTRO, flush=True)
    status = _run_campaign(args.out, chosen, args, files)
    if status != 0:
        return status
    print("\nHow much of it holds in the reference beam model (each champion re-simulated in both engines):",
          flush=True)
    return _transfer(args.out, args, champions=True)


def _bodies(directory, args) -> dict:
    """body, damages and scenarios for ``preset(...)``: --body (default the quadruped) and the --damage specs,
    whose scenario names are the campaign's scenarios; else, for a campaign in ``directory`` on another body or
    damages than the paper's, those it recorded (it resumes without the user's files; --scenarios may pick some);
    else the --scenarios given (None: the preset's)."""
    from mjshift.campaign.runner import recorded_bodies
    from mjshift.structure import DAMAGES, GRID_SHAPE, QUADRUPED, apply_damage, load_body

    if args.body is not None or args.damage is not None:
        if args.scenarios is not None and args.damage is not None:
            raise UsageError("--scenarios and --damage both choose the damages: give the paper's by name to --damage")
        body = load_body(args.body or "quadruped")
        if args.damage is None and body.shape != GRID_SHAPE:
            raise UsageError(f"the body {body.name!r} is {' x '.join(map(str, body.shape))}, and the paper's damages "
                             "cut the 6 x 6 x 5 grid: give its damages with --damage (boxes x0:x1,y0:y1,z0:z1 or .npz "
                             "masks)")
        damages = tuple(apply_damage(body, spec) for spec in args.damage or ())
        return {"body": body, "damages": damages,
                "scenarios": tuple(d.name for d in damages) if damages else args.scenarios}
    recorded = recorded_bodies(directory) if directory else None
    if recorded is not None:
        body, damages = recorded
        if body != QUADRUPED or any(damaged != DAMAGES.get(damaged.name) for damaged in damages):
            return {"body": body, "damages": damages,
                    "scenarios": args.scenarios or tuple(damaged.name for damaged in damages)}
    return {"scenarios": args.scenarios}


def cmd_campaign(args) -> int:
    from mjshift.campaign import preset
    from mjshift.campaign.design import cost_table

    check_run_arguments(args)
    chosen = preset(args.preset, options=args.options, n_controllers=args.controllers,
                    control_start=args.control_start, **_confirmation(args.directory, args),
                    lattice=_mujoco(args), physics_settings=_settings(args), engine=args.engine,
                    **_bodies(args.directory, args))
    files = ()
    if args.pretrained:
        from mjshift.campaign.pretrained import pretrained_files, with_pretrained

        files = pretrained_files(args.pretrained)
        chosen = with_pretrained(chosen, files)
    if args.plan:
        print(cost_table(chosen, _speed(chosen, args)))
        return 0
    require_engine(chosen.engine)  # without the gpu extra: one line naming it, before anything is written
    return _run_campaign(args.directory, chosen, args, files)


def cmd_presets(args) -> int:
    from mjshift.campaign import PRESETS
    from mjshift.campaign.design import cost_table

    speed = _speed(PRESETS["quick"], args)  # one measurement prices every preset (same batches and threads)
    print("\n\n".join(cost_table(p, speed) for p in PRESETS.values()))
    return 0


def cmd_report(args) -> int:
    from mjshift.report import report_main

    out = Path(args.out) if args.out is not None else Path(args.run_dir) / "report"
    if out.exists() and not out.is_dir():
        raise UsageError(f"{out} is a file; the report is a folder of files: give --out a folder (new or existing)")
    report = report_main(args.run_dir, args.out, args.resamples, args.seed, args.alpha,
                         progress=lambda line: print(line, file=sys.stderr, flush=True))
    print(report.summary())
    return 0


def cmd_transfer(args) -> int:
    """Every champion of a campaign in its MuJoCo engine (or --engine) and in the reference beam model:
    DIR/transfer.csv and a summary."""
    return _transfer(args.directory, args)


def _transfer(directory, args, champions: bool = False) -> int:
    """Runs ``mjshift transfer`` on ``directory`` and prints its summary: per champion with ``champions``, else
    per kind of run."""
    from mjshift.campaign.transfer import champion_table, transfer_campaign
    from mjshift.records.layout import TRANSFER_FILE

    try:
        table = transfer_campaign(directory, engine=getattr(args, "engine", None), nthread=args.nthread,
                                  progress=not args.no_progress, report=lambda line: print(line, flush=True))
    except KeyboardInterrupt:
        print(f"interrupted: {directory}/{TRANSFER_FILE} holds the rows done so far; run `mjshift transfer "
              f"{directory}` to finish it", file=sys.stderr)
        return 130
    print(table.summary())
    print(champion_table(directory, table) if champions else table.kind_table())
    return 0


def add_commands(sub) -> None:
    """Adds demo, campaign, presets, report and transfer to the subparsers ``sub``."""
    demo = sub.add_parser("demo", formatter_class=DefaultsShown,
                          help="cut the legs off a released quadruped, recover by shape and by control, compare "
                               "in MuJoCo and in the reference (its plan and the time it takes on this machine are "
                               "printed first; a second call reuses the finished runs)")
    demo.add_argument("--out", default="runs/demo", help="campaign directory")
    demo.add_argument("--train", action="store_true",
                      help="train the quadruped here (16 generations) instead of recovering the released one")
    demo.add_argument("--transfer-aware", type=int, metavar="K", help=TRANSFER_AWARE_HELP)
    demo.add_argument("--transfer-penalty", type=nonnegative_float, metavar="P", help=TRANSFER_PENALTY_HELP)
    demo.add_argument("--transfer-hold", type=share, metavar="H", help=TRANSFER_HOLD_HELP)
    add_mujoco_argument(demo)
    demo.add_argument("--set", action="append", metavar="[KIND:]FIELD=VALUE", help=SET_HELP)
    add_run_arguments(demo)
    demo.set_defaults(func=cmd_demo)

    campaign = sub.add_parser("campaign", formatter_class=DefaultsShown,
                              help="run (or resume) a whole campaign from a preset")
    campaign.add_argument("directory", help="campaign directory; an existing one is resumed")
    campaign.add_argument("--preset", default="smoke", choices=list(PRESETS),
                          help="the design and its sizes (`mjshift presets` prints each)")
    campaign.add_argument("--scenarios", nargs="+", choices=list(DAMAGES), metavar="SCENARIO",
                          help=f"damage scenarios instead of the preset's, out of {', '.join(DAMAGES)}")
    campaign.add_argument("--body", metavar="FILE|NAME",
                          help=f"the robot instead of the paper's quadruped: one of {', '.join(BODIES)}, or a .vxa / "
                               ".vxc file (its structure), an .npz holding a boolean grid 'occupied' indexed [x, y, "
                               "z] with z up, or a champion file; recorded by value in campaign.json (a campaign "
                               "resumes without it)")
    campaign.add_argument("--damage", nargs="+", metavar="NAME|FILE|BOX",
                          help="the damage scenarios instead of the preset's: paper damages by name (cuts of the "
                               "6 x 6 x 5 grid), boxes x0:x1,y0:y1,z0:z1 of cells to remove (scenario "
                               "box_<x0>_<x1>_...), or .npz files holding a boolean mask 'remove' of the body's grid "
                               "(scenario: the file's name); each damaged body must stay one piece; recorded by value")
    campaign.add_argument("--options", nargs="+", choices=["control", "shape", "both"],
                          help="recovery options instead of the preset's")
    campaign.add_argument("--controllers", type=positive_int, metavar="N",
                          help="controllers per scenario and option instead of the preset's (at most 4 per "
                               "pretraining run: its quarter-turns)")
    campaign.add_argument("--control-start", choices=["random", "predamage"],
                          help="control recovery from random CPPNs (the original) or the predamage CPPN (default: "
                               "the preset's, random)")
    campaign.add_argument("--transfer-aware", type=int, metavar="K", help=TRANSFER_AWARE_HELP)
    campaign.add_argument("--transfer-penalty", type=nonnegative_float, metavar="P", help=TRANSFER_PENALTY_HELP)
    campaign.add_argument("--transfer-hold", type=share, metavar="H", help=TRANSFER_HOLD_HELP)
    add_mujoco_argument(campaign)
    campaign.add_argument("--set", action="append", metavar="[KIND:]FIELD=VALUE", help=SET_HELP)
    campaign.add_argument("--engine", default="mujoco", choices=MUJOCO_ENGINES, help=CAMPAIGN_ENGINE_HELP)
    campaign.add_argument("--pretrained", nargs="+", metavar="PATH",
                          help="start recovery from released predamage champions instead of pretraining: champion "
                               "files, folders of them, or campaign directories (their pretrain/run_<k>); each "
                               "becomes a pretraining run, so the preset's controllers must fit 4 quarter-turns "
                               "of each; recorded by sha256 in campaign.json")
    campaign.add_argument("--plan", action="store_true",
                          help="print the design and its cost (at the speeds measured here), run nothing")
    add_run_arguments(campaign)
    campaign.set_defaults(func=cmd_campaign)

    presets = sub.add_parser("presets", formatter_class=DefaultsShown,
                             help="print every campaign preset's design and estimated cost")
    presets.set_defaults(func=cmd_presets)

    report = sub.add_parser("report", formatter_class=DefaultsShown,
                            help="statistics, tables and figures of a (possibly partial) campaign")
    report.add_argument("run_dir", help="the campaign directory")
    report.add_argument("--out", help="output folder (default: RUN_DIR/report)")
    report.add_argument("--resamples", type=positive_int, default=9999, metavar="N",
                        help="bootstrap resamples per confidence interval")
    report.add_argument("--seed", type=nonnegative_int, default=0, help="bootstrap seed")
    report.add_argument("--alpha", type=probability, default=0.01,
                        help="significance level of the corrected p-values, in (0, 1)")
    report.set_defaults(func=cmd_report)

    transfer = sub.add_parser("transfer", formatter_class=DefaultsShown,
                              help="simulate every champion of a campaign in the reference beam model too: "
                                   "DIR/transfer.csv (reference cm / MuJoCo cm)")
    transfer.add_argument("directory", help="the campaign directory; a second call computes only new champions")
    transfer.add_argument("--engine", choices=MUJOCO_ENGINES,
                          help=MUJOCO_ENGINE_HELP + "; default: the engine the campaign ran (its campaign.json)")
    transfer.add_argument("--nthread", type=threads, default=0, metavar="N",
                          help="MuJoCo simulation threads; 0 uses every CPU")
    transfer.add_argument("--no-progress", action="store_true", help="no progress bar")
    transfer.set_defaults(func=cmd_transfer)

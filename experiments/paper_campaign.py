"""The paper's full campaign (preset "paper") with its evaluations on a Dask cluster.

Population 50, 1500 predamage and 500 postdamage generations, 9 scenarios x control and shape x 20 controllers
(5 pretraining runs x 4 quarter-turns) and the 2 cm size-effect control: about 1e7 evaluations, some 3000 hours
of this 2-core machine, so a cluster's job. The driver process is light (selection and logging); run it where it
can stay up, e.g. on a login node inside tmux. Rerunning the same command resumes.

Runs go one after another and a generation is 51 evaluations, so about 51 worker threads are all one run can use;
each evaluation then runs single-threaded (nthread=1).

  python experiments/paper_campaign.py campaigns/paper --scheduler tcp://head:8786
  python experiments/paper_campaign.py campaigns/paper --slurm 6 --cores 9      # dask-jobqueue: 6 jobs x 9 cores
  python experiments/paper_campaign.py campaigns/paper --plan                   # design and cost only
"""

import argparse

from mjshift.campaign import PAPER, comparison_table, cost_table, run_campaign
from mjshift.evolve import make_backend


def cluster(args):
    """A scheduler address, or a SLURM cluster scaled to --slurm jobs (dask-jobqueue)."""
    if args.slurm:
        from dask_jobqueue import SLURMCluster

        slurm = SLURMCluster(cores=args.cores, processes=1, memory=f"{2 * args.cores} GiB", walltime="24:00:00")
        slurm.scale(jobs=args.slurm)
        return slurm
    return args.scheduler


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory")
    parser.add_argument("--scheduler", help="Dask scheduler address")
    parser.add_argument("--slurm", type=int, help="start this many SLURM jobs as Dask workers instead")
    parser.add_argument("--cores", type=int, default=8, help="cores per SLURM job")
    parser.add_argument("--plan", action="store_true")
    args = parser.parse_args()
    print(cost_table(PAPER))
    if args.plan:
        return
    if not (args.scheduler or args.slurm):
        parser.error("give --scheduler or --slurm (or --plan)")
    backend = make_backend("dask", scheduler=cluster(args))
    try:
        summary = run_campaign(args.directory, PAPER, backend=backend, nthread=1, progress=True)
    finally:
        backend.close()
    print(comparison_table(summary))


if __name__ == "__main__":
    main()

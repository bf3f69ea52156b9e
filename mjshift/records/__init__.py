"""The files a campaign leaves on disk: how each is named, laid out, written and read back.

One module owns each format; campaign, report, export and transfer read and write through them (the evolve
layer owns its run's checkpoint.npz and log.csv, written with the same atomic writes and lock):

  layout          Experiment, RunKey <-> run directories, the file names, runs_on_disk
  campaign_file   campaign.json: the preset, full configuration, design; recorded_physics, Design
  compat          older records: every form an earlier release wrote and what it is read as now (physics records,
                  campaign.json presets, checkpoint configurations), in one table
  curves          curves.csv: every run's best-so-far curve; RunCurve
  champion        champion.npz: the best robot of a run with its exact physics; one validated Champion;
                  campaign_champions, best_of_each_group
  transfer_table  transfer.csv: every champion in both engines
  vxa             VoxCAD / Voxelyze .vxa files, in and out
  atomic          safe file access: atomic_write (temporary file, fsync, rename; never through a symbolic link),
                  read_file (regular files only, capped), open_log, output_directory, inner_directory
  npz             read_npz: .npz arrays without pickles, declared shapes capped before anything is allocated
  lock            DirectoryLock: one writer per campaign or run directory (flock; a killed holder's lock is free)
"""

from mjshift.records.atomic import atomic_write
from mjshift.records.lock import DirectoryLock, LockError

__all__ = ["atomic_write", "DirectoryLock", "LockError"]

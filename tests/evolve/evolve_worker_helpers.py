"""Evaluation functions for the Dask tests that misbehave once; imported by name on worker processes.

The test module puts this folder on sys.path before it starts a cluster, so spawned workers can import it.
"""

import os
import signal
import time
from dataclasses import dataclass

from mjshift.evolve import travelling_wave


def first_call_anywhere(marker: str) -> bool:
    """True for the first caller in any process: it creates the marker file, which makes every later call False."""
    try:
        os.close(os.open(marker, os.O_CREAT | os.O_EXCL))
    except FileExistsError:
        return False
    return True


@dataclass(frozen=True)
class KillWorkerOnce:
    """Evaluates travelling_wave, except that the first call anywhere (marked by a file) kills its own process."""

    marker: str

    def __call__(self, phenotypes):
        if not first_call_anywhere(self.marker):
            return travelling_wave(phenotypes)
        os.kill(os.getpid(), signal.SIGKILL)


@dataclass(frozen=True)
class FailOnce:
    """Evaluates travelling_wave, except that the first call anywhere (marked by a file) raises."""

    marker: str

    def __call__(self, phenotypes):
        if not first_call_anywhere(self.marker):
            return travelling_wave(phenotypes)
        raise RuntimeError("transient failure")


@dataclass(frozen=True)
class Sleep:
    """Sleeps, then evaluates travelling_wave."""

    seconds: float

    def __call__(self, phenotypes):
        time.sleep(self.seconds)
        return travelling_wave(phenotypes)

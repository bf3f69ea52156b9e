"""A process-wide setting held while any block needs it: the first block to enter (of any thread) applies it, the
last to leave puts back what was there before; blocks nest. MuJoCo's warning handler
(mjshift.simulate.mujoco.quiet_warnings) and Warp's log level (mjshift.simulate.warp.quiet) are such settings.

    COUNTED = SharedSetting(install_counter, mujoco.set_mju_user_warning)
    with COUNTED.held():   # install_counter() ran if no other block held it; its return value is restored later
        ...
"""

from __future__ import annotations

import contextlib
import threading
from typing import Callable, Iterator


class SharedSetting:
    """One process-wide setting, applied while at least one ``held()`` block runs (thread-safe).

    Args:
      apply: sets the setting and returns what ``restore`` needs to put the previous one back.
      restore: called with apply's return value when the last block leaves.
    """

    def __init__(self, apply: Callable[[], object], restore: Callable[[object], None]):
        self._apply, self._restore = apply, restore
        self._lock = threading.Lock()
        self._depth = 0
        self._saved: object = None

    @contextlib.contextmanager
    def held(self) -> Iterator[None]:
        """The setting in force for the block (applied on the first entry, restored on the last exit)."""
        with self._lock:
            if self._depth == 0:
                self._saved = self._apply()
            self._depth += 1
        try:
            yield
        finally:
            with self._lock:
                self._depth -= 1
                if self._depth == 0:
                    saved, self._saved = self._saved, None
                    self._restore(saved)

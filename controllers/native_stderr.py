"""Silence a C++ library's messages on the process's stderr for a block of code.

placo's ``HumanoidRobot`` prints "Can't find head frames in the model,
camera_look_at won't work" from C++ each time a robot model is loaded (the
kid-size robot has no head camera, and nothing here looks through one); a
physics game loads about twenty, a kick calibration or a benchmark dozens,
which buries progress bars and real messages. Python's
``sys.stderr`` cannot catch C++ output, so the block swaps file descriptor 2.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator

__all__ = ["native_stderr_silenced"]


@contextlib.contextmanager
def native_stderr_silenced() -> Iterator[None]:
    """Send fd 2 to /dev/null inside the block (Python exceptions still propagate)."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no usable fd 2: nothing to silence
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        yield
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)

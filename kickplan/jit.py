"""One decorator for the project's numba kernels, with the cache kept out of the package.

``numba.njit(cache=True)`` writes its cache next to the source file, in the
installed package's ``__pycache__``. pip does not know those files (they are not
in the wheel's RECORD), so ``pip uninstall`` and ``pip install -e`` over a wheel
leave a bare ``site-packages/kickplan/`` behind that shadows the next install,
and a read-only install cannot cache at all. :func:`kernel` sends the cache of
this project's kernels to a per-user folder instead:

1. ``NUMBA_CACHE_DIR`` when the user set it (numba's own setting, respected);
2. else ``KICKPLAN_CACHE_DIR`` when set;
3. else the per-user cache folder (``platformdirs.user_cache_dir("kickplan")``,
   e.g. ``~/.cache/kickplan/numba`` on Linux);
4. else, when none of those is writable, a folder in the temporary directory.

If no folder is writable at all, the kernels compile in every process
(``cache=False``) rather than fall back to numba's in-tree cache.

numba reads its cache folder when a function is decorated, so the folder is
set for the duration of our decoration only; other numba code in the same
process keeps its own setting.
"""

from __future__ import annotations

import contextlib
import functools
import os
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numba
from numba.core import config as numba_config

__all__ = ["kernel", "kernel_cache_dir"]


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        # numba checks the same way (a temporary file), so agree with it.
        tempfile.TemporaryFile(dir=folder).close()
    except OSError:
        return False
    return True


def _candidates() -> Iterator[Path]:
    user_set = os.environ.get("NUMBA_CACHE_DIR")
    if user_set:
        yield Path(user_set)
        return  # the user chose: never write anywhere else
    ours = os.environ.get("KICKPLAN_CACHE_DIR")
    if ours:
        yield Path(ours) / "numba"
    import platformdirs

    yield Path(platformdirs.user_cache_dir("kickplan", appauthor=False)) / "numba"
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    yield Path(tempfile.gettempdir()) / f"kickplan-{uid}" / "numba"


@functools.cache
def kernel_cache_dir() -> Path | None:
    """The folder the kernels cache into, or ``None`` when none is writable (chosen once)."""
    for folder in _candidates():
        if _writable(folder):
            return folder
    return None


@contextlib.contextmanager
def _numba_cache_dir(folder: Path) -> Iterator[None]:
    # numba's config module sets its attributes at run time, so mypy sees none.
    previous = getattr(numba_config, "CACHE_DIR")  # noqa: B009
    setattr(numba_config, "CACHE_DIR", str(folder))  # noqa: B010
    try:
        yield
    finally:
        setattr(numba_config, "CACHE_DIR", previous)  # noqa: B010


def kernel(**options: Any) -> Callable[[Callable[..., Any]], Any]:
    """``numba.njit(**options)`` with the cache in :func:`kernel_cache_dir`.

    Use instead of ``@njit(cache=True, ...)`` for every kernel of the project. The
    result is numba's dispatcher (typed ``Any``: numba ships no type stubs).
    """

    def decorate(func: Callable[..., Any]) -> Any:
        folder = kernel_cache_dir()
        if folder is None:
            return numba.njit(cache=False, **options)(func)
        with _numba_cache_dir(folder):
            return numba.njit(cache=True, **options)(func)

    return decorate

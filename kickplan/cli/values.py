"""Checks of option values, as argparse ``type=`` callables.

Each one turns the option's text into its value or raises
:class:`argparse.ArgumentTypeError`; the parser then prints one line naming the
option (``kickplan validate: error: argument --games: must be >= 1, got 0``)
and exits with code 2. Checking while parsing means a bad value is answered
before any heavy import (numba, mujoco, placo) and before anything is written.

Paths are checked for what can be known without writing: an input file or
folder exists and is of the right kind; an output goes where a file or folder
can be created (not under a regular file, not onto a folder when a file is
meant). Whatever the file system refuses beyond that (``/proc``, a full disk)
is caught where the command creates its output, before its long work starts.
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

from kickplan.errors import InvalidInput
from kickplan.scenario import validate_kick_lengths

__all__ = [
    "integer",
    "real",
    "SEED",
    "kick_length",
    "kick_lengths",
    "listed",
    "input_file",
    "input_dir",
    "output_file",
    "output_dir",
    "image_file",
    "output_file_named",
    "IMAGE_SUFFIXES",
]

#: Picture formats the plots write (matplotlib picks the format from the suffix;
#: without one it would silently append ``.png`` to the name given).
IMAGE_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg")


def integer(minimum: int | None = None, maximum: int | None = None) -> Callable[[str], int]:
    """An integer option within [minimum, maximum] (either bound may be None)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        _check_bounds(value, minimum, None, maximum)
        return value

    return parse


def real(
    minimum: float | None = None, above: float | None = None, maximum: float | None = None
) -> Callable[[str], float]:
    """A finite number ``>= minimum`` (or ``> above``) and ``<= maximum``.

    NaN and infinities are refused: no option of the project means anything with them
    (``float("1e400")`` is inf, so a huge number is refused here too).
    """

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
        _check_bounds(value, minimum, above, maximum)
        return value

    return parse


def _check_bounds(
    value: float, minimum: float | None, above: float | None, maximum: float | None
) -> None:
    if minimum is not None and value < minimum:
        raise argparse.ArgumentTypeError(f"must be >= {_show(minimum)}, got {_show(value)}")
    if above is not None and value <= above:
        raise argparse.ArgumentTypeError(f"must be > {_show(above)}, got {_show(value)}")
    if maximum is not None and value > maximum:
        raise argparse.ArgumentTypeError(f"must be <= {_show(maximum)}, got {_show(value)}")


def _show(value: float) -> str:
    return str(value) if isinstance(value, int) else f"{value:g}"


#: Seeds: numpy's SeedSequence takes any integer >= 0 (a negative one is its ValueError).
SEED = integer(minimum=0)


def kick_length(text: str) -> float:
    """One kick length [m], in the range every scenario's ``kick_lengths`` must lie in."""
    value = real()(text)
    try:
        validate_kick_lengths([value])
    except InvalidInput as exc:
        raise argparse.ArgumentTypeError(exc.reason) from None
    return value


def listed(item: Callable[[str], float], what: str) -> Callable[[str], tuple[float, ...]]:
    """``"2,4"`` -> ``(2.0, 4.0)``: comma-separated values, in the order given, each
    checked by ``item``; ``what`` names them in the error for an empty list."""

    def parse(text: str) -> tuple[float, ...]:
        values = tuple(item(v) for v in text.split(",") if v.strip())
        if not values:
            raise argparse.ArgumentTypeError(f"expected comma-separated {what}, got {text!r}")
        return values

    return parse


#: ``--kick-lengths 2,4``: each a valid kick length.
kick_lengths = listed(kick_length, "kick lengths [m]")


def _first_existing(path: Path) -> Path:
    """``path`` or the nearest of its ancestors that exists."""
    for p in (path, *path.absolute().parents):
        if p.exists():
            return p
    return Path(path.anchor or ".")  # pragma: no cover - the root always exists


def _writable(path: Path, text: str) -> None:
    """Refuse ``path`` (a file or folder to create, or a folder to write into) where nothing
    can be created: under a regular file, or in a folder the file system refuses.

    The test creates and removes an empty folder in the nearest existing folder:
    ``os.access`` cannot tell, since it answers yes to root everywhere, ``/proc`` included.
    """
    base = _first_existing(path.absolute())
    if base == path.absolute() and not base.is_dir():
        base = base.parent  # an existing file to replace: its folder must take files
    if not base.is_dir():
        raise argparse.ArgumentTypeError(f"cannot create {text}: {base} is a file, not a folder")
    try:
        with tempfile.TemporaryDirectory(dir=base, prefix=".kickplan-write-test-"):
            pass
    except OSError as exc:
        raise argparse.ArgumentTypeError(
            f"cannot write {text}: {base} does not take new files ({exc.strerror})"
        ) from None


def input_file(text: str) -> Path:
    """An existing file to read."""
    path = Path(text)
    if not path.exists():
        raise argparse.ArgumentTypeError(f"no such file: {text}")
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a folder, expected a file")
    return path


def input_dir(text: str) -> Path:
    """An existing folder to read."""
    path = Path(text)
    if not path.exists():
        raise argparse.ArgumentTypeError(f"no such folder: {text}")
    if not path.is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a file, expected a folder")
    return path


def output_file(text: str) -> Path:
    """A file to write (an existing file is replaced; its folder is created if missing)."""
    path = Path(text)
    # "out/" names a folder even before it exists (Path would drop the slash).
    if not text or text.endswith(("/", os.sep)) or path.is_dir():
        raise argparse.ArgumentTypeError(f"{text!r} is a folder; give a file name")
    _writable(path, text)
    return path


def output_dir(text: str) -> Path:
    """A folder to write into (created if missing, with its parents)."""
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a file, expected a folder")
    _writable(path, text)
    return path


def output_file_named(*suffixes: str) -> Callable[[str], Path]:
    """An :func:`output_file` whose name ends with one of ``suffixes`` (the format)."""

    def parse(text: str) -> Path:
        path = output_file(text)
        if path.suffix.lower() not in suffixes:
            raise argparse.ArgumentTypeError(
                f"{text}: the file name must end with {_either(suffixes)}"
            )
        return path

    return parse


def _either(words: tuple[str, ...]) -> str:
    return words[0] if len(words) == 1 else f"{', '.join(words[:-1])} or {words[-1]}"


#: A picture matplotlib writes, its format named by the suffix.
image_file = output_file_named(*IMAGE_SUFFIXES)

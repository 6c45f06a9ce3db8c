"""Robot, field and ball models, shipped as package data (``kickplan_models``).

The folder is ``models/`` in the repository and installs as the package
``kickplan_models``; code finds files with :func:`model_path`, never relative to
the working directory.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

__all__ = ["model_path"]


def model_path(*parts: str) -> Path:
    """Absolute path of a file under ``models/``: ``model_path("kidsize", "robot.xml")``."""
    return Path(str(files(__name__).joinpath(*parts)))

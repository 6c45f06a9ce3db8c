"""Packaging: every package ships, data files are found from any directory."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _declared_packages() -> set[str]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    return set(config["tool"]["setuptools"]["packages"])


def test_every_subpackage_and_data_folder_is_declared() -> None:
    # A folder of data files without __init__.py (a shipped table, model files)
    # is left out of the wheel unless it is listed too: a plain `pip install .`
    # would then miss it, while an editable install still finds it.
    declared = _declared_packages()
    found = set()
    for top, name in (
        ("kickplan", "kickplan"),
        ("sim_mujoco", "sim_mujoco"),
        ("controllers", "controllers"),
        ("models", "kickplan_models"),
    ):
        for folder in [ROOT / top, *(ROOT / top).rglob("*")]:
            if not folder.is_dir() or folder.name == "__pycache__":
                continue
            if not any(f.is_file() for f in folder.iterdir()):
                continue
            rel = folder.relative_to(ROOT / top)
            found.add(".".join((name, *rel.parts)) if rel.parts else name)
    missing = sorted(found - declared)
    assert not missing, f"add these to [tool.setuptools] packages in pyproject.toml: {missing}"


def test_example_scenario_found_outside_the_repo(tmp_path: Path) -> None:
    # Run from an unrelated directory: data must come from the package, not the cwd.
    result = subprocess.run(
        [sys.executable, "-m", "kickplan", "plan", "--example", "--json"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert '"status": "ok"' in result.stdout

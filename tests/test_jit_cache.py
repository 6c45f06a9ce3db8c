"""Where the numba kernels cache, and that compiling never counts as planning time."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import kickplan
from kickplan import jit

PACKAGE_DIR = Path(kickplan.__file__).parent


@pytest.fixture
def fresh_choice(monkeypatch):
    """Forget the process's chosen folder for the test, and restore it after."""
    jit.kernel_cache_dir.cache_clear()
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.delenv("KICKPLAN_CACHE_DIR", raising=False)
    yield
    jit.kernel_cache_dir.cache_clear()


def test_numba_cache_dir_set_by_the_user_wins(fresh_choice, monkeypatch, tmp_path) -> None:
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba-own"))
    monkeypatch.setenv("KICKPLAN_CACHE_DIR", str(tmp_path / "ours"))
    assert jit.kernel_cache_dir() == tmp_path / "numba-own"


def test_kickplan_cache_dir_next(fresh_choice, monkeypatch, tmp_path) -> None:
    monkeypatch.setenv("KICKPLAN_CACHE_DIR", str(tmp_path / "ours"))
    assert jit.kernel_cache_dir() == tmp_path / "ours" / "numba"


def test_default_is_the_per_user_cache_outside_the_package(fresh_choice) -> None:
    import platformdirs

    folder = jit.kernel_cache_dir()
    assert folder == Path(platformdirs.user_cache_dir("kickplan", appauthor=False)) / "numba"
    assert PACKAGE_DIR not in folder.parents


def test_unwritable_choices_fall_back_to_the_temp_dir(fresh_choice, monkeypatch, tmp_path) -> None:
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    # A folder under a regular file cannot be made, even by root.
    monkeypatch.setenv("KICKPLAN_CACHE_DIR", str(blocker / "cache"))
    monkeypatch.setattr("platformdirs.user_cache_dir", lambda *a, **k: str(blocker / "user"))
    folder = jit.kernel_cache_dir()
    assert folder is not None and folder.name == "numba"
    assert folder.parent.parent == Path(__import__("tempfile").gettempdir())


def test_user_choice_unwritable_means_no_cache_not_the_package(fresh_choice, monkeypatch, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(blocker / "cache"))
    assert jit.kernel_cache_dir() is None

    @jit.kernel()
    def twice(x: float) -> float:
        return 2.0 * x

    assert twice(1.5) == 3.0
    assert twice._cache.__class__.__name__ == "NullCache"


def test_kernels_of_the_package_cache_outside_it() -> None:
    from kickplan import search

    locator = search.astar._cache._impl.locator
    cache_path = Path(locator.get_cache_path())
    assert PACKAGE_DIR not in cache_path.parents and cache_path != PACKAGE_DIR
    assert jit.kernel_cache_dir() in cache_path.parents


FIRST_PLAN = """
import json, time
t0 = time.perf_counter()
from kickplan import Planner
plan = Planner(kick_lengths=(4.0,)).plan((-3.0, 0.2), [(-3.2, 0.2)], [(0.5, 0.0), (4.3, 0.0)])
print(json.dumps({"plan_ms": plan.plan_ms, "wall_s": time.perf_counter() - t0}))
"""


def test_first_plan_after_a_fresh_install_does_not_count_the_compile(tmp_path) -> None:
    """A new cache folder is a fresh install: the kernels compile (seconds), and the
    first plan's ``plan_ms`` must still be the search alone (today 0.1-0.5 ms)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    before = {p for p in PACKAGE_DIR.rglob("*") if p.suffix in (".nbi", ".nbc")}
    out = subprocess.run(
        [sys.executable, "-c", FIRST_PLAN], env=env, capture_output=True, text=True, check=True
    )
    first = json.loads(out.stdout)
    # Not a speed check: compiling the kernels takes seconds (5-40 s measured), a
    # plan 0.1-0.5 ms, so a bound of 1 s tells the two apart on any machine.
    assert first["plan_ms"] < 1000.0, first
    assert any((tmp_path / "cache").rglob("*.nbi")), "kernels were not cached where asked"
    after = {p for p in PACKAGE_DIR.rglob("*") if p.suffix in (".nbi", ".nbc")}
    assert after == before, "numba wrote cache files inside the package"


def test_every_kernel_of_the_package_goes_through_kickplan_jit() -> None:
    """A bare ``@njit(cache=True)`` would put its cache back inside the package."""
    offenders = [
        str(path.relative_to(PACKAGE_DIR))
        for path in PACKAGE_DIR.rglob("*.py")
        if path.name != "jit.py" and "cache=True" in path.read_text()
    ]
    assert offenders == []

"""The Quick start's install path: a wheel, a real command, uninstall, editable over it.

The venv made here borrows the running environment's dependencies through a
``.pth`` file and installs kickplan itself with ``--no-deps``, so the test needs
no network and checks only what kickplan's own packaging does. ``.ci/run`` runs
the same path with real installs (``.ci/install_check.sh``).
"""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import venv
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
OUR_TOP_LEVEL = ("kickplan", "sim_mujoco", "controllers", "kickplan_models", "_kickplan_gym.py")

pytestmark = pytest.mark.slow  # builds a wheel and compiles the kernels afresh (30-60 s)


def _run(cmd: list[str], cwd: Path, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    assert out.returncode == 0, f"{cmd} exited {out.returncode}:\n{out.stdout}\n{out.stderr}"
    assert "Traceback" not in out.stderr, out.stderr
    return out


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """kickplan's wheel, built once for the module's tests."""
    wheel_dir = tmp_path_factory.mktemp("dist")
    pip = [sys.executable, "-m", "pip", "--quiet"]
    _run(
        [*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(wheel_dir), str(REPO)],
        wheel_dir,
        dict(os.environ, PIP_DISABLE_PIP_VERSION_CHECK="1"),
    )
    (built,) = wheel_dir.glob("kickplan-*.whl")
    return built


def _user_env(python: Path, cache: Path) -> dict[str, str]:
    """The environment of a user with a fresh cache folder and the venv's scripts on PATH."""
    env = dict(os.environ, XDG_CACHE_HOME=str(cache), PIP_DISABLE_PIP_VERSION_CHECK="1")
    env.pop("NUMBA_CACHE_DIR", None)
    env["PATH"] = f"{python.parent}{os.pathsep}{env['PATH']}"
    return env


@pytest.fixture
def bare_venv(tmp_path: Path) -> tuple[Path, Path]:
    """A venv without kickplan that sees this environment's dependencies."""
    root = tmp_path / "venv"
    venv.create(root, with_pip=False)
    python = root / "bin" / "python"
    site = Path(
        subprocess.check_output(
            [python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
            text=True,
        ).strip()
    )
    # Dependencies (and pip, setuptools) from the running environment, minus
    # kickplan itself: its editable finder lives in a .pth of that environment,
    # which a path entry does not run.
    (site / "borrowed.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return python, site


def test_wheel_then_uninstall_then_editable_leaves_nothing_behind(
    bare_venv, wheel, tmp_path
) -> None:
    python, site = bare_venv
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = _user_env(python, tmp_path / "user-cache")  # the user's cache, fresh
    bindir = python.parent
    pip = [str(python), "-m", "pip", "--quiet"]

    _run([*pip, "install", "--no-deps", str(wheel)], work, env)
    assert (site / "kickplan" / "__init__.py").is_file()

    # One real command: it compiles the kernels, which must cache outside the package.
    _run(
        [
            str(bindir / "kickplan"),
            "evaluate",
            "--games",
            "1",
            "--layouts",
            "attack",
            "--kick-lengths",
            "4",
            "--out",
            str(work / "eval"),
        ],
        work,
        env,
    )
    assert (work / "eval" / "results.json").is_file()
    assert list((tmp_path / "user-cache" / "kickplan" / "numba").rglob("*.nbi"))
    assert not list((site / "kickplan").rglob("*.nbi"))

    _run([*pip, "uninstall", "--yes", "kickplan"], work, env)
    left = [name for name in OUR_TOP_LEVEL if (site / name).exists()]
    assert left == [], f"pip uninstall left {left} in site-packages"

    # Editable over the same venv; the console script works from another folder.
    _run([*pip, "install", "--no-deps", "--no-build-isolation", "-e", str(REPO)], work, env)
    out = _run([str(bindir / "kickplan"), "plan", "--example", "--json"], work, env)
    assert '"status": "ok"' in out.stdout
    probe = _run([str(python), "-c", "import kickplan; print(kickplan.__file__)"], work, env)
    assert Path(probe.stdout.strip()).parent == REPO / "kickplan"


def test_wheel_over_wheel_upgrade_leaves_no_stale_package(bare_venv, wheel, tmp_path) -> None:
    """Installing the wheel twice (an upgrade) after it cached kernels still works."""
    python, site = bare_venv
    env = _user_env(python, tmp_path / "cache")
    pip = [str(python), "-m", "pip", "--quiet"]
    _run([*pip, "install", "--no-deps", str(wheel)], tmp_path, env)
    _run([str(python.parent / "kickplan"), "plan", "--example"], tmp_path, env)
    _run([*pip, "install", "--no-deps", "--force-reinstall", str(wheel)], tmp_path, env)
    _run([str(python.parent / "kickplan"), "plan", "--example"], tmp_path, env)
    stray = [p for p in (site / "kickplan").rglob("*") if p.suffix in (".nbi", ".nbc")]
    assert stray == []

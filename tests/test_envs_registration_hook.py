"""`gymnasium.make("kickplan/KickPlan2D-v0")` with no `import kickplan.envs`.

gymnasium 1.x dropped its entry-point plugins; a wheel install ships
`kickplan-gymnasium.pth`, which arms `_kickplan_gym`'s one-shot import hook.
"""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

MAKE_WITHOUT_IMPORT = """
import sys
import gymnasium
# Registered, but nothing of kickplan (numba) or mujoco imported yet.
assert "kickplan/KickPlan2D-v0" in gymnasium.registry, sorted(gymnasium.registry)[:5]
assert "kickplan/KickPlanMujoco-v0" in gymnasium.registry
assert "kickplan" not in sys.modules and "mujoco" not in sys.modules
env = gymnasium.make("kickplan/KickPlan2D-v0", layout="attack")
obs, info = env.reset(seed=3)
print(obs.shape[0], info["layout_index"])
"""


def _run(code: str) -> str:
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=ROOT.parent
    )
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_the_hook_registers_when_gymnasium_is_imported() -> None:
    out = _run("import _kickplan_gym; _kickplan_gym.install()\n" + MAKE_WITHOUT_IMPORT)
    assert out.split() == ["32", "0"]


def test_the_hook_registers_when_gymnasium_came_first() -> None:
    code = "import gymnasium, _kickplan_gym; _kickplan_gym.install()\n" + MAKE_WITHOUT_IMPORT
    assert _run(code).split() == ["32", "0"]


def test_the_wheel_ships_the_pth_and_it_works_from_a_site_dir(tmp_path: Path) -> None:
    wheels = tmp_path / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(wheels), str(ROOT)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    (wheel,) = wheels.glob("kickplan-*.whl")
    with zipfile.ZipFile(wheel) as z:
        top = {n for n in z.namelist() if "/" not in n}
        assert {"kickplan-gymnasium.pth", "_kickplan_gym.py"} <= top
        site_dir = tmp_path / "site"
        z.extractall(site_dir)
    # site.addsitedir runs the .pth files of a folder, as interpreter start-up does.
    out = _run(f"import site; site.addsitedir({str(site_dir)!r})\n" + MAKE_WITHOUT_IMPORT)
    assert out.split() == ["32", "0"]

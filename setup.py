"""Build hook only (the project's metadata is in pyproject.toml).

A wheel ships ``kickplan-gymnasium.pth`` at the top of site-packages, so that
``gymnasium.make("kickplan/KickPlan2D-v0")`` works without importing
``kickplan.envs`` first (see ``_kickplan_gym.py``). setuptools has no
declarative way to place a file there, hence this ``build_py``.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

PTH = "kickplan-gymnasium.pth"


class BuildPyWithPth(build_py):
    def run(self) -> None:
        super().run()
        self.copy_file(PTH, str(Path(self.build_lib) / PTH))

    def get_outputs(self, include_bytecode: bool = True) -> list[str]:
        return [*super().get_outputs(include_bytecode), str(Path(self.build_lib) / PTH)]


setup(cmdclass={"build_py": BuildPyWithPth})

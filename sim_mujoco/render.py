"""Headless rendering: PNG frames and MP4/GIF videos from the scene's cameras.

MuJoCo picks its OpenGL platform from ``MUJOCO_GL`` when it is first imported.
:func:`select_gl_backend` sets it to ``egl`` (GPU or Mesa's llvmpipe) when an EGL
library is present, else ``osmesa``, unless the user chose one; call it before
the first ``import mujoco`` (the CLI does).
"""

from __future__ import annotations

import ctypes.util
import os
import sys
import warnings
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from sim_mujoco import names
from sim_mujoco.errors import RenderUnavailable

__all__ = ["select_gl_backend", "Renderer", "write_png", "VideoWriter", "DEFAULT_SIZE"]

DEFAULT_SIZE = (1280, 720)  # (width, height) [px]


#: The values of ``MUJOCO_GL`` mujoco accepts; anything else makes ``import mujoco`` fail.
#: (mujoco's rendering/classic/gl_context.py; glx, wgl and cgl exist on one platform each.)
GL_BACKENDS = (
    *("egl", "osmesa", "glfw", "glx", "wgl", "cgl"),
    *("enable", "enabled", "on", "true", "1"),
    *("disable", "disabled", "off", "false", "0"),
)


def select_gl_backend() -> str:
    """Choose ``MUJOCO_GL`` for headless rendering; returns the backend in effect.

    Raises:
        RenderUnavailable: ``MUJOCO_GL`` names no backend mujoco knows (importing
            mujoco would fail with a traceback).
    """
    chosen = os.environ.get("MUJOCO_GL")
    if chosen:
        if chosen.lower().strip() not in GL_BACKENDS:
            raise RenderUnavailable(
                f"MUJOCO_GL={chosen} is not an OpenGL backend mujoco knows; "
                "use egl (GPU or Mesa) or osmesa (software), or unset it"
            )
        return chosen
    if "mujoco" in sys.modules:
        # Too late to choose: mujoco read MUJOCO_GL at import. Report what it will use.
        return "default"
    for backend, library in (("egl", "EGL"), ("osmesa", "OSMesa")):
        if ctypes.util.find_library(library):
            os.environ["MUJOCO_GL"] = backend
            return backend
    os.environ["MUJOCO_GL"] = "egl"
    return "egl"


class Renderer:
    """An offscreen renderer for one model; use as a context manager (it holds a GL context).

    Args:
        model: the compiled ``MjModel``.
        width, height: image size [px]; at most the model's offscreen buffer
            (1280 × 720 in kickplan scenes).
    """

    def __init__(self, model, width: int = DEFAULT_SIZE[0], height: int = DEFAULT_SIZE[1]) -> None:
        import mujoco

        width = min(width, int(model.vis.global_.offwidth))
        height = min(height, int(model.vis.global_.offheight))
        try:
            # glfw (MUJOCO_GL=glfw without a display) warns before failing; the
            # error below says it all in one line.
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                self._renderer = mujoco.Renderer(model, height=height, width=width)
        except Exception as exc:
            backend = os.environ.get("MUJOCO_GL", "unset")
            raise RenderUnavailable(
                f"no OpenGL for headless rendering (MUJOCO_GL={backend}): "
                f"{str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__}; "
                "install libegl1 (MUJOCO_GL=egl) or libosmesa6 (MUJOCO_GL=osmesa)"
            ) from None
        self.model = model

    def render(self, data, camera: str = names.CAMERA_BROADCAST) -> np.ndarray:
        """An RGB image (height × width × 3, uint8) of ``data`` from ``camera``."""
        if camera not in names.CAMERAS and self.model.camera(camera) is None:
            raise ValueError(camera)
        self._renderer.update_scene(data, camera=camera)
        return self._renderer.render()

    def close(self) -> None:
        """Release the GL context."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB image as PNG."""
    import imageio.v3 as iio

    p = Path(path)
    iio.imwrite(p, image)
    return p


class VideoWriter:
    """Frames to ``.mp4`` (ffmpeg, H.264) or ``.gif``, chosen by the file's suffix."""

    SUFFIXES = (".mp4", ".gif")

    def __init__(self, path: str | Path, fps: float = 30.0) -> None:
        import imageio.v2 as imageio

        self.path = Path(path)
        suffix = self.path.suffix.lower()
        if suffix not in self.SUFFIXES:
            from kickplan.errors import InvalidInput

            raise InvalidInput("video", f"{self.path}: use a .mp4 or .gif file name")
        if suffix == ".gif":
            self._writer = imageio.get_writer(self.path, mode="I", duration=1000.0 / fps, loop=0)
        else:
            self._writer = imageio.get_writer(
                self.path, fps=fps, codec="libx264", quality=7, macro_block_size=8
            )

    def add(self, image: np.ndarray) -> None:
        """Append one RGB frame."""
        self._writer.append_data(image)

    def add_all(self, images: Iterator[np.ndarray]) -> None:
        for im in images:
            self.add(im)

    def close(self) -> None:
        self._writer.close()

    def __enter__(self) -> VideoWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

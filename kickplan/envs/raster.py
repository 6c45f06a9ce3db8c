"""A fast top-down picture of the 2D game as a numpy RGB array (no matplotlib).

The turf and lines are drawn once per field and scale; a frame copies them and
adds the opponent zones, the last kick's path, the robots and the ball. The
colours are :data:`kickplan.plot.COLOURS`' (kept here as RGB so that drawing
never imports matplotlib).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np

from kickplan.field import Field

__all__ = ["FieldRaster"]

_RGB = {
    "turf": (63, 143, 63),
    "line": (255, 255, 255),
    "ours": (31, 95, 208),
    "kicker": (120, 190, 255),
    "theirs": (208, 48, 48),
    "zone": (255, 144, 144),
    "ball": (255, 165, 0),
    "kick": (255, 225, 77),
    "goal": (221, 221, 221),
}
ROBOT_RADIUS = 0.15  # [m], drawn size of a kid-size robot's footprint


class FieldRaster:
    """Draws frames of ``field`` at ``pixels_per_m``, border strip included.

    Image rows run from +y (top) to -y, columns from -x (left, our goal) to +x.
    """

    def __init__(self, field: Field, pixels_per_m: float = 50.0) -> None:
        self.field = field
        self.ppm = float(pixels_per_m)
        self.background = _background(field, self.ppm)
        self.height, self.width = self.background.shape[:2]

    def to_pixels(self, x: Any, y: Any) -> tuple[Any, Any]:
        """Field-frame [m] to (column, row) [px], floats."""
        b = self.field.border_strip
        col = (np.asarray(x) + self.field.half_length + b) * self.ppm
        row = (self.field.half_width + b - np.asarray(y)) * self.ppm
        return col, row

    def _disk(self, img: np.ndarray, x: float, y: float, r: float, rgb, ring: bool = False) -> None:
        cx, cy = self.to_pixels(x, y)
        c, rr = float(cx), float(cy)
        rad = r * self.ppm
        c0, c1 = int(max(c - rad - 1, 0)), int(min(c + rad + 2, self.width))
        r0, r1 = int(max(rr - rad - 1, 0)), int(min(rr + rad + 2, self.height))
        if c0 >= c1 or r0 >= r1:
            return
        yy, xx = np.ogrid[r0:r1, c0:c1]
        d2 = (xx + 0.5 - c) ** 2 + (yy + 0.5 - rr) ** 2
        mask = d2 <= rad * rad
        if ring:
            mask &= d2 >= (rad - 1.5) ** 2
        img[r0:r1, c0:c1][mask] = rgb

    def _segment(self, img: np.ndarray, a, b, rgb) -> None:
        n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1])) * self.ppm * 2) + 2
        xs = np.linspace(a[0], b[0], n)
        ys = np.linspace(a[1], b[1], n)
        c, r = self.to_pixels(xs, ys)
        c = np.clip(c.astype(int), 0, self.width - 1)
        r = np.clip(r.astype(int), 0, self.height - 1)
        img[r, c] = rgb

    def frame(
        self,
        ball: np.ndarray,
        teammates: np.ndarray,
        opponents: np.ndarray,
        kicker: int | None,
        zone_radius: float,
        last_kick: tuple[tuple[float, float], tuple[float, float]] | None = None,
    ) -> np.ndarray:
        """An RGB frame (height × width × 3, uint8) of the given positions [m]."""
        img = self.background.copy()
        for x, y in opponents:
            self._disk(img, x, y, zone_radius, _RGB["zone"], ring=True)
        if last_kick is not None:
            self._segment(img, last_kick[0], last_kick[1], _RGB["kick"])
        for x, y in opponents:
            self._disk(img, x, y, ROBOT_RADIUS, _RGB["theirs"])
        for i, (x, y) in enumerate(teammates):
            self._disk(img, x, y, ROBOT_RADIUS, _RGB["kicker" if i == kicker else "ours"])
        self._disk(img, float(ball[0]), float(ball[1]), 0.1, _RGB["ball"])
        return img


@lru_cache(maxsize=8)
def _background(field: Field, ppm: float) -> np.ndarray:
    """Turf, touch and goal lines, halfway line, centre circle, areas and goals."""
    b = field.border_strip
    hl, hw = field.half_length, field.half_width
    width = int(round((field.length + 2 * b) * ppm))
    height = int(round((field.width + 2 * b) * ppm))
    img = np.empty((height, width, 3), dtype=np.uint8)
    img[:] = _RGB["turf"]
    # Pixel centres in the field frame.
    xs = (np.arange(width) + 0.5) / ppm - hl - b
    ys = hw + b - (np.arange(height) + 0.5) / ppm
    px, py = np.meshgrid(xs, ys)
    half_line = max(field.line_width / 2, 0.75 / ppm)  # at least 1.5 px wide

    def box(x0: float, x1: float, y0: float, y1: float) -> np.ndarray:
        """Outline of the rectangle [x0, x1] × [y0, y1]."""
        inside = (px >= x0 - half_line) & (px <= x1 + half_line)
        inside &= (py >= y0 - half_line) & (py <= y1 + half_line)
        core = (px > x0 + half_line) & (px < x1 - half_line)
        core &= (py > y0 + half_line) & (py < y1 - half_line)
        return inside & ~core

    goal = np.zeros_like(px, dtype=bool)
    for sign in (-1.0, 1.0):
        x_out = sign * (hl + field.goal_depth)
        goal |= (np.minimum(sign * hl, x_out) <= px) & (px <= np.maximum(sign * hl, x_out))
    goal &= np.abs(py) <= field.goal_half_width
    img[goal] = _RGB["goal"]
    lines = box(-hl, hl, -hw, hw)
    lines |= (np.abs(px) <= half_line) & (np.abs(py) <= hw)
    r = field.centre_circle_diameter / 2
    lines |= np.abs(np.hypot(px, py) - r) <= half_line
    for sign in (-1.0, 1.0):
        for depth, w in (
            (field.goal_area_length, field.goal_area_width),
            (field.penalty_area_length, field.penalty_area_width),
        ):
            x0, x1 = sorted((sign * hl, sign * (hl - depth)))
            lines |= box(x0, x1, -w / 2, w / 2)
    img[lines] = _RGB["line"]
    img.setflags(write=False)
    return img

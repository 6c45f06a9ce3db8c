"""Plot of ball distance over time: recorded rolls with the fitted models over them."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sim_mujoco.ballfit import Roll, model_time

__all__ = ["plot_fits"]

_STYLE = {
    "constant": ("tab:red", ":"),
    "deceleration": ("tab:blue", "--"),
    "deceleration_drag": ("tab:green", "-."),
}


def plot_fits(rolls: list[Roll], models: dict, path: str | Path, max_rolls: int = 8) -> Path:
    """Distance vs time of up to ``max_rolls`` rolls (spread over their lengths) and each model."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chosen = sorted(rolls, key=lambda r: r.rest)
    if len(chosen) > max_rolls:
        idx = np.unique(np.linspace(0, len(chosen) - 1, max_rolls).round().astype(int))
        chosen = [chosen[i] for i in idx]
    fig, ax = plt.subplots(figsize=(9, 5.5), dpi=110)
    for k, r in enumerate(chosen):
        ax.plot(r.t, r.s, color="0.2", lw=2.0, alpha=0.6, label="simulated" if k == 0 else None)
        s = np.linspace(0.0, r.rest, 80)
        for name, (colour, ls) in _STYLE.items():
            params = models[name]
            t = model_time(name, params, r.rest, s)
            ax.plot(t, s, color=colour, ls=ls, lw=1.4, label=name if k == 0 else None)
    ax.set_xlabel("time since launch [s]")
    ax.set_ylabel("distance from launch point [m]")
    dec = models["deceleration"]["deceleration"]
    dd = models["deceleration_drag"]
    ax.set_title(
        f"Ball on turf: deceleration fit a = {dec:.3f} m/s²; "
        f"deceleration+drag a = {dd['deceleration']:.3f} m/s², k = {dd['drag']:.3f} 1/s; "
        f"constant v = {models['constant']['ball_speed']:.2f} m/s",
        fontsize=9,
    )
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    p = Path(path)
    fig.savefig(p)
    plt.close(fig)
    return p

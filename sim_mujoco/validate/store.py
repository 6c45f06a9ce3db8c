"""The run folder: one JSON per finished game, trajectories, and results.json assembled from them.

Layout (SPEC section 6 fixes ``results.json`` and ``trajectories/``)::

    DIR/run.json                  the options of the run (``--resume DIR`` reads them)
    DIR/games/<game>.json         one record per finished game, written as it finishes
    DIR/trajectories/<game>_<kick>.csv   t,x,y of the ball after each kick's contact
    DIR/videos/<game>.mp4         with --video
    DIR/results.json              {"games": [...], "summary": {...}}, assembled at the end
    DIR/report.md, DIR/*.png      the report

Every file is written to a temporary name and renamed, so an interrupted run
leaves only whole files; a game counts as finished once its JSON exists.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from kickplan.errors import InvalidInput
from kickplan.timing import write_trajectory_csv
from sim_mujoco.validate.execute import GameOutput

__all__ = ["RunStore", "dump_json"]


def _clean(obj: Any) -> Any:
    """JSON-safe: NaN and infinities become null, tuples lists, numpy scalars floats."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_clean(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item):  # numpy scalar
        return _clean(obj.item())
    return obj


def dump_json(path: Path, obj: Any) -> None:
    """Write ``obj`` as JSON atomically (temporary file, then rename)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(_clean(obj), indent=1, allow_nan=False) + "\n")
    tmp.replace(path)


class RunStore:
    """The files of one run in ``root``."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        self.games_dir = self.root / "games"
        self.trajectories_dir = self.root / "trajectories"
        self.videos_dir = self.root / "videos"

    @property
    def run_json(self) -> Path:
        return self.root / "run.json"

    @property
    def results_json(self) -> Path:
        return self.root / "results.json"

    def create(self, run: dict[str, Any]) -> None:
        self.games_dir.mkdir(parents=True, exist_ok=True)
        self.trajectories_dir.mkdir(parents=True, exist_ok=True)
        dump_json(self.run_json, run)

    def load_run(self) -> dict[str, Any]:
        try:
            return json.loads(self.run_json.read_text())
        except OSError:
            raise InvalidInput(
                "--resume", f"{self.root} has no run.json (not a validate run folder)"
            ) from None
        except json.JSONDecodeError as exc:
            raise InvalidInput("--resume", f"{self.run_json} is not JSON ({exc.msg})") from None

    def game_path(self, game_id: str) -> Path:
        return self.games_dir / f"{game_id}.json"

    def finished(self) -> set[str]:
        """Ids of the games whose record exists (and parses)."""
        done: set[str] = set()
        if not self.games_dir.is_dir():
            return done
        for p in self.games_dir.glob("*.json"):
            try:
                json.loads(p.read_text())
            except (OSError, json.JSONDecodeError):
                continue
            done.add(p.stem)
        return done

    def save(self, out: GameOutput) -> dict[str, Any]:
        """Write a finished game's trajectories, video and record; returns the record."""
        rec = out.record
        gid = rec["game"]
        for k, kick in enumerate(rec.get("kicks", [])):
            traj = out.trajectories.get(k)
            if traj is None:
                kick["trajectory"] = None
                continue
            rel = f"trajectories/{gid}_{k}.csv"
            write_trajectory_csv(self.root / rel, traj)
            kick["trajectory"] = rel
        if out.video is not None:
            self.videos_dir.mkdir(parents=True, exist_ok=True)
            rel = f"videos/{gid}.{out.video_ext}"
            tmp = self.root / f"{rel}.tmp"
            tmp.write_bytes(out.video)
            tmp.replace(self.root / rel)
            rec["video"] = rel
        dump_json(self.game_path(gid), rec)
        return rec

    def load_records(self, order: Iterable[str]) -> list[dict[str, Any]]:
        """The finished games' records, in ``order`` (ids without a record are skipped)."""
        out = []
        for gid in order:
            p = self.game_path(gid)
            if p.exists():
                out.append(json.loads(p.read_text()))
        return out

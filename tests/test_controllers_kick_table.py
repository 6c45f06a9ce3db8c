"""Kick table loading, interpolation and errors."""

from __future__ import annotations

import json

import pytest

from controllers import KickLengthOutOfRange, KickTableError
from controllers.kick_table import DEFAULT_KICK_TABLE, FORMAT, KickTable
from kickplan.errors import KickplanError


def _doc(*rows: tuple[float, float]) -> dict:
    return {
        "format": FORMAT,
        "rows": [
            {
                "strength": s,
                "distance_mean": d,
                "distance_std": 0.1 * d,
                "direction_mean_deg": 5.0,
                "direction_std_deg": 1.0 + s,
            }
            for s, d in rows
        ],
    }


def test_the_shipped_table_loads_and_covers_two_metres() -> None:
    table = KickTable.load()
    assert table.shortest < 1.0 < 2.0 < table.longest
    assert all(r.falls == 0 for r in table.rows)
    assert table.metadata["conditions"]["deceleration"] == 0.5


def test_interpolation_is_linear_in_distance() -> None:
    table = KickTable.from_dict(_doc((0.5, 1.0), (1.0, 3.0)))
    plan = table.plan(2.0)
    assert plan.strength == pytest.approx(0.75)
    assert plan.distance_std == pytest.approx(0.2)
    assert plan.direction_std_deg == pytest.approx(1.75)
    assert table.strength_for(1.0) == pytest.approx(0.5)
    assert table.strength_for(3.0) == pytest.approx(1.0)


def test_rows_are_sorted_by_strength() -> None:
    table = KickTable.from_dict(_doc((1.0, 3.0), (0.5, 1.0)))
    assert [r.strength for r in table.rows] == [0.5, 1.0]


@pytest.mark.parametrize("length", [0.5, 3.5])
def test_a_length_outside_the_table_is_a_clear_error(length: float) -> None:
    table = KickTable.from_dict(_doc((0.5, 1.0), (1.0, 3.0)))
    with pytest.raises(KickLengthOutOfRange) as info:
        table.plan(length)
    assert str(info.value) == (
        f"kick length {length:.3f} m is outside the kick table's range [1.000, 3.000] m"
    )
    assert isinstance(info.value, KickplanError)
    assert (info.value.shortest, info.value.longest) == (1.0, 3.0)


def test_distances_must_grow_with_strength() -> None:
    with pytest.raises(KickTableError, match="increase with strength"):
        KickTable.from_dict(_doc((0.5, 2.0), (1.0, 1.5)))


def test_bad_files_are_reported(tmp_path) -> None:
    bad = tmp_path / "t.json"
    bad.write_text("{not json")
    with pytest.raises(KickTableError, match="cannot read kick table"):
        KickTable.load(bad)
    bad.write_text(json.dumps({"format": "other", "rows": []}))
    with pytest.raises(KickTableError, match="format must be"):
        KickTable.load(bad)
    doc = _doc((0.5, 1.0), (1.0, 2.0))
    del doc["rows"][1]["distance_std"]
    bad.write_text(json.dumps(doc))
    with pytest.raises(KickTableError, match=r"rows\[1\] lacks distance_std"):
        KickTable.load(bad)


def test_round_trip() -> None:
    table = KickTable.load(DEFAULT_KICK_TABLE)
    again = KickTable.from_dict(table.to_dict())
    assert again.rows == table.rows

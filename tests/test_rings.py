"""Kick rings (SPEC §2): (R - 0.5)² <= di² + dj² < (R + 0.5)², R = round(L / cell, 6)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference_graph as ref
from hypothesis import given, settings
from hypothesis import strategies as st

from kickplan import KickplanError
from kickplan.rings import kick_rings, ring_offsets

kick_lengths = st.one_of(
    st.floats(0.2, 9.0),
    st.integers(4, 180).map(lambda k: round(k * 0.05, 2)),  # multiples of 5 cm: half-integer R
)


def test_spec_ring_sizes() -> None:
    assert len(ring_offsets(4.0)) == 264
    assert len(ring_offsets(2.0)) == 112
    assert len(kick_rings((4.0,))) == 264
    assert len(kick_rings((2.0,))) == 112
    assert len(kick_rings((2.0, 4.0))) == 376


def test_half_integer_radius_boundaries() -> None:
    """L = 1.55 m: R = 15.5 exactly (1.55 / 0.1 = 15.500000000000002 before rounding);
    the inner bound is inclusive (d² = 225 in), the outer exclusive (d² = 256 out)."""
    offs = set(ring_offsets(1.55))
    assert (15, 0) in offs and (0, -15) in offs and (9, 12) in offs  # d² = 225
    assert (16, 0) not in offs and (0, 16) not in offs  # d² = 256
    assert offs == set(ref.ring(1.55))


def test_round_to_six_places() -> None:
    """0.3 / 0.1 = 2.9999999999999996: R rounds to 3, so d² = 6.25 bounds hold exactly."""
    offs = set(ring_offsets(0.3))
    assert offs == {
        (a, b) for a in range(-4, 5) for b in range(-4, 5) if 6.25 <= a * a + b * b < 12.25
    }


@settings(max_examples=60, deadline=None)
@given(L=kick_lengths)
def test_ring_equals_the_spec_set(L: float) -> None:
    offs = ring_offsets(L)
    assert len(set(offs)) == len(offs)
    assert set(offs) == set(ref.ring(L))
    r = round(L / 0.1, 6)
    for di, dj in offs:
        assert (r - 0.5) ** 2 <= di * di + dj * dj < (r + 0.5) ** 2


@settings(max_examples=60, deadline=None)
@given(L=kick_lengths)
def test_ring_has_eightfold_symmetry(L: float) -> None:
    offs = set(ring_offsets(L))
    for di, dj in offs:
        for a, b in ((di, dj), (dj, di)):
            for sa in (1, -1):
                for sb in (1, -1):
                    assert (sa * a, sb * b) in offs
    assert (0, 0) not in offs
    assert len(offs) % 4 == 0


@settings(max_examples=40, deadline=None)
@given(lengths=st.lists(kick_lengths, min_size=1, max_size=3, unique=True))
def test_union_of_rings(lengths: list[float]) -> None:
    r = kick_rings(tuple(sorted(lengths)))
    pairs = list(zip(r.di.tolist(), r.dj.tolist()))
    assert len(set(pairs)) == len(pairs)
    assert set(pairs) == set().union(*(set(ref.ring(L)) for L in lengths))
    for (di, dj), ell, kl in zip(pairs, r.length.tolist(), r.kick_length.tolist()):
        assert (di, dj) in ref.ring(kl), "each offset remembers a kick length whose ring holds it"
        assert ell == pytest.approx(0.1 * math.hypot(di, dj), rel=1e-15)
    assert r.longest == pytest.approx(float(np.max(r.length)))


def test_ring_arrays_are_read_only() -> None:
    r = kick_rings((4.0,))
    with pytest.raises(ValueError):
        r.di[0] = 0


@pytest.mark.parametrize("lengths", [(0.1,), (9.5,), (-4.0,), (), (math.nan,), (2.0, 10.0)])
def test_kick_lengths_outside_the_range_are_rejected(lengths: tuple) -> None:
    with pytest.raises(KickplanError):
        kick_rings(lengths)


def test_range_ends_are_allowed() -> None:
    assert len(ring_offsets(0.2)) > 0 and len(ring_offsets(9.0)) > 0
    assert len(kick_rings((0.2, 9.0))) == len(ring_offsets(0.2)) + len(ring_offsets(9.0))

"""Layout generators (SPEC section 5): reproducible, exportable as scenarios."""

from __future__ import annotations

import math

import pytest

from kickplan import DEFAULT_FIELD, parse_scenario
from kickplan.game import GameError, make_layout, make_layouts


@pytest.mark.parametrize("kind", ["random", "attack"])
def test_same_seed_same_layouts_whatever_the_count(kind):
    a = make_layouts(kind, 5, seed=7)
    b = make_layouts(kind, 12, seed=7)
    assert a == b[:5]
    assert make_layout(kind, 3, seed=7) == a[3]
    assert make_layouts(kind, 5, seed=8) != a


@pytest.mark.parametrize("kind", ["random", "attack"])
def test_layouts_export_as_valid_scenarios(kind):
    for lay in make_layouts(kind, 30, seed=1):
        d = lay.to_dict((2.0, 4.0))
        assert d["layout"] == kind and d["opponent_goalkeeper"] == 3
        sc = parse_scenario({k: v for k, v in d.items() if k not in ("layout", "layout_index")})
        assert sc.ball == lay.ball and sc.opponent_goalkeeper == 3
        assert len(sc.teammates) == 3 and len(sc.opponents) == 4
        assert lay.to_scenario((4.0,)).to_dict()["opponent_goalkeeper"] == 3


def test_random_layout_rules():
    f = DEFAULT_FIELD
    for lay in make_layouts("random", 50, seed=2):
        assert all(f.contains(*p) for p in lay.teammates + lay.opponents[:3])
        assert f.contains(*lay.ball)
        assert math.dist(lay.ball, lay.teammates[0]) == pytest.approx(0.2)
        assert lay.opponents[3] == (4.3, 0.0)


def test_attack_layout_rules():
    for lay in make_layouts("attack", 50, seed=3):
        carrier = lay.teammates[0]
        assert -3.5 <= carrier[0] <= -2.5 and abs(carrier[1]) <= 1.5
        assert lay.ball == pytest.approx((carrier[0] + 0.2, carrier[1]))  # in front, facing +x
        assert all(abs(p[0]) <= 0.5 for p in lay.teammates[1:])
        assert lay.teammates[1][1] > 0 > lay.teammates[2][1]
        pen = lay.opponents[0]
        assert -4.5 <= pen[0] <= -2.5 and abs(pen[1]) <= 2.5
        assert -0.5 <= lay.opponents[1][0] <= 1.0
        assert lay.opponents[3] == (4.3, 0.0)
        assert lay.teammate_headings == (0.0, 0.0, 0.0)


def test_ball_offset_is_a_parameter():
    lay = make_layout("random", 0, seed=0, ball_offset=0.35)
    assert math.dist(lay.ball, lay.teammates[0]) == pytest.approx(0.35)


def test_unknown_layout_lists_the_choices():
    with pytest.raises(GameError, match="layout: unknown layout 'corner'; choose random, attack"):
        make_layout("corner", 0)


def test_uniform_draws_are_numpys_uniform():
    """_uniform skips numpy's argument checks but gives rng.uniform's numbers, bit for bit."""
    import numpy as np

    from kickplan.game import layouts

    for seed in range(200):
        a, b = np.random.default_rng(seed), np.random.default_rng(seed)
        x0, y0 = a.uniform(-5, 0, 2)
        b.uniform(-5, 0, 2)
        x1, y1 = x0 + seed / 7.0, y0 + seed / 3.0
        expected = tuple(float(v) for v in a.uniform((x0, y0), (x1, y1)))
        assert layouts._uniform(b, x0, x1, y0, y1) == expected
    with pytest.raises(GameError, match="empty region"):
        layouts._uniform(np.random.default_rng(0), 1.0, 0.0, 0.0, 1.0)


def test_seeded_rng_is_default_rng_of_the_list():
    """seeded_rng's uint32 fast path gives default_rng(list)'s stream (and big words fall back)."""
    import numpy as np

    from kickplan.game.layouts import seeded_rng

    for words in ([0, 1, 2], [7, 2, 41, 0x9A3E], [2**32 - 1, 1, 0], [2**40, 2, 3]):
        expected = np.random.default_rng(words).random(5).tolist()
        assert seeded_rng(words).random(5).tolist() == expected
    with pytest.raises(ValueError):
        seeded_rng([-1, 1, 0])  # as default_rng: seeds are non-negative

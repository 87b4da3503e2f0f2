"""A wall facing the scanner inside the walked outline is the compartment's front panel only
when it is one: a vertical face up to the panel top, joining both side panels. The walk that ran
on along a cab flush with the side then ends at it; a rolled tarp, a heap or a leaning board
does not end the compartment."""

from __future__ import annotations

import numpy as np
import pytest

from core.inside import is_front_panel
from core.method_config import MethodConfig

TOP, WIDTH, THICK = 2.5, 2.3, 0.05
C1, C2, C3 = np.zeros(2), np.array([0.0, WIDTH]), np.array([11.0, 0.0])


def _grain(rng: np.random.Generator, x1: float, level: float) -> np.ndarray:
    n = 20000
    return np.column_stack(
        [rng.uniform(0, x1, n), rng.uniform(THICK, WIDTH - THICK, n), rng.normal(level, 0.01, n)]
    )


def _face(
    rng: np.random.Generator, at: float, y0: float, y1: float, z0: float, z1: float, lean: float
) -> np.ndarray:
    """A face across from y0 to y1, from z0 up to z1, ``lean`` m farther along at its top."""
    n = 3000
    zz = rng.uniform(z0, z1, n)
    x = at + lean * (zz - z0) / max(z1 - z0, 1e-9) + rng.normal(0, 0.01, n)
    return np.column_stack([x, rng.uniform(y0, y1, n), zz])


def _roof(rng: np.random.Generator, x0: float, height: float) -> np.ndarray:
    n = 6000
    return np.column_stack(
        [rng.uniform(x0, 11.0, n), rng.uniform(0, WIDTH, n), rng.normal(height, 0.01, n)]
    )


@pytest.mark.parametrize(("level", "cab"), [(TOP - 0.3, TOP + 0.05), (TOP - 0.15, TOP - 0.04)])
def test_the_front_panel_before_a_flush_cab_is_found(level: float, cab: float) -> None:
    rng = np.random.default_rng(int(100 * level))
    # grain to 9 m, the front panel's inner face at 9.0 from the grain to the top, across the
    # whole inside; the cab's roof beyond a 7 cm gap
    face = _face(rng, 9.0, THICK, WIDTH - THICK, level, TOP, 0.0)
    pts = np.vstack([_grain(rng, 9.0, level), face, _roof(rng, 9.12, cab)])
    assert is_front_panel(pts[:, :2], pts[:, 2], C1, C2, C3, 9.0, TOP, MethodConfig())


@pytest.mark.parametrize("level", [TOP - 0.3, TOP - 0.2])
def test_a_rolled_tarp_or_a_leaning_board_is_not_a_front_panel(level: float) -> None:
    rng = np.random.default_rng(int(100 * level) + 1)
    m = MethodConfig()
    grain = _grain(rng, 11.0, level)
    # a rolled tarp across, 0.2 m short of each side panel, its face up to the panel top
    roll = _face(rng, 6.0, THICK + 0.2, WIDTH - THICK - 0.2, level, TOP, 0.0)
    pts = np.vstack([grain, roll])
    assert not is_front_panel(pts[:, :2], pts[:, 2], C1, C2, C3, 6.0, TOP, m)
    # a board across the whole width leaning 10 cm over its height
    board = _face(rng, 6.0, THICK, WIDTH - THICK, level, TOP, 0.1)
    pts = np.vstack([grain, board])
    assert not is_front_panel(pts[:, :2], pts[:, 2], C1, C2, C3, 6.0, TOP, m)
    # a wall across that stops 15 cm under the panel top (a load's back, a low partition)
    low = _face(rng, 6.0, THICK, WIDTH - THICK, level - 0.2, TOP - 0.15, 0.0)
    pts = np.vstack([grain, low])
    assert not is_front_panel(pts[:, :2], pts[:, 2], C1, C2, C3, 6.0, TOP, m)


def test_grain_alone_is_not_a_front_panel() -> None:
    rng = np.random.default_rng(4)
    pts = _grain(rng, 11.0, TOP - 0.05)
    assert not is_front_panel(pts[:, :2], pts[:, 2], C1, C2, C3, 6.0, TOP, MethodConfig())

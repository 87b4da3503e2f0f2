"""Where a pattern puts its points in the sampling zone (the outline shrunk by the margin): each
point with its cell and, in order of preference, the places in the cell it may move to when its
first place is blocked, all drawn from one seeded generator so a plan can be re-made."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from core.sampling_config import SamplingConfig

CANDIDATES = 64  # places per cell a point may take, its first place included
LATTICE = 9  # fixed patterns: a LATTICE x LATTICE grid of places around the first


@dataclass(frozen=True)
class PatternLayout:
    """Points as fractions (length from the rear, width from the scanned side) of the zone.

    ``candidates`` (K, C, 2): per point its places in order of preference, the first its own;
    ``cells`` (K, 4): l0, l1, w0, w1, the cell's bounds as fractions.
    """

    candidates: np.ndarray
    cells: np.ndarray


def pattern_layout(
    cfg: SamplingConfig,
    zone_length: float,
    zone_width: float,
    count: int,
    rng: np.random.Generator,
) -> PatternLayout:
    """The layout of ``cfg.pattern`` in a zone of the given size (m); ``count`` for the random
    patterns (from the count table)."""
    if cfg.pattern == "random":
        return _random(count, rng)
    if cfg.pattern == "stratified":
        return _stratified(count, zone_length, zone_width, rng)
    if cfg.pattern == "five-point":
        fl = min(0.5, cfg.corner_inset / max(zone_length, 1e-9))
        fw = min(0.5, cfg.corner_inset / max(zone_width, 1e-9))
        first = np.array([[fl, fw], [fl, 1 - fw], [1 - fl, fw], [1 - fl, 1 - fw], [0.5, 0.5]])
        return _fixed(first, None, cfg.max_move, zone_length, zone_width)
    if cfg.pattern == "grid":
        rows, cols = int(cfg.rows or 1), int(cfg.columns or 1)
        li, wi = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
        l0, w0 = li.reshape(-1) / rows, wi.reshape(-1) / cols
        cells = np.column_stack([l0, l0 + 1 / rows, w0, w0 + 1 / cols])
        first = np.column_stack([l0 + 0.5 / rows, w0 + 0.5 / cols])
        return _fixed(first, cells, cfg.max_move, zone_length, zone_width)
    if cfg.pattern == "custom":
        first = np.asarray(cfg.positions or [], dtype=np.float64).reshape(-1, 2)
        return _fixed(first, None, cfg.max_move, zone_length, zone_width)
    raise ValueError(f"unknown sampling pattern {cfg.pattern!r}")


def _random(count: int, rng: np.random.Generator) -> PatternLayout:
    # the paper's draw, as before: (width, length) fractions, so a seed gives the same points
    st = rng.random((count, 2))
    more = rng.random((count, CANDIDATES - 1, 2))
    cand = np.concatenate([st[:, None, ::-1], more], axis=1)
    cells = np.tile([0.0, 1.0, 0.0, 1.0], (count, 1))
    return PatternLayout(candidates=cand, cells=cells)


def strata(count: int, zone_length: float, zone_width: float) -> np.ndarray:
    """(count, 4) cells l0, l1, w0, w1: the length cut into equal slices, each slice cut across
    the width too when the slices would be narrower than about half their width."""
    across = max(1, min(count, math.floor(math.sqrt(count * zone_width / zone_length) + 0.5)))
    slices = max(1, round(count / across))
    per = np.full(slices, count // slices)
    extra = count - int(per.sum())
    spread = np.floor((np.arange(1, slices + 1) * extra) / slices) - np.floor(
        (np.arange(slices) * extra) / slices
    )
    per = per + spread.astype(int)
    rows = []
    for i, n in enumerate(per):
        for j in range(int(n)):
            rows.append([i / slices, (i + 1) / slices, j / n, (j + 1) / n])
    return np.array(rows, dtype=np.float64).reshape(-1, 4)


def _stratified(
    count: int, zone_length: float, zone_width: float, rng: np.random.Generator
) -> PatternLayout:
    cells = strata(count, zone_length, zone_width)
    u = rng.random((count, CANDIDATES, 2))
    lo, span = cells[:, None, [0, 2]], (cells[:, [1, 3]] - cells[:, [0, 2]])[:, None, :]
    return PatternLayout(candidates=lo + u * span, cells=cells)


def _fixed(
    first: np.ndarray,
    cells: np.ndarray | None,
    max_move: float,
    zone_length: float,
    zone_width: float,
) -> PatternLayout:
    """Fixed places; each may move up to ``max_move`` m inside its cell (its own box when the
    pattern has no cells), nearest places first."""
    step = np.array([max_move / max(zone_length, 1e-9), max_move / max(zone_width, 1e-9)])
    box = np.column_stack(
        [first[:, 0] - step[0], first[:, 0] + step[0], first[:, 1] - step[1], first[:, 1] + step[1]]
    )
    if cells is not None:
        box = np.column_stack(
            [
                np.maximum(box[:, 0], cells[:, 0]),
                np.minimum(box[:, 1], cells[:, 1]),
                np.maximum(box[:, 2], cells[:, 2]),
                np.minimum(box[:, 3], cells[:, 3]),
            ]
        )
    box = np.clip(box, 0.0, 1.0)
    g = np.linspace(-1.0, 1.0, LATTICE)
    gl, gw = np.meshgrid(g, g, indexing="ij")
    offsets = np.column_stack([gl.reshape(-1), gw.reshape(-1)])
    metres = offsets * max_move
    order = np.argsort(np.hypot(metres[:, 0], metres[:, 1]), kind="stable")
    cand = first[:, None, :] + (offsets[order] * step)[None, :, :]
    cand[:, :, 0] = np.clip(cand[:, :, 0], box[:, None, 0], box[:, None, 1])
    cand[:, :, 1] = np.clip(cand[:, :, 1], box[:, None, 2], box[:, None, 3])
    return PatternLayout(candidates=cand, cells=box)

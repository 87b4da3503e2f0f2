"""The rear panel's top rim seen from above: where the rear's outer face stands when the rear is
seen edge-on or from inside (the truck's rear stopped near the scanner's position along the
lane), and the rear line fitted on its points."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.arrays import rows
from core.lines import LineModel, intersect, ransac_line
from core.method_config import MethodConfig
from core.panel import PanelFit
from core.walk import coverage

COLUMN_POINTS = 8  # rim points per column across the rear, on average
MIN_COLUMNS = 4
MAX_COLUMNS = 20
RIM_COVERAGE = 0.6  # of the columns across the rear: a rim, not a heap or a person at its height
RIM_SPREAD = 0.03  # m, interquartile range of the rim's outer edge over the columns: straight
REACH_BIN = 0.1  # m along the rear: the bins its rim must hold points in to reach the far side
RIM_REACH = 0.8  # of those bins
RIM_CONTRAST = 3.0  # its strip's points per point in the same width just inside it: a strip


@dataclass(frozen=True)
class RearRim:
    """The rear rim's outer edge, in metres from c1 toward the rear along the side line."""

    outer: float  # > 0: outside c1 (the line sat on the rim or the inner face)
    coverage: float  # fraction of the columns across the rear holding rim points
    spread: float  # m, interquartile range of the columns' outer edges (a straight rim: ~1 cm)
    contrast: float  # points in its strip (a thickness wide) per point in the next thickness in
    middle: float  # m from c1 across the rear: where the columns' median edge stands
    points: np.ndarray  # (K, 2) the rim's points carried to its height, local frame
    u: np.ndarray  # (K,) their distance toward the rear from c1

    def seen(self) -> bool:
        """A rim straight across the rear: not grain heaped at its height (no strip), nor a
        heap or a person filling a few columns."""
        return (
            self.coverage >= RIM_COVERAGE
            and self.spread <= RIM_SPREAD
            and self.contrast >= RIM_CONTRAST
        )


def rear_rim(
    ab: np.ndarray,
    z: np.ndarray,
    side: PanelFit,
    c1: np.ndarray,
    inward: np.ndarray,
    width: float,
    scanner: np.ndarray,
    z_rim: float,
    thickness: float,
    m: MethodConfig,
) -> RearRim | None:
    """The rear panel's top rim, seen from above across the width, and its outer edge.

    Seen edge-on or from inside, the rear shows its inner face only to grazing rays, but its
    top rim from above across its whole thickness: the rim's outer edge is the outer face, where
    the line may sit on the inner face, the middle of the rim or the grain's edge inside it.
    Each point at the rim's height (``rim_layer``) away from the side panels
    (``rear_side_clearance``) is carried along its ray to that height (no range noise); per
    column across the rear the outermost point, and the median over the columns (a person or a
    heap standing at rim height fills a few columns; a rim fills them all) and how the strip
    a ``thickness`` wide inside that edge stands out from the next (``seen``). None when fewer
    than a quarter of ``rim_min_points`` such points are seen.
    """
    toward_rear = -side.line.direction  # the walk turned it from c1 to the front
    layer = np.flatnonzero(np.abs(z - z_rim) <= m.rim_layer)
    pts, zs = np.take(ab, layer, axis=0), np.take(z, layer)
    below = np.where(np.abs(zs - scanner[2]) > 1e-6, zs - scanner[2], -1e-6)
    on_rim = scanner[:2] + ((z_rim - scanner[2]) / below)[:, None] * (pts - scanner[:2])
    u = (on_rim - c1) @ toward_rear
    s = (on_rim - c1) @ inward
    lo, hi = m.rear_side_clearance, width - m.rear_side_clearance
    keep = (s > lo) & (s < hi) & (u > -(m.max_thickness + 0.05)) & (u < m.rear_top_depth)
    if np.count_nonzero(keep) < m.rim_min_points // 4 or hi <= lo:
        return None
    u, s, on_rim = u[keep], s[keep], rows(on_rim, keep)
    n_cols = int(np.clip(u.size // COLUMN_POINTS, MIN_COLUMNS, MAX_COLUMNS))
    col = np.minimum(((s - lo) / (hi - lo) * n_cols).astype(np.int64), n_cols - 1)
    order = np.lexsort((u, col))
    col_sorted = col[order]
    last = np.flatnonzero(np.diff(col_sorted, append=n_cols))  # each column's outermost
    counts = np.diff(np.concatenate([[-1], last]))
    # the second outermost where a column holds three or more: one stray return is not a rim
    pick = np.where(counts >= 3, last - 1, last)
    outer_cols = u[order][pick]
    q1, q3 = np.percentile(outer_cols, [25, 75])
    outer = float(np.median(outer_cols))
    # a rim is a strip its thickness wide; grain heaped at its height runs on inside it
    strip = np.count_nonzero((u > outer - thickness) & (u <= outer + 0.01))
    inner = np.count_nonzero((u > outer - 2 * thickness - 0.01) & (u <= outer - thickness - 0.01))
    return RearRim(
        outer=outer,
        coverage=len(last) / n_cols,
        spread=float(q3 - q1),
        contrast=strip / max(inner, 1),
        middle=(lo + hi) / 2.0,
        points=on_rim,
        u=u,
    )


def rim_reach(
    ab: np.ndarray,
    z: np.ndarray,
    side: PanelFit,
    c1: np.ndarray,
    inward: np.ndarray,
    span: tuple[float, float],
    scanner: np.ndarray,
    z_rim: float,
    thickness: float,
    m: MethodConfig,
) -> float:
    """The fraction of 10 cm bins across the rear over ``span`` (m from c1, square to the side
    line) where its top rim is seen from above: points at the rim's height carried along their
    rays to it, within the strip from the outer face (c1) a ``thickness`` in. A rear panel that
    runs on to the far side shows its rim there, sparse but unbroken, where the walk may have
    ended on a density step (the rim seen from inside thins out away from the scanner)."""
    lo, hi = span
    if hi - lo < REACH_BIN:
        return 1.0
    toward_rear = -side.line.direction
    layer = np.flatnonzero(np.abs(z - z_rim) <= m.rim_layer)
    pts, zs = np.take(ab, layer, axis=0), np.take(z, layer)
    below = np.where(np.abs(zs - scanner[2]) > 1e-6, zs - scanner[2], -1e-6)
    on_rim = scanner[:2] + ((z_rim - scanner[2]) / below)[:, None] * (pts - scanner[:2])
    u = (on_rim - c1) @ toward_rear
    s = (on_rim - c1) @ inward
    strip = (u <= 0.01) & (u >= -thickness - 0.01) & (s >= lo) & (s < hi)
    n_bins = int((hi - lo) / REACH_BIN)
    held = np.unique(np.minimum(((s[strip] - lo) / REACH_BIN).astype(np.int64), n_bins - 1))
    return held.size / n_bins


def panel_strip_coverage(
    rear: PanelFit,
    ab: np.ndarray,
    z: np.ndarray,
    c1: np.ndarray,
    z_rim: float,
    thickness: float,
    m: MethodConfig,
) -> float:
    """The occupied fraction of the rear's width in the strip from its outer face (the line
    through c1) a ``thickness`` in, over its upper part (``rear_top_depth`` under the rim):
    seen edge-on or from inside, the rear panel shows its top rim from above and its inner
    face, not its outer face, and a stretch hidden from the scanner is empty there too."""
    upper = np.flatnonzero((z > z_rim - m.rear_top_depth) & (z < z_rim + 0.05))
    pts = np.take(ab, upper, axis=0)
    r = rear.line.residuals(pts) - float(rear.line.residuals(c1[None, :])[0])
    t = rear.line.along(pts, origin=c1)
    strip = (r <= 0.02) & (r >= -(thickness + 0.02)) & (t >= 0) & (t < rear.end)
    return coverage(t[strip], rear.end, m)


def rim_line(
    rim: RearRim, thickness: float, direction: np.ndarray, m: MethodConfig, rng: np.random.Generator
) -> LineModel | None:
    """The rear line's direction fitted on the rim's strip (its outer edge to the thickness
    inside it): the rim read from above, when the line found lay inside the panel."""
    strip = (rim.u <= rim.outer + 0.02) & (rim.u >= rim.outer - thickness - 0.01)
    if np.count_nonzero(strip) < m.min_line_inliers:
        return None
    fit = ransac_line(
        rows(rim.points, strip),
        iterations=m.ransac_iterations,
        tolerance=m.ransac_tolerance,
        sample=m.ransac_sample,
        rng=rng,
    )
    if fit is None or fit.n_inliers < m.min_line_inliers:
        return None
    return fit.model.oriented(direction)


def outer_face_from_rim(
    side: PanelFit,
    rear: PanelFit,
    c1: np.ndarray,
    c2: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    thickness: float,
    m: MethodConfig,
    rng: np.random.Generator,
) -> float | None:
    """How far the rear's outer face lies behind c1 (toward the rear), from its top rim seen
    from above, or None when the rim is not seen straight across the rear. A line found farther
    inside than the rim's thickness is not on the rear panel (the grain's edge at the panel top
    won it), and one off square sits on another face: the rear line is fitted again on the
    rim's strip, through its outer edge, and kept when nearer square."""
    width = float(np.linalg.norm(c2 - c1))
    # across the rear square to the side line: the rear line's direction is in question here
    inward = side.line.normal * (np.sign(float(side.line.normal @ (c2 - c1))) or 1.0)
    z_rim = side.info.get("rim_height", side.height)
    found = rear_rim(ab, z, side, c1, inward, width, scanner, z_rim, thickness, m)
    if found is not None:
        rear.info["rim_outer"] = round(found.outer, 4)
        rear.info["rim_coverage"] = round(found.coverage, 3)
        rear.info["rim_spread"] = round(found.spread, 4)
        rear.info["rim_contrast"] = round(found.contrast, 2)
    if found is None or not found.seen():
        return None
    inside = found.outer > thickness + m.thickness_agreement
    if not inside and off_square(side.line, rear.line) <= m.max_corner_angle_error:
        return found.outer
    line = rim_line(found, thickness, rear.line.direction, m, rng)
    if line is None or off_square(side.line, line) >= off_square(side.line, rear.line):
        return None if inside else found.outer
    toward_rear = -side.line.direction
    edge = c1 + found.outer * toward_rear + found.middle * inward  # the rim's outer edge there
    at = intersect(side.line, LineModel(edge, line.direction))
    if at is None:
        return None if inside else found.outer
    shift = float((at - c1) @ toward_rear)
    rear.info["rim_line"] = round(off_square(side.line, line), 3)
    rear.line = LineModel(at, line.direction)
    return shift


def off_square(a: LineModel, b: LineModel) -> float:
    return 90.0 - float(np.degrees(np.arccos(min(1.0, abs(float(a.direction @ b.direction))))))

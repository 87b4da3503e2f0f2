"""Corner extraction (paper section 2.D and past it): reference lines by the nearest-point
principle, RANSAC panel lines, c1 at their intersection, the rear-far step behind c1 and the
refit on the panel ends; the walk along each panel is in core/walk.py."""

from __future__ import annotations

import numpy as np

from core.arrays import rows
from core.lines import LineModel, intersect, ransac_line
from core.method_config import MethodConfig
from core.panel import PanelFit
from core.walk import (
    FINE,
    cell_quantile,
    central_along,
    edge_position,
    far_end_position,
    walk_panel,
)

__all__ = [
    "FINE",
    "GRID",
    "PanelFit",
    "cell_quantile",
    "central_along",
    "continuation_past_end",
    "edge_position",
    "fit_panel",
    "fit_rear",
    "other_inliers",
    "rear_extent",
    "reference_line",
    "refit_on_ends",
    "walk_panel",
    "walk_rear_rim",
]

GRID = 0.05  # m, occupancy grid cell for the reference lines
ALONG_SIDE = 45.0  # deg off square: a rear line nearer the side's direction than square to it
REAR_REFITS = 2  # times a rear line along the side has its inliers set aside and is fitted again


def reference_line(
    ab: np.ndarray,
    rows_axis: np.ndarray,
    outward: np.ndarray,
    min_points: int,
    rng: np.random.Generator,
    row_range: tuple[float, float] | None = None,
) -> LineModel | None:
    """The nearest-point principle, per grid row: in GRID cells holding at least ``min_points``
    points, each row's outermost cell along ``outward``; then a loose RANSAC line through those
    edge points (so a truck parked askew still gets its own line).

    ``rows_axis`` and ``outward`` are orthogonal unit vectors of the local frame; ``row_range``
    limits the rows (coordinates along ``rows_axis``).
    """
    r = ab @ rows_axis
    o = ab @ outward
    if row_range is not None:
        sel = (r >= row_range[0]) & (r <= row_range[1])
        r, o = r[sel], o[sel]
    if r.size < 3:
        return None
    r0, o0 = float(r.min()), float(o.min())
    nr = int((r.max() - r0) / GRID) + 1
    no = int((o.max() - o0) / GRID) + 1
    if nr * no > 20_000_000:
        return None
    ir = ((r - r0) / GRID).astype(np.int64)
    io = ((o - o0) / GRID).astype(np.int64)
    counts = np.bincount(ir * no + io, minlength=nr * no).reshape(nr, no)
    occupied = counts >= min_points
    has = occupied.any(axis=1)
    rows = np.nonzero(has)[0]
    if rows.size < 3:
        return None
    last = no - 1 - np.argmax(occupied[rows, ::-1], axis=1)
    edge = np.column_stack([r0 + (rows + 0.5) * GRID, o0 + (last + 0.5) * GRID])
    fit = ransac_line(edge, iterations=150, tolerance=1.5 * GRID, sample=2, rng=rng)
    if fit is None:
        return None
    basis = np.column_stack([rows_axis, outward])
    return LineModel(point=basis @ fit.model.point, direction=basis @ fit.model.direction)


def fit_panel(
    ab: np.ndarray,
    z: np.ndarray,
    reference: LineModel,
    outward: np.ndarray,
    m: MethodConfig,
    rng: np.random.Generator,
) -> PanelFit | None:
    """RANSAC the panel's line on the points within ``line_band`` of its reference line; the
    line's normal points ``outward``. None when no line is found."""
    band = np.flatnonzero(np.abs(reference.residuals(ab)) <= m.line_band)
    pts = np.take(ab, band, axis=0)
    fit = ransac_line(
        pts,
        iterations=m.ransac_iterations,
        tolerance=m.ransac_tolerance,
        sample=m.ransac_sample,
        rng=rng,
    )
    if fit is None or fit.n_inliers < 2:
        return None
    line = fit.model
    if float(line.normal @ outward) < 0:
        line = LineModel(line.point, -line.direction)
    return PanelFit(
        line=line, fit=fit, n_band=int(pts.shape[0]), band_ab=pts, band_z=np.take(z, band)
    )


def rear_extent(
    side: PanelFit,
    c1: np.ndarray,
    scanner: np.ndarray,
    m: MethodConfig,
    reach: float = 0.15,
) -> float:
    """How far the side panel's outer face runs on behind c1 (toward the rear), in metres.

    With the rear panel seen from inside (rear far), c1 from the rear line sits on the panel's
    inner face; the side panel's outer face runs on to the rear's outer face: this is that step.
    """
    line = side.line
    on = np.flatnonzero(np.abs(line.residuals(side.band_ab)) <= m.ransac_tolerance)
    t = central_along(line, c1, np.take(side.band_ab, on, axis=0), scanner)
    t = t[(t > -reach - 0.1) & (t < m.cell)]
    if t.size < 20:
        return 0.0
    edges = np.arange(-reach - 0.1, m.cell + FINE / 2, FINE)
    hist = np.convolve(np.histogram(t, bins=edges)[0].astype(float), np.ones(3) / 3.0, "same")
    zero = int(np.searchsorted(edges, 0.0))
    ref = float(hist[zero:].mean()) if hist[zero:].size else 0.0
    if ref <= 0:
        return 0.0
    i = zero
    while i > 0 and hist[i - 1] >= m.hole_fraction * ref:
        i -= 1
    back = t[(t >= edges[i]) & (t < 0)]
    rough = float(min(reach, -back.min())) if back.size else 0.0
    # the count-preserving end of the outer face's upper part behind c1, as for any far end
    # (the walk's last points and the rough step above are carried out by noise and bloom)
    refined = _back_end(side, c1, on, reach, m)
    side.info["thickness_rough"] = round(rough, 4)
    side.info["thickness_edge"] = round(refined, 4)
    return (rough + refined) / 2.0


def _back_end(
    side: PanelFit, c1: np.ndarray, on: np.ndarray, reach: float, m: MethodConfig
) -> float:
    """How far the side's outer face runs behind c1, placed as any far end is: where its fine
    occupancy ends, then from the upper part's last point back (``far_end_position``)."""
    shift = 2.0  # keeps the reference stretch at positive coordinates
    s_all = shift - side.line.along(np.take(side.band_ab, on, axis=0), origin=c1)
    s_up = s_all[np.take(side.band_z, on) >= side.info.get("z_cut", -np.inf)]
    edges = np.arange(shift - 0.6, shift + reach + 0.1 + FINE / 2, FINE)
    hist = np.convolve(np.histogram(s_all, bins=edges)[0].astype(float), np.ones(3) / 3.0, "same")
    centres = edges[:-1] + FINE / 2
    ref_bins = centres < shift - 0.1
    ref = float(hist[ref_bins].mean()) if ref_bins.any() else 0.0
    if ref <= 0:
        return 0.0
    empty = np.nonzero((centres > shift - 0.02) & (hist < m.hole_fraction * ref))[0]
    hole = float(edges[empty[0]]) if empty.size else shift + reach
    est = far_end_position(s_up, s_all, hole, hole + 0.3, FINE, m) - shift
    return float(np.clip(est, 0.0, reach))


def refit_on_ends(
    panel: PanelFit, c1: np.ndarray, m: MethodConfig, rng: np.random.Generator
) -> None:
    """Refit the panel line on its two end stretches (the corner posts hold them straight), so a
    bulged panel does not push the line; record the bulge the middle shows against it."""
    line = panel.line
    ab = panel.band_ab
    res = line.residuals(ab)
    near = np.abs(res) <= m.line_band
    t = line.along(ab, origin=c1)
    e = min(m.end_stretch, panel.end / 3.0)
    ends = near & (((t >= 0) & (t <= e)) | ((t >= panel.end - e) & (t <= panel.end)))
    # the outer face only: seen from above, the top rim lies inside it and, dense near the
    # scanner, would pull that end of the line inward (the wheels and chassis lie below)
    face = ends & (panel.band_z >= panel.info.get("z_cut", -np.inf))
    if np.isfinite(panel.height):
        face &= panel.band_z <= panel.height - m.rim_layer - 0.02
    if np.count_nonzero(face) >= 20:
        ends = face
    if np.count_nonzero(ends) < 20:
        return
    fit = ransac_line(
        rows(ab, ends),
        iterations=m.ransac_iterations,
        tolerance=m.ransac_tolerance,
        sample=m.ransac_sample,
        rng=rng,
    )
    if fit is None or fit.n_inliers < 10:
        return
    new = fit.model
    if float(new.direction @ line.direction) < 0:
        new = LineModel(new.point, -new.direction)
    turn = np.degrees(np.arccos(min(1.0, float(new.direction @ line.direction))))
    if turn > m.max_corner_angle_error:
        # a bulge moves a line by centimetres; a turn this large is another face caught at an
        # end (the far side panel's first stretch inside a rear panel's band)
        panel.info["end_fit_turn"] = round(float(turn), 2)
        return
    mid = near & (t > e) & (t < panel.end - e) & (np.abs(new.residuals(ab)) <= m.line_band)
    if np.count_nonzero(mid) > 20:
        r = new.residuals(rows(ab, mid))
        panel.bulge = float(np.percentile(r, 90) if np.median(r) > 0 else -np.percentile(r, 10))
    panel.line = new
    panel.info["end_fit_rms"] = fit.rms


def continuation_past_end(
    panel: PanelFit, c1: np.ndarray, ab: np.ndarray, z: np.ndarray, m: MethodConfig
) -> tuple[float, int]:
    """Upper-panel points just past the panel's end, per point just before it, and their count.

    A compartment's end is followed by a gap or open space; a panel that goes on there (its end
    placed too early, on a bulge or a shadow) shows nearly as many points past the end as before.
    """
    res = np.abs(panel.line.residuals(ab))
    t = panel.line.along(ab, origin=c1)
    h = panel.height if np.isfinite(panel.height) else float(np.max(z, initial=0.0))
    upper = (res < m.continuation_band) & (z > h - m.continuation_depth) & (z < h + 0.1)
    lo, hi = 0.05, 0.05 + m.continuation_window
    past = int(np.count_nonzero(upper & (t > panel.end + lo) & (t < panel.end + hi)))
    before = int(np.count_nonzero(upper & (t < panel.end - lo) & (t > panel.end - hi)))
    return past / max(before, 1), past


def corner_from(line: LineModel, c1: np.ndarray, end: float) -> np.ndarray:
    return line.at(end, origin=line.point + line.along(c1[None, :])[0] * line.direction)


def cross_lines(side: PanelFit, rear: PanelFit) -> np.ndarray | None:
    return intersect(side.line, rear.line)


def fit_rear(
    ab: np.ndarray,
    z: np.ndarray,
    side: PanelFit,
    rear_out: np.ndarray,
    m: MethodConfig,
    rng: np.random.Generator,
) -> PanelFit | None:
    """The rear panel's line, in the frame of the side line: rows across the truck, outward to
    the rear, only as far in from the side as a compartment can be wide.

    A rear seen edge-on or from inside (the truck's rear stopped near the scanner's position
    along the lane) holds few points, and the side panel's dense first stretch inside the band
    can win the fit with a line along the side; then the rear is looked for again on the points
    away from the side panel (``rear_side_clearance``) near the panel top (``rear_top_depth``),
    and the fit nearer a right angle kept. A square fit with a straight face at the panel top
    outside it (the rim, where the bumper and the grain's edge won) gives way to that face.
    """
    u = side.line.direction * np.sign(float(side.line.direction @ rear_out) or 1)
    v = side.line.normal
    v_side = float(side.line.point @ v)
    row_range = (v_side - m.max_width - 0.2, v_side + 0.2)
    top = _face_top(side, m)
    first = _fit_rear_on(ab, z, u, v, row_range, m, rng)
    # its upper part only (the top rim seen from above, the face under it): the grain's edge
    # and the bumper lie inside and under the rear in the same band

    def upper_away(pts: np.ndarray, h: np.ndarray) -> np.ndarray:
        away = np.abs(side.line.residuals(pts)) > m.rear_side_clearance
        return away & (h > top - m.rear_top_depth) & (h < top + 0.1)

    if first is not None and _off_square(side, first) <= m.max_corner_angle_error:
        keep = upper_away(first.band_ab, first.band_z)
        outer = _outer_face(first.band_ab[keep], first.band_z[keep], first, u, m, rng)
        if outer is not None and _off_square(side, outer) <= m.max_corner_angle_error:
            outer.info["outer_face_beyond"] = True
            return outer
        return first
    keep = upper_away(ab, z)
    again = _fit_rear_on(ab[keep], z[keep], u, v, row_range, m, rng)
    best = first
    if again is not None and (first is None or _off_square(side, again) < _off_square(side, first)):
        again.info["refit_away_from_side"] = True
        best = again
    return other_inliers(best, side, u, m, rng)


def other_inliers(
    fit: PanelFit | None, side: PanelFit, outward: np.ndarray, m: MethodConfig,
    rng: np.random.Generator,
) -> PanelFit | None:  # fmt: skip
    """A rear line nearer the side panel's direction than square to it is another face in the
    rear's band: seen edge-on or from inside, the far side panel's dense first stretch there
    outnumbers the sparse rear panel. Its inliers are set aside and the line looked for again
    on the band's other points (up to ``REAR_REFITS`` times); the first fit square to the side
    (``max_corner_angle_error``) over half the narrowest compartment's width is kept. A line a
    few degrees off square is the rim's to settle (core/rear_rim.py)."""
    current = fit
    for _ in range(REAR_REFITS):
        if current is None or _off_square(side, current) <= ALONG_SIDE:
            break
        rest = ~current.fit.inliers
        pts, h = rows(current.band_ab, rest), current.band_z[rest]
        again = ransac_line(
            pts,
            iterations=m.ransac_iterations,
            tolerance=m.ransac_tolerance,
            sample=m.ransac_sample,
            rng=rng,
        )
        if again is None or again.n_inliers < m.min_line_inliers:
            break
        line = again.model
        span = line.along(rows(pts, again.inliers))
        if float(np.ptp(span)) < m.min_width / 2:  # a face across the rear, not a post or a person
            break
        if float(line.normal @ outward) < 0:
            line = LineModel(line.point, -line.direction)
        info = dict(current.info)
        info["set_aside"] = info.get("set_aside", 0) + int(current.fit.n_inliers)
        current = PanelFit(
            line=line, fit=again, n_band=int(pts.shape[0]), band_ab=pts, band_z=h, info=info
        )
    square = current is not None and _off_square(side, current) <= m.max_corner_angle_error
    return current if square and current is not fit else fit


def _face_top(side: PanelFit, m: MethodConfig, step: float = 0.05) -> float:
    """The side panel's top: where its face, dense from the bottom up, ends. Grain heaped above
    the rim touches the panel's line too, but in a thin fringe of returns, not a face."""
    on = np.abs(side.line.residuals(side.band_ab)) <= m.ransac_tolerance
    h = side.band_z[on]
    if h.size == 0:
        return np.inf
    top = float(np.percentile(h, 98))
    counts, edges = np.histogram(h, bins=max(1, int(np.ceil((h.max() - h.min()) / step))))
    thin = counts < m.face_top_fraction * np.percentile(counts, 75)  # the face's returns
    peak = int(np.argmax(counts))
    ends = np.flatnonzero(thin[peak:])
    if ends.size == 0:
        return top
    below = h[h <= edges[peak + ends[0]]]
    return min(top, float(np.percentile(below, 98))) if below.size else top


def _outer_face(
    ab: np.ndarray,
    z: np.ndarray,
    fit: PanelFit,
    outward: np.ndarray,
    m: MethodConfig,
    rng: np.random.Generator,
) -> PanelFit | None:
    """A straight face at the panel's top outside the line found (the nearest-point principle:
    the panel is the outermost face), or None: a rear seen edge-on shows its rim as a sparse line
    while the bumper under it and the grain's edge inside it win the fit with more points. It
    must hold ``min_line_inliers`` over at least half the narrowest compartment's width (a
    person standing behind the truck is no panel)."""
    res = fit.line.residuals(ab)
    out = (res > 2 * m.ransac_tolerance) & (res < m.line_band)
    if np.count_nonzero(out) < m.min_line_inliers:
        return None
    shift = float(np.median(res[out]))
    ref = LineModel(fit.line.point + shift * fit.line.normal, fit.line.direction)
    face = fit_panel(ab[out], z[out], ref, outward, m, rng)
    if face is None or face.fit.n_inliers < m.min_line_inliers:
        return None
    on = np.abs(face.line.residuals(face.band_ab)) <= m.ransac_tolerance
    t = face.line.along(face.band_ab[on])
    if t.size == 0 or float(np.ptp(t)) < m.min_width / 2:
        return None
    return face


def _fit_rear_on(
    ab: np.ndarray,
    z: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    row_range: tuple[float, float],
    m: MethodConfig,
    rng: np.random.Generator,
) -> PanelFit | None:
    ref = reference_line(ab, v, u, m.grid_min_points, rng, row_range=row_range)
    return None if ref is None else fit_panel(ab, z, ref, u, m, rng)


def _off_square(side: PanelFit, rear: PanelFit) -> float:
    """Degrees the two panel lines are off a right angle."""
    cos = abs(float(side.line.direction @ rear.line.direction))
    return 90.0 - float(np.degrees(np.arccos(min(cos, 1.0))))


def walk_rear_rim(
    rear: PanelFit,
    side: PanelFit,
    c1: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    limit: float,
    m: MethodConfig,
    per_deg2: float | None = None,
) -> None:
    """Walk the rear again on its upper part away from the side panel, when the first walk ended
    narrower than any compartment: a rear seen edge-on is a sparse rim, and the side panel's end
    and the bumper under the rear make its first cells so dense that the rim after them reads as
    the end. When the second walk goes farther, the rear is the rim from then on."""
    top = side.height if np.isfinite(side.height) else float(np.percentile(side.band_z, 98))
    keep = np.abs(side.line.residuals(rear.band_ab)) > m.rear_side_clearance
    keep &= (rear.band_z > top - m.rear_top_depth) & (rear.band_z < top + 0.1)
    if np.count_nonzero(keep) < m.min_line_inliers:
        return
    rim = PanelFit(
        line=rear.line,
        fit=rear.fit,
        n_band=rear.n_band,
        band_ab=rear.band_ab[keep],
        band_z=rear.band_z[keep],
        info=dict(rear.info),
    )
    walk_panel(rim, c1, ab, z, scanner, limit, m, per_deg2)
    if rim.end > rear.end:
        first = rear.end
        names = ("line", "end", "stop", "density_step", "coverage", "height", "bridged")
        for name in (*names, "band_ab", "band_z"):  # the walks after it read the rim too
            setattr(rear, name, getattr(rim, name))
        rear.info = rim.info
        rear.info["rim_walk"] = True
        rear.info["first_walk_end"] = round(first, 4)

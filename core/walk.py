"""The walk along a panel (paper section 2.D and past it): the density walk made robust with a
fine gap test that asks whether rays passed through, an occluder test and the panel's height
profile; the end placed from the count of its points, or from its end face."""

from __future__ import annotations

import numpy as np

from core.arrays import median_below_zero, rows
from core.lines import LineModel
from core.method_config import MethodConfig
from core.panel import PanelFit
from core.panel_rays import (
    PanelRays,
    comes_back,
    dark_top,
    lit_cells,
    panel_rays,
    upper_band,
    upper_seen,
)

FINE = 0.02  # m, bin of the fine occupancy along a panel


def central_along(
    line: LineModel, c1: np.ndarray, pts: np.ndarray, scanner: np.ndarray
) -> np.ndarray:
    """Where each point's ray from the scanner crosses the line, as distance from c1.

    Range noise moves a point along its ray; this projection removes it from the along-panel
    position (an orthogonal projection keeps it), so a panel's end and a narrow gap stay sharp.
    """
    scanner = scanner[:2]
    n, d = line.normal, line.direction
    num = float((line.point - scanner) @ n)
    den = pts @ n - float(scanner @ n)
    ok = np.abs(den) > 1e-6
    lam = np.divide(num, den, out=np.ones_like(den), where=ok)
    lam = np.where(ok & (lam > 0) & (lam < 3), lam, 1.0)
    # (scanner + lam (p - scanner) - c1) . d, without (N, 2) temporaries
    return float((scanner - c1) @ d) + lam * (pts @ d - float(scanner @ d))


def walk_panel(
    panel: PanelFit,
    c1: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    limit: float,
    m: MethodConfig,
    per_deg2: float | None = None,
) -> None:
    """Walk from c1 along the panel line until the panel ends; sets end, stop and evidence.

    The paper's test: cells of length l, density rho = N / l, the walk ends at the first cell
    whose density is followed by ``lookahead`` cells all lower by more than ``density_drop``.
    Past it: a hole in the fine occupancy that no occluder explains also ends the panel (a cab
    close behind the compartment), and so does a sustained change of the panel's top height.
    """
    line = panel.line
    res = line.residuals(panel.band_ab)
    on = np.flatnonzero(np.abs(res) <= m.ransac_tolerance)
    ab_on = np.take(panel.band_ab, on, axis=0)
    t_all = central_along(line, c1, ab_on, scanner)
    z_on = np.take(panel.band_z, on)
    if t_all.size and median_below_zero(t_all):
        line = LineModel(line.point, -line.direction)
        panel.line = line
        t_all = -t_all
        res = -res
    t_orth_all = line.along(ab_on, origin=c1)
    keep = (t_all >= 0) & (t_all <= limit)
    t, zz = t_all[keep], z_on[keep]
    in_range = (t_orth_all >= 0) & (t_orth_all <= limit)
    t_orth = t_orth_all[in_range]
    z_orth = z_on[in_range]
    res_on = np.take(res, on)
    tight = (np.abs(res_on) <= m.end_tolerance)[keep]
    if t.size == 0:
        panel.stop = "empty"
        return
    cell = m.cell
    n_cells = max(1, int(np.ceil(limit / cell)))
    k = np.minimum((t / cell).astype(np.int64), n_cells - 1)
    counts = np.bincount(k, minlength=n_cells).astype(np.float64)
    # the density of the walk counts a wider band, so a bulged panel does not end it early
    wide_t = line.along(rows(panel.band_ab, np.abs(res) <= m.walk_band), origin=c1)
    wide_t = wide_t[(wide_t >= 0) & (wide_t <= limit)]
    walk_counts = np.bincount(
        np.minimum((wide_t / cell).astype(np.int64), n_cells - 1), minlength=n_cells
    ).astype(np.float64)
    rho = walk_counts / cell
    top = cell_quantile(k, zz, n_cells, 0.9)  # a high quantile: dust and bows are sparse
    look = max(1, m.lookahead)
    first = np.nonzero(counts > 0)[0]
    height = float(np.median(top[first[: max(3, look)]])) if first.size else float("nan")
    band = upper_band(zz, height, m)
    rays: PanelRays | None = None

    def rays_here() -> PanelRays:
        nonlocal rays
        if rays is None:
            rays = panel_rays(line, c1, ab, z, band, scanner, limit, m, per_deg2)
        return rays

    # the paper's density walk; past it, a drop the panel comes back from and no rays passed
    # through is a dark span of the panel (few returns), not its end
    end_cell = n_cells - 1
    stop = "roi"
    drop = 1.0 - m.density_drop
    lit: np.ndarray | None = None
    dark: list[tuple[float, float]] = []
    # the corner cell also holds the crossing panel's returns (its face lies across the band):
    # its density is no panel's own, so the walk reads a drop from the next cell on
    drops = _density_drops(rho, look, drop)
    i = 1 if n_cells > 1 + look else 0
    while True:
        later = drops[drops >= i]
        if later.size == 0:
            break
        i = int(later[0])
        if lit is None:
            lit = lit_cells(rays_here(), t, zz, band, n_cells, cell, drop, m.gap_points)
        back = comes_back(rho[i + 1 :], top[i + 1 :], drop * rho[i], height, lit[i + 1 :], m)
        lo = (i + 1) * cell
        if back.size:
            j = i + 1 + int(back[0])
            if rays_here().dark(lo, j * cell, m):
                dark.append((round(lo, 2), round(j * cell, 2)))
                i = j
                continue
        # the panel stands on, dark, up to the first place the rays pass where its upper
        # part still returns points in every cell before it: it ends there, not at the drop
        hi = j * cell if back.size else limit
        opened = rays_here().open_at(lo, hi, m)
        end_cell = i
        seen_to = lo + cell * int((opened - lo) / cell) if opened is not None else lo
        if seen_to > lo and upper_seen(t, zz, band, lo, seen_to, cell):
            dark.append((round(lo, 2), round(opened, 2)))
            end_cell = max(i, int(opened / cell) - 1)
        stop = "density"
        break
    # past the paper: the panel's top height must stay the compartment's
    # the panel's end is read on its upper part only: wheels stand out past a compartment's end
    # right under the panel, and the chassis and steps below it
    z_cut = -np.inf
    if np.isfinite(height):
        walked = (end_cell + 1) * cell
        mid = (t > 0.35 * walked) & (t < 0.65 * walked)
        low = float(np.percentile(zz[mid] if np.count_nonzero(mid) >= 50 else zz, 5))
        z_cut = low + m.end_fraction * max(height - low, 0.0)
    upper = zz >= z_cut
    upper_orth = z_orth >= z_cut
    for i in _height_steps(top, counts, height, look, m.height_step, end_cell + 1):
        run = top[i : i + look]
        # the top dropped: an end lets the rays on over what stands lower, a dark span of
        # the panel stops them and still returns a few points up to its top
        lo, hi = i * cell, (i + look) * cell
        if np.all(run < height) and dark_top(rays_here(), t, zz, band, lo, hi, m):
            dark.append((round(i * cell, 2), round((i + look) * cell, 2)))
            continue
        end_cell, stop = max(i - 1, 0), "height"
        break
    # past the paper: a fine density walk up to the end cell; the first stretch where the
    # density falls below hole_fraction of the panel's own, longer than a gap and not a shadow
    span = (min(end_cell + 2, n_cells)) * cell
    nf = max(1, int(np.ceil(span / FINE)))
    # the orthogonal foot of each point: an inset surface behind a gap (a cab's back wall)
    # stays where it is, where the projection along the rays would carry it into the gap
    tf = t_orth[t_orth < span]
    fine = np.bincount((tf / FINE).astype(np.int64), minlength=nf)[:nf].astype(float)
    fine = np.convolve(fine, np.ones(3) / 3.0, mode="same")
    win = max(1, round(cell / FINE))
    csum = np.concatenate([[0.0], np.cumsum(fine)])
    idx = np.arange(nf)
    lo_i = np.maximum(idx - win, 0)
    ref = (csum[idx] - csum[lo_i]) / np.maximum(idx - lo_i, 1)
    ref[:win] = max(float(fine[:win].mean()), 1e-9)
    occ = (fine >= m.hole_fraction * ref) & (fine > 0)
    dense = counts[: end_cell + 1] > 0
    density = float(np.median(rho[: end_cell + 1][dense])) if dense.any() else 0.0
    min_hole = max(m.min_gap, m.gap_points / max(density, 1e-6))
    end = None
    bridged = 0
    seen: list[tuple[float, float, float, float]] = []
    for h0, h1 in _holes(occ, FINE):
        i0, i1 = round(h0 / FINE), round(h1 / FINE)
        local = ref[min(i0, nf - 1)] / FINE  # points per metre before it
        trailing = h1 >= span - 1e-9
        if h1 - h0 < max(min_hole, m.gap_points / max(local, 1e-6)) and not trailing:
            continue
        # weighed against the rays sent there, not the returns before it (a dark stretch)
        passed, expected = rays_here().passed(i0, i1) if not trailing else (0.0, 0.0)
        seen.append((round(h0, 2), round(h1, 2), passed, round(float(expected), 1)))
        if not trailing and passed < m.gap_through * expected:
            bridged += 1  # no rays crossed the panel there: a shadow or a scan-line stripe
            continue
        end, stop = h0, ("gap" if not trailing else stop)
        gap_end = h1 if not trailing else h0 + 0.3
        break
    # a height stop without a hole is only known to the cell; a hole to the fine bin
    # the top height changes within two cells: a hole bridged there (the cab behind it stops
    # the rays) is where the panel ends, not the cab's last points; a hole bridged metres
    # before (a shadow, a stripe) is not
    near = [h for h in seen if h[0] >= (end_cell - 1) * cell] if stop == "height" else []
    slack = cell if end is None and stop == "height" and not near else FINE
    if end is None and near:
        end, gap_end = near[0][0], near[0][1]
    if end is None:
        last = np.flatnonzero(occ)
        end = (last[-1] + 1) * FINE if last.size else span
        gap_end = end + 0.3
    hole_start = end
    # a panel end that faces the scanner shows its end face (the panel's thickness): only
    # points right on the face count there
    facing = float((scanner[:2] - c1) @ line.direction) > end
    if facing:
        # and only those on the scanner's side of the face: the end face lies behind it
        toward = np.sign(float(line.residuals(scanner[None, :2])[0])) or 1.0
        front = (res_on * toward >= 0)[keep]
        end = edge_position(t[tight & front & upper], end, gap_end)
        face = face_position(panel, line, c1, res * toward, z_cut, end, m)
        panel.info["end_count"] = end
        if face is not None:
            end = face
    else:
        end = far_end_position(t_orth[upper_orth], t_orth, end, gap_end, slack, m)
    panel.end = end
    panel.stop = stop
    panel.bridged = bridged
    panel.height = height
    ec = min(int(end / cell), n_cells - 1)
    before = rho[ec - 1] if ec > 0 else rho[ec]
    after = rho[ec + 1 : ec + 1 + look]
    panel.density_step = float(after.mean() / before) if after.size and before > 0 else 0.0
    panel.coverage = coverage(t[t < end], end, m)
    panel.info.update(
        {
            "rho": rho,
            "top": top,
            "min_hole": min_hole,
            "holes": seen,
            "hole_start": hole_start,
            "facing": facing,
            "z_cut": z_cut,
            "dark_spans": dark,
        }
    )


def _density_drops(rho: np.ndarray, look: int, drop: float) -> np.ndarray:
    """The cells of the paper's test, in order: a cell with points whose next ``look`` cells
    (those there are) all hold ``drop`` of its density or less; never the last cell."""
    n = rho.size
    after = np.concatenate([rho[1:], np.full(look, -np.inf)])  # -inf: no cell, no objection
    ahead = np.lib.stride_tricks.sliding_window_view(after, look)[:n]
    low = np.all(ahead <= drop * rho[:, None], axis=1)
    low &= rho > 0
    low[n - 1 :] = False
    return np.flatnonzero(low)


def _height_steps(
    top: np.ndarray, counts: np.ndarray, height: float, look: int, step: float, n: int
) -> list[int]:
    """The cells before ``n``, in order, whose next ``look`` cells all hold points (an empty
    cell shows no height at all) and all stand more than ``step`` off the panel's height."""
    if top.size < look or n <= 0:  # no cell has look cells from it on
        return []
    win = np.lib.stride_tricks.sliding_window_view
    seen = np.all(win(counts, look)[:n] > 0, axis=1)
    off = np.all(np.abs(win(top, look)[:n] - height) > step, axis=1)
    return [int(i) for i in np.flatnonzero(seen & off)]


def coverage(t: np.ndarray, end: float, m: MethodConfig) -> float:
    """The occupied fraction of [0, end] in bins sized to the panel's own point spacing: only
    a hole longer than the spacing explains (a stretch hidden from the scanner) is empty."""
    if end <= 0 or t.size == 0:
        return 0.0
    spacing = m.coverage_points * end / t.size
    width = float(np.clip(spacing, FINE, max(m.coverage_max_bin, FINE)))
    n = max(1, int(np.ceil(end / width)))
    occupied = np.bincount(np.minimum((t / width).astype(np.int64), n - 1), minlength=n) > 0
    return float(occupied.mean())


def far_end_position(
    t_up: np.ndarray,
    t_all: np.ndarray,
    hole: float,
    gap_end: float,
    slack: float,
    m: MethodConfig,
) -> float:
    """A panel end turned away from the scanner, from its upper part's points (orthogonal feet).

    Grazing rays carry range noise along the panel; the count-preserving estimate undoes it
    from the last upper point back, with a long reference (scan-line stripes make the density
    uneven over centimetres), and never lies past that last point (the last upper point
    within ``slack`` of where the panel's occupancy ended).
    """
    before = t_up[t_up <= hole + slack]
    if before.size < m.face_min_points:
        return edge_position(t_all, hole, gap_end)
    last = float(before.max())
    h1 = min(last + 0.3, max(gap_end, last + 2 * FINE))
    est = edge_position(t_up, last, h1, reach=m.end_reach, ref_len=m.end_reference)
    return min(est, last)


def face_position(
    panel: PanelFit,
    line: LineModel,
    c1: np.ndarray,
    depth: np.ndarray,
    z_min: float,
    guess: float,
    m: MethodConfig,
) -> float | None:
    """Where a panel end that faces the scanner lies, from its end face (and the front panel's
    face beside it): the points just behind the outer face around the end, orthogonally
    projected, sit on the end's plane; range noise spreads them evenly, so the median is
    unbiased, where the outer face's last points are carried past the end by the face's own
    points."""
    along = line.along(panel.band_ab, origin=c1)
    behind = (depth <= -m.face_min_depth) & (depth >= -m.line_band) & (panel.band_z >= z_min)
    centre = guess
    for w in (2 * m.face_window, m.face_window):
        sel = behind & (np.abs(along - centre) <= w)
        if np.count_nonzero(sel) < m.face_min_points:
            return None
        centre = float(np.median(along[sel]))
    return centre


def cell_quantile(k: np.ndarray, values: np.ndarray, n: int, q: float) -> np.ndarray:
    """Per cell index 0..n-1 the q-quantile of ``values`` (-inf for an empty cell).

    The points grouped by cell with one stable integer sort (a radix sort for small cell
    counts), then one partition per cell: twice as fast as a full sort by cell and value."""
    out = np.full(n, -np.inf)
    if values.size == 0:
        return out
    order = np.argsort(k.astype(np.int16) if n < 32_768 else k, kind="stable")
    grouped = np.take(values, order)
    counts = np.bincount(k, minlength=n)[:n]
    ends = np.cumsum(counts)
    for c in np.flatnonzero(counts):  # a loop over cells, not points
        seg = grouped[ends[c] - counts[c] : ends[c]]
        i = min(int(q * counts[c]), counts[c] - 1)
        out[c] = np.partition(seg, i)[i]
    return out


def edge_position(
    t: np.ndarray, h0: float, h1: float, reach: float = 0.15, ref_len: float = 0.3
) -> float:
    """Where a panel ends, from the count of its points past a point well inside it.

    Noise blurs the end symmetrically but keeps the count: with density rho just before, the
    points found from ``h0 - reach`` up to the middle of the hole [h0, h1] put the end at
    a + N / rho. Unbiased whatever the noise, unlike the farthest point.
    """
    a = h0 - reach
    b = max(h0 + FINE, (h0 + h1) / 2.0)
    n_ref = np.count_nonzero((t >= a - ref_len) & (t < a))
    if n_ref < 10 or a - ref_len < 0:
        inside = t[t <= h0 + 1e-9]
        return float(inside.max()) if inside.size else h0
    rho = n_ref / ref_len
    n_edge = np.count_nonzero((t >= a) & (t < b))
    return float(np.clip(a + n_edge / rho, a, b))


def _holes(occ: np.ndarray, step: float) -> list[tuple[float, float]]:
    """Runs of empty bins between occupied ones, as (start, end) in metres."""
    if occ.size == 0 or not occ.any():
        return []
    padded = np.concatenate([[1], occ.astype(np.int8), [1]])
    diff = np.diff(padded)
    starts = np.nonzero(diff == -1)[0]
    ends = np.nonzero(diff == 1)[0]
    first_occ = np.argmax(occ)
    return [(s * step, e * step) for s, e in zip(starts, ends, strict=True) if s > first_occ]

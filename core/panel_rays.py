"""What the rays say of a stretch of panel: whether it stands there or is open.

A dark or wet panel returns few of the rays it stops; an open stretch (an end, a gap) lets them
go on to what lies behind. Neither changes how many rays the scanner sent there: its sampling
per square degree times the stretch's solid angle. So a stretch is open where the rays that
went on behind it are a share of the rays sent, never of the returns the panel gave nearby
(within a dark span those are few, and two stray rays read as an opening).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.density import returns_per_square_degree
from core.lines import LineModel
from core.method_config import MethodConfig

FINE = 0.02  # m, bin along a panel
WINDOW = 0.1  # m of panel over which rays through are weighed
SQ_DEG_PER_SR = (180.0 / np.pi) ** 2


@dataclass(frozen=True)
class PanelRays:
    """Per FINE bin along a panel's upper part: the rays that crossed it and returned behind it
    (``through``) and the rays the scanner sent across it (``sent``)."""

    through: np.ndarray
    sent: np.ndarray

    def windows(self, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
        """Rays through and rays sent per WINDOW sliding over [lo, hi)."""
        i0, i1 = int(lo / FINE), int(np.ceil(hi / FINE))
        win = max(1, round(WINDOW / FINE))
        seg_t, seg_s = self.through[i0:i1], self.sent[i0:i1]
        if seg_t.size < win:
            return np.zeros(0), np.zeros(0)
        k = np.ones(win)
        return np.convolve(seg_t, k, "valid"), np.convolve(seg_s, k, "valid")

    def open_at(self, lo: float, hi: float, m: MethodConfig) -> float | None:
        """Where in [lo, hi) the first WINDOW starts that let through ``gap_through`` of the
        rays sent across it, or None."""
        w_t, w_s = self.windows(lo, hi)
        opened = np.flatnonzero(w_t >= m.gap_through * w_s)
        return None if opened.size == 0 else int(lo / FINE) * FINE + float(opened[0]) * FINE

    def dark(self, lo: float, hi: float, m: MethodConfig) -> bool:
        """Whether [lo, hi) stopped the rays all along: no WINDOW of it is open."""
        w_t, _ = self.windows(lo, hi)
        return w_t.size > 0 and self.open_at(lo, hi, m) is None

    def passed(self, i0: int, i1: int) -> tuple[float, float]:
        """Rays through and rays sent over the fine bins i0..i1."""
        return float(self.through[i0:i1].sum()), float(self.sent[i0:i1].sum())


def panel_rays(
    line: LineModel,
    c1: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    band: tuple[float, float],
    scanner: np.ndarray,
    span: float,
    m: MethodConfig,
    per_deg2: float | None = None,
) -> PanelRays:
    """The rays through and the rays sent per FINE bin over [0, span) of the panel's upper part
    (``band``), at the scene's returns per square degree ``per_deg2`` (scene_sampling's, read
    here when not given)."""
    nf = max(1, int(np.ceil(span / FINE)))
    through = through_rays(line, c1, ab, z, band, scanner, span, nf, m)
    if per_deg2 is None:
        per_deg2 = scene_sampling(ab, z, scanner)
    sent = rays_sent(line, c1, band, scanner, nf) * per_deg2 * SQ_DEG_PER_SR
    return PanelRays(through=through, sent=sent)


def scene_sampling(ab: np.ndarray, z: np.ndarray, scanner: np.ndarray) -> float:
    """Returns per square degree of the whole scene (``ab``, ``z``) around the scanner: the
    same for every walk of one locate, so it is read once there."""
    step = max(1, ab.shape[0] // 50_000)
    scene = np.column_stack([ab[::step], z[::step]])
    return step * returns_per_square_degree(scene, scanner, max_points=scene.shape[0] + 1)


def rays_sent(
    line: LineModel, c1: np.ndarray, band: tuple[float, float], scanner: np.ndarray, nf: int
) -> np.ndarray:
    """The solid angle (sr) each FINE bin of the panel's plane between the band's heights
    subtends at the scanner: a vertical strip at horizontal distance h, its heights u above or
    below the scanner, spans FINE * dp * [u / (h^2 sqrt(h^2 + u^2))] over u."""
    zlo, zhi = band
    if not zhi > zlo:
        return np.zeros(nf)
    ts = float((scanner[:2] - c1) @ line.direction)
    dp = abs(float(line.residuals(scanner[None, :2])[0]))
    tm = (np.arange(nf) + 0.5) * FINE
    h2 = dp**2 + (tm - ts) ** 2

    def prim(u: float) -> np.ndarray:
        return u / (h2 * np.sqrt(h2 + u * u))

    return FINE * dp * (prim(zhi - float(scanner[2])) - prim(zlo - float(scanner[2])))


def through_rays(
    line: LineModel,
    c1: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    band: tuple[float, float],
    scanner: np.ndarray,
    span: float,
    nf: int,
    m: MethodConfig,
    max_points: int = 400_000,
) -> np.ndarray:
    """Per fine bin along the panel, how many rays crossed the panel's plane there, within its
    upper part (``band``), and hit something behind it: a real gap lets rays through, a shadow
    or a scan-line stripe does not. Rays over the panel's top or under its lower edge (between
    the wheels, to the chassis) say nothing of the panel."""
    step = max(1, ab.shape[0] // max_points)  # a regular subsample, counts scaled back
    ab, z = ab[::step], z[::step]
    res = line.residuals(ab)
    side = np.sign(float(line.residuals(scanner[None, :2])[0])) or 1.0
    res *= side
    behind = (res < -2 * m.end_tolerance) & (res > -4.0)
    zlo, zhi = band
    if not np.any(behind) or not zhi > zlo:
        return np.zeros(nf)
    idx = np.flatnonzero(behind)
    pts = np.take(ab, idx, axis=0)
    s2 = scanner[:2]
    n, d = line.normal, line.direction
    num = float((line.point - s2) @ n)
    den = pts @ n - float(s2 @ n)
    ok = np.abs(den) > 1e-6
    lam = np.divide(num, den, out=np.zeros_like(den), where=ok)
    # the rays that crossed the plane first (a fraction of the points behind it), then the rest
    crossed = np.flatnonzero(ok & (lam > 0) & (lam < 1))
    lam = lam[crossed]
    t = float((s2 - c1) @ d) + lam * ((pts @ d)[crossed] - float(s2 @ d))
    zc = scanner[2] + lam * (np.take(z, idx[crossed]) - scanner[2])
    keep = (zc >= zlo) & (zc <= zhi) & (t >= 0) & (t < span)
    hist = np.bincount((t[keep] / FINE).astype(np.int64), minlength=nf)[:nf]
    return hist.astype(float) * step


def upper_band(zz: np.ndarray, height: float, m: MethodConfig) -> tuple[float, float]:
    """The heights where rays through the panel are counted: its upper part, from
    ``end_fraction`` of its height up to its top (the walk's top quantile, under the rim), so
    neither a cab taller than the panel nor the wheels under it lend their rays."""
    if zz.size < 10:
        return (0.0, 0.0)
    if not np.isfinite(height):
        lo, hi = np.percentile(zz, [10, 90])
        return float(lo), float(hi)
    low = float(np.percentile(zz, 5))
    return low + m.end_fraction * max(height - low, 0.0), height


def upper_seen(
    t: np.ndarray, zz: np.ndarray, band: tuple[float, float], lo: float, hi: float, cell: float
) -> bool:
    """Whether the panel's upper part returns points on its line in every cell of [lo, hi): a
    dark panel still returns a few, open space past an end returns none."""
    n = round((hi - lo) / cell)
    if n <= 0:
        return False
    upper = (zz >= band[0]) & (zz <= band[1] + 0.05) & (t >= lo) & (t < lo + n * cell)
    k = ((t[upper] - lo) / cell).astype(np.int64)
    return bool(np.all(np.bincount(k, minlength=n)[:n] > 0))


def dark_top(
    rays: PanelRays,
    t: np.ndarray,
    zz: np.ndarray,
    band: tuple[float, float],
    lo: float,
    hi: float,
    m: MethodConfig,
) -> bool:
    """A stretch where the panel's top seems to drop is a dark span of the panel when no rays
    passed through its upper part there and that upper part still returns points: an end
    leaves it open (rays through, or nothing at all on the plane)."""
    return upper_seen(t, zz, band, lo, hi, m.cell) and rays.dark(lo, hi, m)


def lit_cells(
    rays: PanelRays,
    t: np.ndarray,
    zz: np.ndarray,
    band: tuple[float, float],
    n: int,
    cell: float,
    share: float,
    min_points: float,
) -> np.ndarray:
    """Per cell of the walk, whether the panel's upper part returned ``share`` of the rays the
    scanner sent across it there: a lit panel returns nearly all, a dark one a few, open space
    none; and at least ``min_points`` returns (a panel seen edge-on is sent few rays, and a
    few returns of dust past its end are no panel)."""
    upper = (zz >= band[0]) & (zz <= band[1] + 0.05) & (t >= 0) & (t < n * cell)
    got = np.bincount((t[upper] / cell).astype(np.int64), minlength=n)[:n].astype(float)
    per = max(1, round(cell / FINE))
    sent = np.zeros(n * per)
    k = min(sent.size, rays.sent.size)
    sent[:k] = rays.sent[:k]
    return got >= np.maximum(share * sent.reshape(n, per).sum(axis=1), min_points)


def comes_back(
    rho: np.ndarray, top: np.ndarray, level: float, height: float, lit: np.ndarray, m: MethodConfig
) -> np.ndarray:
    """The cells past a density drop where the panel comes back: its density over ``level``
    again, or (the panel farther from the scanner returns fewer points per metre) rising
    1 / (1 - density_drop) times over the lowest since the drop with the panel's own top height,
    lit again (``lit``: its upper part returning a share of the rays sent there) after a cell
    that was not: the same panel after a dark span, where a cab in line stands taller, and
    not a few returns of dust over an empty stretch (a rise over nothing)."""
    low = np.minimum.accumulate(np.concatenate([[np.inf], rho[:-1]]))
    panel = np.abs(top - height) <= m.height_step
    after_dark = np.concatenate([[False], np.logical_or.accumulate(~lit)[:-1]])
    risen = rho * (1.0 - m.density_drop) > low
    return np.flatnonzero((rho > level) | (risen & panel & lit & after_dark))

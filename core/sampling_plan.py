"""The sampling plan in three dimensions: the pattern's points inside the shrunk outline, each on
grain the scan saw, clear of what stands above the grain, with the surface height and the depth
limit above the floor under it; or the reason no safe plan exists."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from core.obstacles import footprints, person_sized
from core.reasons import Reason, register
from core.sampling import shrink_parallelogram
from core.sampling_config import SamplingConfig
from core.sampling_load import (
    NEIGHBOUR_SHIFTS,
    load_extent,
    loaded_cells,
    neighbour_candidates,
    zone_fractions,
)
from core.sampling_patterns import pattern_layout
from core.sampling_surface import (
    CELL,
    ISLAND_AREA,
    CompartmentFrame,
    InsideGrid,
    clearance_at,
    inside_grid,
    obstacle_min_points,
    on_island,
    panel_edges,
    seen_around,
    surface_at,
    used_points,
)

MIN_SURFACE_POINTS = 3  # grain points under the probe for its surface to count as seen
MAX_OFF_CENTRE = 0.025  # m: their centroid this near the place, so they lie around it, not to
# one side (on a 30 deg face the mean of one side's points is 1.4 cm off the height there)
FLOOR_CUT_ABOVE_EDGE = 0.05  # m: points lower than the panel's lower edge + this are not inside
MIN_DEPTH = 0.05  # m of grain between the surface and the depth limit worth a probe
MAX_ABOVE_RIM = 0.3  # m: a "surface" higher above the panel top is a bar or a bow seen alone
# (its grain in a panel's shadow), not grain: the point moves

TOO_SMALL = register(
    "too_small",  # the id locate gave it before the plan moved here
    "The compartment ({length:.2f} x {width:.2f} m) is too small for a sampling margin of "
    "{margin} m.",
)
PERSON = register(
    "sampling.person",
    "Someone may be on the load: a person-sized shape stands {height:.1f} m above the grain "
    "inside the compartment; nothing is sampled until it is clear.",
)
NO_FLOOR = register(
    "sampling.no_floor",
    "The floor's height is not known: the scanned side panel's lower edge was not seen; set "
    "[sampling] floor_height in the site file.",
)
BLOCKED = register(
    "sampling.blocked",
    "Sampling point {point} ({pattern}) cannot be placed {clearance:.2f} m clear of what stands "
    "above the grain anywhere in its cell; the plan is refused.",
)
NO_SURFACE = register(
    "sampling.no_surface",
    "The grain surface under sampling point {point} ({pattern}) was not seen anywhere in its "
    "cell; the plan is refused.",
)
UNSEEN = register(
    "sampling.unseen_around",
    "The grain around sampling point {point} ({pattern}) was not seen {clearance:.2f} m all "
    "round anywhere in its cell (a shadow may hide something standing there); the plan is "
    "refused.",
)
ISLAND = register(
    "sampling.island",
    "The grain at sampling point {point} ({pattern}) was seen only on patches smaller than "
    "{area:.1f} square metres with unseen ground all round them anywhere in its cell: such a "
    "patch may be the top of something lying on the load; the plan is refused.",
)
EMPTY = register(
    "sampling.empty",
    "The compartment looks empty: no grain deeper than {depth:.2f} m above the floor's "
    "clearance was seen; nothing to sample.",
)
SHALLOW = register(
    "sampling.shallow",
    "There is no grain deeper than {depth:.2f} m above the floor's clearance under sampling point "
    "{point} ({pattern}) anywhere in its cell; the plan is refused.",
)

MOVED_SURFACE = "surface not seen"
MOVED_OBSTACLE = "too close to an obstacle"
MOVED_SHALLOW = "grain too shallow"
MOVED_UNSEEN = "its surroundings not seen"
MOVED_ISLAND = "on a small patch seen with unseen ground all round"
MOVED_BESIDE = "no grain to take in its cell: moved beside it"


@dataclass(frozen=True)
class SamplingPlan3D:
    """Points (K, 2) site frame with their heights (site frame, ground at 0)."""

    points: np.ndarray
    safe_zone: np.ndarray  # (4, 2)
    seed: int | None
    surface_z: np.ndarray  # (K,)
    depth_limit_z: np.ndarray  # (K,)
    cells: np.ndarray  # (K,) int
    moved: list[str | None]
    obstacles: list[np.ndarray]  # (4, 2) site-frame polygons
    info: dict[str, Any] = field(default_factory=dict)

    def entries(self) -> list[dict[str, Any]]:
        """The result's ``sampling`` list."""
        return [
            {
                "site": [round(float(x), 6), round(float(y), 6)],
                "surface_z": round(float(s), 4),
                "depth_limit_z": round(float(d), 4),
                "cell": int(c),
                "moved": m,
            }
            for (x, y), s, d, c, m in zip(
                self.points, self.surface_z, self.depth_limit_z, self.cells, self.moved, strict=True
            )
        ]


def plan_sampling(
    xyz_site: np.ndarray,
    corners_site: np.ndarray,
    cfg: SamplingConfig,
    *,
    rng: np.random.Generator | None = None,
    returns_per_deg2: float | None = None,
    scanner: np.ndarray | None = None,
) -> SamplingPlan3D | Reason:
    """The plan for a compartment with corners c1..c4 (4, 2) site frame, from the ROI's scan
    points (N, 3) site frame; a Reason when no safe plan exists. ``returns_per_deg2``: the
    scan's sampling (None: a full scan's), which the obstacle test scales with; ``scanner`` its
    site-frame position (None: unknown, every small seen patch ringed by unseen ground is left
    unsampled)."""
    c1, c2, c3 = (np.asarray(c, dtype=np.float64)[:2] for c in corners_site[:3])
    frame = CompartmentFrame.from_corners(c1, c2, c3)
    inner = shrink_parallelogram(c1, c2, c3, cfg.margin)
    if inner is None:
        return Reason(
            TOO_SMALL, {"length": frame.length, "width": frame.width, "margin": cfg.margin}
        )
    origin, eu, ev = inner
    used_seed: int | None = cfg.seed
    if rng is None:
        if used_seed is None:
            used_seed = int(np.random.SeedSequence().entropy % (2**63))
        rng = np.random.default_rng(used_seed)
    else:
        used_seed = None
    zone_w, zone_l = float(np.linalg.norm(eu)), float(np.linalg.norm(ev))
    count = cfg.count_for(frame.length)
    pts = used_points(np.asarray(xyz_site))
    info: dict[str, Any] = {"pattern": cfg.pattern, "count": int(count), "points_used": len(pts)}
    pts_lw = frame.to_lw(pts[:, :2])
    floor, source, rim = _floor(pts[:, 2], pts_lw, frame, cfg)
    if floor is None:
        return Reason(NO_FLOOR, {})
    # what the scan shows under the floor came in below the panels' lower edge
    cut = floor - cfg.floor_above_edge + FLOOR_CUT_ABOVE_EDGE
    grid = inside_grid(pts, pts_lw, frame, z_min=cut,
                       min_points=obstacle_min_points(returns_per_deg2))  # fmt: skip
    if grid is not None:
        height = person_sized(grid)
        if height is not None:
            return Reason(PERSON, {"height": height})
    depth = floor + cfg.floor_clearance
    info.update(floor_z=round(floor, 4), floor_source=source, depth_limit_z=round(depth, 4))
    info["panel_top"] = None if rim is None else round(rim, 4)
    keep_out = cfg.probe_radius + cfg.obstacle_clearance
    info["keep_out"] = round(keep_out, 4)
    room = None
    if grid is not None:
        at = None if scanner is None else np.asarray(scanner, dtype=np.float64)
        if at is not None and np.isfinite(at[:3]).all():
            island = on_island(grid, frame.to_lw(at[None, :2])[0])
        else:  # unknown: every small ringed patch is left unsampled
            island = on_island(grid, None)
        room = (seen_around(grid, keep_out), ~island)
    extent = None
    if grid is not None:
        extent = load_extent(loaded_cells(grid, depth, MIN_DEPTH, rim, MAX_ABOVE_RIM))
    if extent is None:
        return Reason(EMPTY, {"depth": MIN_DEPTH})
    zone_l0, zone_l1 = (float(frame.to_lw(p[None])[0, 0]) for p in (origin, origin + ev))
    f0, f1 = (0.0, 1.0) if cfg.pattern == "custom" else zone_fractions(extent, zone_l0, zone_l1)
    info["load_extent"] = [round(extent[0], 3), round(extent[1], 3)]
    info["pattern_extent"] = [round(zone_l0 + f * (zone_l1 - zone_l0), 3) for f in (f0, f1)]
    origin_p, ev_p = origin + f0 * ev, (f1 - f0) * ev
    layout = pattern_layout(cfg, (f1 - f0) * zone_l, zone_w, count, rng)

    def _to_xy(frac: np.ndarray) -> np.ndarray:
        return origin_p + frac[..., 1:2] * eu + frac[..., 0:1] * ev_p

    cand_xy = _to_xy(layout.candidates)
    surface, seen, clear, deep, around, apart = _assess(
        grid, frame, cand_xy, cfg, rim, depth, keep_out, room
    )
    good = seen & clear & deep & around & apart
    chosen = np.argmax(good, axis=1)
    k_idx = np.arange(count)
    points = cand_xy[k_idx, chosen]
    surface_k = surface[k_idx, chosen]
    beside = np.zeros(count, dtype=bool)
    placed = np.zeros(count, dtype=bool)
    failing = np.flatnonzero(~good[k_idx, chosen])
    if failing.size and cfg.pattern != "custom":
        # a cell with no grain it can take: the nearest cell-sized stretch beside it, within
        # the shrunk outline
        lo, hi = -f0 / (f1 - f0), (1.0 - f0) / (f1 - f0)
        near = neighbour_candidates(layout.candidates[failing], layout.cells[failing], lo, hi)
        n_xy = _to_xy(near)
        n_surf, n_seen, n_clear, n_deep, n_around, n_apart = _assess(
            grid, frame, n_xy, cfg, rim, depth, keep_out, room
        )
        n_good = (n_seen & n_clear & n_deep & n_around & n_apart).reshape(failing.size, -1)
        pick = np.argmax(n_good, axis=1)
        found = n_good[np.arange(failing.size), pick]
        flat_xy, flat_surf = n_xy.reshape(failing.size, -1, 2), n_surf.reshape(failing.size, -1)
        took = failing[found]
        points[took] = flat_xy[found, pick[found]]
        surface_k[took] = flat_surf[found, pick[found]]
        beside[took] = True
        failing = failing[~found]
        # then the seen grain's own cells in that stretch, nearest first (a sparse scan's few
        # seen cells beside a shadow are missed by the random places)
        w0, w1 = (float(frame.to_lw(p[None])[0, 1]) for p in (origin, origin + eu))
        for k in failing.tolist():
            c0, c1 = (zone_l0 + (f0 + (f1 - f0) * layout.cells[k, i]) * (zone_l1 - zone_l0)
                      for i in (0, 1))  # fmt: skip
            reach = max(NEIGHBOUR_SHIFTS) * (c1 - c0)
            place = _beside_cell(grid, frame, (c0, c1), reach, (zone_l0, zone_l1), (w0, w1))
            if place is None:
                continue
            p_surf, p_seen, p_clear, p_deep, p_around, p_apart = _assess(
                grid, frame, place, cfg, rim, depth, keep_out, room
            )
            ok = np.flatnonzero(p_seen & p_clear & p_deep & p_around & p_apart)
            if ok.size:
                points[k], surface_k[k], placed[k] = place[ok[0]], p_surf[ok[0]], True
                l_new = float(frame.to_lw(place[ok[0]][None])[0, 0])
                beside[k] = not c0 <= l_new <= c1  # else it moved within its own cell
        failing = failing[~placed[failing]]
    for k in failing:
        figures = {"point": int(k) + 1, "pattern": cfg.pattern}
        if not clear[k].any():
            return Reason(BLOCKED, {**figures, "clearance": keep_out})
        if not (seen[k] & clear[k]).any():
            return Reason(NO_SURFACE, figures)
        if not (seen[k] & clear[k] & around[k]).any():
            return Reason(UNSEEN, {**figures, "clearance": keep_out})
        if not (seen[k] & clear[k] & around[k] & apart[k]).any():
            return Reason(ISLAND, {**figures, "area": ISLAND_AREA})
        return Reason(SHALLOW, {**figures, "depth": MIN_DEPTH})
    moved: list[str | None] = []
    for k, c in enumerate(chosen.tolist()):
        if beside[k]:
            moved.append(MOVED_BESIDE)
        elif c == 0 and not placed[k]:
            moved.append(None)
        elif not clear[k, 0]:
            moved.append(MOVED_OBSTACLE)
        elif not seen[k, 0]:
            moved.append(MOVED_SURFACE)
        elif not around[k, 0]:
            moved.append(MOVED_UNSEEN)
        elif not apart[k, 0]:
            moved.append(MOVED_ISLAND)
        else:
            moved.append(MOVED_SHALLOW)
    obstacles = footprints(grid) if grid is not None else []
    info.update(moved=sum(m is not None for m in moved), obstacles=len(obstacles))
    zone = np.array([origin, origin + eu, origin + eu + ev, origin + ev])
    return SamplingPlan3D(
        points=points,
        safe_zone=zone,
        seed=used_seed,
        surface_z=surface_k,
        depth_limit_z=np.full(count, depth),
        cells=k_idx.copy(),
        moved=moved,
        obstacles=obstacles,
        info=info,
    )


def _assess(
    grid: InsideGrid | None,
    frame: CompartmentFrame,
    xy: np.ndarray,
    cfg: SamplingConfig,
    rim: float | None,
    depth: float,
    keep_out: float,
    room: tuple[np.ndarray, np.ndarray] | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per place (..., 2) site frame: the surface height, whether it was seen, whether it is
    clear of obstacles, whether the grain is deep enough there, whether its surroundings were
    seen and whether it is off the small seen patches (``room``: seen_around's map and
    on_island's negated)."""
    shape = xy.shape[:-1]
    if grid is None or room is None:
        none = np.zeros(shape, dtype=bool)
        return np.full(shape, np.nan), none, np.ones(shape, dtype=bool), none, none, none
    lw = frame.to_lw(xy.reshape(-1, 2)).reshape(xy.shape)
    surface, n, off_centre = surface_at(grid, lw, cfg.probe_radius)
    seen = (n >= MIN_SURFACE_POINTS) & (off_centre <= MAX_OFF_CENTRE)
    if rim is not None:
        seen &= surface <= rim + MAX_ABOVE_RIM
    i, j = grid.cell_of(lw)
    # cell centres stand for both places: the obstacle and the probe may each sit up to half
    # a cell's diagonal from them
    clear = clearance_at(grid, i, j) - CELL * np.sqrt(2.0) > keep_out
    deep = seen & (surface - depth >= MIN_DEPTH)
    around, apart = room[0][i, j], room[1][i, j]
    return surface, seen, clear, deep, around, apart


def _beside_cell(
    grid: InsideGrid | None,
    frame: CompartmentFrame,
    cell: tuple[float, float],
    reach: float,
    zone_l: tuple[float, float],
    zone_w: tuple[float, float],
) -> np.ndarray | None:
    """Site-frame centres (P, 2) of the grid cells with grain seen, within ``reach`` m along
    the length of the cell's stretch ``cell`` (l0, l1 m) and inside the zone, nearest first."""
    if grid is None:
        return None
    lw = grid.centres().reshape(-1, 2)
    seen = (grid.surf_n > 0).reshape(-1)
    gap = np.maximum(np.maximum(cell[0] - lw[:, 0], lw[:, 0] - cell[1]), 0.0)
    inside = (
        seen
        & (gap <= reach)
        & (lw[:, 0] >= zone_l[0]) & (lw[:, 0] <= zone_l[1])
        & (lw[:, 1] >= zone_w[0]) & (lw[:, 1] <= zone_w[1])
    )  # fmt: skip
    idx = np.flatnonzero(inside)
    if idx.size == 0:
        return None
    idx = idx[np.argsort(gap[idx], kind="stable")]
    return frame.to_xy(lw[idx])


def _floor(
    z: np.ndarray, lw: np.ndarray, frame: CompartmentFrame, cfg: SamplingConfig
) -> tuple[float | None, str, float | None]:
    """The floor's top, where it came from, and the panel's top (None when not seen)."""
    edges = panel_edges(z, lw, frame)
    rim = None if edges is None else edges[1]
    if cfg.floor_height is not None:
        return float(cfg.floor_height), "site", rim
    if edges is None:
        return None, "none", None
    return edges[0] + cfg.floor_above_edge, "panel edge", rim


def result_fields(plan: SamplingPlan3D, transform: np.ndarray | None) -> dict[str, Any]:
    """The LocateResult fields the plan adds: the ``sampling`` entries, the heights in the arm
    frame when the site has an arm transform, and the obstacles' footprints."""
    out: dict[str, Any] = {"sampling": plan.entries(), "obstacles": plan.obstacles}
    if transform is not None:
        t = np.asarray(transform, dtype=np.float64)
        for key, z in (
            ("sampling_surface_arm", plan.surface_z),
            ("sampling_depth_limit_arm", plan.depth_limit_z),
        ):
            p = np.column_stack([plan.points, z])
            out[key] = p @ t[:3, :3].T + t[:3, 3]
    return out

"""Vectorised ray casting against the ground plane and sets of boxes, nearest hit wins, so what a
LiDAR beam returns is what it would see first on site (far faces hidden behind near ones).

All geometry is in the ground frame: z along the ground normal, the ground at z = 0. An object's
boxes are axis-aligned in the object's own frame, so a chunk of rays is turned into that frame
once and tested against the object's bounds, then its groups' bounds, then only those boxes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hardware.sim.solids import Solid, solid_entry

MISS = -1
GROUND = 0  # surface id of the ground; box k of the scene is surface k + 1
_TINY = 1e-30
FREE = 4  # normal_axis code: the hit's normal is in free_normal (a solid's slanted face)


@dataclass(frozen=True, eq=False)
class Box:
    """One axis-aligned box in its object's frame: a panel, a wheel, the grain..."""

    label: str
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    reflectivity: float
    group: str
    returns: float = 1.0  # chance a return that would be detected is kept (dark, wet surfaces)


@dataclass(frozen=True, eq=False)
class SceneObject:
    """A rigid set of boxes (a truck, a person) placed on the ground by a yaw and an origin, with
    optional convex solids (grain heaps) cast after the boxes. Surface k of the object is box k,
    then solid k - len(boxes)."""

    name: str
    rotation: np.ndarray  # (3, 3) object frame -> ground frame
    origin: np.ndarray  # (3,) object origin in the ground frame
    boxes: tuple[Box, ...]
    solids: tuple[Solid, ...] = ()
    lo: np.ndarray = field(init=False, repr=False)  # (K, 3) box minima, object frame
    hi: np.ndarray = field(init=False, repr=False)  # (K, 3) box maxima
    reflectivity: np.ndarray = field(init=False, repr=False)  # (K + J,) boxes, then solids
    returns: np.ndarray = field(init=False, repr=False)  # (K + J,)
    groups: tuple[tuple[int, ...], ...] = field(init=False, repr=False)  # box indices per group

    def __post_init__(self) -> None:
        lo = np.array([b.lo for b in self.boxes], dtype=np.float64).reshape(-1, 3)
        object.__setattr__(self, "lo", lo)
        hi = np.array([b.hi for b in self.boxes], dtype=np.float64).reshape(-1, 3)
        object.__setattr__(self, "hi", hi)
        parts = (*self.boxes, *self.solids)
        refl = np.array([b.reflectivity for b in parts], dtype=np.float64)
        object.__setattr__(self, "reflectivity", refl)
        object.__setattr__(self, "returns", np.array([b.returns for b in parts], dtype=np.float64))
        groups: dict[str, list[int]] = {}
        for k, box in enumerate(self.boxes):
            groups.setdefault(box.group, []).append(k)
        object.__setattr__(self, "groups", tuple(tuple(g) for g in groups.values()))

    @property
    def n_surfaces(self) -> int:
        return len(self.boxes) + len(self.solids)

    def to_ground(self, points: np.ndarray) -> np.ndarray:
        """Object-frame points (N, 3) into the ground frame."""
        return np.asarray(points, dtype=np.float64) @ self.rotation.T + self.origin

    def to_object(self, points: np.ndarray) -> np.ndarray:
        """Ground-frame points (N, 3) into the object frame."""
        return (np.asarray(points, dtype=np.float64) - self.origin) @ self.rotation


@dataclass(frozen=True)
class Hits:
    """Per ray: distance along the unit direction (inf on a miss), surface id, unit normal facing
    the ray (ground frame), |cos| of the incidence angle, the surface's diffuse reflectivity and
    the chance its return is kept (below 1 on dark or wet surfaces)."""

    t: np.ndarray
    surface: np.ndarray
    normal: np.ndarray
    cos_incidence: np.ndarray
    reflectivity: np.ndarray
    returns: np.ndarray


Vec = tuple[np.ndarray, np.ndarray, np.ndarray]


def _slab(o: Vec, inv: Vec, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, ...]:
    """Entry distance, exit distance and entry axis of rays (components o, 1/d) on one box."""
    near = []
    far = None
    for k in range(3):
        a = (lo[k] - o[k]) * inv[k]
        b = (hi[k] - o[k]) * inv[k]
        near.append(np.minimum(a, b))
        f = np.maximum(a, b)
        far = f if far is None else np.minimum(far, f)
    t01 = np.maximum(near[0], near[1])
    t_in = np.maximum(t01, near[2])
    axis = np.where(near[0] >= near[1], 0, 1)
    axis = np.where(t01 >= near[2], axis, 2)
    return t_in, far, axis


def _bounds_mask(o: Vec, inv: Vec, lo: np.ndarray, hi: np.ndarray, limit: np.ndarray) -> np.ndarray:
    """Rays that enter the box (lo, hi) before ``limit``; the cheap test that prunes the rest."""
    t_in = None
    far = None
    for k in range(3):
        a = (lo[k] - o[k]) * inv[k]
        b = (hi[k] - o[k]) * inv[k]
        n, f = np.minimum(a, b), np.maximum(a, b)
        t_in = n if t_in is None else np.maximum(t_in, n)
        far = f if far is None else np.minimum(far, f)
    return (far >= t_in) & (far > 0.0) & (t_in < limit)


def _inverse(d: Vec) -> Vec:
    return tuple(1.0 / np.where(c == 0.0, _TINY, c) for c in d)  # type: ignore[return-value]


def _ground_bounds(obj: SceneObject) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds of the object in the ground frame."""
    lo = np.vstack([obj.lo, *(s.lo for s in obj.solids)]).min(axis=0)
    hi = np.vstack([obj.hi, *(s.hi for s in obj.solids)]).max(axis=0)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])  # fmt: skip
    g = obj.to_ground(corners)
    return g.min(axis=0), g.max(axis=0)


def _cast_object(
    obj: SceneObject,
    first_surface: int,
    o_g: Vec,
    inv_g: Vec,
    d_all: np.ndarray,
    o_all: np.ndarray,
    best_t: np.ndarray,
    surface: np.ndarray,
    normal_axis: np.ndarray,
    free_normal: np.ndarray | None,
) -> None:
    """Update best_t / surface / normal_axis (object-frame signed axis 1..3, or FREE with the
    object-frame normal in free_normal) in place."""
    glo, ghi = _ground_bounds(obj)
    cand = np.flatnonzero(_bounds_mask(o_g, inv_g, glo, ghi, best_t))
    if cand.size == 0:
        return
    ol = (o_all[cand] - obj.origin) @ obj.rotation
    dl = d_all[cand] @ obj.rotation
    o: Vec = (ol[:, 0].copy(), ol[:, 1].copy(), ol[:, 2].copy())
    inv = _inverse((dl[:, 0], dl[:, 1], dl[:, 2]))
    lo_all, hi_all = obj.lo, obj.hi
    for group in obj.groups:
        members = list(group)
        glo, ghi = lo_all[members].min(axis=0), hi_all[members].max(axis=0)
        sub = np.flatnonzero(_bounds_mask(o, inv, glo, ghi, best_t[cand]))
        if sub.size == 0:
            continue
        rays = cand[sub]
        os_: Vec = (o[0][sub], o[1][sub], o[2][sub])
        invs: Vec = (inv[0][sub], inv[1][sub], inv[2][sub])
        for k in members:
            t_in, t_out, axis = _slab(os_, invs, lo_all[k], hi_all[k])
            hit = (t_out >= t_in) & (t_in > 0.0) & (t_in < best_t[rays])
            if not hit.any():
                continue
            r = rays[hit]
            best_t[r] = t_in[hit]
            surface[r] = first_surface + k
            ax = axis[hit]
            inv_ax = np.choose(ax, (invs[0][hit], invs[1][hit], invs[2][hit]))
            normal_axis[r] = np.where(inv_ax > 0, -(ax + 1), ax + 1)  # normal faces the ray
    if obj.solids and free_normal is not None:
        d: Vec = (dl[:, 0], dl[:, 1], dl[:, 2])
        _cast_solids(obj, first_surface, cand, o, inv, d, best_t, surface, normal_axis, free_normal)


def _cast_solids(
    obj: SceneObject,
    first_surface: int,
    cand: np.ndarray,
    o: Vec,
    inv: Vec,
    d: Vec,
    best_t: np.ndarray,
    surface: np.ndarray,
    normal_axis: np.ndarray,
    free_normal: np.ndarray,
) -> None:
    """The object's solids, each on the rays that enter its clip box before the nearest hit."""
    first = first_surface + len(obj.boxes)
    for j, solid in enumerate(obj.solids):
        lo, hi = np.asarray(solid.lo), np.asarray(solid.hi)
        sub = np.flatnonzero(_bounds_mask(o, inv, lo, hi, best_t[cand]))
        if sub.size == 0:
            continue
        pick: tuple[Vec, ...] = tuple((c[0][sub], c[1][sub], c[2][sub]) for c in (o, inv, d))
        t, n = solid_entry(solid, *pick)
        rays = cand[sub]
        hit = t < best_t[rays]
        if not hit.any():
            continue
        r = rays[hit]
        best_t[r] = t[hit]
        surface[r] = first + j
        normal_axis[r] = FREE
        free_normal[r] = n[hit]


def cast_rays(
    objects: tuple[SceneObject, ...],
    origins: np.ndarray,
    dirs: np.ndarray,
    *,
    reflectivity_ground: float = 0.2,
    max_t: float = np.inf,
) -> Hits:
    """Nearest hit of each ray (origins, unit dirs: (N, 3) ground frame) on ground and boxes."""
    n = origins.shape[0]
    o_g: Vec = (origins[:, 0].copy(), origins[:, 1].copy(), origins[:, 2].copy())
    d_g: Vec = (dirs[:, 0].copy(), dirs[:, 1].copy(), dirs[:, 2].copy())
    inv_g = _inverse(d_g)
    t_ground = np.where(d_g[2] < 0.0, -o_g[2] * inv_g[2], np.inf)
    best_t = np.where(t_ground <= max_t, t_ground, np.inf)
    surface = np.where(np.isfinite(best_t), GROUND, MISS).astype(np.int32)
    normal_axis = np.where(surface == GROUND, 3, 0).astype(np.int8)
    free_normal = np.zeros((n, 3)) if any(obj.solids for obj in objects) else None
    first = 1
    spans: list[tuple[int, SceneObject]] = []
    for obj in objects:
        _cast_object(
            obj, first, o_g, inv_g, dirs, origins, best_t, surface, normal_axis, free_normal
        )
        spans.append((first, obj))
        first += obj.n_surfaces
    normal = np.zeros((n, 3), dtype=np.float64)
    refl = np.zeros(n, dtype=np.float64)
    keep = np.ones(n, dtype=np.float64)
    ground = surface == GROUND
    normal[ground, 2] = 1.0
    refl[ground] = reflectivity_ground
    for start, obj in spans:
        on = np.flatnonzero((surface >= start) & (surface < start + obj.n_surfaces))
        if on.size == 0:
            continue
        ax = normal_axis[on].astype(np.int64)
        local = np.zeros((ax.size, 3))
        boxed = np.abs(ax) < FREE
        local[np.flatnonzero(boxed), np.abs(ax[boxed]) - 1] = np.sign(ax[boxed])
        if free_normal is not None and not boxed.all():
            local[~boxed] = free_normal[on[~boxed]]
        normal[on] = local @ obj.rotation.T
        refl[on] = obj.reflectivity[surface[on] - start]
        keep[on] = obj.returns[surface[on] - start]
    cos_inc = np.abs(d_g[0] * normal[:, 0] + d_g[1] * normal[:, 1] + d_g[2] * normal[:, 2])
    return Hits(
        t=best_t,
        surface=surface,
        normal=normal,
        cos_incidence=cos_inc,
        reflectivity=refl,
        returns=keep,
    )

"""Loads as they come to a depot: grain poured from one to three spouts into cones or ridges at
its angle of repose over a base layer, part loads, empty compartments, loads heaped above the rim,
and dark or wet panels that return few points; drawn from a seed so every truck differs.

All geometry is in the truck frame (``hardware.sim.truck_model``): x to the driver's right, y
forward from the rear panel's outer face, z up from the ground.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from core.errors import InputError
from hardware.sim.raycast import Box
from hardware.sim.solids import Solid
from hardware.sim.trucks import TruckSpec

LOAD_KINDS: tuple[str, ...] = ("flat", "heaps", "part", "empty", "above-rim")
# how often each kind comes to the depot
LOAD_WEIGHTS: dict[str, float] = {
    "heaps": 0.5,
    "part": 0.15,
    "above-rim": 0.1,
    "empty": 0.1,
    "flat": 0.15,
}
DARK_CHANCE = 0.25  # trucks with dark or wet spans of panel
REPOSE_DEG = (22.0, 30.0)
GRAIN, DARK = 0.35, 0.05  # reflectivities
GROUP = "compartment"


@dataclass(frozen=True)
class Heap:
    """Grain under one spout: a cone (y0 == y1) or a ridge along the length from y0 to y1."""

    x: float
    y0: float
    y1: float
    apex: float  # apex height above the ground (may be cut flat at the load's cap)
    repose_deg: float

    @property
    def slope(self) -> float:
        return math.tan(math.radians(self.repose_deg))


@dataclass(frozen=True)
class DarkSpan:
    """A stretch of panel (dark paint, wet, a dark tarp over it) that returns few points."""

    panel: str  # "side-left", "side-right" or "rear"
    y0: float
    y1: float
    returns: float  # chance a return is kept


@dataclass(frozen=True)
class Load:
    """What is in the compartment and how its panels look to the LiDAR."""

    kind: str
    base: float  # top of the base layer above the ground (the floor when there is none)
    extent: tuple[float, float]  # y span of the base layer (inside the walls)
    cap: float  # heaps are cut flat here (the apex when a heap is not cut)
    heaps: tuple[Heap, ...] = ()
    dark: tuple[DarkSpan, ...] = ()

    def to_json_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "base": self.base,
            "extent": list(self.extent),
            "cap": self.cap,
            "heaps": [h.__dict__.copy() for h in self.heaps],
            "dark": [d.__dict__.copy() for d in self.dark],
        }


def check_load(kind: str | None) -> None:
    if kind is not None and kind not in LOAD_KINDS:
        raise InputError(f"unknown load {kind!r} (choose from: {', '.join(LOAD_KINDS)})")


def _interior(spec: TruckSpec) -> tuple[float, float, float, float]:
    w2, t = spec.width / 2.0, spec.panel_thickness
    return -w2 + t, w2 - t, t, spec.length - t


def _spouts(rng: np.random.Generator, y0: float, y1: float, n: int) -> list[float]:
    """n spout positions spread along [y0, y1], each jittered within its share."""
    share = (y1 - y0) / n
    return [y0 + share * (i + 0.5 + float(rng.uniform(-0.2, 0.2))) for i in range(n)]


def _heap(
    rng: np.random.Generator, spec: TruckSpec, y: float, share: float, apex: float, x_room: float
) -> Heap:
    """A cone or a ridge (the truck crept under the spout) centred at y."""
    repose = float(rng.uniform(*REPOSE_DEG))
    half = 0.0
    if rng.uniform() < 0.4:
        half = float(rng.uniform(0.15, 0.35)) * share
    x = float(rng.uniform(-1.0, 1.0)) * x_room
    return Heap(x=x, y0=y - half, y1=y + half, apex=apex, repose_deg=repose)


def draw_load(
    spec: TruckSpec, rng: np.random.Generator, kind: str | None = None, dark: bool | None = None
) -> Load:
    """A load of the given kind (drawn by LOAD_WEIGHTS when None), dark spans by DARK_CHANCE."""
    check_load(kind)
    kinds = list(LOAD_WEIGHTS)
    weights = np.array([LOAD_WEIGHTS[k] for k in kinds])
    drawn = str(rng.choice(kinds, p=weights / weights.sum()))
    kind = kind or drawn
    dark_drawn = bool(rng.uniform() < DARK_CHANCE)
    dark = dark_drawn if dark is None else dark
    x0, x1, y0, y1 = _interior(spec)
    hf, top, ph = spec.floor_height, spec.panel_top, spec.panel_height
    base = hf + float(rng.uniform(0.3, 0.7)) * ph
    cap = top - float(rng.uniform(0.05, 0.2))
    n = int(rng.integers(1, 4))
    heaps: list[Heap] = []
    extent = (y0, y1)
    if kind == "flat":
        base, cap = top - spec.fill_depth, top - spec.fill_depth
    elif kind == "empty":
        base, cap = hf, hf
    elif kind in ("heaps", "part"):
        if kind == "part":
            frac = float(rng.uniform(0.3, 0.7))
            span = frac * (y1 - y0)
            where = float(rng.choice([0.0, 0.5, 1.0]))  # against the rear, mid, the front
            start = y0 + where * (y1 - y0 - span)
            extent = (start, start + span)
            n = min(n, 2)
        share = (extent[1] - extent[0]) / n
        for y in _spouts(rng, extent[0], extent[1], n):
            apex = base + float(rng.uniform(0.5, 1.0)) * (cap - base) + float(rng.uniform(0, 0.3))
            heaps.append(_heap(rng, spec, y, share, apex, 0.15 * (x1 - x0)))
    else:  # above the rim: the heaps rise over the panel top, never over the walls
        base = hf + float(rng.uniform(0.5, 0.7)) * ph
        for y in _spouts(rng, y0, y1, n):
            repose = float(rng.uniform(*REPOSE_DEG))
            k = math.tan(math.radians(repose))
            rise = float(rng.uniform(0.1, min(0.35, 0.8 * k * (x1 - x0) / 2.0)))
            x_room = max(0.0, (x1 - x0) / 2.0 - rise / k - 0.02)
            room_y = min(y - y0, y1 - y) - 0.02
            rise = min(rise, max(0.02, k * room_y))
            x = float(rng.uniform(-1.0, 1.0)) * min(x_room, 0.15 * (x1 - x0))
            heaps.append(Heap(x=x, y0=y, y1=y, apex=top + rise, repose_deg=repose))
        cap = max(h.apex for h in heaps)
    spans = _dark_spans(rng, spec) if dark else ()
    return Load(kind=kind, base=base, extent=extent, cap=cap, heaps=tuple(heaps), dark=spans)


def _dark_spans(rng: np.random.Generator, spec: TruckSpec) -> tuple[DarkSpan, ...]:
    """One to three dark stretches of side panel (15-40 % of the length), sometimes the rear."""
    out = []
    for _ in range(int(rng.integers(1, 4))):
        panel = str(rng.choice(["side-left", "side-right"]))
        span = float(rng.uniform(0.15, 0.4)) * spec.length
        y0 = float(rng.uniform(0.0, spec.length - span))
        out.append(DarkSpan(panel, y0, y0 + span, float(rng.uniform(0.02, 0.2))))
    if rng.uniform() < 0.3:
        out.append(DarkSpan("rear", 0.0, spec.length, float(rng.uniform(0.05, 0.3))))
    return tuple(out)


def grain_parts(spec: TruckSpec, load: Load) -> tuple[list[Box], list[Solid]]:
    """The grain as boxes (a flat layer) and convex solids (heaps, a part load's sloped ends)."""
    x0, x1, y0, y1 = _interior(spec)
    hf = spec.floor_height
    if load.kind == "flat":
        heap = min(0.12, 0.5 * spec.fill_depth)
        t = spec.panel_thickness
        return [
            Box("grain", (x0, y0, hf), (x1, y1, load.base), GRAIN, GROUP),
            Box("grain-heap", (x0 + 0.35, t + 0.6, load.base),
                (x1 - 0.35, spec.length - t - 0.6, load.base + heap), GRAIN, GROUP),
        ], []  # fmt: skip
    boxes: list[Box] = []
    solids: list[Solid] = []
    if load.base > hf and load.extent == (y0, y1):
        boxes.append(Box("grain", (x0, y0, hf), (x1, y1, load.base), GRAIN, GROUP))
    elif load.base > hf:
        solids.append(_part_base(spec, load))
    for i, h in enumerate(load.heaps):
        solids += _heap_solids(f"grain-heap-{i}", h, (x0, x1, y0, y1), hf, load.cap)
    return boxes, solids


def _part_base(spec: TruckSpec, load: Load) -> Solid:
    """A part load's base layer: flat on top, its free ends sloping down at the angle of repose."""
    x0, x1, y0, y1 = _interior(spec)
    hf, (ya, yb) = spec.floor_height, load.extent
    k = load.heaps[0].slope if load.heaps else math.tan(math.radians(26.0))
    run = (load.base - hf) / k
    planes = []
    lo_y, hi_y = y0, y1
    if ya > y0 + 1e-9:  # free rear end: z - hf <= k (y - (ya - run))
        planes.append((0.0, -k, 1.0, hf - k * (ya - run)))
        lo_y = max(y0, ya - run)
    if yb < y1 - 1e-9:  # free front end: z - hf <= k ((yb + run) - y)
        planes.append((0.0, k, 1.0, hf + k * (yb + run)))
        hi_y = min(y1, yb + run)
    return Solid("grain", (x0, lo_y, hf), (x1, hi_y, load.base), GRAIN, GROUP, np.array(planes))


def _heap_solids(
    label: str, h: Heap, interior: tuple[float, float, float, float], hf: float, cap: float
) -> list[Solid]:
    """A heap clipped by the walls and cut flat at cap: a cone, or a ridge as a prism with a
    half-cone at each end (the union is the ridge exactly)."""
    x0, x1, y0, y1 = interior
    k, top = h.slope, min(cap, h.apex)
    reach = (h.apex - hf) / k
    lo_x, hi_x = max(x0, h.x - reach), min(x1, h.x + reach)
    cones = [h.y0] if h.y1 - h.y0 < 1e-9 else [h.y0, h.y1]
    out = []
    for j, yc in enumerate(cones):
        lo = (lo_x, max(y0, yc - reach), hf)
        hi = (hi_x, min(y1, yc + reach), top)
        out.append(Solid(f"{label}-{j}" if len(cones) > 1 else label, lo, hi, GRAIN, GROUP,
                         apex=(h.x, yc, h.apex), slope=k))  # fmt: skip
    if len(cones) > 1:
        planes = np.array([(k, 0.0, 1.0, h.apex + k * h.x), (-k, 0.0, 1.0, h.apex - k * h.x)])
        lo = (lo_x, max(y0, h.y0), hf)
        hi = (hi_x, min(y1, h.y1), top)
        out.append(Solid(f"{label}-ridge", lo, hi, GRAIN, GROUP, planes))
    return out


def grain_height(spec: TruckSpec, load: Load, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The grain surface's height over truck-frame (x, y) (the floor where there is none)."""
    boxes, solids = grain_parts(spec, load)
    z = np.full(np.broadcast(x, y).shape, spec.floor_height)
    for b in boxes:
        inside = (x >= b.lo[0]) & (x <= b.hi[0]) & (y >= b.lo[1]) & (y <= b.hi[1])
        z = np.where(inside, np.maximum(z, b.hi[2]), z)
    for s in solids:
        z = np.maximum(z, s.height_at(x, y))
    return z

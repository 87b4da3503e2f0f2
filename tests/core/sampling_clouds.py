"""Synthetic compartments for the sampling tests: a grain surface, the scanned side panel's
outer face, what stands on the load and what the scanner sees under the floor, site frame."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from core.sampling_config import SamplingConfig
from core.sampling_surface import OBSTACLE_MIN_POINTS, CompartmentFrame, InsideGrid, inside_grid

C1 = np.array([1.0, 2.0])
LENGTH, WIDTH = 6.0, 2.4
FLOOR, EDGE, TOP = 1.3, 1.12, 2.6  # floor top, side panel's lower edge, panel top
DENSITY = 20_000  # points per square metre of grain
REPOSE = np.tan(np.radians(25.0))  # grain's free faces slope at its angle of repose
THICKNESS = 0.05  # m: the panels' thickness (the outline is their outer faces)


@dataclass
class Compartment:
    """Length along +y from c1, width along +x; the scanned side is x = c1.x."""

    grain: float = 2.2
    heap: float = 0.0  # a ridge of grain along the middle, its crest this much higher
    part: tuple[float, float] | None = None  # l0, l1: grain only there, its ends at REPOSE
    cones: list[tuple[float, float, float]] = field(default_factory=list)  # l, w, crest above
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(1))
    parts: list[np.ndarray] = field(default_factory=list)

    @property
    def corners(self) -> np.ndarray:
        c1 = C1
        c2 = C1 + np.array([WIDTH, 0.0])
        c3 = C1 + np.array([0.0, LENGTH])
        return np.array([c1, c2, c3, c2 + c3 - c1])

    def surface(self, xy: np.ndarray) -> np.ndarray:
        w, a = xy[:, 0] - C1[0], xy[:, 1] - C1[1]
        z = self.grain + self.heap * np.clip(1.0 - np.abs(w - WIDTH / 2) / (WIDTH / 2), 0, 1)
        for cl, cw, crest in self.cones:
            z = np.maximum(z, self.grain + crest - REPOSE * np.hypot(a - cl, w - cw))
        if self.part is not None:
            out = np.maximum(np.maximum(self.part[0] - a, a - self.part[1]), 0.0)
            z = np.maximum(z - REPOSE * out, FLOOR)
        return z

    def add_grain(self, hole: tuple[float, float, float, float] | None = None) -> Compartment:
        n = int(DENSITY * LENGTH * WIDTH)
        xy = C1 + self.rng.uniform([0.05, 0.05], [WIDTH - 0.05, LENGTH - 0.05], (n, 2))
        if hole is not None:  # l0, l1, w0, w1: a patch the scanner does not see
            a, w = xy[:, 1] - C1[1], xy[:, 0] - C1[0]
            xy = xy[~((a >= hole[0]) & (a <= hole[1]) & (w >= hole[2]) & (w <= hole[3]))]
        z = self.surface(xy) + self.rng.normal(0.0, 0.01, len(xy))
        self.parts.append(np.column_stack([xy, z]))
        return self

    def add_side_face(self, edge: float = EDGE) -> Compartment:
        n = 30_000
        y = C1[1] + self.rng.uniform(0, LENGTH, n)
        z = self.rng.uniform(edge, TOP, n)
        x = C1[0] + self.rng.normal(0.0, 0.01, n) - 0.01
        self.parts.append(np.column_stack([x, y, z]))
        return self

    def add_walls(self, n: int = 40_000, inset: float = THICKNESS) -> Compartment:
        """The inner faces the scanner sees: the far side panel's and both end panels', from
        the grain (the floor where there is none) up to the panel top, ``inset`` in from the
        outline (a thick panel and the outline's error put them inside the grid)."""
        rng = self.rng
        faces = []
        a = rng.uniform(0.0, LENGTH, n)
        faces.append(np.column_stack([np.full(n, WIDTH - inset), a]))
        for at in (inset, LENGTH - inset):
            faces.append(np.column_stack([rng.uniform(0.0, WIDTH, n // 4), np.full(n // 4, at)]))
        wl = np.concatenate(faces)
        xy = C1 + wl
        z = rng.uniform(FLOOR, TOP, len(xy))
        keep = z >= self.surface(xy)
        self.parts.append(np.column_stack([xy[keep], z[keep]]))
        return self

    def add_dust(self, n: int = 600, up_to: float = 1.0) -> Compartment:
        """Airborne dust: ``n`` isolated returns spread evenly through the air over the load, up
        to ``up_to`` above the rim."""
        p = self.rng.uniform(
            [0.1, 0.1, FLOOR], [WIDTH - 0.1, LENGTH - 0.1, TOP + up_to], (4 * n, 3)
        )
        xy = C1 + p[:, :2]
        air = np.flatnonzero(p[:, 2] >= self.surface(xy) + 0.15)[:n]
        self.parts.append(np.column_stack([xy[air], p[air, 2]]))
        return self

    def add_under_floor(self) -> Compartment:
        n = 20_000
        xy = C1 + self.rng.uniform([0.2, 0.2], [WIDTH - 0.2, LENGTH - 0.2], (n, 2))
        self.parts.append(np.column_stack([xy, self.rng.uniform(0.3, EDGE - 0.05, n)]))
        return self

    def add_box(self, lo: tuple[float, float, float], hi: tuple[float, float, float],
                n: int = 3000) -> Compartment:  # fmt: skip
        """A solid seen over its top and sides; lo/hi in (w, l, z) from c1."""
        p = self.rng.uniform(lo, hi, (n, 3))
        self.parts.append(np.column_stack([C1[0] + p[:, 0], C1[1] + p[:, 1], p[:, 2]]))
        return self

    def add_bow(self, at: float) -> Compartment:
        """A tarp bow across the width 0.4 m above the rim, 4 cm thick."""
        return self.add_box((0.05, at - 0.02, TOP + 0.36), (WIDTH - 0.05, at + 0.02, TOP + 0.4))

    def add_person(self, w: float, at: float) -> Compartment:
        """A person standing on the grain (the floor where there is none): a body 0.45 x 0.3 m,
        1.7 m tall."""
        z = float(self.surface(C1[None] + np.array([[w, at]]))[0])
        return self.add_box((w - 0.22, at - 0.15, z), (w + 0.22, at + 0.15, z + 1.7), n=6000)

    def cloud(self) -> np.ndarray:
        return np.concatenate(self.parts).astype(np.float32)


def plan_cfg(**kw) -> SamplingConfig:
    """The [sampling] these compartments are planned with: stratified, seed 4, the floor at
    FLOOR over the side panel's lower edge EDGE; ``kw`` overrides."""
    kw.setdefault("pattern", "stratified")
    kw.setdefault("seed", 4)
    kw.setdefault("floor_above_edge", FLOOR - EDGE)
    return SamplingConfig(**kw)


def inside_of(
    cloud: np.ndarray, corners: np.ndarray, min_points: int = OBSTACLE_MIN_POINTS
) -> InsideGrid:
    """The plan's inside grid of a compartment's cloud, the floor cut just above EDGE."""
    frame = CompartmentFrame.from_corners(*corners[:3])
    grid = inside_grid(
        cloud, frame.to_lw(cloud[:, :2]), frame, z_min=EDGE + 0.05, min_points=min_points
    )
    assert grid is not None
    return grid

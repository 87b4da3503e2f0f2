"""What stands between the sampling arm and the grain in a simulated truck: a ladder hooked over
the rim, a rolled tarp lying on the load, a ridge bar without bows, a person on the load; and the
scene's solids as oriented boxes, so the simulated arm can check a probe path against them.

Boxes are in the truck frame (see truck_model); what lies or stands on the load rests on the
drawn load's highest point under it (the floor of an empty compartment).
"""

from __future__ import annotations

from collections.abc import Collection
from typing import Any

import numpy as np

from hardware.sim.loads import Load, grain_height
from hardware.sim.raycast import Box
from hardware.sim.trucks import TruckSpec

OBSTACLE_CASES: tuple[str, ...] = ("ladder", "tarp-roll", "ridge-bar", "person-on-load")
STEEL, TARP, PERSON = 0.15, 0.3, 0.3
GRAIN_WORDS = ("grain", "heap", "load")  # box labels that are the load, not a solid


def resting_height(
    spec: TruckSpec, load: Load, lo: tuple[float, float], hi: tuple[float, float]
) -> float:
    """The height something lying on the load over the footprint lo..hi (x, y) rests at: the
    load's highest point under it (5 cm steps)."""
    xs = np.linspace(lo[0], hi[0], max(2, int(np.ceil((hi[0] - lo[0]) / 0.05)) + 1))
    ys = np.linspace(lo[1], hi[1], max(2, int(np.ceil((hi[1] - lo[1]) / 0.05)) + 1))
    x, y = np.meshgrid(xs, ys)
    return float(grain_height(spec, load, x, y).max())


def obstacle_boxes(
    spec: TruckSpec, hard: Collection[str], rng: np.random.Generator, load: Load
) -> list[Box]:
    """The boxes of the chosen obstacle cases; draws from ``rng`` only for cases asked for."""
    boxes: list[Box] = []
    if "ladder" in hard:
        boxes += ladder_boxes(spec, rng, load)
    if "tarp-roll" in hard:
        boxes += tarp_roll_boxes(spec, rng, load)
    if "ridge-bar" in hard:
        boxes += ridge_bar_boxes(spec)
    if "person-on-load" in hard:
        boxes += person_on_load_boxes(spec, rng, load)
    return boxes


def ladder_boxes(spec: TruckSpec, rng: np.random.Generator, load: Load) -> list[Box]:
    """A ladder hooked over one side panel's rim: rails down the inside to near the grain, a
    hook over the rim, rungs every 0.3 m."""
    w2, t, top = spec.width / 2.0, spec.panel_thickness, spec.panel_top
    s = float(rng.choice([-1.0, 1.0]))
    y0 = float(rng.uniform(1.0, max(1.1, spec.length - 1.5)))
    face = s * (w2 - t)  # the panel's inner face
    x_in = (face - s * 0.12, face - s * 0.04)  # 4-12 cm in from it
    xl, xh = min(x_in), max(x_in)
    low = max(resting_height(spec, load, (xl, y0), (xh, y0 + 0.45)) + 0.05, top - 0.6)
    high = top + 0.4
    g = "obstacle"
    boxes = [
        Box("ladder-rail-a", (xl, y0, low), (xh, y0 + 0.05, high), STEEL, g),
        Box("ladder-rail-b", (xl, y0 + 0.4, low), (xh, y0 + 0.45, high), STEEL, g),
        Box("ladder-hook", (min(xl, s * w2), y0, high - 0.05), (max(xh, s * w2), y0 + 0.45, high),
            STEEL, g),
    ]  # fmt: skip
    for k, z in enumerate(np.arange(low + 0.15, high - 0.05, 0.3)):
        boxes.append(Box(f"ladder-rung-{k}", (xl, y0, z), (xh, y0 + 0.45, z + 0.03), STEEL, g))
    return boxes


def tarp_roll_boxes(spec: TruckSpec, rng: np.random.Generator, load: Load) -> list[Box]:
    """A rolled tarp, 0.3 m thick, lying on the grain across the width or along the length."""
    w2, t = spec.width / 2.0, spec.panel_thickness
    d = 0.3
    if rng.random() < 0.5:  # across, somewhere along the length
        y = float(rng.uniform(0.8, spec.length - 0.8 - d))
        (x0, y0), (x1, y1) = (-w2 + t + 0.2, y), (w2 - t - 0.2, y + d)
    else:
        x = float(rng.uniform(-w2 + t + 0.3, w2 - t - 0.3 - d))
        run = float(rng.uniform(1.5, 2.5))
        y = float(rng.uniform(0.5, max(0.6, spec.length - 0.5 - run)))
        (x0, y0), (x1, y1) = (x, y), (x + d, y + run)
    z0 = resting_height(spec, load, (x0, y0), (x1, y1))
    return [Box("tarp-roll", (x0, y0, z0), (x1, y1, z0 + d), TARP, "obstacle")]


def ridge_bar_boxes(spec: TruckSpec) -> list[Box]:
    """A ridge bar along the middle 0.4 m above the rim, on a post at each end."""
    top, length = spec.panel_top, spec.length
    g = "obstacle"
    return [
        Box("ridge-bar", (-0.02, 0.3, top + 0.36), (0.02, length - 0.3, top + 0.4), STEEL, g),
        Box("ridge-post-rear", (-0.02, 0.3, top - 0.25), (0.02, 0.34, top + 0.36), STEEL, g),
        Box("ridge-post-front", (-0.02, length - 0.34, top - 0.25), (0.02, length - 0.3,
            top + 0.36), STEEL, g),
    ]  # fmt: skip


def person_on_load_boxes(spec: TruckSpec, rng: np.random.Generator, load: Load) -> list[Box]:
    """A person standing on the grain (legs, torso, head), facing along or across the truck."""
    w2, t = spec.width / 2.0, spec.panel_thickness
    x = float(rng.uniform(-w2 + t + 0.4, w2 - t - 0.4))
    y = float(rng.uniform(0.8, spec.length - 0.8))
    across = rng.random() < 0.5
    fx, fy = (0.12, 0.2) if across else (0.2, 0.12)
    z = resting_height(spec, load, (x - fx, y - fy), (x + fx, y + fy))
    parts = (("legs", 0.2, 0.12, 0.0, 0.85), ("torso", 0.23, 0.14, 0.85, 1.5),
             ("head", 0.1, 0.11, 1.52, 1.75))  # fmt: skip
    boxes = []
    for name, a, b, z0, z1 in parts:
        hx, hy = (b, a) if across else (a, b)
        boxes.append(
            Box(f"load-person-{name}", (x - hx, y - hy, z + z0), (x + hx, y + hy, z + z1),
                PERSON, "person")
        )  # fmt: skip
    return boxes


def is_load(box: Box) -> bool:
    return any(word in box.label for word in GRAIN_WORDS)


def solid_boxes(scene: Any, to_frame: Any) -> list[dict[str, Any]]:
    """Every solid of the scene but the load and the floor, as an oriented box in the frame
    ``to_frame`` maps ground-frame points into: {label, group, corner, edges (3, 3)}."""
    out = []
    for obj in scene.objects:
        for box in obj.boxes:
            if is_load(box) or box.label == "floor":
                continue
            lo, hi = np.asarray(box.lo, dtype=np.float64), np.asarray(box.hi, dtype=np.float64)
            pts = np.array(
                [lo, [hi[0], lo[1], lo[2]], [lo[0], hi[1], lo[2]], [lo[0], lo[1], hi[2]]]
            )
            p = to_frame(obj.to_ground(pts))
            out.append(
                {
                    "label": box.label,
                    "group": box.group if obj.name == "truck" else obj.name,
                    "corner": p[0].tolist(),
                    "edges": (p[1:] - p[0]).tolist(),
                }
            )
    return out

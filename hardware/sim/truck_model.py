"""A truck (and a bystander) as boxes in their own frame, with the clutter that makes a real
compartment hard to find: panel thickness, the load (``hardware.sim.loads``), a cab close in
front, wheels.

Truck frame: x to the driver's right, y forward (towards the cab), z up; origin on the ground
under the middle of the rear panel's outer face. The compartment's outer walls are
x = +-width/2, y = 0 (rear) and y = length (front).
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import replace

import numpy as np

from hardware.sim.loads import DARK, DarkSpan, Load, grain_parts
from hardware.sim.obstacles import obstacle_boxes
from hardware.sim.raycast import Box
from hardware.sim.solids import Solid
from hardware.sim.trucks import TruckSpec

PANEL, FLOOR, CAB, STEEL, TYRE, TARP, PERSON = 0.55, 0.3, 0.5, 0.15, 0.05, 0.3, 0.3


def _panel(label: str, lo: tuple, hi: tuple, dark: tuple[DarkSpan, ...]) -> list[Box]:
    """A panel box, cut along its length where dark spans make it return few points."""
    spans = sorted((d for d in dark if d.panel == label), key=lambda d: d.y0)
    if not spans:
        return [Box(label, lo, hi, PANEL, "compartment")]
    if label == "rear":
        return [Box(label, lo, hi, DARK, "compartment", returns=min(d.returns for d in spans))]
    out, y = [], lo[1]
    for i, d in enumerate(spans):
        a, b = max(y, d.y0), min(hi[1], d.y1)
        if b <= a:
            continue
        if a > y:
            out.append(Box(label, (lo[0], y, lo[2]), (hi[0], a, hi[2]), PANEL, "compartment"))
        out.append(Box(f"{label}-dark-{i}", (lo[0], a, lo[2]), (hi[0], b, hi[2]), DARK,
                       "compartment", returns=d.returns))  # fmt: skip
        y = b
    if y < hi[1]:
        out.append(Box(label, (lo[0], y, lo[2]), (hi[0], hi[1], hi[2]), PANEL, "compartment"))
    return out


def compartment_parts(spec: TruckSpec, load: Load) -> tuple[list[Box], list[Solid]]:
    """Floor, the four panels with their thickness, and the load inside."""
    w2, length, t = spec.width / 2.0, spec.length, spec.panel_thickness
    hf, top = spec.floor_height, spec.panel_top
    low = hf - 0.18  # the panels' bottom rail reaches below the floor
    g, dark = "compartment", load.dark
    boxes = [
        Box("floor", (-w2 + t, t, hf - 0.12), (w2 - t, length - t, hf), FLOOR, g),
        *_panel("side-left", (-w2, 0.0, low), (-w2 + t, length, top), dark),
        *_panel("side-right", (w2 - t, 0.0, low), (w2, length, top), dark),
        *_panel("rear", (-w2 + t, 0.0, low), (w2 - t, t, top), dark),
        Box("front", (-w2 + t, length - t, low), (w2 - t, length, top), PANEL, g),
    ]
    grain_boxes, solids = grain_parts(spec, load)
    return boxes + grain_boxes, solids


def cab_boxes(spec: TruckSpec) -> list[Box]:
    """The cab in front of the compartment, with its lower front (bumper, steps)."""
    c2 = spec.cab_width / 2.0
    y0 = spec.length + spec.cab_gap
    y1 = y0 + spec.cab_length
    return [
        Box("cab", (-c2, y0, 0.95), (c2, y1, spec.cab_height), CAB, "cab"),
        Box("cab-lower", (-c2 + 0.05, y1 - 0.45, 0.35), (c2 - 0.05, y1, 0.95), STEEL, "cab"),
    ]


def chassis_boxes(spec: TruckSpec) -> list[Box]:
    """Frame rails under the floor and the rear underride guard."""
    base = spec.floor_height - 0.12
    y_end = spec.overall_length - 0.3
    w2 = spec.width / 2.0
    g = "chassis"
    return [
        Box("rail-left", (-0.5, 0.3, base - 0.3), (-0.4, y_end, base), STEEL, g),
        Box("rail-right", (0.4, 0.3, base - 0.3), (0.5, y_end, base), STEEL, g),
        Box("underride", (-w2 + 0.15, 0.1, 0.45), (w2 - 0.15, 0.22, 0.6), STEEL, g),
        Box("underride-post-left", (-0.5, 0.1, 0.6), (-0.4, 0.22, base - 0.3), STEEL, g),
        Box("underride-post-right", (0.4, 0.1, 0.6), (0.5, 0.22, base - 0.3), STEEL, g),
    ]


def _tyre(name: str, x0: float, x1: float, y: float, r: float) -> list[Box]:
    """A tyre as a cross of two boxes (close enough to a disc for a LiDAR at metres)."""
    return [
        Box(name, (x0, y - 0.92 * r, 0.0), (x1, y + 0.92 * r, 1.55 * r), TYRE, "wheels"),
        Box(name, (x0, y - 0.55 * r, 0.0), (x1, y + 0.55 * r, 2.0 * r), TYRE, "wheels"),
    ]


def wheel_boxes(spec: TruckSpec) -> list[Box]:
    """Dual tyres on the rear axles, singles on the steering axle under the cab."""
    r = spec.wheel_radius
    w2 = spec.width / 2.0 - 0.05
    dual = 0.5 if spec.kind != "light" else 0.4
    axles = list(spec.rear_axles)
    if spec.kind == "semitrailer":  # the tractor's drive axles under the trailer's front
        axles += [spec.length - 1.6, spec.length - 0.3]
    boxes: list[Box] = []
    for i, y in enumerate(axles):
        boxes += _tyre(f"tyre-{i}-left", -w2, -w2 + dual, y, r)
        boxes += _tyre(f"tyre-{i}-right", w2 - dual, w2, y, r)
    y_front = spec.length + spec.cab_gap + 0.55 * spec.cab_length
    c2 = spec.cab_width / 2.0 - 0.05
    boxes += _tyre("tyre-front-left", -c2, -c2 + 0.3, y_front, r)
    boxes += _tyre("tyre-front-right", c2 - 0.3, c2, y_front, r)
    return boxes


def tarp_bow_boxes(spec: TruckSpec, rng: np.random.Generator) -> list[Box]:
    """Tarp bows: arches standing 0.35-0.5 m above the panel top every 1.1-1.5 m."""
    w2, t, top = spec.width / 2.0, spec.panel_thickness, spec.panel_top
    rise = float(rng.uniform(0.35, 0.5))
    n = max(2, round(spec.length / float(rng.uniform(1.1, 1.5))))
    boxes = []
    for i, y in enumerate(np.linspace(0.4, spec.length - 0.4, n)):
        y = float(y)
        boxes += [
            Box(f"bow-{i}", (-w2 + t, y - 0.02, top + rise - 0.04), (w2 - t, y + 0.02, top + rise),
                TARP, "tarp"),
            Box(f"bow-{i}-post-left", (-w2 + t, y - 0.02, top - 0.25),
                (-w2 + t + 0.04, y + 0.02, top + rise - 0.04), TARP, "tarp"),
            Box(f"bow-{i}-post-right", (w2 - t - 0.04, y - 0.02, top - 0.25),
                (w2 - t, y + 0.02, top + rise - 0.04), TARP, "tarp"),
        ]  # fmt: skip
    boxes.append(
        Box("ridge", (-0.02, 0.4, top + rise - 0.04), (0.02, spec.length - 0.4, top + rise),
            TARP, "tarp")
    )  # fmt: skip
    return boxes


def bulge_boxes(spec: TruckSpec, rng: np.random.Generator, segments: int = 12) -> list[Box]:
    """Side panels bowed out by the grain: up to 3-7 cm at mid-length, none at the corners."""
    w2, length = spec.width / 2.0, spec.length
    b_max = float(rng.uniform(0.03, 0.07))
    edges = np.linspace(0.12 * length, 0.88 * length, segments + 1)
    lo_z, hi_z = spec.floor_height + 0.05, spec.panel_top - 0.05
    boxes = []
    for i in range(segments):
        y0, y1 = float(edges[i]), float(edges[i + 1])
        u = ((y0 + y1) / 2.0 - length / 2.0) / (0.38 * length)
        b = b_max * max(0.0, 1.0 - u * u)
        boxes += [
            Box(f"bulge-{i}-left", (-w2 - b, y0, lo_z), (-w2, y1, hi_z), PANEL, "bulge"),
            Box(f"bulge-{i}-right", (w2, y0, lo_z), (w2 + b, y1, hi_z), PANEL, "bulge"),
        ]
    return boxes


def truck_parts(
    spec: TruckSpec, hard: Collection[str], rng: np.random.Generator, load: Load
) -> tuple[tuple[Box, ...], tuple[Solid, ...]]:
    """Every box and solid of the truck, with its load and the optional tarp bows and bulged
    sides (a dark truck's tarp is dark too)."""
    boxes, solids = compartment_parts(spec, load)
    boxes += cab_boxes(spec) + chassis_boxes(spec) + wheel_boxes(spec)
    if "tarp-bows" in hard:
        bows = tarp_bow_boxes(spec, rng)
        if load.dark:
            bows = [replace(b, reflectivity=DARK, returns=0.2) for b in bows]
        boxes += bows
    if "bulged-side" in hard:
        boxes += bulge_boxes(spec, rng)
    boxes += obstacle_boxes(spec, hard, rng, load)
    return tuple(boxes), tuple(solids)


def person_boxes() -> tuple[Box, ...]:
    """A person about 1.75 m tall: legs, torso, head (frame: on the ground, facing +y)."""
    g = "person"
    return (
        Box("legs", (-0.2, -0.12, 0.0), (0.2, 0.12, 0.85), PERSON, g),
        Box("torso", (-0.23, -0.14, 0.85), (0.23, 0.14, 1.5), PERSON, g),
        Box("head", (-0.1, -0.11, 1.52), (0.1, 0.11, 1.75), PERSON, g),
    )

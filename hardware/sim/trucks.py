"""Truck dimensions for the simulated station: the paper's Table 1 trucks, a few common classes
and seeded random trucks, so the method is tried on the sizes it meets at a grain depot."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np


@dataclass(frozen=True)
class TruckSpec:
    """One truck's build, metres; the compartment is measured at its OUTER walls.

    Attributes
    ----------
    width, length : outer compartment width and length (what the method measures).
    floor_height : top of the compartment floor above the ground.
    panel_height : panel top above the floor.
    panel_thickness : side, rear and front panel thickness.
    fill_depth : grain surface below the panel top.
    cab_gap : gap between the compartment's front panel and the cab's back.
    cab_length, cab_height, cab_width : the cab box (height = roof above ground).
    wheel_radius : tyre radius.
    rear_axles : axle positions, metres forward of the rear panel's outer face.
    kind : "semitrailer", "rigid" or "light" (only shapes the chassis and the wheels).
    """

    name: str
    width: float
    length: float
    floor_height: float
    panel_height: float
    panel_thickness: float = 0.05
    fill_depth: float = 0.3
    cab_gap: float = 0.5
    cab_length: float = 2.2
    cab_height: float = 3.0
    cab_width: float = 2.45
    wheel_radius: float = 0.5
    rear_axles: tuple[float, ...] = (1.3, 2.6, 3.9)
    kind: str = "semitrailer"

    @property
    def panel_top(self) -> float:
        """Panel top above the ground, m."""
        return self.floor_height + self.panel_height

    @property
    def overall_length(self) -> float:
        """Rear panel to the cab's front, m."""
        return self.length + self.cab_gap + self.cab_length


def _semi(name: str, w_cm: float, l_cm: float, floor: float, panel: float, gap: float) -> TruckSpec:
    return TruckSpec(
        name=name,
        width=w_cm / 100.0,
        length=l_cm / 100.0,
        floor_height=floor,
        panel_height=panel,
        panel_thickness=0.05,
        fill_depth=0.35,
        cab_gap=gap,
        cab_length=2.3,
        cab_height=3.1,
        cab_width=round(w_cm / 100.0 - 0.06, 3),
        wheel_radius=0.52,
        rear_axles=(1.4, 2.71, 4.02),
        kind="semitrailer",
    )


def _light(
    name: str, w_cm: float, l_cm: float, floor: float, panel: float, gap: float
) -> TruckSpec:
    return TruckSpec(
        name=name,
        width=w_cm / 100.0,
        length=l_cm / 100.0,
        floor_height=floor,
        panel_height=panel,
        panel_thickness=0.04,
        fill_depth=0.2,
        cab_gap=gap,
        cab_length=1.75,
        cab_height=2.45,
        cab_width=round(w_cm / 100.0 - 0.1, 3),
        wheel_radius=0.42,
        rear_axles=(1.25,),
        kind="light",
    )


# Table 1 of the paper: outer width x length in cm; heights and gaps chosen as on such trucks.
TABLE1: tuple[TruckSpec, ...] = (
    _semi("table1-1", 254.4, 1295.8, 1.35, 1.45, 0.55),
    _semi("table1-2", 257.3, 1301.9, 1.30, 1.60, 0.70),
    _semi("table1-3", 255.2, 1297.0, 1.38, 1.20, 0.45),
    _semi("table1-4", 257.1, 1298.6, 1.32, 1.50, 0.60),
    _semi("table1-5", 255.5, 1298.2, 1.40, 1.00, 0.80),
    _semi("table1-6", 255.1, 1295.3, 1.36, 1.35, 0.50),
    _semi("table1-7", 258.3, 1301.5, 1.28, 1.55, 0.65),
    _light("table1-8", 212.5, 392.6, 1.12, 0.85, 0.35),
    _light("table1-9", 213.1, 393.0, 1.15, 0.80, 0.40),
    _light("table1-10", 213.7, 393.3, 1.10, 0.90, 0.30),
)

# Common Chinese truck classes by compartment length.
OTHER_TRUCKS: tuple[TruckSpec, ...] = (
    TruckSpec(
        "rigid-9.6", 2.45, 9.60, 1.30, 1.20, 0.05, 0.3, 0.45, 2.1, 3.05, 2.40, 0.52,
        (2.2, 3.5), "rigid",
    ),
    TruckSpec(
        "rigid-6.8", 2.40, 6.80, 1.25, 1.00, 0.05, 0.3, 0.40, 2.0, 2.95, 2.35, 0.50,
        (1.9,), "rigid",
    ),
    TruckSpec(
        "light-4.2", 2.10, 4.20, 1.12, 0.70, 0.04, 0.2, 0.35, 1.75, 2.45, 2.0, 0.42,
        (1.3,), "light",
    ),
)  # fmt: skip

TRUCK_PRESETS: dict[str, TruckSpec] = {t.name: t for t in (*TABLE1, *OTHER_TRUCKS)}


def random_truck(rng: np.random.Generator) -> TruckSpec:
    """A plausible truck of any class: width 2.0-2.6 m, length 3.5-13.5 m."""
    width = float(rng.uniform(2.0, 2.6))
    length = float(rng.uniform(3.5, 13.5))
    if length > 11.0:
        kind, wheel = "semitrailer", 0.52
        axles = tuple(float(a) for a in 1.4 + 1.31 * np.arange(3))
    elif length > 5.5:
        kind, wheel = "rigid", 0.5
        axles = (float(0.3 * length),) if length < 8.0 else (0.25 * length, 0.25 * length + 1.3)
    else:
        kind, wheel = "light", 0.42
        axles = (float(0.32 * length),)
    floor = float(rng.uniform(1.0, 1.4))
    return TruckSpec(
        name="random",
        width=round(width, 4),
        length=round(length, 4),
        floor_height=round(floor, 3),
        panel_height=round(float(rng.uniform(0.6, 1.6)), 3),
        panel_thickness=round(float(rng.uniform(0.035, 0.07)), 3),
        fill_depth=round(float(rng.uniform(0.1, 0.5)), 3),
        cab_gap=round(float(rng.uniform(0.3, 0.8)), 3),
        cab_length=round(float(rng.uniform(1.7, 2.4)), 3),
        cab_height=round(float(rng.uniform(floor + 1.2, floor + 2.0)), 3),
        cab_width=round(width - float(rng.uniform(0.03, 0.15)), 3),
        wheel_radius=wheel,
        rear_axles=tuple(round(float(a), 3) for a in axles),
        kind=kind,
    )


def tight_cab(spec: TruckSpec, rng: np.random.Generator) -> TruckSpec:
    """The cab-gap hard case: the cab 5-15 cm in front of the compartment, its roof at panel top."""
    return replace(
        spec,
        cab_gap=round(float(rng.uniform(0.05, 0.15)), 3),
        cab_height=round(spec.panel_top + float(rng.uniform(-0.1, 0.1)), 3),
        cab_width=round(spec.width - 0.03, 3),
    )

"""Where drivers stop: the truck's near end anywhere from about 3 m short of the scanner's
position along the lane to 0.5 m past it, a degree or two askew, nearer to or farther from the
pillar; and the parking rectangle a technician drew around such trucks.

Ground frame as in ``hardware.sim.scene``: the pillar's foot at the origin, y along the lane.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from core.errors import InputError

STOP_RANGE = (-0.5, 3.0)  # m short of the scanner along the lane (negative: past it)
ASKEW_RANGE = (-2.0, 2.0)  # deg, the truck's yaw to the lane
SIDE_GAP_RANGE = (2.5, 5.5)  # m, pillar to the scanned side panel, across the lane
PARKING_MODES = ("drivers", "legacy")


@dataclass(frozen=True)
class Parking:
    """How the driver parked.

    ``stop``: how far the truck's end nearer the scanner (the rear panel with rear near, the
    cab's front with rear far) stopped short of the scanner along the lane, m (negative: past).
    ``askew_deg``: the truck's yaw to the lane. ``side_gap``: the pillar's axis to the scanned
    side panel's outer face at that end, across the lane, m.
    """

    stop: float
    askew_deg: float
    side_gap: float

    def to_json_dict(self) -> dict[str, Any]:
        return {"stop": self.stop, "askew_deg": self.askew_deg, "side_gap": self.side_gap}


@dataclass(frozen=True)
class ParkingChoice:
    """What the caller fixes; None fields are drawn. ``mode="legacy"`` is the older model (the
    truck anywhere in a rectangle 0.5-2 m past the pillar, yaw within 8 deg)."""

    mode: str = "drivers"
    stop: float | None = None
    askew_deg: float | None = None
    side_gap: float | None = None

    def check(self) -> None:
        if self.mode not in PARKING_MODES:
            raise InputError(f"unknown parking {self.mode!r} (choose drivers or legacy)")
        for name, value, (lo, hi), unit in (
            ("stop", self.stop, (-3.0, 8.0), "m"),
            ("askew", self.askew_deg, (-15.0, 15.0), "deg"),
            ("side gap", self.side_gap, (1.5, 10.0), "m"),
        ):
            if value is not None and not (lo <= value <= hi):
                raise InputError(
                    f"parking {name} must be within {lo:g}..{hi:g} {unit}, got {value}"
                )
        if self.mode == "legacy" and (self.stop, self.askew_deg, self.side_gap) != (None,) * 3:
            raise InputError("legacy parking takes no stop, askew or side gap")


def draw_parking(rng: np.random.Generator, choice: ParkingChoice) -> Parking:
    """The driver's parking, with the caller's fixed values kept."""
    stop = float(rng.uniform(*STOP_RANGE))
    askew = float(rng.uniform(*ASKEW_RANGE))
    gap = float(rng.uniform(*SIDE_GAP_RANGE))
    return Parking(
        stop=stop if choice.stop is None else float(choice.stop),
        askew_deg=askew if choice.askew_deg is None else float(choice.askew_deg),
        side_gap=gap if choice.side_gap is None else float(choice.side_gap),
    )


def park_truck(
    parking: Parking, width: float, overall: float, heading: float, s_x: float
) -> tuple[float, np.ndarray]:
    """Truck yaw phi (truck frame -> ground) and origin (ground frame, on the ground) for a
    truck of compartment width ``width`` and overall length ``overall``; heading +1 when the
    rear is the near end, s_x the side of the lane (+1: the truck at +x of the pillar)."""
    askew = math.radians(parking.askew_deg)
    phi = askew if heading > 0 else math.pi + askew
    c, s = math.cos(phi), math.sin(phi)
    near = np.array([s_x * (parking.side_gap + width / 2.0), parking.stop])
    # the near end is the rear panel (truck y = 0), or with the rear far the cab's front
    origin = near if heading > 0 else near - np.array([-s * overall, c * overall])
    return phi, np.array([*origin, 0.0])


def rectangle_around(rng: np.random.Generator, footprint: np.ndarray, s_x: float) -> np.ndarray:
    """The parking rectangle (4, 2) a technician drew around where trucks park: 0.4-1.2 m clear
    of the truck towards the pillar (but at least 2 m from it), 0.5-1.5 m beyond its far side,
    0.3-1.5 m beyond its near end and 0.5-2 m beyond its far end."""
    ax = s_x * footprint[:, 0]
    x_near = max(2.0, float(ax.min()) - float(rng.uniform(0.4, 1.2)))
    x_far = float(ax.max()) + float(rng.uniform(0.5, 1.5))
    y_near = float(footprint[:, 1].min()) - float(rng.uniform(0.3, 1.5))
    y_far = float(footprint[:, 1].max()) + float(rng.uniform(0.5, 2.0))
    xn, xf = s_x * x_near, s_x * x_far
    return np.array([[xn, y_near], [xf, y_near], [xf, y_far], [xn, y_far]])

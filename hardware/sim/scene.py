"""One simulated station with a truck parked in it: pillar, tilted scanner, sloping ground,
parking rectangle, the truck as placed by its driver and the optional hard cases, all from a seed.

The ground frame has z along the ground normal and the ground at z = 0, its origin at the foot of
the pillar and y along the parking rectangle's long side. The scanner frame (what the scanner
delivers) is ``p_scanner = R.T @ (p_ground - o)`` with ``R = scanner_rotation`` and
``o = scanner_origin``: tilted by the mounting error and the ground's slope, turned by a yaw.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from core.errors import InputError
from hardware.mount import LidarMount
from hardware.sim.lidar import LidarModel
from hardware.sim.loads import Load, check_load, draw_load
from hardware.sim.obstacles import OBSTACLE_CASES
from hardware.sim.parking import Parking, ParkingChoice, draw_parking, park_truck, rectangle_around
from hardware.sim.raycast import SceneObject
from hardware.sim.truck_model import person_boxes, truck_parts
from hardware.sim.trucks import TRUCK_PRESETS, TruckSpec, random_truck, tight_cab

HARD_CASES: tuple[str, ...] = (
    "cab-gap",
    "tarp-bows",
    "bulged-side",
    "person",
    "dust",
    "rotated-roi",
)
SIDES = ("left", "right")
REARS = ("near", "far")
# The simulated assembly's LiDAR-on-motor calibration: a few cm off the axis, a few mrad off square.
SIM_MOUNT = LidarMount(offset=(0.03, -0.01, 0.0), roll=0.002, pitch=-0.0015, yaw=0.001)
GROUND_REFLECTIVITY = 0.2
# make_scene(..., **LEGACY): the flat load and the parking of the simulator before issue 10, for
# tests of things other than the load
LEGACY: dict[str, Any] = {"load": "flat", "dark": False, "parking": ParkingChoice("legacy")}


@dataclass(frozen=True, eq=False)
class DustCloud:
    """Airborne dust over the parking area: each metre of beam inside it returns with chance
    ``1 - exp(-extinction)``; ground frame box."""

    lo: np.ndarray
    hi: np.ndarray
    extinction: float  # 1/m
    reflectivity: float = 0.03


@dataclass(frozen=True, eq=False)
class Scene:
    """Everything the simulated scanner sees, and where it stands (see the module docstring)."""

    truck_name: str
    seed: int
    spec: TruckSpec
    side: str
    rear: str
    hard: tuple[str, ...]
    lidar: LidarModel
    mount: LidarMount
    scanner_rotation: np.ndarray  # (3, 3) scanner frame -> ground frame
    scanner_origin: np.ndarray  # (3,) ground frame
    objects: tuple[SceneObject, ...]  # the truck first
    parking: np.ndarray  # (4, 2) parking rectangle corners on the ground, ground frame
    ground_patch: np.ndarray  # (K, 2) where the technician picks the ground, ground frame
    dust: DustCloud | None = None
    ground_reflectivity: float = GROUND_REFLECTIVITY
    load: Load | None = None
    parked: Parking | None = None  # None: the legacy parking model
    params: dict[str, Any] = field(default_factory=dict)
    assumed_mount: LidarMount | None = None  # what the scanner's assembly takes; None: ``mount``

    @property
    def assembly_mount(self) -> LidarMount:
        """The mount the simulated scanner assembles with (the station's ``[mount]``), which
        need not be where the simulated LiDAR really sits (``mount``)."""
        return self.mount if self.assumed_mount is None else self.assumed_mount

    @property
    def truck(self) -> SceneObject:
        return self.objects[0]

    def to_scanner(self, points_ground: np.ndarray) -> np.ndarray:
        """Ground-frame points (N, 3) into the scanner frame."""
        return (np.asarray(points_ground, dtype=np.float64) - self.scanner_origin) @ (
            self.scanner_rotation
        )

    def to_ground(self, points_scanner: np.ndarray) -> np.ndarray:
        """Scanner-frame points (N, 3) into the ground frame."""
        p = np.asarray(points_scanner, dtype=np.float64)
        return p @ self.scanner_rotation.T + self.scanner_origin


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues: rotation by ``angle`` (rad) about the unit ``axis``."""
    x, y, z = axis / np.linalg.norm(axis)
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def yaw_rotation(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _horizontal(rng: np.random.Generator) -> np.ndarray:
    a = float(rng.uniform(0.0, 2.0 * math.pi))
    return np.array([math.cos(a), math.sin(a), 0.0])


def check_choices(
    truck: str,
    side: str | None,
    rear: str | None,
    hard: Sequence[str],
    load: str | None = None,
    parking: ParkingChoice | None = None,
) -> None:
    """Raise InputError naming the bad choice and the valid ones."""
    check_load(load)
    if parking is not None:
        parking.check()
    if truck != "random" and truck not in TRUCK_PRESETS:
        names = ", ".join([*TRUCK_PRESETS, "random"])
        raise InputError(f"unknown truck {truck!r} (choose one of: {names})")
    if side is not None and side not in SIDES:
        raise InputError(f"unknown side {side!r} (choose left or right)")
    if rear is not None and rear not in REARS:
        raise InputError(f"unknown rear {rear!r} (choose near or far)")
    for case in hard:
        if case not in HARD_CASES + OBSTACLE_CASES:
            names = ", ".join(HARD_CASES + OBSTACLE_CASES)
            raise InputError(f"unknown hard case {case!r} (choose from: {names})")


def make_scene(
    truck: str = "table1-1",
    seed: int = 0,
    *,
    side: str | None = None,
    rear: str | None = None,
    hard: Sequence[str] = (),
    mount: LidarMount | None = None,
    assumed_mount: LidarMount | None = None,
    load: str | None = None,
    dark: bool | None = None,
    parking: ParkingChoice | None = None,
) -> Scene:
    """Build the station and park a truck in it; every free choice is drawn from ``seed``.

    ``mount`` is where the LiDAR really sits on the motor (default ``SIM_MOUNT``);
    ``assumed_mount`` is what the scanner's assembly takes it to be (default: ``mount``).
    ``load`` (one of ``hardware.sim.loads.LOAD_KINDS``) and ``dark`` force the load, ``parking``
    fixes some or all of the parking; left None they are drawn (their own random streams, so
    forcing one leaves the station and the rest as drawn). ``load="flat", dark=False,
    parking=ParkingChoice("legacy")`` is the scene the simulator made before loads and parking
    were drawn.
    """
    choice = parking or ParkingChoice()
    check_choices(truck, side, rear, hard, load, choice)
    hard = tuple(dict.fromkeys(hard))
    rng = np.random.default_rng(seed)
    load_rng = np.random.default_rng([0x10AD, seed])
    park_rng = np.random.default_rng([0x9A4C, seed])
    spec = random_truck(rng) if truck == "random" else TRUCK_PRESETS[truck]
    pick_side, pick_rear = str(rng.choice(SIDES)), str(rng.choice(REARS))
    side, rear = side or pick_side, rear or pick_rear
    if "cab-gap" in hard:
        spec = tight_cab(spec, rng)

    # station: pillar beside and behind the parking rectangle
    pillar = float(rng.uniform(4.0, 6.0))
    lateral_gap = float(rng.uniform(2.0, 3.5))  # pillar to the rectangle's near long side
    behind = float(rng.uniform(0.5, 2.0))  # pillar to the rectangle's near end, along y
    tilt = math.radians(float(rng.uniform(0.3, 1.5)))
    slope = math.radians(float(rng.uniform(0.5, 2.0)))
    tilt_axis, slope_axis = _horizontal(rng), _horizontal(rng)
    legacy = choice.mode == "legacy"
    if "rotated-roi" in hard:
        turn = float(rng.uniform(20.0, 35.0 if legacy else 40.0))
        yaw = math.radians(turn * float(rng.choice([-1.0, 1.0])))
    else:
        yaw = math.radians(float(rng.uniform(-2.0, 2.0)))
    rotation = _axis_angle(slope_axis, slope) @ _axis_angle(tilt_axis, tilt) @ yaw_rotation(yaw)
    origin = np.array([0.0, 0.0, pillar])

    # parking rectangle and the truck in it
    heading = 1.0 if rear == "near" else -1.0  # +y: the cab at the far end
    s_x = 1.0 if (side == "left") == (heading > 0) else -1.0  # which side of the pillar
    truck_yaw = math.radians(float(rng.uniform(-8.0, 8.0)))
    phi = truck_yaw if heading > 0 else math.pi + truck_yaw
    overall = spec.overall_length
    ext_x = abs(math.cos(phi)) * spec.width + abs(math.sin(phi)) * overall
    ext_y = abs(math.sin(phi)) * spec.width + abs(math.cos(phi)) * overall
    rect_w = max(spec.width + float(rng.uniform(2.0, 3.0)), ext_x + 0.6)
    rect_l = max(overall + float(rng.uniform(2.5, 4.0)), ext_y + 0.6)
    slack_x = min(1.0, (rect_w - ext_x) / 2.0 - 0.2)
    slack_y = min(1.0, (rect_l - ext_y) / 2.0 - 0.2)
    dx, dy = float(rng.uniform(-1, 1)) * slack_x, float(rng.uniform(-1, 1)) * slack_y
    x_near, x_far = s_x * lateral_gap, s_x * (lateral_gap + rect_w)
    y_near, y_far = behind, behind + rect_l
    parking = np.array([[x_near, y_near], [x_far, y_near], [x_far, y_far], [x_near, y_far]])
    centre = parking.mean(axis=0) + np.array([dx, dy])
    truck_rot = yaw_rotation(phi)
    truck_origin = np.array([*centre, 0.0]) - truck_rot @ np.array([0.0, overall / 2.0, 0.0])
    the_load = draw_load(spec, load_rng, load, dark)
    boxes, solids = truck_parts(spec, hard, rng, the_load)
    parked = None
    if not legacy:
        parked = draw_parking(park_rng, choice)
        phi, truck_origin = park_truck(parked, spec.width, overall, heading, s_x)
        truck_rot = yaw_rotation(phi)
        foot = np.array([[x, y, 0.0] for x in (-spec.width / 2, spec.width / 2)
                         for y in (0.0, overall)])  # fmt: skip
        footprint = (foot @ truck_rot.T + truck_origin)[:, :2]
        parking = rectangle_around(park_rng, footprint, s_x)
        x_near, x_far = parking[0, 0], parking[1, 0]
        y_near, y_far = parking[0, 1], parking[2, 1]
        rect_w, rect_l = abs(x_far - x_near), y_far - y_near
        lateral_gap = abs(x_near)
        truck_yaw = math.radians(parked.askew_deg)
        centre_now = truck_origin[:2] + truck_rot[:2, :2] @ np.array([0.0, overall / 2.0])
        dx, dy = (centre_now - parking.mean(axis=0)).tolist()
    objects = [SceneObject("truck", truck_rot, truck_origin, boxes, solids)]

    if "person" in hard:
        objects.append(_place_person(rng, parking, objects[0], spec, side))
    dust = None
    if "dust" in hard:
        lo = np.array([min(x_near, x_far) - 1.0, y_near - 1.0, 0.0])
        hi = np.array([max(x_near, x_far) + 1.0, y_far + 1.0, 3.0])
        dust = DustCloud(lo, hi, extinction=float(rng.uniform(0.003, 0.008)))

    # the ground the technician picks: the free strip between the pillar and the rectangle
    xa, xb = s_x * 1.0, s_x * (lateral_gap - 0.4)
    ya, yb = y_near + 0.3, y_near + 0.75 * rect_l
    patch = np.array([[xa, ya], [xb, ya], [xb, yb], [(xa + xb) / 2, yb + 0.5], [xa, yb]])

    lidar = LidarModel(
        range_noise=float(rng.uniform(0.02, 0.03)),
        azimuth0=float(rng.uniform(0.0, 2.0 * math.pi)),
        motor0=float(rng.uniform(0.0, 2.0 * math.pi)),
    )
    params = {
        "pillar_height": pillar,
        "mount_tilt_deg": math.degrees(tilt),
        "ground_slope_deg": math.degrees(slope),
        "scanner_yaw_deg": math.degrees(yaw),
        "truck_yaw_deg": math.degrees(truck_yaw),
        "truck_offset": [dx, dy],
        "parking_size": [rect_w, rect_l],
        "range_noise": lidar.range_noise,
        "load": the_load.to_json_dict(),
        "parking": {"mode": choice.mode, **(parked.to_json_dict() if parked else {})},
    }
    return Scene(
        truck_name=truck,
        seed=int(seed),
        spec=spec,
        side=side,
        rear=rear,
        hard=hard,
        lidar=lidar,
        mount=mount if mount is not None else SIM_MOUNT,
        scanner_rotation=rotation,
        scanner_origin=origin,
        objects=tuple(objects),
        parking=parking,
        ground_patch=patch,
        dust=dust,
        params=params,
        assumed_mount=assumed_mount,
        load=the_load,
        parked=parked,
    )


def _place_person(
    rng: np.random.Generator, parking: np.ndarray, truck: SceneObject, spec: TruckSpec, side: str
) -> SceneObject:
    """A person inside the parking rectangle, 0.3 m clear of the truck, in the scanner's view:
    on the scanned side if there is room, else beyond one end."""
    lo, hi = parking.min(axis=0) + 0.3, parking.max(axis=0) - 0.3
    cand = rng.uniform(lo, hi, size=(400, 2))
    local = truck.to_object(np.column_stack([cand, np.zeros(len(cand))]))
    w2 = spec.width / 2.0 + 0.55
    scanned = -local[:, 0] if side == "left" else local[:, 0]
    beyond = (local[:, 1] < -0.6) | (local[:, 1] > spec.overall_length + 0.6)
    choice = np.flatnonzero(scanned > w2)
    if choice.size == 0:
        choice = np.flatnonzero(beyond & (np.abs(local[:, 0]) < spec.width))
    spot = cand[choice[0]] if choice.size else np.array([lo[0], lo[1]])
    rot = yaw_rotation(float(rng.uniform(0.0, 2.0 * math.pi)))
    return SceneObject("person", rot, np.array([*spot, 0.0]), person_boxes())

"""What is true of a simulated scene (the compartment's outer corners, its size, the ground) and
the site file a technician would pick on its scan, so the method's answer can be scored."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from core.sampling_config import NEW_SITE_PATTERN
from core.site import ArmConfig, GroundConfig, LayoutConfig, RoiConfig, SamplingConfig, Site
from hardware.sim.obstacles import solid_boxes
from hardware.sim.scene import Scene

PICK_ERROR_XY = 0.03  # m, sigma of a technician's pick on the screen, along the ground
PICK_ERROR_Z = 0.01  # m, the picked point is a scan point: range noise across the ground


@dataclass(frozen=True)
class Truth:
    """The compartment as built and parked, scanner frame (contract corner order c1..c4).

    ``outline`` is the same four ground-level corners in walking order c1, c2, c4, c3.
    """

    corners: np.ndarray  # (4, 3)
    length: float
    width: float
    ground_normal: np.ndarray  # (3,) unit, scanner frame
    ground_offset: float  # n . p + offset = 0 on the ground
    outline: np.ndarray  # (4, 3)
    side: str
    rear: str
    floor_height: float = 0.0  # the floor's top above the ground, m
    solids: tuple[dict[str, Any], ...] = ()  # oriented boxes, scanner frame (obstacles.py)

    def to_json_dict(self) -> dict[str, Any]:
        return {
            "corners": self.corners.tolist(),
            "length": self.length,
            "width": self.width,
            "ground_normal": self.ground_normal.tolist(),
            "ground_offset": self.ground_offset,
            "outline": self.outline.tolist(),
            "side": self.side,
            "rear": self.rear,
            "floor_height": self.floor_height,
            "solids": list(self.solids),
        }


def corners_truck_frame(scene: Scene) -> np.ndarray:
    """(4, 3) c1..c4 in the truck frame: c1 where the rear panel meets the scanned side."""
    w2, length = scene.spec.width / 2.0, scene.spec.length
    s = -1.0 if scene.side == "left" else 1.0  # x of the scanned side
    return np.array(
        [[s * w2, 0.0, 0.0], [-s * w2, 0.0, 0.0], [s * w2, length, 0.0], [-s * w2, length, 0.0]]
    )


def truth_of(scene: Scene) -> Truth:
    """Ground truth of the scene in the scanner frame."""
    corners = scene.to_scanner(scene.truck.to_ground(corners_truck_frame(scene)))
    normal = scene.scanner_rotation.T @ np.array([0.0, 0.0, 1.0])
    offset = float(scene.scanner_origin[2])  # n . p_scanner = -height for ground points
    return Truth(
        corners=corners,
        length=float(scene.spec.length),
        width=float(scene.spec.width),
        ground_normal=normal,
        ground_offset=offset,
        outline=corners[[0, 1, 3, 2]].copy(),
        side=scene.side,
        rear=scene.rear,
        floor_height=float(scene.spec.floor_height),
        solids=tuple(solid_boxes(scene, scene.to_scanner)),
    )


def _picks(rng: np.random.Generator, xy: np.ndarray) -> np.ndarray:
    """Ground-frame picks near the intended ground points (K, 2) -> (K, 3)."""
    n = xy.shape[0]
    err = np.column_stack(
        [rng.normal(0.0, PICK_ERROR_XY, (n, 2)), rng.normal(0.0, PICK_ERROR_Z, n)]
    )
    return np.column_stack([xy, np.zeros(n)]) + err


def site_of(scene: Scene, seed: int | None = None) -> Site:
    """The site a technician would set up on this scan: ground patch, parking rectangle, layout,
    and the identity arm transform, since the simulated arm works in the site frame."""
    seed = scene.seed if seed is None else seed
    rng = np.random.default_rng([scene.seed, seed, 0x517E])
    patch = scene.to_scanner(_picks(rng, scene.ground_patch))
    roi = scene.to_scanner(_picks(rng, scene.parking))
    return Site(
        ground=GroundConfig(patch=patch),
        roi=RoiConfig(corners=roi, min_height=0.3),
        layout=LayoutConfig(side=scene.side, rear=scene.rear),
        sampling=SamplingConfig(pattern=NEW_SITE_PATTERN, seed=seed),
        arm=ArmConfig(transform=np.eye(4)),
    )

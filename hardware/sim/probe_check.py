"""The simulated arm's own check of each probe against the simulated truck: the probe goes down
vertically (arm frame) from above to its depth limit; touching a solid or passing the floor is
a fault with its own code, so a test shows a plan is safe instead of assuming it."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from core.errors import InputError

FAULT_PATH_OBSTACLE = 11  # the probe's path meets a tarp bow, ridge bar, ladder, tarp roll
FAULT_PATH_PANEL = 12  # ... a panel, the cab or another part of the truck
FAULT_PATH_PERSON = 13  # ... a person
FAULT_DEPTH_FLOOR = 14  # the depth limit lies below the floor's top
FAULT_NAMES = {
    FAULT_PATH_OBSTACLE: "probe path through an obstacle",
    FAULT_PATH_PANEL: "probe path through a panel",
    FAULT_PATH_PERSON: "probe path through a person",
    FAULT_DEPTH_FLOOR: "depth limit past the floor",
}
PROBE_TOP = 8.0  # m above the ground (arm frame z) where the probe path starts
PATH_STEP = 0.01  # m between the tested places on the path


@dataclass(frozen=True)
class TruckGeometry:
    """The simulated truck's solids as oriented boxes and its floor, in the arm frame."""

    corners: np.ndarray  # (B, 3) one corner per box
    edges: np.ndarray  # (B, 3, 3) the three edge vectors from it
    groups: tuple[str, ...]
    labels: tuple[str, ...]
    floor_z: float  # the floor's top, arm frame z (the arm is levelled: transform keeps z up)
    probe_radius: float = 0.05

    def check(self, x: float, y: float, depth_z: float | None) -> tuple[int, str]:
        """(fault code, what was hit) for a probe at arm-frame (x, y) down to ``depth_z``
        (None: to the floor); (0, "") when the path is clear."""
        if depth_z is not None and depth_z < self.floor_z:
            return FAULT_DEPTH_FLOOR, f"depth {depth_z:.3f} m below the floor at {self.floor_z:.3f}"
        bottom = self.floor_z if depth_z is None else depth_z
        z = np.arange(bottom, PROBE_TOP, PATH_STEP)
        path = np.column_stack([np.full(z.size, x), np.full(z.size, y), z])
        for code, group_ok in (
            (FAULT_PATH_PERSON, lambda g: g == "person"),
            (FAULT_PATH_OBSTACLE, lambda g: g in ("tarp", "obstacle")),
            (FAULT_PATH_PANEL, lambda g: g not in ("person", "tarp", "obstacle")),
        ):
            pick = np.array([group_ok(g) for g in self.groups], dtype=bool)
            if not pick.any():
                continue
            hit = _touching(path, self.corners[pick], self.edges[pick], self.probe_radius)
            if hit is not None:
                return code, np.array(self.labels)[pick][hit]
        return 0, ""


def _touching(
    path: np.ndarray, corners: np.ndarray, edges: np.ndarray, radius: float
) -> int | None:
    """Index of the first box the path (P, 3) comes within ``radius`` of, or None."""
    for b in range(corners.shape[0]):
        e = edges[b]
        lengths2 = (e**2).sum(axis=1)
        s = (path - corners[b]) @ e.T / lengths2  # box coordinates, 0..1 inside
        gap = (np.clip(s, 0.0, 1.0) - s) * np.sqrt(lengths2)  # edges are square to each other
        if (np.einsum("ij,ij->i", gap, gap) < radius * radius).any():
            return b
    return None


def geometry_from_truth(
    truth: dict[str, Any], roi_corners: np.ndarray, transform: np.ndarray | None, radius: float
) -> TruckGeometry:
    """The truck in the arm frame from truth.json (scanner frame) and the site's ROI (which
    turns the site frame) and arm transform (site -> arm)."""
    from core.ground import levelling_for

    try:
        normal = np.asarray(truth["ground_normal"], dtype=np.float64)
        offset = float(truth["ground_offset"])
        solids = truth["solids"]
        floor = float(truth["floor_height"])
    except (KeyError, TypeError, ValueError) as err:
        raise InputError(
            f"the truth file lacks {err} (made by an older truckloc simulate?): simulate again"
        ) from err
    lev = levelling_for(normal, offset, np.asarray(roi_corners, dtype=np.float64))
    t = np.eye(4) if transform is None else np.asarray(transform, dtype=np.float64)
    rot, shift = t[:3, :3] @ lev.rotation, t[:3, :3] @ lev.translation + t[:3, 3]
    if not solids:
        corners, edges = np.zeros((0, 3)), np.zeros((0, 3, 3))
    else:
        corners = np.array([s["corner"] for s in solids], dtype=np.float64) @ rot.T + shift
        edges = np.array([s["edges"] for s in solids], dtype=np.float64) @ rot.T
    floor_arm = float((t[:3, :3] @ np.array([0.0, 0.0, floor]) + t[:3, 3])[2])
    return TruckGeometry(
        corners=corners,
        edges=edges,
        groups=tuple(str(s["group"]) for s in solids),
        labels=tuple(str(s["label"]) for s in solids),
        floor_z=floor_arm,
        probe_radius=radius,
    )


def load_geometry(truth_path: Path, site_path: Path, radius: float | None = None) -> TruckGeometry:
    """The truck for ``truckloc arm simulate --truth``: truth.json and the site beside it."""
    from core.site import load_site

    try:
        truth = json.loads(Path(truth_path).read_text(encoding="utf-8"))
    except FileNotFoundError as err:
        raise InputError(f"truth file {truth_path} does not exist") from err
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise InputError(f"truth file {truth_path} cannot be read as JSON: {err}") from err
    if not isinstance(truth, dict):
        raise InputError(f"truth file {truth_path} is not a truckloc truth file")
    site = load_site(site_path)
    r = site.sampling.probe_radius if radius is None else radius
    return geometry_from_truth(truth, site.roi.corners, site.arm.transform, r)

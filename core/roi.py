"""The parking rectangle (paper section 2.B): clip the levelled scan to the ROI polygon and to
heights above the ground, and name the truck's layout {side, rear} relative to the scanner."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.arrays import rows
from core.cloud import Cloud, box_indices
from core.errors import InputError
from core.ground import Levelling, convex_polygon, inside_convex
from core.site import LayoutConfig
from core.site_messages import M_LAYOUT_CONTRADICTS, M_ROI_AREA


@dataclass(frozen=True)
class RoiFrame:
    """The ROI in the site frame, with local axes: ``along`` its long side, ``across`` its short."""

    polygon: np.ndarray  # (4, 2) counter-clockwise, site frame
    centre: np.ndarray  # (2,)
    along: np.ndarray  # (2,) unit
    across: np.ndarray  # (2,) unit, along turned +90 deg
    half_length: float
    half_width: float

    def to_local(self, xy: np.ndarray) -> np.ndarray:
        basis = np.column_stack([self.along, self.across])
        return np.asarray(xy) @ basis - self.centre @ basis  # no (N, 2) temporary

    def to_site(self, ab: np.ndarray) -> np.ndarray:
        ab = np.asarray(ab, dtype=np.float64)
        return self.centre + ab[..., :1] * self.along + ab[..., 1:2] * self.across


def roi_frame(corners_site: np.ndarray) -> RoiFrame:
    """Local axes of the picked parking rectangle (corners (4, 2) or (4, 3), site frame)."""
    poly = convex_polygon(np.asarray(corners_site, dtype=np.float64)[:, :2])
    area = 0.5 * abs(
        float(np.sum(poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1]))
    )
    if poly.shape[0] < 3 or area < 1.0:
        raise InputError.of(M_ROI_AREA, area=area)
    edges = np.roll(poly, -1, axis=0) - poly
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    along = edges[np.argmax(lengths)] / lengths.max()
    if along[1] < 0 or (abs(along[1]) < 1e-12 and along[0] < 0):
        along = -along
    across = np.array([-along[1], along[0]])
    centre = poly.mean(axis=0)
    local = (poly - centre) @ np.column_stack([along, across])
    return RoiFrame(
        polygon=poly,
        centre=centre,
        along=along,
        across=across,
        half_length=float(np.abs(local[:, 0]).max()),
        half_width=float(np.abs(local[:, 1]).max()),
    )


@dataclass(frozen=True)
class Layout:
    """Which ROI sides hold the scanned side panel and the rear panel (local unit vectors)."""

    side: str
    rear: str
    side_out: np.ndarray  # local (a, b) unit vector from the truck toward the scanner's side
    rear_out: np.ndarray  # local unit vector from the compartment toward its rear panel
    derived: bool


def derive_layout(frame: RoiFrame, config: LayoutConfig, scanner_xy: np.ndarray) -> Layout:
    """Resolve {side, rear}: from the site when given, else from where the scanner stands."""
    s = frame.to_local(np.asarray(scanner_xy, dtype=np.float64)[None, :])[0]
    side_out = np.array([0.0, 1.0 if s[1] >= 0 else -1.0])
    near_out = np.array([1.0 if s[0] >= 0 else -1.0, 0.0])

    def side_name(rear_out: np.ndarray) -> str:
        forward = -rear_out
        left = np.array([-forward[1], forward[0]])
        return "left" if float(side_out @ left) > 0 else "right"

    rear, side = config.rear, config.side
    if rear is not None:
        rear_out = near_out if rear == "near" else -near_out
        implied = side_name(rear_out)
        if side is not None and side != implied:
            raise InputError.of(M_LAYOUT_CONTRADICTS, side=side, rear=rear, implied=implied)
        return Layout(implied, rear, side_out, rear_out, derived=False)
    if side is not None:
        rear_out = near_out if side_name(near_out) == side else -near_out
        return Layout(
            side, "near" if rear_out @ near_out > 0 else "far", side_out, rear_out, derived=False
        )
    return Layout(side_name(near_out), "near", side_out, near_out, derived=True)


@dataclass(frozen=True)
class RoiPoints:
    """The scan's points inside the ROI prism, site frame, with how many there were."""

    xyz: np.ndarray  # (M, 3) float32 site frame
    n_in_polygon: int


def crop_roi(
    cloud: Cloud, levelling: Levelling, frame: RoiFrame, min_height: float, max_height: float
) -> RoiPoints:
    """Points inside the ROI polygon with min_height <= z <= max_height (site frame)."""
    prism = np.array([[x, y, z] for x, y in frame.polygon for z in (min_height, max_height)])
    box = levelling.to_scanner(prism)
    lo, hi = box.min(axis=0), box.max(axis=0)
    sub = np.take(cloud.xyz, box_indices(cloud.xyz, lo, hi), axis=0)
    rot = levelling.rotation.astype(np.float32)
    site = sub @ rot.T + levelling.translation.astype(np.float32)
    inside = inside_convex(site[:, :2], frame.polygon)
    n_poly = int(np.count_nonzero(inside))
    z = site[:, 2]
    keep = inside & (z >= min_height) & (z <= max_height)
    return RoiPoints(xyz=rows(site, keep), n_in_polygon=n_poly)

"""Which points of a located result go to the arm, refused before anything is written when the
result is not ok, holds none, or does not hold together (a hand-edited or corrupted file must
never steer the probe into a panel or outside the truck)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from core.errors import InputError
from hardware.arm import registers as rm

RESULT_SCHEMA_VERSION = 1
INSIDE_TOLERANCE = 0.001  # m a sampling point may sit past the compartment outline (rounding)
PLANE_TOLERANCE = 0.10  # m a sampling point may sit off the corners' ground plane
PARALLELOGRAM_TOLERANCE = 0.01  # m between c4 and c2 + c3 - c1
RIGID_TOLERANCE = 0.005  # m between a distance in the scanner frame and the same in the arm frame


def _triples(value: Any, name: str, what: str) -> np.ndarray:
    """A list of finite [x, y, z] numbers as an (K, 3) array; InputError otherwise."""
    if not isinstance(value, list) or not all(isinstance(p, list) for p in value):
        raise InputError(f"{name}: {what} must be a list of [x, y, z] points")
    for p in value:
        if len(p) != 3 or any(isinstance(c, bool) or not isinstance(c, int | float) for c in p):
            raise InputError(f"{name}: {what} must be finite [x, y, z] triples of numbers")
    arr = np.array(value, dtype=np.float64).reshape(-1, 3)
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name}: {what} must be finite [x, y, z] triples of numbers")
    return arr


def _check_inside(points: np.ndarray, corners: np.ndarray, name: str) -> None:
    """Every point inside the parallelogram c1, c2, c3, c4 (c4 = c2 + c3 - c1), near its plane."""
    c1, c2, c3, c4 = corners
    if np.linalg.norm(c4 - (c2 + c3 - c1)) > PARALLELOGRAM_TOLERANCE:
        raise InputError(f"{name}: corners are not the contract's c1..c4 (c4 != c2 + c3 - c1)")
    e1, e2 = c2 - c1, c3 - c1
    lengths = np.array([np.linalg.norm(e1), np.linalg.norm(e2)])
    normal = np.cross(e1, e2)
    if lengths.min() < 0.1 or np.linalg.norm(normal) < 1e-3 * lengths.prod():
        raise InputError(f"{name}: corners do not span a compartment")
    basis = np.column_stack([e1, e2])
    st, *_ = np.linalg.lstsq(basis, (points - c1).T, rcond=None)
    off_plane = np.linalg.norm(points - c1 - (basis @ st).T, axis=1)
    along = st.T * lengths  # metres from c1 along c1->c2 and c1->c3
    outside = (along < -INSIDE_TOLERANCE) | (along > lengths + INSIDE_TOLERANCE)
    bad = np.flatnonzero(outside.any(axis=1) | (off_plane > PLANE_TOLERANCE))
    if bad.size:
        k = int(bad[0])
        raise InputError(
            f"{name}: sampling point {k + 1} lies outside the compartment's corners; "
            "nothing was sent to the arm"
        )


def _check_rigid(scanner: np.ndarray, arm: np.ndarray, name: str) -> None:
    """The arm points must be the scanner points moved rigidly (same distances between them)."""
    d_scanner = np.linalg.norm(scanner[:, None, :] - scanner[None, :, :], axis=2)
    d_arm = np.linalg.norm(arm[:, None, :] - arm[None, :, :], axis=2)
    if np.abs(d_scanner - d_arm).max(initial=0.0) > RIGID_TOLERANCE:
        raise InputError(
            f"{name}: sampling_points_arm are not sampling_points moved rigidly into the arm "
            "frame (edited by hand?); nothing was sent to the arm"
        )


def plan_points(result: Mapping[str, Any], name: str = "the result") -> np.ndarray:
    """(K, 3) arm-frame points to send (``sampling_points_arm``). InputError unless ``ok`` is
    true, the result is of this schema, holds 1..32 finite points inside its four corners, and its
    arm points are its scanner points moved rigidly; scanner-frame points are never sent, since
    the arm would take them for its own frame."""
    if "ok" not in result:
        raise InputError(
            f'{name} is not a truckloc result file (it has no "ok" key; truckloc locate --json '
            "or truckloc scan --site writes one); nothing was sent to the arm"
        )
    if result.get("ok") is not True:
        why = result.get("error") or "no reason given"
        raise InputError(f"{name} is not ok ({why}); nothing was sent to the arm")
    version = result.get("schema_version", RESULT_SCHEMA_VERSION)
    if isinstance(version, bool) or version != RESULT_SCHEMA_VERSION:
        raise InputError(
            f"{name} has schema_version {version!r}; this truckloc reads "
            f"{RESULT_SCHEMA_VERSION}. Nothing was sent to the arm"
        )
    if result.get("error") not in (None, ""):
        raise InputError(
            f"{name} says ok but also gives an error ({result.get('error')}); "
            "nothing was sent to the arm"
        )
    raw = result.get("sampling_points")
    if raw is None or (isinstance(raw, list) and not raw):
        raise InputError(f"{name} holds no sampling points; nothing was sent to the arm")
    scanner = _triples(raw, name, "sampling_points")
    if not 1 <= len(scanner) <= rm.MAX_POINTS:
        raise InputError(
            f"{name} holds {len(scanner)} sampling points; a plan takes 1..{rm.MAX_POINTS}. "
            "Nothing was sent to the arm"
        )
    if result.get("corners") is None:
        raise InputError(
            f"{name} has no corners, so its sampling points cannot be checked; "
            "nothing was sent to the arm"
        )
    corners = _triples(result.get("corners"), name, "corners")
    if len(corners) != 4:
        raise InputError(f"{name}: corners must be 4 points, got {len(corners)}")
    _check_inside(scanner, corners, name)
    raw_arm = result.get("sampling_points_arm")
    if raw_arm is None:
        raise InputError(
            f"{name} has no arm-frame points: set [arm] transform in the site file (the identity "
            "when the arm works in the site frame) and locate again; nothing was sent to the arm"
        )
    arm = _triples(raw_arm, name, "sampling_points_arm")
    if len(arm) != len(scanner):
        raise InputError(
            f"{name} has {len(arm)} arm-frame points for {len(scanner)} sampling points; "
            "nothing was sent to the arm"
        )
    _check_rigid(scanner, arm, name)
    return arm


def plan_depths(
    result: Mapping[str, Any], count: int, name: str = "the result"
) -> np.ndarray | None:
    """(K, 2) arm-frame surface z and depth limit z for the DEPTH block, from the result's
    ``sampling_surface_arm`` and ``sampling_depth_limit_arm``; None for a result made before
    them. InputError when they are present but do not match the points."""
    surface, limit = result.get("sampling_surface_arm"), result.get("sampling_depth_limit_arm")
    if surface is None and limit is None:
        return None
    if surface is None or limit is None:
        raise InputError(
            f"{name} gives only one of sampling_surface_arm and sampling_depth_limit_arm; "
            "nothing was sent to the arm"
        )
    s = _triples(surface, name, "sampling_surface_arm")
    d = _triples(limit, name, "sampling_depth_limit_arm")
    if len(s) != count or len(d) != count:
        raise InputError(
            f"{name} has surface and depth heights for {len(s)} and {len(d)} points, but "
            f"{count} sampling points; nothing was sent to the arm"
        )
    if np.any(d[:, 2] >= s[:, 2]):
        k = int(np.flatnonzero(d[:, 2] >= s[:, 2])[0])
        raise InputError(
            f"{name}: sampling point {k + 1}'s depth limit is not below its grain surface; "
            "nothing was sent to the arm"
        )
    return np.column_stack([s[:, 2], d[:, 2]])

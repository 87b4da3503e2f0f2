"""A test scan: its coverage and largest gap, and the mount's roll read from the ground, which
each half of the LiDAR's spin sees once per motor turn: a roll error tilts the two views of the
ground apart (one up, one down with distance), so the roll that lays them on one plane is read.

A flat ground does not show the mount's pitch, yaw or offset (to first order they move the
ground along itself); a quick mount fit on the whole turn (the two halves laid on each other,
as ``truckloc calibrate-mount`` does) reads the pitch and offset from the walls."""

from __future__ import annotations

import dataclasses
import math
import threading

import numpy as np
from scipy.optimize import minimize_scalar

from core.errors import TruckLocError
from core.mount_fit import MountFitConfig
from hardware.assembly import assemble_scan
from hardware.check.report import CheckStep, failed, passed, skipped
from hardware.mount import LidarMount, lidar_to_scanner
from hardware.scanslice import ScanSlice
from hardware.station_settings import Station

DEV = "scan"
ROLL_LIMIT_DEG = 0.1
HALVES = "mount (two halves)"
HALVES_ANGLE_DEG = 0.05  # 1.3 cm at 15 m; the quick fit itself is good to about 0.01
HALVES_OFFSET_MM = 5.0
MAX_GROUND_POINTS = 40_000
QUICK_FIT = MountFitConfig(max_points=200_000, fine_rematches=0)  # a few seconds


def lidar_points(s: ScanSlice) -> tuple[np.ndarray, np.ndarray] | None:
    """A slice's LiDAR-frame points and motor angles: kept by the real scanner (keep_lidar) or
    rebuilt from the simulator's ray data (azimuth, range, laser)."""
    if "lidar_xyz" in s.info:
        return s.info["lidar_xyz"], s.info["angles"]
    if {"azimuth", "range", "laser", "motor_angle"} <= set(s.info):
        from hardware.sim.lidar import VLP16_ELEVATION_DEG

        w = np.radians(VLP16_ELEVATION_DEG[s.info["laser"]])
        a, r = s.info["azimuth"], s.info["range"]
        xyz = np.c_[r * np.cos(w) * np.sin(a), r * np.cos(w) * np.cos(a), r * np.sin(w)]
        return xyz, np.asarray(s.info["motor_angle"], dtype=np.float64)
    return None


def _plane(p: np.ndarray) -> tuple[np.ndarray, float, float]:
    """Least-squares plane (unit normal with +z, offset d: n.p + d = 0) and its RMS residual."""
    c = p.mean(axis=0)
    _, _, vt = np.linalg.svd(p - c, full_matrices=False)
    n = vt[2] if vt[2, 2] >= 0 else -vt[2]
    r = (p - c) @ n
    return n, float(-n @ c), float(np.sqrt(np.mean(r**2)))


def ground_indices(xyz: np.ndarray, band: float) -> np.ndarray:
    """Points within ``band`` of the ground: a plane through the lowest point of each 1 m cell
    between 2 and 25 m out, refitted on its inliers."""
    rho = np.hypot(xyz[:, 0], xyz[:, 1])
    near = np.flatnonzero((rho > 2.0) & (rho < 25.0))
    if near.size < 100:
        return np.zeros(0, dtype=np.int64)
    cell = np.floor(xyz[near, :2]).astype(np.int64)
    key = (cell[:, 0] + 1000) * 4000 + (cell[:, 1] + 1000)
    order = np.lexsort((xyz[near, 2], key))
    first = np.r_[True, key[order][1:] != key[order][:-1]]
    low = xyz[near[order[first]]]
    keep = np.ones(len(low), dtype=bool)
    for _ in range(4):
        n, d, _rms = _plane(low[keep])
        keep = np.abs(low @ n + d) < 0.15
    dist = np.abs(xyz[near] @ n + d)
    return near[dist < band]


def read_roll(
    lidar: np.ndarray, angles: np.ndarray, mount: LidarMount
) -> tuple[float, float, float]:
    """(roll error, rad; joint-plane RMS before and after, m) of ground points in the LiDAR
    frame: the roll added to ``mount`` that lays both halves of the spin on one plane (the
    mount's rotation Rz Ry Rx(roll + delta) N, with Rx(delta) applied elementwise)."""
    from hardware.mount import rotation_from_rpy

    u = lidar @ (rotation_from_rpy(mount.roll, 0.0, 0.0) @ mount.nominal).T
    outer = rotation_from_rpy(0.0, mount.pitch, mount.yaw)
    t = mount.translation
    c, s = np.cos(angles), np.sin(angles)

    def rms(delta: float) -> float:
        cd, sd = math.cos(delta), math.sin(delta)
        y = cd * u[:, 1] - sd * u[:, 2]
        z = sd * u[:, 1] + cd * u[:, 2]
        v = [outer[k, 0] * u[:, 0] + outer[k, 1] * y + outer[k, 2] * z + t[k] for k in range(3)]
        p = np.column_stack((c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]))
        return _plane(p)[2]

    best = minimize_scalar(
        rms, bounds=(-math.radians(2.0), math.radians(2.0)), method="bounded",
        options={"xatol": 1e-6},
    )  # fmt: skip
    return float(best.x), rms(0.0), float(best.fun)


def mount_roll_step(slices: list[ScanSlice], station: Station) -> CheckStep:
    parts = [lidar_points(s) for s in slices]
    if not parts or any(p is None for p in parts):
        return skipped(DEV, "mount roll (ground)", "this scanner gives no LiDAR-frame points")
    lidar = np.concatenate([p[0] for p in parts if p is not None])
    angles = np.concatenate([p[1] for p in parts if p is not None])
    mount, label = station.mount.to_mount(), "[mount]"
    if slices and "mount" in slices[0].info and station.mount == type(station.mount)():
        mount, label = slices[0].info["mount"], "the simulator's mount"  # [mount] left at default
    rng = np.random.default_rng(0)
    if len(lidar) > 6 * MAX_GROUND_POINTS:  # the ground needs no more to be found
        pick = rng.choice(len(lidar), 6 * MAX_GROUND_POINTS, replace=False)
        lidar, angles = lidar[pick], angles[pick]
    delta = 0.0
    first_rms: float | None = None
    for band in (0.3, 0.06):  # coarse, then on the ground alone under the corrected mount
        m = dataclasses.replace(mount, roll=mount.roll + delta)
        idx = ground_indices(lidar_to_scanner(lidar, angles, m), band)
        if idx.size < 1000:
            return failed(
                DEV,
                "mount roll (ground)",
                f"only {idx.size} ground points found",
                "clear the lane around the scanner and scan again",
            )
        if idx.size > MAX_GROUND_POINTS:
            idx = rng.choice(idx, MAX_GROUND_POINTS, replace=False)
        step, before, after = read_roll(lidar[idx], angles[idx], m)
        first_rms = before if first_rms is None else first_rms
        delta += step
    deg = math.degrees(delta)
    set_deg = math.degrees(mount.roll)
    figure = (
        f"roll {set_deg + deg:+.3f} degrees read from the ground against {set_deg:+.3f} in "
        f"{label} ({deg:+.3f}); ground RMS {100 * (first_rms or 0.0):.1f} cm -> "
        f"{100 * after:.1f} cm"
    )
    if abs(deg) > ROLL_LIMIT_DEG:
        return failed(
            DEV,
            "mount roll (ground)",
            figure,
            "run truckloc calibrate-mount on a recording of the lane, or set [mount] "
            f"roll_deg = {set_deg + deg:.3f}",
            roll_error_deg=deg,
        )
    return passed(DEV, "mount roll (ground)", figure, roll_error_deg=deg)


def mount_halves_step(slices: list[ScanSlice], station: Station) -> CheckStep:
    """The mount the two halves of the LiDAR's spin show against the one the scan was assembled
    with: a quick mount fit (core.mount_fit, coarse pass only), so the pitch and offset, which a
    flat ground hides, are checked too; the halves' separation before and after."""
    from core.mount_fit import MountPose, fit_mount

    parts = [lidar_points(s) for s in slices]
    if not parts or any(p is None for p in parts):
        return skipped(DEV, HALVES, "this scanner gives no LiDAR-frame points")
    lidar = np.concatenate([p[0] for p in parts if p is not None])
    angles = np.concatenate([p[1] for p in parts if p is not None])
    mount, label = station.mount.to_mount(), "[mount]"
    if slices and "mount" in slices[0].info and station.mount == type(station.mount)():
        mount, label = slices[0].info["mount"], "the simulator's mount"  # [mount] left at default
    pose = MountPose(mount.roll, mount.pitch, mount.yaw, mount.offset, mount.nominal)
    try:
        fit = fit_mount(lidar, angles, start=pose, config=QUICK_FIT)
    except TruckLocError as err:
        return failed(DEV, HALVES, str(err), "clear the lane around the scanner and scan again")
    d_roll = math.degrees(fit.pose.roll - pose.roll)
    d_pitch = math.degrees(fit.pose.pitch - pose.pitch)
    d_xy = 1000.0 * np.subtract(fit.pose.offset[:2], pose.offset[:2])
    figure = (
        f"halves {100 * fit.median_before:.2f} cm apart under {label}, "
        f"{100 * fit.median_after:.2f} cm with the mount they show: roll {d_roll:+.3f}, "
        f"pitch {d_pitch:+.3f} degrees, offset x {d_xy[0]:+.1f}, y {d_xy[1]:+.1f} mm from {label}"
    )
    values = {"roll_error_deg": d_roll, "pitch_error_deg": d_pitch,
              "offset_error_mm": [float(d_xy[0]), float(d_xy[1])],
              "halves_median_before_m": fit.median_before}  # fmt: skip
    if max(abs(d_roll), abs(d_pitch)) > HALVES_ANGLE_DEG or np.abs(d_xy).max() > HALVES_OFFSET_MM:
        return failed(
            DEV,
            HALVES,
            figure,
            f"more than {HALVES_ANGLE_DEG:g} degrees or {HALVES_OFFSET_MM:g} mm off: run "
            "truckloc calibrate-mount on a recording of the lane (truckloc scan keeps one)",
            **values,
        )
    return passed(DEV, HALVES, figure, **values)


def check_scan(station: Station, stop: threading.Event | None = None) -> list[CheckStep]:
    """One scan through the station's own scanner, then its coverage, gap and mount roll."""
    from hardware.factory import open_scanner

    names = ("coverage", "largest gap", "mount roll (ground)", HALVES)
    st = station
    if station.lidar.source == "sim":  # nobody needs to wait for a simulated motor
        st = dataclasses.replace(station, sim=dataclasses.replace(station.sim, realtime=0.0))
    scanner = open_scanner(st)
    if hasattr(scanner, "keep_lidar"):
        scanner.keep_lidar = True  # type: ignore[attr-defined]
    if hasattr(scanner, "record"):
        scanner.record = False  # type: ignore[attr-defined]
    try:
        scanner.connect()
        slices = list(scanner.scan_slices(stop or threading.Event()))
    except TruckLocError as err:
        return [
            failed(
                DEV,
                "coverage",
                f"the scan failed: {err}",
                "fix the LiDAR and drive steps above first",
            ),
            *[skipped(DEV, n, "no scan") for n in names[1:]],
        ]
    finally:
        scanner.disconnect()
    cloud = assemble_scan(slices, strict=False, max_lost_fraction=station.lidar.max_lost_fraction)
    cov = cloud.metadata["coverage"]
    figure = (
        f"{cov['turn_deg']:.1f} of 360 degrees, {len(cloud):,} points, {cov['lost_packets']} "
        f"lost packets"
    )
    problems = [p for p in cov["problems"] if "gap" not in p]
    steps = [
        failed(DEV, "coverage", figure, "; ".join(problems))
        if problems
        else passed(DEV, "coverage", figure, turn_deg=cov["turn_deg"])
    ]
    gap = cov["max_gap_deg"]
    limit = max(2.0, 1.6 * cov["slice_step_deg"])
    figure = f"{gap:.2f} degrees between slices (usual step {cov['slice_step_deg']:.2f})"
    steps.append(
        failed(
            DEV,
            "largest gap",
            figure,
            "packets or encoder readings stopped for a while: "
            "see the LiDAR lost packets and drive jitter steps",
        )
        if gap > limit
        else passed(DEV, "largest gap", figure, max_gap_deg=gap)
    )
    steps.append(mount_roll_step(slices, station))
    steps.append(mount_halves_step(slices, station))
    return steps

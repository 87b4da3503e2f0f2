"""Mount calibration on simulated recordings: the simulated LiDAR sits off its nominal seat by
up to 1 degree in roll, pitch and yaw and 3 cm in offset, the station's [mount] says nominal;
each turn is written as a raw recording and calibrated through ``calibrate_recording`` (the live
scanner's path). Prints found vs true, the halves' separation before and after, time per fit,
and the corner errors of the scan assembled with the found mount against the true one.

Yaw and the offset along the motor axis are not observable from a recording (they turn and lift
the whole cloud); a site is set up on scans assembled with the station's mount, so the scan with
the found mount is scored against the truth turned and lifted the same way (the site too).

    .venv/bin/python bench/mount.py [--n 20] [--density 0.3] [--seed 0]
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from core.locate import locate
from core.site import Site
from hardware.mount import LidarMount
from hardware.mount_calibration import calibrate_mount, pose_of, recording_turn
from hardware.recording import assemble_recording, load_recording
from hardware.sim import make_scene
from hardware.sim.recording import write_sim_recording
from hardware.sim.truth import site_of, truth_of
from hardware.station_settings import MountSettings, Station

ANGLE_TARGET_DEG = 0.02
OFFSET_TARGET_M = 0.005
CORNER_TOLERANCE = 0.05


def gauge(points: np.ndarray, dyaw: float, dz: float) -> np.ndarray:
    """Points turned by ``dyaw`` about the motor axis and lifted by ``dz``."""
    c, s = math.cos(dyaw), math.sin(dyaw)
    p = np.asarray(points, dtype=np.float64)
    return np.column_stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1], p[:, 2] + dz])


def site_in_gauge(site: Site, dyaw: float, dz: float) -> Site:
    ground = dataclasses.replace(site.ground, patch=gauge(site.ground.patch, dyaw, dz))
    roi = dataclasses.replace(site.roi, corners=gauge(site.roi.corners, dyaw, dz))
    return dataclasses.replace(site, ground=ground, roi=roi)


def corner_errors(cloud, site: Site, truth_corners: np.ndarray) -> np.ndarray | None:  # type: ignore[no-untyped-def]
    result = locate(cloud, site)
    if not result.ok:
        return None
    truth_site = result.levelling.to_site(truth_corners)[:, :2]
    return np.linalg.norm(result.corners_site - truth_site, axis=1)


def random_mount(rng: np.random.Generator) -> LidarMount:
    roll, pitch, yaw = np.radians(rng.uniform(-1.0, 1.0, 3))
    off = rng.uniform(-0.03, 0.03, 3)
    return LidarMount(offset=tuple(float(v) for v in off), roll=roll, pitch=pitch, yaw=yaw)


def run_case(k: int, rng: np.random.Generator, density: float, work: Path) -> dict:
    true = random_mount(rng)
    assumed = MountSettings()  # typed in as nominal
    scene = make_scene("random", seed=1000 + k, mount=true, assumed_mount=assumed.to_mount())
    station = Station()
    path = write_sim_recording(scene, work, station, density=density, name=f"rec{k}")
    rec = load_recording(path)
    q, theta = recording_turn(rec)
    cal = calibrate_mount(q, theta, assumed)
    fit, found = cal.fit, pose_of(cal.after)
    dyaw, dz = found.yaw - true.yaw, found.offset[2] - true.offset[2]
    c, s = math.cos(dyaw), math.sin(dyaw)
    tx, ty = true.offset[0], true.offset[1]
    expect = (c * tx - s * ty, s * tx + c * ty)  # the true offset in the found mount's gauge
    truth = truth_of(scene)
    site = site_of(scene)
    err_true = corner_errors(assemble_recording(rec, true), site, truth.corners)
    err_found = corner_errors(
        assemble_recording(rec, cal.after),
        site_in_gauge(site, dyaw, dz),
        gauge(truth.corners, dyaw, dz),
    )
    err_start = corner_errors(
        assemble_recording(rec, assumed),
        site_in_gauge(site, -true.yaw, -true.offset[2]),
        gauge(truth.corners, -true.yaw, -true.offset[2]),
    )
    return {
        "true": true,
        "d_roll": math.degrees(found.roll - true.roll),
        "d_pitch": math.degrees(found.pitch - true.pitch),
        "d_yaw": math.degrees(dyaw),
        "d_x": found.offset[0] - expect[0],
        "d_y": found.offset[1] - expect[1],
        "before": fit.median_before,
        "after": fit.median_after,
        "seconds": fit.seconds,
        "points": len(q),
        "corner_start": err_start,
        "corner_true": err_true,
        "corner_found": err_found,
    }


def _cm(err: np.ndarray | None) -> str:
    return "  refused" if err is None else f"{100 * err.max():9.2f}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=20, help="simulated recordings")
    ap.add_argument("--density", type=float, default=0.3, help="share of the firings simulated")
    ap.add_argument("--seed", type=int, default=0, help="seed of the mounting errors")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    print(
        f"{args.n} simulated recordings at density {args.density:g}; errors up to 1 deg, 3 cm; "
        "[mount] nominal before\n"
        "  k  true roll pitch  yaw (deg)  offset (mm)       | found-true: roll   pitch    "
        "x mm  y mm | halves cm before after | fit s | max corner err cm: nominal true found"
    )
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-mount-") as tmp:
        for k in range(args.n):
            t0 = time.perf_counter()
            r = run_case(k, rng, args.density, Path(tmp))
            rows.append(r)
            t = r["true"]
            off = " ".join(f"{1000 * v:+5.1f}" for v in t.offset)
            print(
                f"{k:3d} {math.degrees(t.roll):+6.3f} {math.degrees(t.pitch):+6.3f} "
                f"{math.degrees(t.yaw):+6.3f}  {off} | {r['d_roll']:+8.4f} {r['d_pitch']:+8.4f} "
                f"{1000 * r['d_x']:+5.1f} {1000 * r['d_y']:+5.1f} | {100 * r['before']:6.2f} "
                f"{100 * r['after']:5.2f} | {r['seconds']:5.1f} |"
                f"{_cm(r['corner_start'])}{_cm(r['corner_true'])}{_cm(r['corner_found'])}"
                f"   ({time.perf_counter() - t0:.0f} s in all)",
                flush=True,
            )
    ang = np.array([[r["d_roll"], r["d_pitch"]] for r in rows])
    off = np.array([[r["d_x"], r["d_y"]] for r in rows])
    worst_roll, worst_pitch = np.abs(ang).max(axis=0)
    print(
        f"\nroll: max |error| {worst_roll:.4f} deg, pitch: {worst_pitch:.4f}"
        f" deg (target {ANGLE_TARGET_DEG}); within target: "
        f"{int(np.sum(np.abs(ang).max(axis=1) <= ANGLE_TARGET_DEG))} of {len(rows)}"
    )
    print(
        f"offset x, y: max |error| {1000 * np.abs(off).max():.1f} mm (target "
        f"{1000 * OFFSET_TARGET_M:g}); within: "
        f"{int(np.sum(np.abs(off).max(axis=1) <= OFFSET_TARGET_M))} of {len(rows)}"
    )
    print(
        "yaw and offset z: not observable, kept at [mount] (errors up to "
        f"{max(abs(r['d_yaw']) for r in rows):.3f} deg left to the site's calibration)"
    )
    print(
        f"halves apart (median): before {100 * np.median([r['before'] for r in rows]):.2f} cm, "
        f"after {100 * np.median([r['after'] for r in rows]):.2f} cm; fit "
        f"{np.median([r['seconds'] for r in rows]):.1f} s median, "
        f"{max(r['seconds'] for r in rows):.1f} s max, "
        f"{np.median([r['points'] for r in rows]) / 1e6:.2f} M points"
    )
    for name in ("corner_start", "corner_true", "corner_found"):
        errs = [r[name] for r in rows]
        ok = [e for e in errs if e is not None]
        good = sum(1 for e in ok if e.max() <= CORNER_TOLERANCE)
        worst = max((e.max() for e in ok), default=float("nan"))
        label = {"corner_start": "nominal", "corner_true": "true", "corner_found": "found"}[name]
        print(
            f"corners with the {label} mount: {len(ok)} located, {good} within "
            f"{100 * CORNER_TOLERANCE:g} cm, worst {100 * worst:.2f} cm"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())

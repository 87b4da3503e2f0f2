"""``truckloc calibrate-ground SCAN --site SITE``: fit the ground plane once on a scan and store
it in the site file, so every later ``locate`` levels the same way and skips the fit."""

from __future__ import annotations

import argparse
from pathlib import Path

NAME = "calibrate-ground"
HELP = "Fit the ground plane to the site's ground patch in a scan and write it into the site file."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scan", type=Path, help="scan file: .pcd, .ply, .las, .laz, .npy or .npz")
    parser.add_argument(
        "--site", type=Path, required=True, help="site file (TOML), updated in place"
    )
    parser.add_argument("--dry-run", action="store_true", help="print the fit, do not write")


def run(args: argparse.Namespace) -> int:
    from core.errors import InputError
    from core.formats import load_cloud
    from core.ground import calibrate_ground
    from core.site import load_site, save_site

    site = load_site(args.site)
    cloud = load_cloud(args.scan)
    site.ground.normal = None
    site.ground.offset = None
    fit = calibrate_ground(cloud, site)
    print(
        f"ground tilt {fit.tilt_deg:.3f} deg, fit RMS {100 * fit.rms:.2f} cm, "
        f"{fit.n_points} points used"
    )
    n = fit.normal
    print(f"normal [{n[0]:.6f}, {n[1]:.6f}, {n[2]:.6f}], offset {fit.offset:.4f} m")
    if args.dry_run:
        return 0
    site.ground.normal = fit.normal
    site.ground.offset = fit.offset
    try:
        save_site(site, args.site)
    except OSError as err:
        raise InputError(f"cannot write {args.site}: {err.strerror or err}") from err
    print(f"written to {args.site}")
    return 0

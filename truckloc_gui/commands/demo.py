"""``truckloc demo``: the main job on the built-in simulated station, so a new user sees the whole
station work (scan, locate, check against the truth) without any device attached."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

from core.errors import InputError

NAME = "demo"
HELP = (
    "Run the station on the built-in simulator: open the window when a display is available; "
    "otherwise simulate, locate and check a truck against its ground truth, then run the "
    "window's operator flow (scan, locate, send to the simulated arm) headless and save a "
    "screenshot."
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("truckloc-demo"), help="output folder")
    parser.add_argument("--truck", default="table1-1", help="truck preset (see truckloc simulate)")
    parser.add_argument("--seed", type=int, default=1, help="scene seed")
    parser.add_argument(
        "--density", type=float, default=1.0, help="fraction of the LiDAR firings kept (0, 1]"
    )
    parser.add_argument(
        "--headless", action="store_true", help="never open a window, even with a display"
    )
    parser.add_argument(
        "--no-station",
        action="store_true",
        help="headless: skip the window's operator flow (no screenshot), files only",
    )


def _has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def run(args: argparse.Namespace) -> int:
    if not 0.0 < args.density <= 1.0:
        raise InputError(f"--density must be in (0, 1], got {args.density}")
    if args.seed < 0:
        raise InputError(f"--seed must be 0 or more, got {args.seed}")
    if _has_display() and not args.headless:
        from truckloc_gui.app import main as gui_main

        print(history_note())
        return gui_main([])
    code = run_headless_pipeline(args.out, truck=args.truck, seed=args.seed, density=args.density)
    if code != 0 or args.no_station:
        return code
    from truckloc_gui.app import run_demo

    print("running the station's operator flow headless (scan, locate, send to the arm) ...")
    code = run_demo(args.out / "station", headless=True)
    print(history_note())
    return code


def history_note() -> str:
    """Where the simulated station's runs are recorded, and how to list them."""
    from hardware.station import default_station_path, load_station
    from truckloc_gui.records_view.location import history_location

    path = default_station_path()
    where = history_location(load_station(path), path).url.removeprefix("sqlite:///")
    return (
        f"  history:    the simulated station's runs are recorded in {where}; "
        "list them with: truckloc history --sim"
    )


def run_headless_pipeline(out: Path, *, truck: str, seed: int, density: float) -> int:
    """Simulate one truck, write scan, site and truth, locate it and compare with the truth."""
    from core.locate import locate, write_result_json
    from hardware.sim import make_scene, simulate_scan, write_outputs

    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(f"cannot create the output folder {out}: {err.strerror}") from err

    t0 = time.perf_counter()
    scene = make_scene(truck, seed=seed)  # its load and parking drawn, as at the station
    sim = simulate_scan(scene, density=density, seed=seed)
    t_sim = time.perf_counter() - t0
    paths = write_outputs(sim, out)
    print(f"simulated {truck} (seed {seed}): {len(sim.cloud):,} points in {t_sim:.1f} s")
    for label, path in paths.items():
        print(f"  wrote {label:<6} {path}")

    result = locate(sim.cloud, sim.site)
    result_path = out / "result.json"
    write_result_json(result, result_path)
    print(f"  wrote result {result_path}")
    method_s = sum(result.timings.values())
    if not result.ok:
        print(f"truckloc: not localized: {result.error}", file=sys.stderr)
        return 3

    err = np.linalg.norm(result.corners - sim.truth.corners, axis=1)
    print(
        f"located in {method_s:.2f} s: length {result.length:.3f} m "
        f"(truth {sim.truth.length:.3f}), width {result.width:.3f} m (truth {sim.truth.width:.3f})"
    )
    print(
        "corner errors vs truth: "
        + ", ".join(f"c{i + 1} {e * 100:.1f} cm" for i, e in enumerate(err))
    )
    print(f"{len(result.sampling_points)} sampling points, seed {result.seed}")
    summary = {"truth_corner_error_m": err.tolist(), "scan_points": len(sim.cloud)}
    (out / "demo-summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    return 0

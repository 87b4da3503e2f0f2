"""``truckloc simulate``: a scan of a simulated truck with its site file and truth, so the method
can be tried, scored and demonstrated with no scanner attached."""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from core.errors import InputError
from hardware.sim import HARD_CASES, TRUCK_PRESETS, make_scene, simulate_scan, write_outputs
from hardware.sim.obstacles import OBSTACLE_CASES
from hardware.sim.output import prepare_out_dir
from hardware.sim.scene import check_choices

NAME = "simulate"
HELP = (
    "Simulate the rotating scanner's 40 s scan of a parked truck and write scan.pcd, "
    "site.toml and truth.json."
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    trucks = ", ".join([*TRUCK_PRESETS, "random"])
    parser.add_argument(
        "--truck", default="table1-1", metavar="NAME", help=f"truck preset: {trucks}"
    )
    parser.add_argument("--seed", type=int, default=0, help="seed of the scene and the scan")
    parser.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder")
    parser.add_argument(
        "--density",
        type=float,
        default=1.0,
        metavar="F",
        help="fraction of the LiDAR firings kept, uniform over the 40 s, in (0, 1]",
    )
    parser.add_argument("--side", choices=("left", "right"), help="truck side facing the scanner")
    parser.add_argument("--rear", choices=("near", "far"), help="rear panel near or far end")
    parser.add_argument(
        "--hard",
        nargs="+",
        action="extend",
        default=[],
        metavar="CASE",
        help=f"hard cases: {', '.join(HARD_CASES + OBSTACLE_CASES)}",
    )


def run(args: argparse.Namespace) -> int:
    density = float(args.density)
    if math.isnan(density) or not 0.0 < density <= 1.0:
        raise InputError(f"--density must be in (0, 1], got {args.density}")
    if args.seed < 0:
        raise InputError(f"--seed must be 0 or more, got {args.seed}")
    check_choices(args.truck, args.side, args.rear, args.hard)
    out = prepare_out_dir(args.out)

    t0 = time.perf_counter()
    scene = make_scene(args.truck, args.seed, side=args.side, rear=args.rear, hard=args.hard)
    sim = simulate_scan(scene, density=density, seed=args.seed)
    seconds = time.perf_counter() - t0
    if len(sim.cloud) == 0:
        raise InputError(
            f"--density {density:g} keeps no LiDAR returns of the 40 s scan; nothing was written"
        )
    paths = write_outputs(sim, out)

    meta, spec, truth = sim.cloud.metadata, scene.spec, sim.truth
    hard = ", ".join(scene.hard) or "none"
    print(
        f"simulated {spec.name} (seed {args.seed}): compartment {truth.length:.3f} m long, "
        f"{truth.width:.3f} m wide; {scene.side} side towards the scanner, rear {scene.rear}; "
        f"hard cases: {hard}"
    )
    print(
        f"{meta['firings']:,} firings (density {density:g}) -> {len(sim.cloud):,} points "
        f"in {seconds:.1f} s"
    )
    for label, path in paths.items():
        print(f"wrote {label:<5} {path}")
    return 0

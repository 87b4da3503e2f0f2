"""``truckloc simulate``: a scan of a simulated truck with its site file and truth, so the method
can be tried, scored and demonstrated with no scanner attached."""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from core.errors import InputError
from hardware.sim import HARD_CASES, TRUCK_PRESETS, make_scene, simulate_scan, write_outputs
from hardware.sim.loads import LOAD_KINDS
from hardware.sim.obstacles import OBSTACLE_CASES
from hardware.sim.output import prepare_out_dir
from hardware.sim.parking import PARKING_MODES, ParkingChoice
from hardware.sim.scene import Scene, check_choices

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
    parser.add_argument(
        "--out", type=Path, required=True, metavar="DIR", help="output folder (new or empty)"
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="write into a folder that holds files (its old result.json is removed)",
    )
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
    parser.add_argument(
        "--load",
        metavar="KIND",
        help=f"the load ({', '.join(LOAD_KINDS)}); default: drawn from the seed",
    )
    parser.add_argument(
        "--dark",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="dark or wet panel spans that return few points (--no-dark: none); default: drawn",
    )
    parser.add_argument(
        "--parking",
        default="drivers",
        metavar="MODE",
        help=f"parking model ({', '.join(PARKING_MODES)}); default drivers",
    )
    parser.add_argument(
        "--stop",
        type=float,
        metavar="M",
        help="the truck's near end stops M metres short of the scanner (negative: past it)",
    )
    parser.add_argument("--askew", type=float, metavar="DEG", help="the truck's yaw to the lane")
    parser.add_argument(
        "--side-gap", type=float, metavar="M", help="pillar to the scanned side panel, metres"
    )


def run(args: argparse.Namespace) -> int:
    density = float(args.density)
    if math.isnan(density) or not 0.0 < density <= 1.0:
        raise InputError(f"--density must be in (0, 1], got {args.density}")
    if args.seed < 0:
        raise InputError(f"--seed must be 0 or more, got {args.seed}")
    parking = ParkingChoice(args.parking, args.stop, args.askew, args.side_gap)
    check_choices(args.truck, args.side, args.rear, args.hard, args.load, parking)
    _check_out(args.out, args.force)
    out = prepare_out_dir(args.out)

    t0 = time.perf_counter()
    scene = make_scene(
        args.truck,
        args.seed,
        side=args.side,
        rear=args.rear,
        hard=args.hard,
        load=args.load,
        dark=args.dark,
        parking=parking,
    )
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
    print(f"load: {describe_load(scene)}; parking: {describe_parking(scene)}")
    print(
        f"{meta['firings']:,} firings (density {density:g}) -> {len(sim.cloud):,} points "
        f"in {seconds:.1f} s"
    )
    for label, path in paths.items():
        print(f"wrote {label:<5} {path}")
    return 0


# What an earlier run may have left beside the scan that would describe another truck.
STALE_NAMES = ("result.json",)


def _check_out(out: Path, force: bool) -> None:
    """Like ``truckloc scan``: an existing folder with files is refused unless ``--force``; with
    it, a result of the old scan is removed so it cannot sit beside the new one."""
    if not out.is_dir() or not any(out.iterdir()):
        return
    if not force:
        raise InputError(
            f"--out {out} already exists and is not an empty folder; name a new one "
            "(or --force to write into it)"
        )
    for name in STALE_NAMES:
        try:
            (out / name).unlink(missing_ok=True)
        except OSError as err:
            raise InputError(f"cannot remove the old {out / name}: {err.strerror or err}") from err


def describe_load(scene: Scene) -> str:
    """One phrase: the load's kind, its heaps and dark spans."""
    load = scene.load
    if load is None:
        return "flat"
    text = load.kind
    if load.heaps:
        text += f" ({len(load.heaps)} heap{'s' if len(load.heaps) > 1 else ''})"
    if load.dark:
        text += f", {len(load.dark)} dark span{'s' if len(load.dark) > 1 else ''}"
    return text


def describe_parking(scene: Scene) -> str:
    p = scene.parked
    if p is None:
        return "legacy"
    where = "short of" if p.stop >= 0 else "past"
    return (
        f"near end {abs(p.stop):.2f} m {where} the scanner, {p.askew_deg:+.1f} deg askew, "
        f"{p.side_gap:.2f} m from the pillar"
    )

"""How fast the simulated station makes scans: a full 40 s revolution (target under 30 s here),
a --density 0.1 scan (a few seconds), and the live slice stream against real time."""

from __future__ import annotations

import argparse
import resource
import time

from hardware.sim import make_scene, simulate_scan, stream_slices


def _peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _time_scan(truck: str, seed: int, density: float, hard: list[str], load: str | None) -> None:
    scene = make_scene(truck, seed, hard=hard, load=load)
    t0 = time.perf_counter()
    sim = simulate_scan(scene, density=density, seed=seed)
    seconds = time.perf_counter() - t0
    meta = sim.cloud.metadata
    print(
        f"density {density:<4g} {truck:<10} {scene.load.kind:<9} firings {meta['firings']:>11,}  "
        f"returns {meta['returns']:>10,}  {seconds:6.2f} s  "
        f"({meta['firings'] / seconds / 1e6:.2f} M firings/s)  peak RSS {_peak_rss_mb():,.0f} MB"
    )


def _time_stream(truck: str, seed: int, seconds_of_scan: float) -> None:
    scene = make_scene(truck, seed)
    t0 = time.perf_counter()
    n = points = 0
    for s in stream_slices(scene, seed=seed):
        n += 1
        points += len(s)
        if s.t + 0.1 >= seconds_of_scan:
            break
    wall = time.perf_counter() - t0
    print(
        f"stream   {truck:<10} {n} slices ({seconds_of_scan:g} s of scan, {points:,} points) "
        f"in {wall:.2f} s: {seconds_of_scan / wall:.1f}x real time"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--truck", default="table1-1")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--hard", nargs="*", default=[], help="hard cases for the scans")
    parser.add_argument("--load", help="force the load (default: drawn from the seed)")
    args = parser.parse_args()
    _time_scan(args.truck, args.seed, 0.1, args.hard, args.load)
    _time_scan(args.truck, args.seed, 1.0, args.hard, args.load)
    _time_scan(
        args.truck, args.seed, 1.0, ["person", "dust", "tarp-bows", "bulged-side"], args.load
    )
    _time_stream(args.truck, args.seed, 5.0)


if __name__ == "__main__":
    main()

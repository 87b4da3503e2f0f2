"""Accuracy of the localization method on the simulated station: Table 1 trucks, random trucks
and every hard case (with side/rear variants), on seeds the tests do not use.

Prints per group: success rate, max and mean corner error, max length/width error, and sampling
points outside the outline shrunk by (margin - 5 cm). Run:

    .venv/bin/python bench/accuracy.py                 # full density (slow: ~5 M points a scan)
    .venv/bin/python bench/accuracy.py --density 0.2   # quick
    .venv/bin/python bench/accuracy.py --sensors       # also 20 trucks under 5 other sensor
                                                       # settings (is the method tuned to one?)
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass, replace

import numpy as np

from core.locate import locate
from core.sampling import shrink_parallelogram
from hardware.sim import HARD_CASES, make_scene, simulate_scan

SEED_BASE = 7000  # tests use seeds below 1000
TOLERANCE = 0.05


@dataclass
class Case:
    group: str
    truck: str
    seed: int
    side: str | None = None
    rear: str | None = None
    hard: tuple[str, ...] = ()
    lidar: tuple[tuple[str, float], ...] = ()  # LidarModel fields changed from the simulator's


SENSOR_VARIANTS: dict[str, dict[str, float]] = {
    "noise1.5cm": {"range_noise": 0.015},
    "noise3.5cm": {"range_noise": 0.035},
    "spin20Hz": {"spin_hz": 20.0},
    "motor2rpm": {"motor_rpm": 2.0, "duration": 30.0},
    "dropout10%": {"dropout": 0.10},
}


def cases(n_random: int, sensors: bool = False) -> list[Case]:
    out = []
    for i in range(1, 11):
        out.append(Case("table1", f"table1-{i}", SEED_BASE + i))
    for i in range(n_random):
        out.append(Case("random", "random", SEED_BASE + 100 + i))
    for j, hard in enumerate(HARD_CASES):
        for k, (side, rear) in enumerate(
            [("left", "near"), ("right", "near"), ("left", "far"), ("right", "far")]
        ):
            truck = "table1-1" if k % 2 == 0 else "table1-8"
            out.append(Case(hard, truck, SEED_BASE + 500 + 10 * j + k, side, rear, (hard,)))
    for k, (side, rear) in enumerate([("right", "near"), ("left", "far"), ("right", "far")]):
        out.append(Case("layouts", "random", SEED_BASE + 800 + k, side, rear))
    if sensors:
        trucks = [f"table1-{i}" for i in range(1, 11)] + ["random"] * 10
        for name, fields in SENSOR_VARIANTS.items():
            for i, truck in enumerate(trucks):
                lidar = tuple(fields.items())
                out.append(Case(f"sensor:{name}", truck, SEED_BASE + 300 + i, lidar=lidar))
    return out


def outside_safe_zone(points: np.ndarray, corners: np.ndarray, margin: float) -> int:
    """Sampling points (K, 2) outside the TRUE outline shrunk by margin - 5 cm."""
    inner = shrink_parallelogram(corners[0], corners[1], corners[2], max(margin - 0.05, 0.0))
    if inner is None:
        return len(points)
    origin, eu, ev = inner
    m = np.column_stack([eu, ev])
    st = np.linalg.solve(m, (points - origin).T).T
    return int(np.count_nonzero((st < -1e-9).any(axis=1) | (st > 1 + 1e-9).any(axis=1)))


def run_case(case: Case, density: float) -> dict:
    scene = make_scene(case.truck, case.seed, side=case.side, rear=case.rear, hard=case.hard)
    if case.lidar:
        scene = replace(scene, lidar=replace(scene.lidar, **dict(case.lidar)))
    sim = simulate_scan(scene, density=density, seed=case.seed)
    t0 = time.perf_counter()
    result = locate(sim.cloud, sim.site)
    elapsed = time.perf_counter() - t0
    row = {
        "case": case,
        "ok": result.ok,
        "error": result.error,
        "time": elapsed,
        "length": scene.spec.length,
        "layout": f"{scene.side}/{scene.rear}",
    }
    if result.ok:
        truth_site = result.levelling.to_site(sim.truth.corners)[:, :2]
        err = np.linalg.norm(result.corners_site - truth_site, axis=1)
        row.update(
            corner_err=err,
            length_err=abs(result.length - sim.truth.length),
            width_err=abs(result.width - sim.truth.width),
            outside=outside_safe_zone(
                result.overlay["sampling"], truth_site, sim.site.sampling.margin
            ),
        )
    return row


def summarise(group: str, rows: list[dict]) -> str:
    ok = [r for r in rows if r["ok"]]
    good = [r for r in ok if r["corner_err"].max() <= TOLERANCE]
    wrong = len(ok) - len(good)
    if ok:
        errs = np.concatenate([r["corner_err"] for r in ok])
        text = (
            f"max corner {100 * errs.max():5.1f} cm  mean {100 * errs.mean():4.1f} cm  "
            f"max dL {100 * max(r['length_err'] for r in ok):5.1f} cm  "
            f"max dW {100 * max(r['width_err'] for r in ok):4.1f} cm  "
            f"outside safe zone {sum(r['outside'] for r in ok)}"
        )
    else:
        text = "no result"
    return (
        f"{group:18s} n={len(rows):3d} ok {len(ok):3d} ({100 * len(ok) / len(rows):3.0f}%) "
        f"within 5 cm {len(good):3d} wrong-but-ok {wrong:2d} refused {len(rows) - len(ok):2d}"
        f" | {text}"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--density", type=float, default=1.0, help="scan density 0..1")
    parser.add_argument("--random", type=int, default=30, help="number of random trucks")
    parser.add_argument("--group", action="append", help="only these groups")
    parser.add_argument(
        "--sensors", action="store_true", help="add 20 trucks under each of 5 sensor settings"
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="one line per case")
    args = parser.parse_args(argv)
    rows: dict[str, list[dict]] = {}
    start = time.perf_counter()
    for case in cases(args.random, args.sensors):
        if args.group and case.group not in args.group:
            continue
        row = run_case(case, args.density)
        rows.setdefault(case.group, []).append(row)
        if args.verbose:
            c = case
            what = f"{c.group:18s} {c.truck:9s} seed {c.seed} {row['layout']:10s}"
            if row["ok"]:
                e = np.round(100 * row["corner_err"], 1)
                flag = "" if row["corner_err"].max() <= TOLERANCE else "  <-- WRONG"
                print(
                    f"{what} ok  corners cm {e} dL {100 * row['length_err']:.1f} "
                    f"dW {100 * row['width_err']:.1f} ({row['time']:.2f} s){flag}",
                    flush=True,
                )
            else:
                print(f"{what} REFUSED {row['error']}", flush=True)
    print(
        f"density {args.density}, {sum(len(v) for v in rows.values())} scenes, "
        f"{time.perf_counter() - start:.0f} s"
    )
    for group, group_rows in rows.items():
        print(summarise(group, group_rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())

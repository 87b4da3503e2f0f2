"""Accuracy of the localization method on the simulated station: Table 1 trucks, random trucks
and every hard case (with side/rear variants), on seeds the tests do not use; or on scans from
elsewhere (--external). Every simulated truck has its load (heaps, part, empty, above the rim,
flat; dark panels) and its parking (near end 3 m short of the scanner to 0.5 m past it, askew,
nearer or farther from the pillar) drawn from its seed, so every number includes them.

Prints per group: right (ok and every corner within 5 cm; an empty compartment refused as
empty with its corners within 5 cm is right too, and counted as "empty"), refused (and of
those, how many had their corners right before a later check or the sampling refused), wrong
(ok but a corner further), max and mean corner error, max length/width error, sampling points
outside the true outline shrunk by (margin - 5 cm); then the same by load kind and by where the
truck stopped, and a table of refusals by check and group. Numbers only, no pass/fail. Run:

    .venv/bin/python bench/accuracy.py                 # full density (slow: ~5 M points a scan)
    .venv/bin/python bench/accuracy.py --density 0.3 --jobs 2
    .venv/bin/python bench/accuracy.py --external ../shared/data/external
    .venv/bin/python bench/accuracy.py --group random --load heaps --stop 0.2 -v
    .venv/bin/python bench/accuracy.py --seed 7120 --seed 7545 --density 0.3 -v
    .venv/bin/python bench/accuracy.py --sensors       # also 20 trucks under 5 other sensor
                                                       # settings (is the method tuned to one?)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from accuracy_report import print_report  # the sibling modules: bench/ is run as scripts
from pools import case_pool

from core.formats import load_cloud
from core.locate import locate
from core.sampling import shrink_parallelogram
from core.site import load_site
from hardware.sim import make_scene, simulate_scan
from hardware.sim.loads import LOAD_KINDS
from hardware.sim.parking import ParkingChoice

SEED_BASE = 7000  # tests use seeds below 1000
TOLERANCE = 0.05
HARD_GROUPS = ("cab-gap", "tarp-bows", "bulged-side", "person", "dust", "rotated-roi")
LAYOUTS = [("left", "near"), ("right", "near"), ("left", "far"), ("right", "far")]
PER_HARD_GROUP = 6


@dataclass(frozen=True)
class Case:
    group: str
    truck: str
    seed: int
    side: str | None = None
    rear: str | None = None
    hard: tuple[str, ...] = ()
    dark: bool | None = None
    lidar: tuple[tuple[str, float], ...] = ()  # LidarModel fields changed from the simulator's
    folder: str = ""  # an external scan's folder


@dataclass(frozen=True)
class Forced:
    """What the command line fixes for every simulated case (None: drawn from the seed)."""

    load: str | None = None
    dark: bool | None = None
    parking: ParkingChoice = field(default_factory=ParkingChoice)


SENSOR_VARIANTS: dict[str, dict[str, float]] = {
    "noise1.5cm": {"range_noise": 0.015},
    "noise3.5cm": {"range_noise": 0.035},
    "spin20Hz": {"spin_hz": 20.0},
    "motor2rpm": {"motor_rpm": 2.0, "duration": 30.0},
    "dropout10%": {"dropout": 0.10},
}


def cases(n_random: int, sensors: bool = False) -> list[Case]:
    out = [Case("table1", f"table1-{i}", SEED_BASE + i) for i in range(1, 11)]
    out += [Case("random", "random", SEED_BASE + 100 + i) for i in range(n_random)]
    trucks = ("table1-1", "table1-8", "random")
    for j, hard in enumerate((*HARD_GROUPS, "dark")):
        for k in range(PER_HARD_GROUP):
            side, rear = LAYOUTS[k % 4]
            seed = SEED_BASE + 500 + 10 * j + k
            if hard == "dark":
                out.append(Case("dark", trucks[k % 3], seed, side, rear, dark=True))
            else:
                out.append(Case(hard, trucks[k % 3], seed, side, rear, (hard,)))
    for k, (side, rear) in enumerate(LAYOUTS):
        out.append(Case("layouts", "random", SEED_BASE + 800 + k, side, rear))
    if sensors:
        names = [f"table1-{i}" for i in range(1, 11)] + ["random"] * 10
        for name, fields in SENSOR_VARIANTS.items():
            for i, truck in enumerate(names):
                lidar = tuple(fields.items())
                out.append(Case(f"sensor:{name}", truck, SEED_BASE + 300 + i, lidar=lidar))
    return out


def external_cases(folder: Path) -> list[Case]:
    """One case per sub-folder holding truth.json, site.toml and a scan."""
    out = []
    for sub in sorted(p for p in folder.iterdir() if (p / "truth.json").is_file()):
        out.append(Case("external", sub.name, 0, folder=str(sub)))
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


def refusal_key(quality: dict, error: str | None) -> str:
    """The check that refused: quality["refused_by"] when the method names it, else the first
    words of the reason with its figures left out."""
    name = quality.get("refused_by")
    if name:
        return str(name)
    words = (error or "no reason").replace(",", " ").replace(";", " ").split()
    kept = [w for w in words if not any(c.isdigit() for c in w) and w not in _UNITS]
    return " ".join(kept[:6])


_UNITS = {"m", "cm", "deg", "%", "s"}


def _score(row: dict, result, truth_corners: np.ndarray, truth_length: float,
           truth_width: float, margin: float) -> None:  # fmt: skip
    quality = result.quality or {}
    row["ok"], row["error"] = result.ok, result.error
    row["checks"] = [(c.get("name"), bool(c.get("fired"))) for c in quality.get("checks", []) or []]
    if not result.ok:
        row["refused_by"] = refusal_key(quality, result.error)
        found = result.overlay.get("corners") if result.overlay else None
        if found is not None and result.levelling is not None:
            # refused after the corners were found (a later check, the sampling): were they right?
            truth_site = result.levelling.to_site(truth_corners)[:, :2]
            err = np.linalg.norm(np.asarray(found)[:, :2] - truth_site, axis=1)
            row["refused_corner_err"] = err
        # an empty compartment found empty with its corners right is the answer wanted
        row["found_empty"] = (
            row.get("load") == "empty"
            and result.error_id == "sampling.empty"
            and "refused_corner_err" in row
            and float(row["refused_corner_err"].max()) <= TOLERANCE
        )
        return
    truth_site = result.levelling.to_site(truth_corners)[:, :2]
    row["corner_err"] = np.linalg.norm(result.corners_site - truth_site, axis=1)
    row["length_err"] = abs(result.length - truth_length)
    row["width_err"] = abs(result.width - truth_width)
    row["outside"] = outside_safe_zone(result.overlay["sampling"], truth_site, margin)


def run_case(case: Case, density: float, forced: Forced) -> dict:
    if case.folder:
        return _run_external(case)
    dark = case.dark if forced.dark is None else forced.dark
    scene = make_scene(case.truck, case.seed, side=case.side, rear=case.rear, hard=case.hard,
                       load=forced.load, dark=dark, parking=forced.parking)  # fmt: skip
    if case.lidar:
        scene = replace(scene, lidar=replace(scene.lidar, **dict(case.lidar)))
    sim = simulate_scan(scene, density=density, seed=case.seed)
    parked = scene.parked
    row: dict = {
        "case": case,
        "length": scene.spec.length,
        "layout": f"{scene.side}/{scene.rear}",
        "load": scene.load.kind if scene.load else "flat",
        "dark": bool(scene.load and scene.load.dark),
        "stop": None if parked is None else parked.stop,
    }
    t0 = time.perf_counter()
    try:
        result = locate(sim.cloud, sim.site)
    except Exception as err:  # a crash is a result the bench must show, not stop at
        row.update(ok=False, error=f"exception {err!r}", refused_by="exception", checks=[])
        return row
    row["time"] = time.perf_counter() - t0
    truth = sim.truth
    _score(row, result, truth.corners, truth.length, truth.width, sim.site.sampling.margin)
    return row


def _run_external(case: Case) -> dict:
    folder = Path(case.folder)
    truth = json.loads((folder / "truth.json").read_text())
    scan = next(p for p in (folder / "scan.laz", folder / "scan.las", folder / "scan.pcd")
                if p.exists())  # fmt: skip
    site = load_site(folder / "site.toml")
    cloud = load_cloud(scan)
    layout = truth.get("layout", {})
    row: dict = {
        "case": case,
        "length": float(truth["length"]),
        "layout": f"{layout.get('side')}/{layout.get('rear')}",
        "load": truth.get("description", "").rsplit(";", 1)[-1].strip(),
        "dark": "dark" in truth.get("description", ""),
        "stop": None,
    }
    t0 = time.perf_counter()
    try:
        result = locate(cloud, site)
    except Exception as err:
        row.update(ok=False, error=f"exception {err!r}", refused_by="exception", checks=[])
        return row
    row["time"] = time.perf_counter() - t0
    corners = np.asarray(truth["corners"], dtype=np.float64)
    _score(row, result, corners, float(truth["length"]), float(truth["width"]),
           site.sampling.margin)  # fmt: skip
    return row


def describe(row: dict) -> str:
    c = row["case"]
    stop = "" if row["stop"] is None else f"stop {row['stop']:+.2f}"
    load = row["load"] + ("+dark" if row["dark"] and "dark" not in row["load"] else "")
    what = f"{c.group:12s} {c.truck:9s} seed {c.seed:5d} {row['layout']:10s} {load:16s} {stop:10s}"
    if row.get("found_empty"):
        e = np.round(100 * row["refused_corner_err"], 1)
        return f"{what} EMPTY (right: nothing to sample) corners cm {e}"
    if not row["ok"]:
        return f"{what} REFUSED [{row['refused_by']}] {row['error']}"
    e = np.round(100 * row["corner_err"], 1)
    flag = "" if row["corner_err"].max() <= TOLERANCE else "  <-- WRONG"
    return (
        f"{what} ok  corners cm {e} dL {100 * row['length_err']:.1f} "
        f"dW {100 * row['width_err']:.1f} ({row['time']:.2f} s){flag}"
    )


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--density", type=float, default=1.0, help="scan density 0..1")
    parser.add_argument("--random", type=int, default=50, help="number of random trucks")
    parser.add_argument("--group", action="append", help="only these groups")
    parser.add_argument("--seed", type=int, action="append", help="only these seeds (repeat)")
    parser.add_argument("--jobs", type=int, default=1, help="cases run in parallel")
    parser.add_argument(
        "--external", type=Path, metavar="DIR", help="score the scans in DIR instead"
    )
    parser.add_argument("--with-sim", action="store_true", help="with --external: both")
    parser.add_argument("--load", choices=LOAD_KINDS, help="force this load on every truck")
    parser.add_argument("--dark", action=argparse.BooleanOptionalAction, default=None,
                        help="force dark panel spans on (or off) every truck")  # fmt: skip
    parser.add_argument("--parking", choices=("drivers", "legacy"), default="drivers")
    parser.add_argument("--stop", type=float, help="force the near end's stop (m short)")
    parser.add_argument("--askew", type=float, help="force the truck's yaw to the lane (deg)")
    parser.add_argument("--side-gap", type=float, help="force pillar to scanned side (m)")
    parser.add_argument(
        "--sensors", action="store_true", help="add 20 trucks under each of 5 sensor settings"
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="one line per case")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    forced = Forced(
        load=args.load,
        dark=args.dark,
        parking=ParkingChoice(args.parking, args.stop, args.askew, args.side_gap),
    )
    todo: list[Case] = []
    if args.external is None or args.with_sim:
        todo += cases(args.random, args.sensors)
    if args.external is not None:
        todo += external_cases(args.external)
    if args.group:
        todo = [c for c in todo if c.group in args.group]
    if args.seed:
        todo = [c for c in todo if c.seed in args.seed]
    rows: dict[str, list[dict]] = {}
    start = time.perf_counter()
    jobs = max(1, args.jobs)
    with case_pool(jobs) as pool:
        done = pool.map(run_case, todo, [args.density] * len(todo), [forced] * len(todo))
        for row in done:
            rows.setdefault(row["case"].group, []).append(row)
            if args.verbose:
                print(describe(row), flush=True)
    scenes = sum(len(v) for v in rows.values())
    print(f"density {args.density}, {scenes} scenes, {time.perf_counter() - start:.0f} s")
    print_report(rows, TOLERANCE)
    return 0


if __name__ == "__main__":
    sys.exit(main())

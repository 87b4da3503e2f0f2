"""The three-dimensional sampling plan against the simulator's truth: loaded trucks with tarp
bows, ladders, tarp rolls, ridge bars and people on the load.

Prints: points within probe_radius + obstacle_clearance of a true obstacle (target 0); depth
limits below the true floor + floor_clearance (target 0); the surface height error at every point
(target within 3 cm); people on the load refused (target all); per pattern the largest stretch of
the length with no point (coverage); and the plan's time on top of locate. Run:

    .venv/bin/python bench/sampling.py --jobs 2         # 100 trucks, full density
    .venv/bin/python bench/sampling.py --trucks 30 --density 0.5
    .venv/bin/python bench/sampling.py --timing --trucks 8   # the plan's time on full scans
    .venv/bin/python bench/sampling.py --only 42 81          # these trucks alone
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace

import numpy as np
from pools import case_pool  # the sibling module: bench/ is run as scripts

from core.locate import locate
from core.reasons import Reason
from core.sampling_config import SamplingConfig
from core.sampling_plan import plan_sampling
from core.sampling_surface import CompartmentFrame
from hardware.sim import make_scene, simulate_scan
from hardware.sim.obstacles import is_load

SEED_BASE = 9100
OBSTACLE_GROUPS = ("tarp", "obstacle", "person")
MIXES: tuple[tuple[str, ...], ...] = (
    ("tarp-bows",),
    ("ladder",),
    ("tarp-roll",),
    ("ridge-bar",),
    ("person-on-load",),
    ("tarp-bows", "ladder"),
    ("ridge-bar", "tarp-roll", "ladder"),
    ("person",),
    (),
    ("tarp-bows", "person-on-load"),
)
PATTERNS: dict[str, SamplingConfig] = {
    "random": SamplingConfig(pattern="random", count=5),
    "stratified": SamplingConfig(pattern="stratified", count=5),
    "five-point": SamplingConfig(pattern="five-point"),
    "grid 5x1": SamplingConfig(pattern="grid", rows=5, columns=1),
}


def footprint_distance(points: np.ndarray, solids: list[dict], lev) -> np.ndarray:
    """Per point (K, 2) site frame, metres to the nearest true obstacle's footprint from above."""
    best = np.full(len(points), np.inf)
    for s in solids:
        if s["group"] not in OBSTACLE_GROUPS:
            continue
        c, e = np.asarray(s["corner"]), np.asarray(s["edges"])
        corners = np.array([c + a * e[0] + b * e[1] + d * e[2]
                            for a in (0, 1) for b in (0, 1) for d in (0, 1)])  # fmt: skip
        xy = lev.to_site(corners)[:, :2]
        best = np.minimum(best, _polygon_distance(points, _hull(xy)))
    return best


def _hull(xy: np.ndarray) -> np.ndarray:
    from scipy.spatial import ConvexHull

    try:
        return xy[ConvexHull(xy).vertices]
    except Exception:  # a degenerate (flat) footprint: its bounding segment
        return xy[[np.argmin(xy[:, 0]), np.argmax(xy[:, 0])]]


def _polygon_distance(p: np.ndarray, poly: np.ndarray) -> np.ndarray:
    a, b = poly, np.roll(poly, -1, axis=0)
    ab = b - a
    t = np.clip(
        np.einsum("kij,ij->ki", p[:, None] - a, ab) / np.maximum((ab**2).sum(1), 1e-12), 0, 1
    )
    d = np.linalg.norm(p[:, None] - (a + t[..., None] * ab), axis=2).min(axis=1)
    cross = ab[:, 0] * (p[:, None, 1] - a[:, 1]) - ab[:, 1] * (p[:, None, 0] - a[:, 0])
    inside = (cross >= 0).all(axis=1) | (cross <= 0).all(axis=1)
    return np.where(inside & (len(poly) > 2), 0.0, d)


def true_surface(scene, lev, xy: np.ndarray, z_guess: np.ndarray) -> np.ndarray:
    """The load's top under each site-frame point, from the truck's load boxes and the drawn
    load's grain (the floor where there is none: a point over bare floor shows as an error)."""
    scanner = lev.to_scanner(np.column_stack([xy, z_guess]))
    local = scene.truck.to_object(scene.to_ground(scanner))
    top = np.full(len(xy), np.nan)
    for box in scene.truck.boxes:
        if not is_load(box):
            continue
        inside = (
            (local[:, 0] >= box.lo[0]) & (local[:, 0] <= box.hi[0])
            & (local[:, 1] >= box.lo[1]) & (local[:, 1] <= box.hi[1])
        )  # fmt: skip
        top = np.where(inside, np.fmax(top, box.hi[2]), top)
    if getattr(scene, "load", None) is not None:  # heaps and part loads are solids, not boxes
        from hardware.sim.loads import grain_height

        top = np.fmax(top, grain_height(scene.spec, scene.load, local[:, 0], local[:, 1]))
    return top


def footprint_surface(scene, lev, xy: np.ndarray, z: np.ndarray, cfg) -> np.ndarray:
    """The load's top averaged over the probe's footprint (a box heap's cliff edge is a step
    that no footprint reads as its centre's height)."""
    a = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    ring = np.r_[[[0.0, 0.0]], 0.5 * cfg.probe_radius * np.c_[np.cos(a), np.sin(a)],
                 cfg.probe_radius * np.c_[np.cos(a), np.sin(a)]]  # fmt: skip
    tops = np.array([true_surface(scene, lev, xy + d, z) for d in ring])
    return np.nanmean(tops, axis=0), np.nanmax(tops, axis=0) - np.nanmin(tops, axis=0)


def largest_gap(points: np.ndarray, corners: np.ndarray) -> float:
    """Metres: the longest stretch of the compartment's length with no point."""
    frame = CompartmentFrame.from_corners(*corners[:3])
    l_pos = np.sort(frame.to_lw(points.astype(np.float32))[:, 0].astype(np.float64))
    edges = np.r_[0.0, l_pos, frame.length]
    return float(np.diff(edges).max())


def run_one(i: int, density: float) -> dict:
    """One truck: simulate, locate, score the plan against the truth, and lay every pattern
    over the same scan for the coverage table."""
    from core.roi import crop_roi, roi_frame

    hard = MIXES[i % len(MIXES)]
    seed = SEED_BASE + i
    scene = make_scene("random", seed, hard=hard)
    sim = simulate_scan(scene, density=density, seed=seed)
    site = sim.site
    result = locate(sim.cloud, site)
    row: dict = {"i": i, "hard": hard, "ok": result.ok, "error": result.error}
    row["n_points"] = len(sim.cloud)
    row["load"] = scene.load.kind if scene.load else "flat"
    on_load = "person-on-load" in hard
    row["person"] = on_load
    row["person_refused"] = (not result.ok) and "someone may be on the load" in (
        result.error or ""
    ).lower()
    row["gaps"] = {}
    if not result.ok:
        return row
    cfg = site.sampling
    pts = np.array([e["site"] for e in result.sampling])
    surf = np.array([e["surface_z"] for e in result.sampling])
    depth = np.array([e["depth_limit_z"] for e in result.sampling])
    solids = list(sim.truth.solids)
    dist = footprint_distance(pts, solids, result.levelling)
    row["near"] = int(np.count_nonzero(dist <= cfg.probe_radius + cfg.obstacle_clearance))
    row["min_dist"] = float(dist.min())
    row["shallow"] = int(
        np.count_nonzero(depth < sim.truth.floor_height + cfg.floor_clearance - 1e-3)
    )
    row["depth_over"] = depth - (sim.truth.floor_height + cfg.floor_clearance)
    truth = true_surface(scene, result.levelling, pts, surf)
    row["surf_err"] = surf - truth
    fp, step = footprint_surface(scene, result.levelling, pts, surf, cfg)
    row["surf_err_fp"] = surf - fp
    row["on_step"] = step > 0.03  # the footprint straddles a box heap's vertical edge
    row["surf_err_flat"] = np.where(row["on_step"], np.nan, surf - truth)
    row["plan_time"] = result.timings.get("sampling", np.nan)
    frame = roi_frame(result.levelling.to_site(site.roi.corners)[:, :2])
    roi = crop_roi(sim.cloud, result.levelling, frame, site.roi.min_height, 6.0).xyz
    scanner = result.levelling.to_site(np.zeros((1, 3)))[0]
    per_deg2 = result.quality.get("returns_per_deg2")
    row["plan_cpu"] = plan_cpu(roi, result.corners_site, cfg, scanner, per_deg2)
    for name, pcfg in PATTERNS.items():
        p = plan_sampling(roi, result.corners_site, replace(pcfg, seed=seed), scanner=scanner,
                          returns_per_deg2=per_deg2)  # fmt: skip
        if not isinstance(p, Reason):
            row["gaps"][name] = largest_gap(p.points, result.corners_site)
    return row


def plan_cpu(
    roi: np.ndarray,
    corners: np.ndarray,
    cfg: SamplingConfig,
    scanner: np.ndarray,
    per_deg2: float | None,
    repeats: int = 3,
) -> float:
    """Seconds of CPU the plan takes on the ROI's points, the least of ``repeats`` (the machine
    is shared: CPU time is the plan's own cost, wall time what it met)."""
    times = []
    for _ in range(repeats):
        t0 = time.process_time()
        plan_sampling(roi, corners, cfg, scanner=scanner, returns_per_deg2=per_deg2)
        times.append(time.process_time() - t0)
    return min(times)


def run(n: int, density: float, jobs: int = 1, only: list[int] | None = None) -> int:
    rows = []
    t_start = time.perf_counter()
    trucks = only if only else list(range(n))
    with case_pool(jobs) as pool:
        for row in pool.map(run_one, trucks, [density] * len(trucks)):
            rows.append(row)
            print(_line(row["i"], row), flush=True)
    gaps: dict[str, list[float]] = {k: [r["gaps"][k] for r in rows if k in r["gaps"]]
                                    for k in PATTERNS}  # fmt: skip
    plan_times = [r["plan_time"] for r in rows if r["ok"]]
    print_summary(rows, gaps, plan_times, density, time.perf_counter() - t_start)
    return 0


def _line(i: int, row: dict) -> str:
    hard = "+".join(row["hard"]) or "plain"
    if not row["ok"]:
        return f"{i:3d} {hard:32s} refused  {row['load']:9s} {row['error']}"
    err = np.abs(row["surf_err"])
    return (
        f"{i:3d} {hard:32s} ok  {row['load']:9s} near {row['near']}  min dist "
        f"{row['min_dist']:.2f} m  surface err max {100 * np.nanmax(err):.1f} cm (footprint "
        f"{100 * np.nanmax(np.abs(row['surf_err_fp'])):.1f})  plan {1000 * row['plan_time']:.0f} "
        f"ms wall, {1000 * row['plan_cpu']:.0f} ms CPU on {row['n_points']:,} points"
    )


def print_summary(rows, gaps, plan_times, density: float, seconds: float) -> None:
    ok = [r for r in rows if r["ok"]]
    print(f"\n{len(rows)} simulated trucks at density {density}, {seconds:.0f} s; located "
          f"{len(ok)}, refused {len(rows) - len(ok)}")  # fmt: skip
    if ok:
        err = np.concatenate([r["surf_err"] for r in ok])
        over = np.concatenate([r["depth_over"] for r in ok])
        print(f"points within probe_radius + obstacle_clearance of an obstacle: "
              f"{sum(r['near'] for r in ok)} (of {len(err)} points)")  # fmt: skip
        print(f"depth limits below true floor + clearance: {sum(r['shallow'] for r in ok)}; "
              f"depth limit above it by min {100 * over.min():.1f} / median "
              f"{100 * np.median(over):.1f} / max {100 * over.max():.1f} cm")  # fmt: skip
        steps = sum(int(r["on_step"].sum()) for r in ok)
        print(f"points whose footprint straddles a step of the load's surface: {steps}")
        for name, key in (
            ("at the point", "surf_err"),
            ("over the footprint", "surf_err_fp"),
            ("at the point, off steps", "surf_err_flat"),
        ):
            e = np.concatenate([r[key] for r in ok])
            finite = e[np.isfinite(e)]
            within = np.mean(np.abs(finite) <= 0.03)
            print(f"surface height error vs truth {name}: |max| {100 * np.abs(finite).max():.1f} "
                  f"cm, mean {100 * finite.mean():+.1f} cm, within 3 cm {within:.1%} "
                  f"({len(e) - len(finite)} left out)")  # fmt: skip
        t = np.array(plan_times)
        print(f"plan time (locate's sampling stage, wall): median {1000 * np.median(t):.1f} ms, "
              f"max {1000 * t.max():.1f} ms")  # fmt: skip
        c = np.array([r["plan_cpu"] for r in ok])
        print(f"plan CPU time (least of 3): median {1000 * np.median(c):.1f} ms, max "
              f"{1000 * c.max():.1f} ms")  # fmt: skip
        bad = [(r["i"], float(np.nanmax(np.abs(r["surf_err"])))) for r in ok
               if np.nanmax(np.abs(r["surf_err"])) > 0.03]  # fmt: skip
        print(
            f"trucks with a point's surface more than 3 cm off: {len(bad)} "
            + " ".join(f"#{i} {100 * e:.1f} cm" for i, e in bad)
        )
    people = [r for r in rows if r["person"]]
    print(f"people on the load refused: {sum(not r['ok'] for r in people)} of {len(people)} "
          f"({sum(r['person_refused'] for r in people)} with 'someone may be on the load', the "
          "rest by the method's checks before the plan)")  # fmt: skip
    others = [r for r in rows if not r["person"] and not r["ok"]]
    for r in others:
        print(f"  refused without a person: {'+'.join(r['hard']) or 'plain'}: {r['error']}")
    print("\ncoverage: the longest stretch of the length with no point (m)")
    print(f"{'pattern':12s} {'trucks':>6s} {'median':>7s} {'p90':>6s} {'max':>6s}")
    for name, values in gaps.items():
        if values:
            v = np.array(values)
            print(f"{name:12s} {len(v):6d} {np.median(v):7.2f} {np.percentile(v, 90):6.2f} "
                  f"{v.max():6.2f}")  # fmt: skip


def timing(n: int, density: float, repeats: int = 7) -> int:
    """The plan alone on full scans: each truck's ROI points planned ``repeats`` times (the
    machine is shared, so the minimum is the plan's own cost and the median what it met)."""
    from core.roi import crop_roi, roi_frame

    best: list[float] = []
    best_cpu: list[float] = []
    typical: list[float] = []
    for i in range(n):
        seed = SEED_BASE + 500 + i
        scene = make_scene("random", seed, hard=MIXES[i % 4])
        sim = simulate_scan(scene, density=density, seed=seed)
        result = locate(sim.cloud, sim.site)
        if not result.ok:
            print(f"{i:3d} refused: {result.error}")
            continue
        frame = roi_frame(result.levelling.to_site(sim.site.roi.corners)[:, :2])
        roi = crop_roi(sim.cloud, result.levelling, frame, sim.site.roi.min_height, 6.0).xyz
        scanner = result.levelling.to_site(np.zeros((1, 3)))[0]
        times, cpu = [], []
        for _ in range(repeats):
            t0, c0 = time.perf_counter(), time.process_time()
            plan_sampling(roi, result.corners_site, sim.site.sampling, scanner=scanner,
                          returns_per_deg2=result.quality.get("returns_per_deg2"))  # fmt: skip
            times.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
        best.append(min(times))
        best_cpu.append(min(cpu))
        typical.append(float(np.median(times)))
        print(f"{i:3d} scan {len(sim.cloud):,} points, ROI {len(roi):,}: plan min "
              f"{1000 * min(times):.1f} ms, median {1000 * np.median(times):.1f} ms, CPU min "
              f"{1000 * min(cpu):.1f} ms, locate total "
              f"{1000 * result.timings['total']:.0f} ms")  # fmt: skip
    if best:
        b, m = 1000 * np.array(best), 1000 * np.median(typical)
        print(f"\nplan on {len(best)} full scans (density {density}): min {b.min():.1f} / "
              f"median of minima {np.median(b):.1f} / worst minimum {b.max():.1f} ms; "
              f"median of medians {m:.1f} ms")  # fmt: skip
        c = 1000 * np.array(best_cpu)
        print(f"plan CPU: median of minima {np.median(c):.1f} / worst {c.max():.1f} ms")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trucks", type=int, default=100)
    parser.add_argument("--density", type=float, default=1.0)
    parser.add_argument("--jobs", type=int, default=1, help="trucks run in parallel")
    parser.add_argument("--timing", action="store_true", help="time the plan alone on N scans")
    parser.add_argument("--only", type=int, nargs="+", help="run only these truck numbers")
    args = parser.parse_args(argv)
    if args.timing:
        return timing(args.trucks, args.density)
    return run(args.trucks, args.density, max(1, args.jobs), args.only)


if __name__ == "__main__":
    sys.exit(main())

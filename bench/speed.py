"""Speed and memory of ``truckloc locate`` on a full 40 s simulated scan (about 5 million points).

Prints wall time of the whole process (start included), time per stage, and peak memory against
the scan's size in memory, for each scene in ``--load``: ``legacy`` (the flat load and old parking,
the scene of the earlier timings) and the drawn loads (``heaps`` etc., parked as drivers park).
Targets: <= 0.44 s in all with a calibrated ground, < 0.2 s for the method after loading, peak
memory < 3x the scan. Run:

    .venv/bin/python bench/speed.py            # makes the scans once into --cache
    .venv/bin/python bench/speed.py --runs 5 --load legacy heaps
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hardware.sim.loads import LOAD_KINDS

CACHE = Path(tempfile.gettempdir()) / "truckloc-bench-speed"


def make_scan(cache: Path, truck: str, seed: int, load: str) -> dict[str, Path]:
    """Simulate the full scan once and keep it (scan.pcd, site.toml, truth.json)."""
    from hardware.sim import make_scene, simulate_scan, write_outputs
    from hardware.sim.scene import LEGACY

    marker = cache / (f"{truck}-{seed}" if load == "legacy" else f"{truck}-{seed}-{load}")
    if (marker / "scan.pcd").exists():
        return {
            k: marker / f"{k}.{e}"
            for k, e in (("scan", "pcd"), ("site", "toml"), ("truth", "json"))
        }
    marker.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    # legacy: the flat load and old parking, the same scene as the earlier timings
    scene_args = LEGACY if load == "legacy" else {"load": load, "dark": False}
    sim = simulate_scan(make_scene(truck, seed, **scene_args), density=1.0, seed=seed)
    print(f"simulated {len(sim.cloud):,} points in {time.perf_counter() - t0:.1f} s")
    return write_outputs(sim, marker)


_WRAPPER = (
    "import resource, subprocess, sys, time\n"
    "t0 = time.perf_counter()\n"
    "p = subprocess.run(sys.argv[1:], capture_output=True, text=True)\n"
    "wall = time.perf_counter() - t0\n"
    "u = resource.getrusage(resource.RUSAGE_CHILDREN)\n"
    "print(p.returncode, wall, u.ru_maxrss, u.ru_utime + u.ru_stime)\n"
    "sys.stderr.write(p.stderr)\n"
)


def run_cli(scan: Path, site: Path, out: Path) -> tuple[float, float, int, int, dict]:
    """One ``truckloc locate`` process, started from a small wrapper so its peak memory is its
    own (a child forked from this big process would count our pages until it execs)."""
    cmd = [
        sys.executable,
        "-m",
        "truckloc_gui.cli",
        "locate",
        str(scan),
        "--site",
        str(site),
        "--json",
        str(out),
        "--quiet",
    ]
    proc = subprocess.run([sys.executable, "-c", _WRAPPER, *cmd], capture_output=True, text=True)
    code, wall, peak_kb, cpu = proc.stdout.split()
    if int(code) not in (0, 3):
        raise SystemExit(f"truckloc locate failed: {proc.stderr.strip()}")
    return float(wall), float(cpu), int(code), int(peak_kb), json.loads(out.read_text())


def report(label: str, scan: Path, site: Path, runs: int, nbytes: int) -> None:
    walls, cpus, stages, peaks = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "r.json"
        for _ in range(runs):
            wall, cpu, code, peak_kb, result = run_cli(scan, site, out)
            walls.append(wall)
            cpus.append(cpu)
            stages.append(result["timings"])
            peaks.append(peak_kb)
    print(
        f"\n[{label}] truckloc locate: exit {code}, ok={result['ok']}, "
        f"length {result['length']} width {result['width']}"
    )
    print(
        f"wall time (process start to exit): best {min(walls):.3f} s, "
        f"median {float(np.median(walls)):.3f} s over {len(walls)} runs  [target <= 0.44 s]"
    )
    # on a shared machine the wall time counts the others' work too; the CPU time does not
    print(
        f"CPU time of the process (user + sys): best {min(cpus):.3f} s, "
        f"median {float(np.median(cpus)):.3f} s"
    )
    for name in stages[0]:
        vals = [s.get(name, 0.0) for s in stages]
        print(
            f"  {name:10s} best {1000 * min(vals):6.1f} ms  median "
            f"{1000 * float(np.median(vals)):6.1f} ms"
        )
    method = [s["total"] for s in stages]
    print(
        f"method after loading (total): best {1000 * min(method):.0f} ms, median "
        f"{1000 * float(np.median(method)):.0f} ms  [target < 200 ms]"
    )
    peak = max(peaks) * 1e3
    print(
        f"peak memory of a run: {peak / 1e6:.0f} MB = {peak / nbytes:.2f} x the scan  [target < 3x]"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--truck", default="table1-1")
    parser.add_argument("--seed", type=int, default=9001)
    parser.add_argument("--cache", type=Path, default=CACHE)
    parser.add_argument(
        "--load",
        nargs="+",
        default=["legacy", "heaps"],
        choices=["legacy", *LOAD_KINDS],
        help="scenes to time: legacy (flat load, old parking) and/or a drawn load kind",
    )
    args = parser.parse_args(argv)
    if sys.flags.dont_write_bytecode:
        print("PYTHONDONTWRITEBYTECODE is set: every run compiles truckloc's modules again")
    for load in args.load:
        print(f"\n=== scene: {args.truck} seed {args.seed}, load {load} ===")
        time_scene(make_scan(args.cache, args.truck, args.seed, load), args.runs)
    return 0


def time_scene(files: dict[str, Path], runs: int) -> None:
    """Both reports for one scene: the ground fitted on the scan, then a calibrated ground."""

    from core.formats import load_cloud

    cloud = load_cloud(files["scan"])
    nbytes = cloud.xyz.shape[0] * 12 + sum(v.nbytes for v in cloud.fields.values())
    print(
        f"scan: {len(cloud):,} points, {nbytes / 1e6:.0f} MB in memory "
        f"({files['scan'].stat().st_size / 1e6:.0f} MB file)"
    )
    del cloud

    report("site as picked: ground fitted on the scan", files["scan"], files["site"], runs, nbytes)
    calibrated = files["scan"].parent / "calibrated-site.toml"
    calibrated.write_text(files["site"].read_text())
    subprocess.run(
        [
            sys.executable,
            "-m",
            "truckloc_gui.cli",
            "calibrate-ground",
            str(files["scan"]),
            "--site",
            str(calibrated),
        ],
        check=True,
        capture_output=True,
    )
    report(
        "after calibrate-ground: normal and offset in the site",
        files["scan"],
        calibrated,
        runs,
        nbytes,
    )


if __name__ == "__main__":
    sys.exit(main())

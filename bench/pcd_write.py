"""What saving a full scan as PCD costs a window that records it in a worker: the longest the
main thread waits for the GIL while ``save_pcd`` runs in another thread, and the write's time.

    .venv/bin/python bench/pcd_write.py [--points 5491022] [--runs 6]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from core.cloud import make_cloud
from core.pcd import save_pcd


def _save(path: Path, cloud: object, done: threading.Event) -> None:
    save_pcd(path, cloud)  # type: ignore[arg-type]
    done.set()


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", type=int, default=5_491_022, help="a full-density simulated scan")
    p.add_argument("--runs", type=int, default=6)
    args = p.parse_args()
    rng = np.random.default_rng(0)
    n = args.points
    cloud = make_cloud(
        rng.normal(size=(n, 3)).astype(np.float32),
        {
            "intensity": rng.random(n).astype(np.float32),
            "ring": rng.integers(0, 16, n).astype(np.uint16),
            "time": rng.random(n),
        },
    )
    gaps_ms, walls_ms = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.runs):
            done = threading.Event()
            path = Path(tmp) / f"scan{k}.pcd"
            worker = threading.Thread(target=_save, args=(path, cloud, done))
            longest, last = 0.0, time.perf_counter()
            start = last
            worker.start()
            while not done.is_set():
                time.sleep(0.001)
                now = time.perf_counter()
                longest, last = max(longest, now - last), now
            worker.join()
            gaps_ms.append(longest * 1000)
            walls_ms.append((last - start) * 1000)
    print(f"save_pcd of {n:,} points in a worker, {args.runs} runs")
    print(f"main thread's longest wait: median {np.median(gaps_ms):.1f} ms, max {max(gaps_ms):.1f}")
    print(f"write time: median {np.median(walls_ms):.0f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""What recording a truck costs the station window: the UI thread's event-loop latency while a
full-density scan is saved and recorded in the worker, and the worker's wall time.

    xvfb-run -a .venv/bin/python bench/records_ui.py [--density 1.0] [--runs 3]

Prints the scan size, the worker's time per record (PCD write + SQLite insert), the time the
UI thread spends in the records' slots, and the event-loop latency p50/p99/max meanwhile.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--density", type=float, default=1.0, help="simulated scan density (0, 1]")
    p.add_argument("--runs", type=int, default=3)
    p.add_argument(
        "--settle-ms",
        type=float,
        default=0.0,
        help="let the window repaint this long after Next truck before measuring latency",
    )
    p.add_argument("--no-scan", action="store_true", help="record without keeping the scan")
    args = p.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="truckloc-bench-"))
    os.environ["TRUCKLOC_DB"] = str(tmp / "history.sqlite3")

    from PySide6.QtCore import QElapsedTimer, QSettings, QTimer

    QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, str(tmp / "cfg"))
    from core.locate import locate
    from hardware.sim import make_scene, simulate_scan
    from hardware.sim.scene import LEGACY
    from records import count_runs
    from truckloc_gui.app import make_app
    from truckloc_gui.main_window import MainWindow
    from truckloc_gui.records_view import attach_records

    scene = make_scene("table1-1", seed=0, **LEGACY)  # a located run to record
    sim = simulate_scan(scene, density=args.density, seed=0)
    result = locate(sim.cloud, sim.site)
    print(f"scan: {len(sim.cloud):,} points (density {args.density}); located ok={result.ok}")

    app = make_app()
    w = MainWindow(dialogs=False)
    ui = attach_records(w)
    w.resize(1400, 880)
    w.show()
    if args.no_scan:
        from hardware.station_settings import Station

        w.station = Station()
        w.station.records.keep_scans = False
    w.set_site(sim.site)
    w.show_cloud(sim.cloud)
    app.processEvents()

    records_ms: list[float] = []

    def timed(fn):  # type: ignore[no-untyped-def]
        def run(*a):  # type: ignore[no-untyped-def]
            t = time.perf_counter()
            fn(*a)
            records_ms.append((time.perf_counter() - t) * 1000)

        return run

    # time the records' own slots (the window's are not ours)
    for signal, slot in (
        (w.locate_ctl.result, ui.recorder._on_located),
        (w.flow.changed, ui.recorder._on_step),
        (w.flow.changed, ui._on_step),
    ):
        signal.disconnect(slot)
        signal.connect(timed(slot))

    lat: list[float] = []
    slot_ms: list[float] = []
    record_s: list[float] = []
    clock = QElapsedTimer()
    last = [0.0]

    def tick() -> None:
        now = clock.nsecsElapsed() / 1e6
        lat.append(now - last[0] - 10.0)
        last[0] = now

    timer = QTimer()
    timer.setInterval(10)
    timer.timeout.connect(tick)
    for i in range(args.runs):
        w.flow.set_cloud(sim.cloud)
        t0 = time.perf_counter()
        w.locate_ctl.result.emit(result)  # the window's own path for a located truck
        w.operator.next_button.click()  # the operator moves on: recorded as refused
        t2 = time.perf_counter()
        slot_ms.append((t2 - t0) * 1000)
        records_ms.append(-1.0)  # run separator
        settle = time.perf_counter() + args.settle_ms / 1000
        while time.perf_counter() < settle:
            app.processEvents()
            time.sleep(0.001)
        clock.start()
        last[0] = 0.0
        timer.start()
        start = time.perf_counter()
        while count_runs(ui.db) < i + 1 or ui.recorder.busy:
            app.processEvents()
            time.sleep(0.001)
        record_s.append(time.perf_counter() - start)
        timer.stop()
    w.close()
    app.processEvents()

    a = np.maximum(np.array(lat), 0.0)
    print(f"worker per record (PCD write + insert): {np.median(record_s):.2f} s median")
    per_run = [sum(x for x in chunk) for chunk in _split(records_ms) if chunk]
    print(f"UI thread, located + next truck, all slots: {np.median(slot_ms):.1f} ms median")
    print(f"  of which the records' slots: {np.median(per_run):.2f} ms median per run")
    if len(a) == 0:
        print("event-loop latency: the record was done before the first tick")
        return 0
    print(
        f"event-loop latency while recording: p50 {np.percentile(a, 50):.1f} ms, "
        f"p99 {np.percentile(a, 99):.1f} ms, max {a.max():.1f} ms ({len(a)} ticks)"
    )
    return 0


def _split(values: list[float]) -> list[list[float]]:
    out: list[list[float]] = [[]]
    for v in values:
        if v < 0:
            out.append([])
        else:
            out[-1].append(v)
    return out


if __name__ == "__main__":
    sys.exit(main())

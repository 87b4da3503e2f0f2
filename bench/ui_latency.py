"""Event-loop latency of the window while a scan streams in at the VLP-16's rate.

A 5 ms probe timer runs on the GUI thread; its lateness is how long the window could not react
to a click. Prints p50/p95/p99/max latency (target: p99 < 50 ms), the slices and points received
and the frame times of the 3-D view. Runs under Xvfb when there is no display.

    .venv/bin/python bench/ui_latency.py [--seconds 40] [--station FILE]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

PROBE_MS = 5


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=40.0, help="stop the scan after this long")
    p.add_argument("--station", type=Path, help="station file (default: the simulated station)")
    p.add_argument(
        "--baseline", type=float, default=10.0, help="seconds of probing an idle window first"
    )
    args = p.parse_args(argv)

    display = None
    if not os.environ.get("DISPLAY"):
        from pyvirtualdisplay import Display

        display = Display(visible=False, size=(1600, 1000), color_depth=24)
        display.start()
    try:
        return run(args.seconds, args.station, args.baseline)
    finally:
        if display is not None:
            display.stop()


def run(seconds: float, station: Path | None, baseline: float = 10.0) -> int:
    from PySide6.QtCore import QElapsedTimer, QSettings, QTimer

    QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, "/tmp/truckloc-bench")
    from truckloc_gui.app import make_app

    app = make_app()
    from truckloc_gui.controllers.flow import Step
    from truckloc_gui.main_window import MainWindow
    from truckloc_gui.session import open_station

    w = MainWindow(dialogs=False)
    open_station(w, station)
    w.resize(1600, 960)
    w.show()
    for _ in range(20):
        app.processEvents()
        time.sleep(0.01)

    lateness: list[float] = []
    clock = QElapsedTimer()
    last = [0.0]
    frames: list[float] = []
    render = w.view.render_now

    frame_ends: list[float] = []

    def timed_render() -> None:
        t = time.perf_counter()
        render()
        frames.append(time.perf_counter() - t)
        frame_ends.append(time.perf_counter())

    w.view.render_now = timed_render  # type: ignore[method-assign]

    late_at: list[float] = []

    def probe() -> None:
        now = clock.nsecsElapsed() / 1e6
        lateness.append(max(0.0, now - last[0] - PROBE_MS))
        if lateness[-1] > 40.0:
            late_at.append(time.perf_counter())
        last[0] = now

    timer = QTimer()
    timer.setInterval(PROBE_MS)
    timer.timeout.connect(probe)
    idle = np.array([0.0])
    if baseline > 0:
        # the machine's own noise: the same probe on the idle window (other processes, Xvfb)
        clock.start()
        timer.start()
        t_idle = time.perf_counter()
        while time.perf_counter() - t_idle < baseline:
            app.processEvents()
            time.sleep(0.0005)
        timer.stop()
        idle = np.array(lateness)
        lateness.clear()
        late_at.clear()
        last[0] = 0.0
    t0 = time.perf_counter()
    w.start_scan()
    clock.start()
    timer.start()
    drawn = 0
    while w.flow.step == Step.SCANNING and time.perf_counter() - t0 < seconds:
        app.processEvents()
        drawn = max(drawn, w.view.live_points)
        time.sleep(0.0005)
    elapsed = time.perf_counter() - t0
    timer.stop()
    received = w.view._live.received if w.view._live is not None else 0
    if w.flow.step == Step.SCANNING:
        w.abort()
        while w.flow.step == Step.SCANNING:
            app.processEvents()
            time.sleep(0.005)
    lat = np.array(lateness)
    fr = np.array(frames) * 1000.0
    print(
        f"ui_latency: {elapsed:.1f} s of streaming, {received:,} points received "
        f"({received / max(elapsed, 1e-9):,.0f} points/s), {drawn:,} drawn live"
    )
    print(
        f"  event-loop latency  p50 {np.percentile(lat, 50):6.1f} ms   p95 "
        f"{np.percentile(lat, 95):6.1f} ms   p99 {np.percentile(lat, 99):6.1f} ms   "
        f"max {lat.max():6.1f} ms   ({len(lat)} probes; target p99 < 50 ms)"
    )
    if baseline > 0:
        print(
            f"  idle window         p50 {np.percentile(idle, 50):6.1f} ms   p95 "
            f"{np.percentile(idle, 95):6.1f} ms   p99 {np.percentile(idle, 99):6.1f} ms   "
            f"max {idle.max():6.1f} ms   (the machine's own noise; load {os.getloadavg()[0]:.1f})"
        )
    if len(fr):
        print(
            f"  3-D frames          {len(fr)} drawn, median {np.median(fr):.1f} ms, "
            f"p99 {np.percentile(fr, 99):.1f} ms"
        )
    ends = np.array(frame_ends)
    after_frame = sum(1 for t in late_at if len(ends) and np.min(np.abs(ends - t)) < 0.02)
    print(f"  probes late > 40 ms: {len(late_at)}, of them {after_frame} right after a 3-D frame")
    w.close()
    app.processEvents()
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Runs the station check's steps in the order a technician fixes them: the LiDAR, the drive, a
test scan through both, the arm controller; a step that cannot run says which one to fix first."""

from __future__ import annotations

import threading
from collections.abc import Callable

from hardware.check.report import FAIL, CheckReport, CheckStep, skipped
from hardware.station_settings import Station

SCAN_NAMES = ("coverage", "largest gap", "mount roll (ground)", "mount (two halves)")


def run_check(
    station: Station,
    *,
    seconds: float = 2.0,
    on_step: Callable[[CheckStep], None] | None = None,
    stop: threading.Event | None = None,
    scan: bool = True,
) -> CheckReport:
    """Every step of the check, reported one by one through ``on_step``; no plan is started."""
    from hardware.check.arm import check_arm
    from hardware.check.drive import check_drive
    from hardware.check.lidar import check_lidar
    from hardware.check.scan import check_scan

    report = CheckReport(station=str(station.path or "station"))

    def add(steps: list[CheckStep]) -> list[CheckStep]:
        for s in steps:
            report.steps.append(s)
            if on_step is not None:
                on_step(s)
        return steps

    def stopped() -> bool:
        return stop is not None and stop.is_set()

    lidar = add(check_lidar(station, seconds))
    drive = add(check_drive(station, seconds + 1.0)) if not stopped() else []
    broken = [s.device for s in lidar + drive if s.outcome == FAIL]
    if not scan or stopped():
        add([skipped("scan", n, "not asked for") for n in SCAN_NAMES])
    elif broken:
        first = "LiDAR" if "lidar" in broken else "drive"
        add([skipped("scan", n, f"fix the {first} steps above first") for n in SCAN_NAMES])
    else:
        add(check_scan(station, stop))
    if not stopped():
        add(check_arm(station))
    return report

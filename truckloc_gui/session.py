"""Opening a station in the window: its scanner and arm (real, replay or simulated), and the
site file that goes with it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtCore import QCoreApplication

from core.errors import InputError


def open_station(window: Any, path: Path | None, *, site_path: Path | None = None) -> None:
    """Load the station file (default: the simulated station), open its devices in the window
    and load its site (``site_path`` overrides the station's own)."""
    from hardware.station import default_station_path, load_station, open_arm, open_scanner

    path = Path(path) if path is not None else default_station_path()
    station = load_station(path)
    old_scanner, old_arm = window.scan_ctl.scanner, window.arm_ctl.arm
    scanner = open_scanner(station)
    arm = open_arm(station)
    for dev in (old_scanner, old_arm):
        close = getattr(dev, "close", None) or getattr(dev, "disconnect", None)
        if dev is not None and close is not None:
            close()
    window.station = station
    window.station_path = path
    window.set_devices(scanner, arm)
    window.technician.files.station_label.setText(str(path))
    site = _station_site(station, scanner, path, site_path)
    if site is not None:
        window.set_site(*site)
        window.technician.files.site_label.setText(
            str(site[1] or QCoreApplication.translate("MainWindow", "(from the simulator)"))
        )


def _station_site(
    station: Any, scanner: Any, station_path: Path, site_path: Path | None
) -> tuple[Any, Path | None] | None:
    from core.site import load_site

    if site_path is not None:
        return load_site(site_path), Path(site_path)
    named = getattr(station, "site", None)
    if isinstance(named, (str, Path)) and str(named):
        p = Path(named)
        p = p if p.is_absolute() else station_path.parent / p
        if not p.exists():
            raise InputError(f"the station's site file {p} does not exist")
        return load_site(p), p
    sim_site = getattr(scanner, "site", None)
    if sim_site is not None:
        return sim_site, None
    return None

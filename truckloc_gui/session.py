"""Opening a station in the window: its scanner and arm (real, replay or simulated), and the
site file that goes with it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from PySide6.QtCore import QCoreApplication

from core.errors import InputError
from truckloc_gui import prefs


def open_station(
    window: Any,
    path: Path | None = None,
    *,
    station: Any = None,
    site_path: Path | None = None,
    keep_site: bool = False,
) -> None:
    """Load the station file (default: the simulated station), or take ``station`` as given,
    open its devices in the window and load its site (``site_path`` overrides)."""
    from hardware.factory import open_arm, open_scanner
    from hardware.station import default_station_path, load_station

    if station is None:
        path = Path(path) if path is not None else default_station_path()
        station = load_station(path)
    window.scan_ctl.shutdown()
    window.arm_ctl.shutdown()
    scanner = open_scanner(station)
    arm = open_arm(station)
    window.station = station
    window.station_path = path
    window.set_devices(scanner, arm)
    window.technician.files.station_label.setText(
        str(path) if path else QCoreApplication.translate("MainWindow", "(unsaved)")
    )
    window.technician.settings.load_ports()
    say_missing_ports(window, station)
    if keep_site:
        return
    try:
        site, site_file = _station_site(station, scanner, site_path)
    except InputError as err:
        window.site_unusable(err)
        raise
    window.scan_ctl.sync_state()
    if site is not None:
        window.set_site(site, site_file, simulated=site_file is None)
        window.technician.files.site_label.setText(
            str(site_file)
            if site_file
            else QCoreApplication.translate("MainWindow", "(from the simulator)")
        )


def _station_site(station: Any, scanner: Any, site_path: Path | None) -> tuple[Any, Path | None]:
    """The site to use: the one asked for, the simulated scene's own, or the last one used."""
    from core.site import load_site

    if site_path is not None:
        return load_site(site_path), Path(site_path)
    if station.lidar.source == "sim":
        from hardware.sim.truth import site_of

        scanner.connect()  # builds the simulated scene (cheap); the scan connects again anyway
        site = site_of(scanner.scene, station.sim.seed)
        if site.arm.transform is None:
            site.arm.transform = np.eye(4)  # the simulated arm works in the site frame
        return site, None
    last = prefs.last_site()
    if last is not None and last.exists():
        return load_site(last), last
    return None, None


def say_missing_ports(window: Any, station: Any) -> None:
    """A station whose serial port is not on this computer says so when it is opened, not
    only at Connect."""
    from hardware.modbus_line import missing_port
    from truckloc_gui.errors_ui import where_ports_are_set

    ports = [(QCoreApplication.translate("MainWindow", "Sampling arm"), station.arm.port)]
    if station.lidar.source != "sim":
        ports.append((QCoreApplication.translate("MainWindow", "Motor drive"), station.motor.port))
    missing = [
        QCoreApplication.translate("MainWindow", "%s port %s does not exist on this computer.")
        % (name, port)
        for name, port in ports
        if missing_port(port)
    ]
    if missing:
        window.statusBar().showMessage(" ".join([*missing, where_ports_are_set()]))

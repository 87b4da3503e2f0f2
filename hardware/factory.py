"""Devices built from a station's settings: the scanner and the arm link it names."""

from __future__ import annotations

from hardware.protocols import Arm, Scanner
from hardware.station_settings import Station


def open_scanner(station: Station) -> Scanner:
    """The station's scanner: simulated, live VLP-16 + motor drive, or a pcap replay."""
    if station.lidar.source == "sim":
        from hardware.sim.sim_scanner import SimScanner

        return SimScanner(station)
    from hardware.scanner import RotatingScanner

    return RotatingScanner(station)


def open_arm(station: Station) -> Arm:
    """The station's arm link: the real Modbus RTU link, or (port "sim") the real link talking to
    the simulated controller over a pty pair served from a background thread."""
    from hardware.arm.factory import arm_from_settings

    return arm_from_settings(station.arm, station.sim)

"""Connect every device of a station and gather what went wrong into one report, so the GUI's
status bar and a technician see all failures at once instead of the first one."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from core.errors import DeviceError
from hardware.protocols import Arm, DeviceState, Scanner


@dataclass(frozen=True)
class DeviceReport:
    """One device after a connection attempt."""

    role: str  # "scanner", "arm", ...
    name: str
    state: DeviceState
    message: str  # "" when connected

    @property
    def ok(self) -> bool:
        return self.state in (DeviceState.CONNECTED, DeviceState.BUSY)


def connect_all(devices: Mapping[str, Scanner | Arm]) -> list[DeviceReport]:
    """Try to connect each device; never raises for a device failure, reports it instead."""
    reports = []
    for role, device in devices.items():
        try:
            device.connect()
        except DeviceError as err:
            reports.append(DeviceReport(role, device.name, DeviceState.DISCONNECTED, str(err)))
            continue
        reports.append(DeviceReport(role, device.name, device.state, ""))
    return reports


def summary(reports: list[DeviceReport]) -> str:
    """One line per device: ``scanner: simulated VLP-16 ... connected``."""
    lines = []
    for r in reports:
        tail = f": {r.message}" if r.message else ""
        lines.append(f"{r.role}: {r.name} {r.state.value}{tail}")
    return "\n".join(lines)

"""What the scanner's and the arm's controllers share: a device handed over from the station, its
state for the status bar, and a Connect that runs in a worker so a slow device never blocks."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QObject, Signal, Slot

from core.errors import DeviceDisconnected
from hardware.protocols import DeviceState
from truckloc_gui.controllers.jobs import Job, JobOwner


class DeviceController(QObject):
    state_changed = Signal(object)  # DeviceState
    connect_failed = Signal(object)  # exception from Connect (nothing was running)

    kind = "device"  # names the worker jobs

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._state = DeviceState.DISCONNECTED
        self._jobs = JobOwner()

    @property
    def device(self) -> Any:
        """The Scanner or Arm this controller drives, or None before the station hands one over."""
        return None

    @property
    def state(self) -> DeviceState:
        return self._state

    def sync_state(self) -> None:
        """Show the device's own state (it may have been connected before it was handed over)."""
        if self.device is not None:
            self._set_state(self.device.state)

    def _set_state(self, state: DeviceState) -> None:
        if state != self._state:
            self._state = state
            self.state_changed.emit(state)

    def connect_device(self) -> None:
        device = self.device
        if device is None:
            return
        job = Job(f"{self.kind}-connect", lambda report: device.connect())
        job.done.connect(self._on_connected)
        job.error.connect(self._on_connect_error)
        self._jobs.start(job)

    @Slot(object)
    def _on_connected(self, _: object) -> None:
        self._set_state(DeviceState.CONNECTED)

    @Slot(object)
    def _on_connect_error(self, err: object) -> None:
        self._set_state(
            DeviceState.DISCONNECTED if isinstance(err, DeviceDisconnected) else DeviceState.FAULT
        )
        self.connect_failed.emit(err)

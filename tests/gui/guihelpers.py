"""Helpers shared by the GUI tests: small constructed clouds and clicks at 3-D points."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPoint, Qt


def ground_and_box(spacing: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """A flat ground grid at z = -3 m (scanner frame) with a 10 x 2.5 x 2 m box on it."""
    gx, gy = np.meshgrid(np.arange(-4.0, 12.0, spacing), np.arange(-6.0, 10.0, spacing))
    ground = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, -3.0)])
    bx, bz = np.meshgrid(np.arange(2.0, 4.5, spacing), np.arange(-3.0, -1.0, spacing))
    box = np.column_stack([bx.ravel(), np.full(bx.size, -2.0), bz.ravel()])
    return np.vstack([ground, box]).astype(np.float32), ground.astype(np.float32)


def click_world(qtbot, view, point: np.ndarray) -> QPoint:  # type: ignore[no-untyped-def]
    """Click the rendered view where the 3-D ``point`` is drawn (VTK's own projection)."""
    view.render_now()
    ren = view.plotter.renderer
    ren.SetWorldPoint(float(point[0]), float(point[1]), float(point[2]), 1.0)
    ren.WorldToDisplay()
    x, y, _ = ren.GetDisplayPoint()
    height = view.plotter.GetRenderWindow().GetSize()[1]
    dpr = view.plotter.devicePixelRatioF()
    pos = QPoint(round(x / dpr), round((height - y) / dpr))
    qtbot.mouseClick(view.plotter, Qt.MouseButton.LeftButton, pos=pos)
    return pos


class PacedSimScanner:
    """The simulator's slices at ``speed`` times real time, through the Scanner protocol;
    ``fail_at`` makes the link drop after that many slices (a pulled LiDAR cable)."""

    name = "simulated scanner"

    def __init__(self, scene, *, density: float, speed: float = 40.0, fail_at: int | None = None):  # type: ignore[no-untyped-def]
        from hardware.protocols import DeviceState

        self.scene = scene
        self.density = density
        self.speed = speed
        self.fail_at = fail_at
        self._state = DeviceState.DISCONNECTED

    @property
    def state(self):  # type: ignore[no-untyped-def]
        return self._state

    def connect(self) -> None:
        from hardware.protocols import DeviceState

        self._state = DeviceState.CONNECTED

    def disconnect(self) -> None:
        from hardware.protocols import DeviceState

        self._state = DeviceState.DISCONNECTED

    def scan_slices(self, stop):  # type: ignore[no-untyped-def]
        import time

        from core.errors import DeviceDisconnected
        from hardware.protocols import DeviceState
        from hardware.sim import stream_slices

        t0 = time.monotonic()
        self._state = DeviceState.BUSY
        try:
            for s in stream_slices(self.scene, density=self.density, seed=1):
                if stop.is_set():
                    return
                if self.fail_at is not None and s.index >= self.fail_at:
                    self._state = DeviceState.DISCONNECTED
                    raise DeviceDisconnected("the LiDAR stopped sending data (cable unplugged?)")
                wait = t0 + s.t / self.speed - time.monotonic()
                if wait > 0:
                    time.sleep(wait)
                yield s
        finally:
            if self._state == DeviceState.BUSY:
                self._state = DeviceState.CONNECTED


FAST_ARM = {
    "seconds_per_point": 0.08,
    "move_fraction": 0.5,
    "accept_delay": 0.02,
    "heartbeat_timeout": 1.5,
    "settle_seconds": 0.3,
    "boot_seconds": 0.2,
}


class ArmRig:
    """The real arm link talking Modbus RTU to the simulated controller over a real pty pair."""

    def __init__(self, **link_opts: float) -> None:
        from hardware.arm.link import ArmLink, ArmSettings
        from hardware.arm.transport import LineSettings
        from hardware.ptycable import PtyCable
        from hardware.sim.controller import ControllerSettings, SimController

        self.cable = PtyCable()
        self.cable.__enter__()
        self.controller = SimController(
            self.cable.b_path, baudrate=115200, settings=ControllerSettings(**FAST_ARM)
        )
        self.controller.start()
        line = LineSettings(
            self.cable.a_path, baudrate=115200, parity="N", timeout=0.15, retries=3, backoff=0.05
        )
        opts = {
            "heartbeat_s": 0.2,
            "poll_s": 0.02,
            "ack_timeout": 2.0,
            "plan_timeout": 20.0,
            "link_lost_timeout": 1.0,
        }
        opts.update(link_opts)
        self.link = ArmLink(ArmSettings(line, **opts))  # type: ignore[arg-type]

    def close(self) -> None:
        self.link.disconnect()
        self.controller.stop()
        self.cable.close()

"""A simulated rotation drive: a pymodbus RTU server with the station's motor register map that
ramps like a real motor, reports its encoder, and can be made to stall, jump or fall short of
speed, so the motor driver and the scan assembly can be tested on a real serial line."""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from pymodbus.simulator import SimDevice

from hardware.rtu_server import RtuServerThread, model_device
from hardware.station_settings import MotorSettings


@dataclass
class DriveModel:
    """Motor physics (rpm ramp, encoder) behind the drive's registers, advanced on access."""

    settings: MotorSettings = field(default_factory=MotorSettings)
    accel_rpm_s: float = 3.0  # ramp, rpm per second
    clock: Callable[[], float] = time.monotonic
    speed_factor: float = 1.0  # < 1: the motor cannot reach the commanded speed
    stalled: bool = False
    direction: int = 1  # -1: the encoder counts down while the motor turns forward (wired so)

    def __post_init__(self) -> None:
        self.lock = threading.RLock()
        self.rpm = 0.0
        self.target_rpm = 0.0
        self.running = False
        self.position = 0.0  # counts, float
        self._t = self.clock()
        span = max(vars(self.settings.registers).values()) + 2
        self.regs = [0] * (span + 1)

    # ----- controls -----
    def jump(self, counts: int) -> None:
        """The encoder suddenly reads ``counts`` further (a slipped coupling, a bad reading)."""
        with self.lock:
            self.advance()
            self.position += counts

    def stall(self, on: bool = True) -> None:
        with self.lock:
            self.advance()
            self.stalled = on

    # ----- physics -----
    def advance(self) -> None:
        with self.lock:
            now = self.clock()
            dt, self._t = now - self._t, now
            goal = self.target_rpm * self.speed_factor if self.running else 0.0
            if self.stalled:
                self.rpm = 0.0
            else:
                step = self.accel_rpm_s * dt
                start = self.rpm
                self.rpm = min(goal, start + step) if goal > start else max(goal, start - step)
                mean_rpm = 0.5 * (start + self.rpm)
                turned = mean_rpm / 60.0 * dt * self.settings.counts_per_rev
                self.position += self.direction * turned
            self._store()

    def _store(self) -> None:
        s, r = self.settings, self.settings.registers
        at_speed = (
            self.running
            and not self.stalled
            and self.target_rpm != 0
            and abs(self.rpm - self.target_rpm) <= 0.01 * abs(self.target_rpm)
        )
        status = (int(self.running) << s.status_running_bit) | (
            int(at_speed) << s.status_at_speed_bit
        )
        self.regs[r.status] = status
        u = math.floor(self.position) & 0xFFFFFFFF
        self.regs[r.encoder] = u >> 16
        self.regs[r.encoder + 1] = u & 0xFFFF

    def on_write(self, address: int, values: list[int]) -> None:
        with self.lock:
            self.advance()
            r, s = self.settings.registers, self.settings
            for i, v in enumerate(values):
                a = address + i
                if a == r.speed:
                    self.target_rpm = (v - 0x10000 if v >= 0x8000 else v) / s.speed_scale
                elif a == r.command:
                    self.running = v == s.run_value
            self._store()


class SimDrive:
    """The simulated drive served on a serial port (a pty end)."""

    def __init__(
        self,
        port: str,
        settings: MotorSettings,
        *,
        baudrate: int | None = None,
        parity: str = "N",
        accel_rpm_s: float = 3.0,
    ) -> None:
        self.settings = settings
        self.model = DriveModel(settings, accel_rpm_s=accel_rpm_s)
        self._server = RtuServerThread(
            self._device,
            port,
            baudrate=baudrate or settings.baud,
            parity=parity,
            bytesize=settings.bytesize,
            stopbits=settings.stopbits,
        )

    def _device(self) -> SimDevice:
        return model_device(self.model, self.settings.unit, len(self.model.regs) - 1)

    def start(self) -> SimDrive:
        self._server.start()
        return self

    def stop(self) -> None:
        self._server.stop()

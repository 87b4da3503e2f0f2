"""The scanner's rotation drive over Modbus RTU: set the speed, start, stop, read the encoder.
Drives differ, so register addresses, scaling and counts per revolution come from the station
file's [motor] table (documented default map in docs/station.md)."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from core.errors import DeviceError
from hardware.assembly import reading_stamp
from hardware.modbus_line import LineSettings, ModbusLine
from hardware.motor.messages import M_SPEED_RANGE
from hardware.station_settings import MotorSettings


@dataclass(frozen=True)
class DriveStatus:
    """The drive's status flags and encoder position at one instant (host clock)."""

    running: bool
    at_speed: bool
    fault: bool
    counts: int
    stamp: float
    spread: float = 0.0  # the encoder transaction's duration: it was read somewhere inside
    t_start: float = 0.0  # host time the encoder transaction started (or its failed attempt)
    t_end: float = 0.0  # host time it ended


def line_settings(m: MotorSettings) -> LineSettings:
    return LineSettings(
        port=m.port,
        baudrate=m.baud,
        parity=m.parity,
        bytesize=m.bytesize,
        stopbits=m.stopbits,
        unit=m.unit,
        timeout=m.timeout,
        retries=m.retries,
    )


def _signed16(v: int) -> int:
    return v - 0x10000 if v >= 0x8000 else v


def _signed32(hi: int, lo: int) -> int:
    u = (hi << 16) | lo
    return u - 2**32 if u >= 2**31 else u


class ModbusDrive:
    """A drive on Modbus RTU with the register map of ``settings.registers``."""

    # after a failed attempt the drive's late answer may come to one of the next requests (RTU
    # has no transaction ids): their readings may be that old
    SUSPECT_READINGS = 3

    def __init__(self, settings: MotorSettings, line: ModbusLine | None = None) -> None:
        self.settings = settings
        self.line = line or ModbusLine(line_settings(settings), name="motor drive")
        self._suspect_since = 0.0  # start of the transaction whose late answers may still come
        self._suspect_left = 0

    def connect(self) -> None:
        self.line.connect()
        self.read_status()

    def close(self) -> None:
        self.line.close()

    def set_speed(self, rpm: float) -> None:
        """Target speed in rpm (signed), written as ``rpm * speed_scale`` register units."""
        units = round(rpm * self.settings.speed_scale)
        if not -32768 <= units <= 32767:
            raise DeviceError.of(M_SPEED_RANGE, rpm=rpm, scale=self.settings.speed_scale)
        self.line.write(self.settings.registers.speed, [units & 0xFFFF])

    def read_speed_setting(self) -> float:
        return (
            _signed16(self.line.read(self.settings.registers.speed, 1)[0])
            / self.settings.speed_scale
        )

    def start(self) -> None:
        self.line.write(self.settings.registers.command, [self.settings.run_value])

    def stop(self) -> None:
        self.line.write(self.settings.registers.command, [self.settings.stop_value])

    def read_encoder(self) -> int:
        hi, lo = self.line.read(self.settings.registers.encoder, 2)
        return _signed32(hi, lo)

    def read_encoder_span(self) -> tuple[int, float, float]:
        """Encoder counts and the host times between which the drive latched them: the
        transaction's start (or a failed attempt shortly before it, whose late answer this may
        be) and its end."""
        t0 = time.time()
        errors = self.line.errors
        counts = self.read_encoder()
        t1 = time.time()
        start = t0
        if self._suspect_left > 0:
            start = min(t0, self._suspect_since)
            self._suspect_left -= 1
        if self.line.errors != errors:
            self._suspect_since = start
            self._suspect_left = self.SUSPECT_READINGS
        return counts, start, t1

    def read_encoder_stamped(self) -> tuple[int, float, float]:
        """Encoder counts, the host time they were taken (the middle of the span they were
        latched in) and that span's length."""
        counts, t0, t1 = self.read_encoder_span()
        stamp, spread = reading_stamp(t0, t1)
        return counts, stamp, spread

    def read_status(self) -> DriveStatus:
        regs = self.settings.registers
        status = self.line.read(regs.status, 1)[0]
        counts, t0, t1 = self.read_encoder_span()
        stamp, spread = reading_stamp(t0, t1)
        s = self.settings
        return DriveStatus(
            running=bool(status >> s.status_running_bit & 1),
            at_speed=bool(status >> s.status_at_speed_bit & 1),
            fault=bool(status >> s.status_fault_bit & 1),
            counts=counts,
            stamp=stamp,
            spread=spread,
            t_start=t0,
            t_end=t1,
        )

    def counts_to_angle(self, counts: int | float) -> float:
        """Encoder counts -> motor angle, rad (not wrapped)."""
        return 2.0 * math.pi * counts / self.settings.counts_per_rev

"""The motor drive on its own: it answers, reaches its speed, its encoder counts up while turning
forward, the counts per revolution it shows at that speed, and how steady its readings are. The
motor is stopped at the end whatever happened."""

from __future__ import annotations

import contextlib
import dataclasses
import math
import time

import numpy as np

from core.errors import DeviceError
from hardware.assembly import reading_stamp
from hardware.check.report import CheckStep, failed, passed, skipped
from hardware.motor.drive import ModbusDrive
from hardware.station_settings import Station

DEV = "drive"
NAMES = ("answers", "reaches speed", "encoder direction", "counts per revolution", "jitter")
JITTER_LIMIT_MS = 3.0  # the assembly's quick readings are good to about 5 ms


def _open_drive(station: Station) -> tuple[ModbusDrive, list[object]]:
    m = station.motor
    if m.port != "sim":
        return ModbusDrive(m), []
    from hardware.ptycable import PtyCable
    from hardware.sim.drive import SimDrive

    cable = PtyCable()
    settings = dataclasses.replace(m, port=cable.a_path, parity="N")
    sim = SimDrive(cable.b_path, settings, accel_rpm_s=10.0).start()
    return ModbusDrive(settings), [sim, cable]


def _rest(names: tuple[str, ...], why: str) -> list[CheckStep]:
    return [skipped(DEV, n, why) for n in names]


def check_drive(station: Station, seconds: float = 3.0) -> list[CheckStep]:
    m = station.motor
    if m.port == "none":
        return _rest(NAMES, 'no motor ([motor] port = "none")')
    drive, parts = _open_drive(station)
    where = f"{m.port} (unit {m.unit}, {m.baud} baud, parity {m.parity})"
    try:
        try:
            drive.connect()
        except DeviceError as err:
            advice = (
                "check the cable and adapter, [motor] port, baud, parity and unit against the "
                "drive's settings"
            )
            return [failed(DEV, "answers", str(err), advice), *_rest(NAMES[1:], "no answer")]
        steps = [passed(DEV, "answers", f"status read on {where}")]
        try:
            steps += _turning(drive, station, seconds)
        except DeviceError as err:
            done = {s.name for s in steps}
            steps.append(
                failed(
                    DEV,
                    next(n for n in NAMES if n not in done),
                    str(err),
                    "check the drive's display and its Modbus settings",
                )
            )
            done = {s.name for s in steps}
            steps += _rest(tuple(n for n in NAMES if n not in done), "the drive failed above")
        return steps
    finally:
        with contextlib.suppress(DeviceError):
            drive.stop()
        drive.close()
        for part in parts:
            with contextlib.suppress(Exception):
                part.stop() if hasattr(part, "stop") else part.close()  # type: ignore[attr-defined]


def _turning(drive: ModbusDrive, station: Station, seconds: float) -> list[CheckStep]:
    m = station.motor
    drive.set_speed(m.speed_rpm)
    drive.start()
    t0 = time.monotonic()
    deadline = t0 + m.spinup_timeout
    steps: list[CheckStep] = []
    while True:
        status = drive.read_status()
        if status.fault:
            return [
                failed(
                    DEV,
                    "reaches speed",
                    "the drive reports a fault",
                    "read the fault on the drive's display and clear it",
                )
            ]
        if status.at_speed:
            steps.append(
                passed(
                    DEV,
                    "reaches speed",
                    f"at {m.speed_rpm:g} rpm after {time.monotonic() - t0:.1f} s "
                    "(the drive's own flag)",
                )
            )
            break
        if time.monotonic() > deadline:
            return [
                failed(
                    DEV,
                    "reaches speed",
                    f"not at {m.speed_rpm:g} rpm within {m.spinup_timeout:g} s",
                    "check the drive is enabled, the load turns freely, [motor] "
                    "speed_scale and the speed register",
                )
            ]
        time.sleep(m.poll_s)
    readings = []
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        counts, a, b = drive.read_encoder_span()
        readings.append((a, b, counts))
        time.sleep(m.poll_s)
    r = np.array(readings, dtype=np.float64)
    t = np.array([reading_stamp(a, b)[0] for a, b, _ in readings])
    c = r[:, 2]
    slope, icpt = np.polyfit(t - t[0], c, 1)  # counts per second
    moved = c[-1] - c[0]
    if moved == 0:
        steps.append(
            failed(
                DEV,
                "encoder direction",
                "the encoder did not count while turning",
                "check the encoder's cable and [motor.registers] encoder",
            )
        )
        return steps + _rest(NAMES[3:], "the encoder does not count")
    if moved < 0:
        steps.append(
            failed(
                DEV,
                "encoder direction",
                f"counts DOWN ({moved:+.0f} in {t[-1] - t[0]:.1f} s) while turning forward",
                "swap the encoder's A and B channels (or its direction parameter in "
                "the drive) so it counts up at a positive speed",
            )
        )
    else:
        steps.append(
            passed(DEV, "encoder direction", f"counts up ({moved:+.0f} in {t[-1] - t[0]:.1f} s)")
        )
    per_rev = abs(slope) * 60.0 / m.speed_rpm
    figure = f"{per_rev:.0f} counts per revolution at {m.speed_rpm:g} rpm, counts_per_rev = " + str(
        m.counts_per_rev
    )
    if abs(per_rev - m.counts_per_rev) > m.speed_tolerance * m.counts_per_rev:
        steps.append(
            failed(
                DEV,
                "counts per revolution",
                figure,
                f"set [motor] counts_per_rev = {round(per_rev)} if the drive turns at "
                "its set speed (else check speed_scale)",
                measured=per_rev,
            )
        )
    else:
        steps.append(passed(DEV, "counts per revolution", figure, measured=per_rev))
    span_ms = 1000.0 * (r[:, 1] - r[:, 0])
    quick = span_ms <= max(2.0 * span_ms.min(), span_ms.min() + 5.0)  # as the assembly judges
    resid = (c - (icpt + slope * (t - t[0])))[quick]
    resid -= resid.mean()
    rms_ms = 1000.0 * float(np.sqrt(np.mean(resid**2))) / max(abs(slope), 1e-9)
    rms_deg = rms_ms / 1000.0 * m.speed_rpm * 6.0
    slow = 1.0 - float(quick.mean())
    figure = (
        f"{rms_ms:.1f} ms RMS about a steady turn ({rms_deg:.3f} degrees at {m.speed_rpm:g} "
        f"rpm); transactions {np.median(span_ms):.1f} ms median, {span_ms.max():.1f} ms longest, "
        f"{slow:.0%} slow (timed by the quick ones only)"
    )
    if not math.isfinite(rms_ms) or rms_ms > JITTER_LIMIT_MS:
        advice = (
            "readings are unsteady: check the serial adapter (a USB hub, its latency timer), "
            "the cable's shielding and the line's termination"
        )
        steps.append(failed(DEV, "jitter", figure, advice, rms_ms=rms_ms))
    else:
        steps.append(passed(DEV, "jitter", figure, rms_ms=rms_ms))
    return steps

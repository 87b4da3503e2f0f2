"""LiDAR packets and encoder readings -> scan slices, one path for a live scan and for a raw
recording played back: which readings place a revolution is decided from the readings
themselves (never from when the computer got round to it), so a replay gives the same cloud."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterable, Iterator
from dataclasses import asdict, dataclass
from typing import Any, Protocol

import numpy as np

from core.errors import DeviceError
from core.reasons import Reason
from hardware.assembly import TWO_PI, EncoderTrack, reading_stamp
from hardware.lidar.decode import PacketDecoder, Revolution
from hardware.lidar.receiver import PacketCounter
from hardware.motor.messages import (
    M_ENCODER_STOPPED,
    M_ENCODER_UNREADABLE,
    M_SCAN_STOPPED,
    Problems,
)
from hardware.mount import LidarMount, lidar_to_scanner
from hardware.scanslice import ScanSlice
from hardware.station_settings import Station

Reading = tuple[float, float, int]  # host seconds of the transaction's start and end, counts
SETTLE_POLLS = 10  # a slow reading places a revolution's end only after this many poll periods


@dataclass(frozen=True)
class AssemblySettings:
    """The station settings that change how packets and readings become a scan."""

    lidar_model: str = "VLP16"
    has_motor: bool = True
    counts_per_rev: int = 36000
    speed_rpm: float = 1.5
    speed_tolerance: float = 0.05
    poll_s: float = 0.05
    revolutions: int = 10
    max_lost_fraction: float = 0.02

    @classmethod
    def from_station(cls, station: Station) -> AssemblySettings:
        m = station.motor
        return cls(
            lidar_model=station.lidar.model,
            has_motor=m.port != "none",
            counts_per_rev=int(m.counts_per_rev),
            speed_rpm=float(m.speed_rpm),
            speed_tolerance=float(m.speed_tolerance),
            poll_s=float(m.poll_s),
            revolutions=int(station.lidar.revolutions),
            max_lost_fraction=float(station.lidar.max_lost_fraction),
        )

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> AssemblySettings:
        names = {f for f in cls.__dataclass_fields__}
        return cls(**{k: v for k, v in d.items() if k in names})

    def new_track(self) -> EncoderTrack:
        return EncoderTrack(
            self.counts_per_rev,
            self.speed_rpm,
            self.speed_tolerance,
            stall_seconds=max(0.2, 4 * self.poll_s),
        )


def readings_needed(
    readings: list[Reading], end: float, settle_s: float, slack: float = 0.005
) -> int | None:
    """How many readings place a revolution ending at ``end``: up to the first quick one past it
    that started within ``settle_s``; else all that started within ``settle_s`` (at least one
    past ``end``). None while the readings so far cannot tell yet."""
    if not readings:
        return None
    r = np.asarray(readings, dtype=np.float64)
    stamp = 0.5 * (r[:, 0] + r[:, 1])
    spread = np.maximum(0.0, r[:, 1] - r[:, 0])
    past = np.flatnonzero(stamp >= end)
    if past.size == 0:
        return None
    fastest = np.minimum.accumulate(spread)
    quick = spread <= np.maximum(2.0 * fastest, fastest + slack)
    limit = end + settle_s
    ok = past[quick[past] & (r[past, 0] <= limit)]
    if ok.size:
        return int(ok[0]) + 1
    if r[-1, 0] > limit:
        return max(int(past[0]) + 1, int(np.count_nonzero(r[:, 0] <= limit)))
    return None


class ReadingSource(Protocol):
    """Encoder readings as they become known (live) or all at once (recording)."""

    def needed(self, end: float, settle_s: float) -> int: ...

    def take(self, lo: int, hi: int) -> list[Reading]: ...


class LiveReadings:
    """Readings appended by the polling thread; ``needed`` waits for them within a bound."""

    def __init__(self, deadline_s: float) -> None:
        self.readings: list[Reading] = []
        self.errors: list[BaseException] = []
        self.lock = threading.Lock()
        self.deadline_s = deadline_s

    def append(self, reading: Reading) -> None:
        with self.lock:
            self.readings.append(reading)

    def needed(self, end: float, settle_s: float) -> int:
        deadline = time.monotonic() + self.deadline_s + settle_s
        while True:
            if self.errors:
                err = self.errors[0]
                raise DeviceError.of(M_ENCODER_UNREADABLE, err=err) from err
            with self.lock:
                n = readings_needed(self.readings, end, settle_s)
            if n is not None:
                return n
            if time.monotonic() > deadline:
                raise DeviceError.of(M_ENCODER_STOPPED)
            time.sleep(0.005)

    def take(self, lo: int, hi: int) -> list[Reading]:
        with self.lock:
            return list(self.readings[lo:hi])


class RecordedReadings:
    """All readings of a recording, known from the start."""

    def __init__(self, readings: list[Reading]) -> None:
        self.readings = readings

    def needed(self, end: float, settle_s: float) -> int:
        n = readings_needed(self.readings, end, settle_s)
        if n is None:
            if not self.readings or self.readings[-1][1] < end:
                raise DeviceError.of(M_ENCODER_STOPPED)
            n = len(self.readings)
        return n

    def take(self, lo: int, hi: int) -> list[Reading]:
        return self.readings[lo:hi]


class SliceMaker:
    """Decodes packets into revolutions and places each at the motor's angle (ScanSlices)."""

    def __init__(
        self,
        settings: AssemblySettings,
        mount: LidarMount,
        readings: ReadingSource,
        ready: float,
        *,
        keep_lidar: bool = False,
    ) -> None:
        self.settings = settings
        self.mount = mount
        self.readings = readings
        self.ready = ready  # returns measured before (motor ramping) are not used
        self.keep_lidar = keep_lidar  # also keep LiDAR-frame points and angles in slice.info
        self.counter = PacketCounter()
        self.track = settings.new_track()  # the readings used so far
        self.scan_start: float | None = None
        self._fed = 0

    def _place(self, rev: Revolution) -> np.ndarray:
        s = self.settings
        n = self.readings.needed(float(rev.time.max()), SETTLE_POLLS * s.poll_s)
        if n > self._fed:
            for t0, t1, counts in self.readings.take(self._fed, n):
                stamp, spread = reading_stamp(t0, t1)
                self.track.add(stamp, counts, spread)
            self._fed = n
        return self.track.angle_at(rev.time)

    def slices(self, packets: Iterable[tuple[float, bytes]]) -> Iterator[ScanSlice]:
        s = self.settings
        has_motor = s.has_motor
        # on the motor every slice is one LiDAR turn, cut at one azimuth, so slice steps are even
        decoder = PacketDecoder(s.lidar_model, cut_angle=0.0 if has_motor else None)
        track, counter = self.track, self.counter
        start_t: float | None = None
        a0 = 0.0
        index = slow = seen = lost = 0
        source = iter(packets)
        finished = False
        while not finished:
            rev: Revolution | None = None
            for stamp, data in source:
                counter.add(data)
                rev = decoder.feed(stamp, data)
                if rev is not None:
                    break
            else:
                rev = decoder.finish()
                finished = True
            if rev is not None and len(rev.time) == 0:
                rev = None  # the decoder can cut an empty revolution after a hole and a late packet
            if rev is not None and has_motor and rev.time.min() < self.ready:
                rev = _select(rev, rev.time >= self.ready)
            if rev is None or len(rev.time) == 0:
                if finished:
                    return
                continue
            angles = self._place(rev) if has_motor else np.zeros(len(rev.time))
            if start_t is None:
                start_t, a0 = float(rev.time.min()), float(angles[np.argmin(rev.time)])
                self.scan_start = start_t
            turned = angles - a0
            keep = turned < TWO_PI if has_motor else np.ones(len(turned), dtype=bool)
            xyz = lidar_to_scanner(rev.xyz[keep], angles[keep], self.mount)
            problems: list[Reason] = []
            if has_motor:
                problems = track.problems()
                t_end = float(rev.time.max())
                t_from = max(self.ready, t_end - max(1.0, 20 * s.poll_s))
                speed = track.speed_problem(t_from, t_end) if t_end - t_from >= 0.5 else None
                slow = slow + 1 if speed and index > 0 else 0
                if speed and slow >= 3:  # a wrong speed that lasts, not a stall seen early
                    problems.append(speed)
                progress = float(min(1.0, turned.max() / TWO_PI))
            else:
                progress = min(1.0, (index + 1) / max(1, s.revolutions))
            first = int(np.argmin(rev.time))
            info: dict[str, Any] = {
                "packets": counter.received - seen,
                "lost_packets": counter.lost - lost,
                "problems": [str(p) for p in problems],
            }
            if not has_motor:
                info["revolutions_wanted"] = s.revolutions
            if self.keep_lidar:
                info["lidar_xyz"] = rev.xyz[keep]
                info["angles"] = angles[keep]
            yield ScanSlice(
                index=index,
                t=float(rev.time[first] - start_t),
                motor_angle=float(angles[first] % TWO_PI),
                progress=progress,
                xyz=xyz.astype(np.float32),
                intensity=rev.intensity[keep],
                ring=rev.ring[keep],
                time=rev.time[keep] - start_t,
                info=info,
            )
            seen, lost = counter.received, counter.lost
            if problems:
                raise DeviceError.of(M_SCAN_STOPPED, problems=Problems(problems))
            index += 1
            if (has_motor and progress >= 1.0) or (not has_motor and index >= s.revolutions):
                return


def _select(rev: Revolution, keep: np.ndarray) -> Revolution:
    return Revolution(rev.xyz[keep], rev.intensity[keep], rev.ring[keep], rev.time[keep], rev.stamp)

"""Scan assembly: LiDAR points timed against the motor's encoder become one motor revolution in
the scanner frame, with its coverage (lost packets, encoder stalls and jumps, motor speed)
checked and recorded, so a scan that cannot be trusted is refused rather than measured."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from core.cloud import Cloud, make_cloud
from core.errors import DeviceError
from core.pcd import save_pcd
from core.reasons import Reason
from hardware.motor.messages import M_ENCODER_TOO_FEW, M_JUMPED, M_NOT_AT_SPEED, M_STALLED
from hardware.scanslice import ScanSlice

TWO_PI = 2.0 * math.pi


def reading_stamp(t_start: float, t_end: float) -> tuple[float, float]:
    """An encoder reading's time (its transaction's middle) and spread (the transaction's
    length: the drive latched the counts somewhere inside it)."""
    return 0.5 * (t_start + t_end), max(0.0, t_end - t_start)


@dataclass
class EncoderTrack:
    """Encoder readings (host time, counts) -> motor angle at any time; and their checks.

    Each reading is stamped at the middle of its transaction and was latched somewhere inside it,
    so a slow transaction (the polling thread descheduled, a retry) has an uncertain time: speeds
    come from the quick readings only, and a slow reading is placed inside its transaction where
    the quick ones before it put it."""

    counts_per_rev: int
    expected_rpm: float
    speed_tolerance: float = 0.05
    stall_seconds: float = 0.5
    quick_slack: float = 0.005  # s a quick transaction may take beyond the fastest one
    t: list[float] = field(default_factory=list)
    counts: list[int] = field(default_factory=list)
    spread: list[float] = field(default_factory=list)  # each reading's transaction duration, s
    checked: int = 0  # readings already checked for jumps

    def add(self, stamp: float, counts: int, spread: float = 0.0) -> None:
        if self.t and stamp <= self.t[-1]:
            return
        self.t.append(stamp)
        self.counts.append(int(counts))
        self.spread.append(max(0.0, float(spread)))

    @property
    def last_time(self) -> float:
        return self.t[-1] if self.t else -math.inf

    def quick(self) -> np.ndarray:
        """Readings whose transaction took at most twice the fastest one (or the fastest plus
        ``quick_slack``): their time is known to within a few milliseconds."""
        s = np.asarray(self.spread)
        if s.size == 0:
            return np.zeros(0, dtype=bool)
        fastest = float(s.min())
        return s <= max(2.0 * fastest, fastest + self.quick_slack)

    @property
    def last_quick_time(self) -> float:
        """Time of the newest quick reading (angles up to it are settled)."""
        fast = np.flatnonzero(self.quick())
        return self.t[int(fast[-1])] if fast.size else -math.inf

    def times(self) -> np.ndarray:
        """Each reading's best time: a quick one at its transaction's middle; a slow one where the
        motor, at its set speed since the last quick reading, reached its counts, kept inside its
        transaction (so a stall or a wrong speed costs at most half of that)."""
        t = np.asarray(self.t)
        quick = self.quick()
        rate = self.expected_rpm / 60.0 * self.counts_per_rev  # counts per second
        if quick.all() or not quick.any() or rate == 0:
            return t
        c = np.asarray(self.counts, dtype=np.float64)
        half = 0.5 * np.asarray(self.spread)
        prev = np.maximum.accumulate(np.where(quick, np.arange(t.size), -1))
        p = np.maximum(prev, 0)
        guess = np.clip(t[p] + (c - c[p]) / rate, t - half, t + half)
        return np.maximum.accumulate(np.where(quick | (prev < 0), t, guess))

    def angle_at(self, times: np.ndarray) -> np.ndarray:
        """Motor angle (rad, not wrapped) at each time, linear between the readings' best times."""
        if len(self.t) < 2:
            raise DeviceError.of(M_ENCODER_TOO_FEW)
        c = np.asarray(self.counts, dtype=np.float64)
        return np.interp(times, self.times(), c) * (TWO_PI / self.counts_per_rev)

    def rpm_between(self, t0: float, t1: float) -> float:
        """Mean measured speed over [t0, t1] from the quick readings inside it."""
        t = np.asarray(self.t)
        inside = np.flatnonzero((t >= t0) & (t <= t1) & self.quick())
        if inside.size < 2:
            return float("nan")
        i, j = inside[0], inside[-1]
        revs = (self.counts[j] - self.counts[i]) / self.counts_per_rev
        return revs / (t[j] - t[i]) * 60.0

    def problems(self) -> list[Reason]:
        """Stalls, jumps and a wrong speed in the readings so far (new readings only)."""
        out: list[Reason] = []
        n = len(self.t)
        if n < 3:
            return out
        t = np.asarray(self.t)
        c = np.asarray(self.counts, dtype=np.float64)
        rate = self.expected_rpm / 60.0 * self.counts_per_rev  # counts per second
        lo = max(self.checked, 1)
        dt = np.diff(t[lo - 1 :])
        dc = np.diff(c[lo - 1 :])
        # further than 1.5x the set speed can turn between the two latches, at the most apart
        # their spans allow (a slow poll alone no longer hides a jump)
        spans = np.asarray(self.spread[lo - 1 :])
        elapsed = dt + 0.5 * (spans[1:] + spans[:-1])
        limit = np.maximum(1.5 * rate * elapsed, self.counts_per_rev / 180.0)
        bad = np.flatnonzero((dc > limit) | (dc < -self.counts_per_rev / 720.0))
        for k in bad[:3]:
            deg = dc[k] * 360.0 / self.counts_per_rev
            out.append(Reason(M_JUMPED, {"deg": float(deg), "dt": float(dt[k])}))
        window = t >= t[-1] - self.stall_seconds
        if t[-1] - t[0] >= self.stall_seconds and np.count_nonzero(window) >= 2:
            moved = c[window][-1] - c[window][0]
            if moved < 0.1 * rate * (t[window][-1] - t[window][0]):
                out.append(
                    Reason(M_STALLED, {"moved": float(moved), "seconds": self.stall_seconds})
                )
        self.checked = n
        return out

    def speed_problem(self, t0: float, t1: float) -> Reason | None:
        rpm = self.rpm_between(t0, t1)
        if math.isfinite(rpm) and abs(rpm - self.expected_rpm) > self.speed_tolerance * abs(
            self.expected_rpm
        ):
            return Reason(M_NOT_AT_SPEED, {"rpm": rpm, "expected": self.expected_rpm})
        return None


@dataclass
class Coverage:
    """What a scan covered and what went wrong, kept in the scan's metadata."""

    slices: int = 0
    points: int = 0
    packets: int = 0
    lost_packets: int = 0
    lost_fraction: float = 0.0
    turn_deg: float = 0.0  # how much of the motor revolution the slices cover
    max_gap_deg: float = 0.0  # largest motor-angle step between consecutive slices
    slice_step_deg: float = 0.0  # the usual step (median)
    revolutions_wanted: int = 0  # LiDAR revolutions a scan without a motor asks for (0: motor)
    problems: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def measure_coverage(slices: list[ScanSlice]) -> Coverage:
    cov = Coverage(slices=len(slices), points=sum(len(s) for s in slices))
    for s in slices:
        cov.packets += int(s.info.get("packets", 0))
        cov.lost_packets += int(s.info.get("lost_packets", 0))
        cov.problems += [p for p in s.info.get("problems", []) if p not in cov.problems]
    total = cov.packets + cov.lost_packets
    cov.lost_fraction = cov.lost_packets / total if total else 0.0
    if slices:
        cov.turn_deg = float(slices[-1].progress) * 360.0
        cov.revolutions_wanted = int(slices[-1].info.get("revolutions_wanted", 0))
        angles = np.unwrap(np.array([s.motor_angle for s in slices], dtype=np.float64))
        if angles.size > 2:
            steps = np.abs(np.diff(angles))
            cov.max_gap_deg = float(np.degrees(steps.max()))
            cov.slice_step_deg = float(np.degrees(np.median(steps)))
    return cov


def assemble_scan(
    slices: Iterable[ScanSlice],
    metadata: dict[str, Any] | None = None,
    *,
    strict: bool = True,
    max_lost_fraction: float = 0.02,
    max_gap_deg: float = 2.0,
    min_turn_deg: float = 359.0,
) -> Cloud:
    """One Cloud from a scan's slices, with ``metadata["coverage"]``; DeviceError when ``strict``
    and the scan cannot be trusted (lost packets, motor problems, an incomplete revolution)."""
    parts = list(slices)
    cov = measure_coverage(parts)
    fatal = list(cov.problems)
    if cov.lost_fraction > max_lost_fraction:
        fatal.append(
            f"{cov.lost_fraction:.1%} of the LiDAR packets were lost "
            f"({cov.lost_packets} of {cov.packets + cov.lost_packets})"
        )
    if cov.turn_deg < min_turn_deg and cov.revolutions_wanted:
        fatal.append(
            f"{cov.slices} of the {cov.revolutions_wanted} LiDAR revolutions wanted "
            "([lidar] revolutions) were found: the recording or the stream ended early"
        )
    elif cov.turn_deg < min_turn_deg:
        fatal.append(f"the scan covers {cov.turn_deg:.1f} of 360 degrees")
    if cov.max_gap_deg > max(max_gap_deg, 1.6 * cov.slice_step_deg):
        fatal.append(f"a {cov.max_gap_deg:.1f} degree gap in the motor angle between slices")
    cov.problems = fatal
    if strict and fatal:
        raise DeviceError("scan cannot be trusted: " + "; ".join(fatal))
    meta = dict(metadata or {})
    meta["coverage"] = cov.to_dict()
    if not parts:
        return make_cloud(np.zeros((0, 3), np.float32), {}, metadata=meta)
    xyz = np.concatenate([s.xyz for s in parts]).astype(np.float32, copy=False)
    fields = {
        "intensity": np.concatenate([s.intensity for s in parts]),
        "ring": np.concatenate([s.ring for s in parts]),
        "time": np.concatenate([s.time for s in parts]),
    }
    return make_cloud(xyz, fields, metadata=meta)


def save_scan(cloud: Cloud, path: str | Path) -> None:
    """Save a scan per the contract: binary PCD with intensity, ring and time, and its metadata."""
    save_pcd(path, cloud)

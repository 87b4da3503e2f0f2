"""``truckloc calibrate-mount RECORDING --station FILE``: the LiDAR's seat on the motor from one
raw recording of the lane (the two halves of the LiDAR's spin laid on each other), written into
the station file's ``[mount]``, so scans stop carrying a hand-typed mounting error."""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path

NAME = "calibrate-mount"
HELP = (
    "Find the LiDAR's mount (roll, pitch, offset across the motor axis) from one raw recording "
    "of the lane and write it into the station file's [mount]; yaw and the offset along the "
    "axis cannot be seen from a recording and are kept."
)
MAX_ANGLE_DEG = 5.0  # a seat further off square than this is a wrong fit, not a mount
MAX_OFFSET_M = 0.25


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("recording", type=Path, help="recording folder (lidar.pcap, encoder.csv)")
    parser.add_argument(
        "--station", type=Path, required=True, help="station file (TOML), [mount] updated in place"
    )
    parser.add_argument("--dry-run", action="store_true", help="print the fit, do not write")


def _cm(v: float) -> str:
    return f"{100.0 * v:.2f} cm"


def run(args: argparse.Namespace) -> int:
    from core.errors import InputError, LocalizationError
    from hardware.mount_calibration import calibrate_recording
    from hardware.station import load_station, save_station

    station = load_station(args.station)
    cal = calibrate_recording(args.recording, station.mount)
    fit, old, new = cal.fit, cal.before, cal.after
    print(
        f"mount fit: {fit.pairs:,} surface patches seen by both halves of the LiDAR's spin, "
        f"{fit.iterations} matchings, {fit.seconds:.1f} s"
    )
    print(
        f"halves apart: median {_cm(fit.median_before)} before, {_cm(fit.median_after)} after "
        f"(RMS {_cm(fit.rms_before)} -> {_cm(fit.rms_after)})"
    )
    for name, a, b, unit in (
        ("roll", old.roll_deg, new.roll_deg, "deg"),
        ("pitch", old.pitch_deg, new.pitch_deg, "deg"),
        ("offset x", old.offset[0], new.offset[0], "m"),
        ("offset y", old.offset[1], new.offset[1], "m"),
    ):
        print(f"  {name:<9} {a:+.4f} -> {b:+.4f} {unit}")
    print(
        f"  yaw {new.yaw_deg:+.4f} deg and offset z {new.offset[2]:+.4f} m kept: they turn and "
        "lift both halves alike, so no recording shows them"
    )
    if (
        max(abs(new.roll_deg), abs(new.pitch_deg)) > MAX_ANGLE_DEG
        or math.hypot(new.offset[0], new.offset[1]) > MAX_OFFSET_M
        or not fit.median_after < max(fit.median_before, 0.01)
    ):
        raise LocalizationError(
            "the mount fit did not converge to a plausible mount (more than "
            f"{MAX_ANGLE_DEG:g} degrees or {100 * MAX_OFFSET_M:g} cm off, or the halves no "
            f"closer); {args.station} was not changed: record a turn that sees the ground and "
            "walls all round"
        )
    if args.dry_run:
        return 0
    station = dataclasses.replace(station, mount=new)
    try:
        save_station(station, args.station, tables=("mount",))
    except OSError as err:
        raise InputError(f"cannot write {args.station}: {err.strerror or err}") from err
    print(f"written to {args.station} [mount]")
    return 0

"""``truckloc replay DIR``: a raw recording assembled into its scan again through the live
scanner's own code, so a scan that went wrong at a depot can be looked at in the lab."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from core.errors import InputError

NAME = "replay"
HELP = (
    "Assemble a raw recording (a scan's recording/ folder) into its scan again, bit for bit; "
    "write it with --out, compare it with a scan file with --compare (exit 1 if they differ)."
)
FIELDS = ("intensity", "ring", "time")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("recording", type=Path, help="recording folder (lidar.pcap, encoder.csv)")
    parser.add_argument("--out", type=Path, help="write the assembled scan here (.pcd)")
    parser.add_argument("--compare", type=Path, metavar="SCAN", help="scan file to compare with")
    parser.add_argument(
        "--station", type=Path, help="use this station file's [mount] instead of the recorded one"
    )
    parser.add_argument(
        "--lenient", action="store_true", help="assemble even a scan the checks would refuse"
    )


def differences(a: object, b: object) -> list[str]:
    """What differs between two clouds' points and fields (empty: identical, bit for bit)."""
    out: list[str] = []
    if len(a) != len(b):  # type: ignore[arg-type]
        return [f"{len(a)} points against {len(b)}"]  # type: ignore[arg-type]
    if not np.array_equal(a.xyz, b.xyz):  # type: ignore[attr-defined]
        out.append("x y z")
    for name in FIELDS:
        fa, fb = a.fields.get(name), b.fields.get(name)  # type: ignore[attr-defined]
        if fa is None or fb is None or not np.array_equal(fa, fb):
            out.append(name)
    return out


def run(args: argparse.Namespace) -> int:
    from core.formats import load_cloud
    from hardware.assembly import save_scan
    from hardware.recording import assemble_recording, load_recording

    rec = load_recording(args.recording)
    mount = None
    if args.station is not None:
        from hardware.station import load_station

        mount = load_station(args.station).mount
    cloud = assemble_recording(rec, mount, strict=not args.lenient)
    cov = cloud.metadata["coverage"]
    print(
        f"replayed {args.recording}: {rec.info.get('packets')} packets, "
        f"{rec.info.get('readings')} encoder readings -> {len(cloud):,} points, "
        f"{cov['turn_deg']:.1f} degrees, {cov['lost_packets']} lost packets"
    )
    if args.out is not None:
        if args.out.suffix.lower() != ".pcd":
            raise InputError(f"--out {args.out}: the replayed scan is written as .pcd")
        save_scan(cloud, args.out)
        print(f"wrote {args.out}")
    if args.compare is not None:
        diff = differences(cloud, load_cloud(args.compare))
        if diff:
            print(f"differs from {args.compare}: {', '.join(diff)}")
            return 1
        print(f"identical to {args.compare}, bit for bit")
    return 0

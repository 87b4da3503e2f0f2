"""``truckloc station check --station FILE``: each device of a station on its own, then a test
scan, every step PASS or FAIL with what to do next; the report is saved (JSON, text, PDF) for the
depot's commissioning file. No plan is ever sent to the arm."""

from __future__ import annotations

import argparse
import sys
from datetime import datetime
from pathlib import Path

NAME = "station"
HELP = "Station tools. 'check': each device on its own and a test scan, PASS or FAIL per step."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", metavar="ACTION", parser_class=type(parser))
    sub.required = True
    p = sub.add_parser(
        "check",
        help="check the LiDAR, the drive, a test scan and the arm controller (exit 4 on a FAIL)",
    )
    p.add_argument("--station", type=Path, required=True, help="station file (TOML)")
    p.add_argument(
        "--out", type=Path, help="folder for the report (default ./station-check-DATE-TIME)"
    )
    p.add_argument("--no-scan", action="store_true", help="skip the test scan")
    p.add_argument(
        "--seconds", type=float, default=2.0, help="seconds of LiDAR traffic and drive readings"
    )
    p.add_argument("--quiet", action="store_true", help="print only the summary")


def run(args: argparse.Namespace) -> int:
    from core.errors import InputError
    from hardware.check.report import write_pdf
    from hardware.check.run import run_check
    from hardware.station import load_station

    if not 0.5 <= args.seconds <= 60:
        raise InputError(f"--seconds must be between 0.5 and 60, got {args.seconds}")
    station = load_station(args.station)
    out = args.out or Path(f"station-check-{datetime.now():%Y%m%d-%H%M%S}")

    def show(step: object) -> None:
        if not args.quiet:
            print(step.line(), flush=True)  # type: ignore[attr-defined]

    if not args.quiet:
        print(f"checking the station {args.station} (no plan is sent to the arm) ...")
    report = run_check(station, seconds=args.seconds, on_step=show, scan=not args.no_scan)
    report.station = str(args.station)
    js, txt = report.save(out)
    pdf = write_pdf(report, out / "station-check.pdf")
    fails = report.failures()
    print(
        "ALL STEPS PASSED"
        if not fails
        else f"{len(fails)} step(s) FAILED: " + ", ".join(f"{s.device} {s.name}" for s in fails)
    )
    print(f"report: {txt}, {js}, {pdf}")
    if fails:
        first = fails[0]
        print(f"truckloc: station check failed at {first.device} {first.name}", file=sys.stderr)
        return 4
    return 0

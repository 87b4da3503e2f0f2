"""``truckloc scan --station FILE --out DIR``: one scan from the station's scanner without the
window, so a technician can scan from a shell at the depot and take the raw data to the lab.

Everything goes into a hidden folder beside DIR that is renamed to DIR only once complete:
Ctrl-C (which stops the motor) or a device failure leaves nothing half-written."""

from __future__ import annotations

import argparse
import contextlib
import shutil
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

from core.errors import DeviceError, InputError
from core.scan_messages import M_SCANNER_NO_POINTS


class SiteMismatchError(InputError):
    """The site does not fit the scan just made: the scan is kept, the site can be fixed."""


NAME = "scan"
HELP = (
    "Run one scan from the station's scanner (simulated, live LiDAR + drive, or a pcap) and write "
    "DIR/scan.pcd, DIR/recording/ (the raw packets and encoder readings, for truckloc replay and "
    "calibrate-mount; the simulated scanner writes one too) and, with "
    "--site, DIR/result.json (exit 3 if not localized, 4 on a device failure)."
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--station", type=Path, required=True, help="station file (TOML)")
    parser.add_argument("--out", type=Path, required=True, help="new output folder")
    parser.add_argument("--site", type=Path, help="site file: also locate and write result.json")
    parser.add_argument("--quiet", action="store_true", help="no progress, only errors")
    from truckloc_gui.commands.locate import add_truck_id_argument

    add_truck_id_argument(parser)


class Progress:
    """Degrees turned, points and lost packets on one terminal line (a line per 10% when piped)."""

    def __init__(self, quiet: bool) -> None:
        self.quiet = quiet
        self.tty = sys.stdout.isatty()
        self.points = 0
        self.lost = 0
        self._shown = -1
        self.t0 = time.monotonic()

    def slice(self, s: Any) -> None:
        self.points += len(s)
        self.lost += int(s.info.get("lost_packets", 0))
        if self.quiet:
            return
        deg = 360.0 * float(s.progress)
        line = f"scanning: {deg:5.1f} degrees, {self.points:,} points, {self.lost} lost packets"
        if self.tty:
            print("\r" + line, end="", flush=True)
        elif int(deg // 36) > self._shown:
            self._shown = int(deg // 36)
            print(line, flush=True)

    def done(self) -> None:
        if not self.quiet and self.tty:
            print()


def _fresh_out(out: Path) -> None:
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise InputError(f"--out {out} already exists and is not an empty folder; name a new one")


def scan_once(scanner: Any, stop: threading.Event, progress: Progress) -> list[Any]:
    """The scan's slices; the generator is closed whatever happens, so the motor is stopped."""
    slices: list[Any] = []
    gen = scanner.scan_slices(stop)
    try:
        for s in gen:
            slices.append(s)
            progress.slice(s)
    finally:
        gen.close()
        progress.done()
    if not slices:
        raise DeviceError.of(M_SCANNER_NO_POINTS)
    return slices


def run(args: argparse.Namespace) -> int:
    from core.site import load_site
    from hardware.factory import open_scanner
    from hardware.station import load_station
    from truckloc_gui.commands.locate import checked_truck_id

    truck_id = checked_truck_id(args)
    station = load_station(args.station)
    site = load_site(args.site) if args.site is not None else None
    out: Path = args.out
    _fresh_out(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{out.name}.part-", dir=out.parent))
    scanner = open_scanner(station)
    if hasattr(scanner, "record_parent"):
        scanner.record_parent = work  # type: ignore[attr-defined]
        scanner.record = True  # type: ignore[attr-defined]
    try:
        try:
            code, result, cloud = _scan_into(scanner, station, site, work, args.quiet, truck_id)
        except SiteMismatchError as err:
            _move_into_place(work, out)
            raise InputError(
                f"{err}; the scan was kept at {out / 'scan.pcd'}: fix the site file and locate "
                f"it again with truckloc locate {out / 'scan.pcd'} --site {args.site}"
            ) from err
        _move_into_place(work, out)
    except DeviceError as err:
        kept = _keep_refused_recording(scanner, work, out)
        if kept is not None:
            raise DeviceError(f"{err} (its raw recording is kept in {kept})") from err
        raise
    finally:
        with contextlib.suppress(Exception):
            scanner.disconnect()
        if work.exists():
            shutil.rmtree(work, ignore_errors=True)
    if not args.quiet:
        print(f"wrote {out}")
    if result is not None:
        _record(result, cloud, site, args, station, out, truck_id)
    return code


def _record(
    result: Any, cloud: Any, site: Any, args: argparse.Namespace, station: Any, out: Path,
    truck_id: str | None,
) -> None:  # fmt: skip
    """A station scan is a run of the station: into its history, as the window records it."""
    from records.location import history_location
    from truckloc_gui.commands.locate import record_cli_run

    location = history_location(station, args.station)
    recording = out / "recording"
    # the history keeps its own copy (it moves what it is given); DIR/recording stays for replay
    with tempfile.TemporaryDirectory(prefix=f".{out.name}.rec-", dir=out.parent) as tmp:
        copy = None
        if recording.is_dir():
            copy = Path(tmp) / "recording"
            shutil.copytree(recording, copy)
        run_id = record_cli_run(result, cloud, site, args.site, location, truck_id, copy)
    if not args.quiet:
        from records.database import resolve_url, sim_history_url

        sim = " --sim" if location.url == resolve_url(sim_history_url()) else ""
        print(f"recorded as run {run_id} of station {location.station} (truckloc history{sim})")


def _move_into_place(work: Path, out: Path) -> None:
    if out.exists():
        out.rmdir()
    work.rename(out)


def _scan_into(
    scanner: Any, station: Any, site: Any, work: Path, quiet: bool, truck_id: str | None = None
) -> tuple[int, Any, Any]:
    """Scan into ``work``; with a site also locate: (exit code, result or None, cloud)."""
    from hardware.assembly import assemble_scan, save_scan
    from hardware.recording import keep_recording, scan_metadata

    stop = threading.Event()
    progress = Progress(quiet)
    scanner.connect()
    try:
        slices = scan_once(scanner, stop, progress)
    except KeyboardInterrupt:
        stop.set()
        raise
    recording = getattr(scanner, "recording", None)
    if recording is not None:
        keep_recording(recording, work / "recording")
    name = str(getattr(scanner, "name", "scanner"))
    cloud = assemble_scan(
        slices, scan_metadata(name, slices), max_lost_fraction=station.lidar.max_lost_fraction
    )
    save_scan(cloud, work / "scan.pcd")
    cov = cloud.metadata["coverage"]
    if not quiet:
        print(
            f"scan: {len(cloud):,} points, {cov['turn_deg']:.1f} degrees, largest gap "
            f"{cov['max_gap_deg']:.2f} degrees, {cov['lost_packets']} lost packets"
        )
    if site is None:
        return 0, None, cloud
    from core.locate import locate
    from truckloc_gui.commands.locate import summary, write_result

    try:
        result = locate(cloud, site)
    except InputError as err:  # the site's ground patch or rectangle misses this scan
        raise SiteMismatchError(str(err)) from err
    write_result(result, work / "result.json", truck_id)
    if not quiet:
        print(summary(result, truck_id))
    if not result.ok:
        print(f"truckloc: not localized: {result.error}", file=sys.stderr)
        return 3, result, cloud
    return 0, result, cloud


def _keep_refused_recording(scanner: Any, work: Path, out: Path) -> Path | None:
    """A complete scan the assembly refused: its raw recording alone goes to DIR/recording, the
    lab's way to see why (no scan.pcd, no result)."""
    rec = work / "recording"
    if not rec.is_dir():
        return None
    for child in work.iterdir():
        if child != rec:
            shutil.rmtree(child) if child.is_dir() else child.unlink()
    if out.exists():
        out.rmdir()
    work.rename(out)
    return out / "recording"

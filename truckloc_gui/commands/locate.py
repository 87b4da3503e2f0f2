"""``truckloc locate SCAN --site SITE``: run the localization method on a recorded scan and say
what it found, so a scan from any station can be re-run and checked from a shell."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

NAME = "locate"
HELP = "Find the compartment's corners and sampling points in a scan file (exit 3 if refused)."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scan", type=Path, help="scan file: .pcd, .ply, .las, .laz, .npy or .npz")
    parser.add_argument("--site", type=Path, required=True, help="site file (TOML)")
    parser.add_argument(
        "--json", type=Path, default=None, metavar="OUT", help="write the result JSON here"
    )
    add_truck_id_argument(parser)
    parser.add_argument("--quiet", action="store_true", help="print nothing but errors")
    parser.add_argument(
        "--record",
        action="store_true",
        help="also record the run in the history (a re-run of a recorded scan is not, by default)",
    )
    from truckloc_gui.commands.dbargs import add_db_argument

    add_db_argument(parser)


def add_truck_id_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--truck-id",
        metavar="ID",
        help="the truck's registration or the depot's ticket number (kept in the result JSON)",
    )


def checked_truck_id(args: argparse.Namespace) -> str | None:
    """``--truck-id`` as stored (exit 2 on bad characters or length), before any work."""
    text = getattr(args, "truck_id", None)
    if text is None:  # the records package (and SQLAlchemy) only when an id is given
        return None
    from records.truck_id import normalize_truck_id

    return normalize_truck_id(text)


def write_result(result: Any, path: Path, truck_id: str | None) -> None:
    """The contract's result JSON (atomically), with ``truck_id`` added when one was given."""
    import json

    from core.fileio import atomic_write

    data = result.to_json_dict()
    if truck_id is not None:
        data["truck_id"] = truck_id
    text = json.dumps(data, indent=2)
    try:
        atomic_write(Path(path), lambda fh: fh.write(text.encode("utf-8") + b"\n"))
    except OSError as err:
        from core.errors import InputError

        raise InputError(f"cannot write {path}: {err.strerror or err}") from err


def record_cli_run(
    result: Any,
    cloud: Any,
    site: Any,
    site_path: Path,
    location: Any,
    truck_id: str | None,
    recording: Path | None = None,
) -> int:
    """File the run as the window does (records.run_writer): "located" when the truck passed
    (this command sends nothing), "refused" when the method refused it; returns the run id."""
    import getpass
    from datetime import UTC, datetime

    from records import HistoryDatabase
    from records.run_writer import PendingRun, RunToRecord, write_record

    try:
        operator = getpass.getuser() or "operator"
    except (OSError, KeyError):
        operator = "operator"
    pending = PendingRun(
        result=result,
        cloud=cloud,
        site=site,
        site_path=site_path,
        started_at=datetime.now(UTC),
        recording=recording,
        truck_id=truck_id,
    )
    decision = "located" if result.ok else "refused"
    with HistoryDatabase(location.url, scan_dir=location.scan_dir) as db:
        return write_record(db, RunToRecord(pending, decision, operator, location, None))


def _fmt_point(p: Any) -> str:
    return "(" + ", ".join(f"{v:8.3f}" for v in p) + ")"


def summary(result: Any, truck_id: str | None = None) -> str:
    """A few lines for a person: dimensions, corners, quality, time per stage."""
    q = result.quality
    lines = [] if truck_id is None else [f"truck {truck_id}"]
    if result.ok:
        lines.append(
            f"compartment {result.length:.3f} m x {result.width:.3f} m "
            f"(layout: {q['layout']['side']} side, rear {q['layout']['rear']})"
        )
        for i, (p, s) in enumerate(zip(result.corners, result.corners_site, strict=True), 1):
            lines.append(f"  c{i} scanner {_fmt_point(p)}   site {_fmt_point(s)}")
        lines.append(f"sampling points: {len(result.sampling_points)} (seed {result.seed})")
        plan = q.get("sampling") or {}
        if plan:
            lines.append(
                f"  pattern {plan['pattern']}, floor {plan['floor_z']:.3f} m "
                f"({plan['floor_source']}), depth limit {plan['depth_limit_z']:.3f} m, "
                f"{plan['moved']} moved, {plan['obstacles']} obstacle footprints"
            )
            if plan.get("pattern_extent"):
                (l0, l1), (p0, p1) = plan["load_extent"], plan["pattern_extent"]
                lines.append(
                    f"  grain seen {l0:.2f}..{l1:.2f} m from the rear; pattern over "
                    f"{p0:.2f}..{p1:.2f} m"
                )
        for k, e in enumerate(result.sampling or [], 1):
            why = f"  moved: {e['moved']}" if e["moved"] else ""
            lines.append(
                f"  {k:2d} site ({e['site'][0]:8.3f}, {e['site'][1]:8.3f})  surface "
                f"{e['surface_z']:.3f} m  depth limit {e['depth_limit_z']:.3f} m{why}"
            )
    else:
        lines.append(f"NOT LOCALIZED: {result.error}")
    for name in ("side", "rear"):
        if name in q:
            p = q[name]
            lines.append(
                f"  {name:4s} panel: line RMS {100 * p['line_rms']:.1f} cm, {p['inliers']} inliers"
                f" ({100 * p['inlier_fraction']:.0f}%), end by {p['stop']}, density step "
                f"{p['density_step']}, coverage {p['coverage']}"
            )
    lines.append("time: " + ", ".join(f"{k} {1000 * v:.0f} ms" for k, v in result.timings.items()))
    return "\n".join(lines)


def _drop_previous_result(path: Path) -> None:
    """A failed run must not leave the last truck's ok result where a script will send it."""
    from core.errors import InputError

    if path.exists() and not path.is_file():
        raise InputError(f"--json {path} is not a regular file (a folder, device or pipe)")
    try:
        path.unlink(missing_ok=True)
    except OSError as err:
        raise InputError(f"cannot replace {path}: {err.strerror or err}") from err


def _history_location(args: argparse.Namespace) -> Any:
    from records.database import resolve_url, sim_history_url
    from records.location import HistoryLocation

    url = sim_history_url() if args.sim else args.db
    return HistoryLocation(url=resolve_url(url), scan_dir=None, keep_scans=True, station="locate")


def run(args: argparse.Namespace) -> int:
    from core.formats import load_cloud
    from core.locate import locate
    from core.site import load_site

    truck_id = checked_truck_id(args)
    if (args.db is not None or args.sim) and not args.record:
        from core.errors import InputError

        raise InputError("--db and --sim name the history --record writes to; add --record")
    if args.json is not None:
        _drop_previous_result(args.json)
    site = load_site(args.site)
    t0 = time.perf_counter()
    cloud = load_cloud(args.scan, fields=args.record)  # a run recorded keeps the fields
    load_time = time.perf_counter() - t0
    result = locate(cloud, site)
    result.timings["load"] = load_time  # the file read is a stage of this command too
    if args.json is not None:
        write_result(result, args.json, truck_id)
    if not args.quiet:
        print(summary(result, truck_id))
    if args.record:
        run_id = record_cli_run(result, cloud, site, args.site, _history_location(args), truck_id)
        if not args.quiet:
            print(f"recorded as run {run_id} (truckloc history{' --sim' if args.sim else ''})")
    if not result.ok:
        print(f"truckloc: not localized: {result.error}", file=sys.stderr)
        return 3
    return 0

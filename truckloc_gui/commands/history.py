"""``truckloc history``: the recorded runs, newest first, as a table or JSON, filtered by date,
dimensions and outcome, so a depot can answer "where was this truck sampled?" from a shell."""

from __future__ import annotations

import argparse
import json
import math
import sys
from datetime import UTC, datetime
from pathlib import Path

from core.errors import InputError
from records import (
    HistoryDatabase,
    RunFilter,
    count_runs,
    export_csv,
    list_audit,
    list_runs,
    list_verifications,
    needs_verification,
)
from records.database import sim_history_url
from records.runs import DECISIONS
from records.truck_id import normalize_truck_id
from truckloc_gui.commands.dbargs import add_db_argument

NAME = "history"
__all__ = ["add_arguments", "add_db_argument", "no_runs_note", "open_history", "run"]

HELP = "List the recorded runs (newest first), filtered by date, dimensions and outcome."


def parse_date(text: str) -> datetime:
    """A date or date-time (ISO 8601); without a zone it is local time."""
    try:
        value = datetime.fromisoformat(text.strip())
    except ValueError as err:
        raise InputError(f"not a date: {text!r} (use YYYY-MM-DD or YYYY-MM-DDTHH:MM)") from err
    return (value if value.tzinfo else value.astimezone()).astimezone(UTC)


def open_history(args: argparse.Namespace) -> HistoryDatabase | None:
    """The history the arguments name; None when none has been made yet at the default place
    (no run recorded on this machine), which is an empty history, not an error."""
    from records.database import resolve_url

    explicit = getattr(args, "db", None)
    url = sim_history_url() if getattr(args, "sim", False) else explicit
    resolved = resolve_url(url)
    sqlite = resolved.startswith("sqlite:///")
    if sqlite and explicit is None and not Path(resolved.removeprefix("sqlite:///")).is_file():
        return None
    return HistoryDatabase(url, must_exist=True)


def no_runs_note(args: argparse.Namespace) -> str:
    """What to say when there are no runs: and where the demo's runs are, if elsewhere."""
    from records.database import resolve_url

    text = "no runs recorded yet"
    if not getattr(args, "sim", False) and getattr(args, "db", None) is None:
        sim = resolve_url(sim_history_url())
        if sim != resolve_url(None) and Path(sim.removeprefix("sqlite:///")).is_file():
            text += " (truckloc demo records the simulated station's runs: truckloc history --sim)"
    return text


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--since", metavar="DATE", help="runs from this date on (local time)")
    parser.add_argument("--until", metavar="DATE", help="runs before this date (local time)")
    parser.add_argument(
        "--outcome", action="append", choices=DECISIONS, help="only these decisions (repeatable)"
    )
    for name in ("min-length", "max-length", "min-width", "max-width"):
        parser.add_argument(f"--{name}", type=float, metavar="M", help=f"{name.replace('-', ' ')}")
    parser.add_argument(
        "--truck-id", metavar="ID", help="only this truck's runs (registration or ticket number)"
    )
    parser.add_argument("--limit", type=int, default=50, help="at most this many runs (0: all)")
    parser.add_argument("--json", action="store_true", help="print the runs as JSON")
    parser.add_argument("--csv", type=Path, metavar="FILE", help="also export them to CSV")
    show = parser.add_mutually_exclusive_group()
    show.add_argument(
        "--verifications", action="store_true", help="list the verifications instead of runs"
    )
    show.add_argument(
        "--audit", action="store_true", help="list the calibration audit trail instead of runs"
    )
    add_db_argument(parser)


def build_filter(args: argparse.Namespace) -> RunFilter:
    return RunFilter(
        since=parse_date(args.since) if args.since else None,
        until=parse_date(args.until) if args.until else None,
        min_length=args.min_length,
        max_length=args.max_length,
        min_width=args.min_width,
        max_width=args.max_width,
        decisions=tuple(args.outcome) if args.outcome else None,
        truck_id=normalize_truck_id(args.truck_id),
    )


def run(args: argparse.Namespace) -> int:
    if args.limit < 0:
        raise InputError("--limit must be 0 (all) or more")
    if args.limit >= 2**63:  # more than any database holds: all of them
        args.limit = 0
    for name in ("min_length", "max_length", "min_width", "max_width"):
        value = getattr(args, name)
        if value is not None and not math.isfinite(value):
            raise InputError(f"--{name.replace('_', '-')} must be a number of metres, got {value}")
    if args.verifications or args.audit:
        return _run_other(args)
    flt = build_filter(args)
    history = open_history(args)
    if history is None:
        print("[]" if args.json else no_runs_note(args))
        return 0
    with history as db:
        runs = list_runs(db, flt, limit=args.limit or None)
        total = count_runs(db, flt)
        if args.csv:
            export_csv(db, [r.id for r in runs], args.csv)
        due = needs_verification(db)
        empty = total == 0 and count_runs(db, RunFilter()) == 0
    if empty and not args.json:
        print(no_runs_note(args))
        return 0
    if args.json:
        rows = [
            {
                "id": r.id,
                "started_at": r.started_at.isoformat(),
                "station": r.station,
                "operator": r.operator,
                "truck_id": r.truck_id,
                "decision": r.decision,
                "ok": r.ok,
                "length": r.length,
                "width": r.width,
                "seed": r.seed,
                "scan_kept": r.scan_kept,
                "recording_kept": r.recording_kept,
            }
            for r in runs
        ]
        print(json.dumps(rows, indent=1))
    else:
        print(
            f"{'id':>7}  {'time (UTC)':19}  {'station':12}  {'operator':12}  {'truck':12}  "
            f"{'decision':8}  {'length':>7}  {'width':>6}"
        )
        for r in runs:
            length = "-" if r.length is None else f"{r.length:.2f}"
            width = "-" if r.width is None else f"{r.width:.2f}"
            print(
                f"{r.id:>7}  {r.started_at:%Y-%m-%d %H:%M:%S}  {r.station[:12]:12}  "
                f"{r.operator[:12]:12}  {(r.truck_id or '-')[:12]:12}  {r.decision:8}  "
                f"{length:>7}  {width:>6}"
            )
        print(f"{len(runs)} of {total} runs")
    if due:
        print(
            "truckloc: warning: the station's verification is due (last passing check is "
            "older than the interval, or none)",
            file=sys.stderr,
        )
    return 0


def _run_other(args: argparse.Namespace) -> int:
    """``--verifications`` / ``--audit``: the station's checks and calibration changes."""
    since = parse_date(args.since) if args.since else None
    limit = args.limit or None
    history = open_history(args)
    if history is None:
        print("[]" if args.json else "(none)")
        return 0
    with history as db:
        if args.verifications:
            items = [v for v in list_verifications(db) if since is None or v.at >= since][:limit]
            rows = [
                {
                    "id": v.id,
                    "at": v.at.isoformat(),
                    "technician": v.technician,
                    "reference": v.reference,
                    "tape_length": v.tape_length,
                    "tape_width": v.tape_width,
                    "measured_length": v.measured_length,
                    "measured_width": v.measured_width,
                    "deviation": v.deviation,
                    "limit": v.limit,
                    "passed": v.passed,
                    "run_id": v.run_id,
                }
                for v in items
            ]
            lines = [
                f"{v.at:%Y-%m-%d %H:%M}  {v.technician[:14]:14}  {v.reference[:12]:12}  "
                f"{v.deviation * 100:5.1f} cm / {v.limit * 100:.1f} cm  "
                f"{'PASS' if v.passed else 'FAIL'}"
                for v in items
            ]
        else:
            entries = list_audit(db, since=since, limit=limit)
            rows = [
                {
                    "id": e.id,
                    "at": e.at.isoformat(),
                    "who": e.who,
                    "role": e.role,
                    "action": e.action,
                    "target": e.target,
                    "key": e.key,
                    "old": e.old,
                    "new": e.new,
                }
                for e in entries
            ]
            lines = [
                f"{e.at:%Y-%m-%d %H:%M}  {e.who[:14]:14}  {e.action:12}  {e.key}: "
                f"{json.dumps(e.old)[:40]} -> {json.dumps(e.new)[:40]}"
                for e in entries
            ]
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        print("\n".join(lines) if lines else "(none)")
    return 0

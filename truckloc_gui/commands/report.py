"""``truckloc report``: the PDF of one recorded run, for the depot's files or a dispute."""

from __future__ import annotations

import argparse
from pathlib import Path

from core.errors import InputError
from records import get_run
from records.report import render_report
from records.report_text import verification_at
from truckloc_gui.commands.history import add_db_argument, no_runs_note, open_history

NAME = "report"
HELP = (
    "Write the PDF report of one recorded run: station, time, operator, truck id, verdict, "
    "dimensions, top view, sampling points, the station's verification, quality checks."
)
REPORT_LANGUAGES = ("en", "zh_CN")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("run_id", type=int, metavar="RUN_ID", help="run id (see truckloc history)")
    parser.add_argument("--out", type=Path, required=True, metavar="FILE.pdf", help="PDF to write")
    parser.add_argument(
        "--lang", choices=REPORT_LANGUAGES, default="en", help="the report's language (en)"
    )
    add_db_argument(parser)


def run(args: argparse.Namespace) -> int:
    translate = None
    if args.lang != "en":  # Qt's translator only when a translation is asked for
        from truckloc_gui.report_i18n import report_translator

        try:
            translate = report_translator(args.lang)
        except FileNotFoundError as err:
            raise InputError(f"{err}; reinstall truckloc") from err
    history = open_history(args)
    if history is None:
        raise InputError(f"no run {args.run_id}: {no_runs_note(args)}")
    with history as db:
        try:
            record = get_run(db, args.run_id)
        except InputError as err:
            raise InputError(f"{err}; {_where_runs_are(args)}") from err
        state = verification_at(db, record.started_at)
    out = render_report(record, args.out, verification=state, translate=translate)
    print(f"report of run {record.id} written to {out}")
    return 0


def _where_runs_are(args: argparse.Namespace) -> str:
    """The next step after an unknown run id: list the runs, or look in the simulator's."""
    if getattr(args, "sim", False):
        return "truckloc history --sim lists its runs"
    hint = "truckloc history lists its runs"
    if getattr(args, "db", None) is None:
        hint += " (the simulated station's runs, from truckloc demo: --sim)"
    return hint

"""``truckloc report``: the PDF of one recorded run, for the depot's files or a dispute."""

from __future__ import annotations

import argparse
from pathlib import Path

from core.errors import InputError
from records import get_run
from records.report import render_report
from truckloc_gui.commands.history import add_db_argument, no_runs_note, open_history

NAME = "report"
HELP = "Write the PDF report of one recorded run (top view, dimensions, quality, arm points)."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("run_id", type=int, metavar="RUN_ID", help="run id (see truckloc history)")
    parser.add_argument("--out", type=Path, required=True, metavar="FILE.pdf", help="PDF to write")
    add_db_argument(parser)


def run(args: argparse.Namespace) -> int:
    history = open_history(args)
    if history is None:
        raise InputError(f"no run {args.run_id}: {no_runs_note(args)}")
    with history as db:
        record = get_run(db, args.run_id)
    out = render_report(record, args.out)
    print(f"report of run {record.id} written to {out}")
    return 0

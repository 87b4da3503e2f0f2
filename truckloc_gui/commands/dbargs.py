"""``--db URL | --sim``, the history a command reads or writes: apart from the history command so
``truckloc locate`` can offer it without importing the records package (and SQLAlchemy)."""

from __future__ import annotations

import argparse


def add_db_argument(parser: argparse.ArgumentParser) -> None:
    where = parser.add_mutually_exclusive_group()
    where.add_argument(
        "--db",
        metavar="URL",
        help="history database: a file path or URL (postgresql://...); "
        "default $TRUCKLOC_DB or the platform data directory",
    )
    where.add_argument(
        "--sim",
        action="store_true",
        help="the simulated station's history (where truckloc demo records its runs)",
    )

"""Bringing an existing history up to this truckloc's tables: additions (a new nullable column
and its index) are made in place, on SQLite and PostgreSQL alike, without touching the rows.

``create_all`` makes missing tables but never alters one that exists, so each addition is
listed here and made when the table lacks it. Additions are idempotent: two lanes opening the
same shared history at once both end with the column once."""

from __future__ import annotations

from dataclasses import dataclass

import sqlalchemy as sa
from sqlalchemy.engine import Connection, Engine
from sqlalchemy.exc import OperationalError, ProgrammingError

from records import schema


@dataclass(frozen=True)
class Addition:
    """One column added to a table after its first release, with its index."""

    table: str
    column: str
    index: str | None


ADDITIONS = (Addition("runs", "truck_id", "ix_runs_truck_id"),)


def missing_additions(conn: Connection) -> list[Addition]:
    """The additions the database's tables do not have yet."""
    inspector = sa.inspect(conn)
    have: dict[str, set[str]] = {}
    out = []
    for a in ADDITIONS:
        if a.table not in have:
            have[a.table] = {c["name"] for c in inspector.get_columns(a.table)}
        if a.column not in have[a.table]:
            out.append(a)
    return out


def _column_ddl(conn: Connection, a: Addition) -> str:
    col = schema.metadata.tables[a.table].c[a.column]
    kind = col.type.compile(dialect=conn.dialect)
    prep = conn.dialect.identifier_preparer
    return f"{prep.quote(a.column)} {kind}"


def apply_addition(conn: Connection, a: Addition) -> None:
    """Add one column (nullable, so every existing row reads null) and its index."""
    prep = conn.dialect.identifier_preparer
    table = prep.quote(a.table)
    if conn.dialect.name == "postgresql":
        conn.execute(
            sa.text(f"ALTER TABLE {table} ADD COLUMN IF NOT EXISTS {_column_ddl(conn, a)}")
        )
    else:
        try:
            conn.execute(sa.text(f"ALTER TABLE {table} ADD COLUMN {_column_ddl(conn, a)}"))
        except OperationalError as err:  # another lane added it first
            if "duplicate column" not in str(err):
                raise
    if a.index:
        conn.execute(
            sa.text(
                f"CREATE INDEX IF NOT EXISTS {prep.quote(a.index)} "
                f"ON {table} ({prep.quote(a.column)})"
            )
        )


def migrate(engine: Engine) -> list[Addition]:
    """Make every missing addition, each in its own transaction; returns what was made."""
    with engine.connect() as conn:
        todo = missing_additions(conn)
    for a in todo:
        try:
            with engine.begin() as conn:
                apply_addition(conn, a)
        except ProgrammingError as err:  # PostgreSQL: a concurrent index creation
            if "already exists" not in str(err):
                raise
    return todo

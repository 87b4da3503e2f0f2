"""Fixtures for the records tests: a fresh history on SQLite always, and on PostgreSQL when
TRUCKLOC_TEST_PG_URL names a server (``scripts/start-postgres.sh`` starts one)."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import sqlalchemy as sa
from recordsdata import T0, make_result  # noqa: F401  (re-exported for the fixtures)

from records import schema
from records.database import HistoryDatabase

PG_URL = os.environ.get("TRUCKLOC_TEST_PG_URL")
BACKENDS = [
    "sqlite",
    pytest.param(
        "postgresql",
        marks=pytest.mark.skipif(
            not PG_URL,
            reason='TRUCKLOC_TEST_PG_URL not set (eval "$(bash scripts/start-postgres.sh)")',
        ),
    ),
]


def _fresh_pg() -> str:
    assert PG_URL
    engine = sa.create_engine(PG_URL)
    schema.metadata.drop_all(engine)
    engine.dispose()
    return PG_URL


@pytest.fixture(params=BACKENDS)
def db(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[HistoryDatabase]:
    url = str(tmp_path / "history.sqlite3") if request.param == "sqlite" else _fresh_pg()
    database = HistoryDatabase(url, scan_dir=tmp_path / "scans")
    yield database
    database.close()


@pytest.fixture
def sqlite_db(tmp_path: Path) -> Iterator[HistoryDatabase]:
    database = HistoryDatabase(tmp_path / "history.sqlite3", scan_dir=tmp_path / "scans")
    yield database
    database.close()


@pytest.fixture
def technician(db: HistoryDatabase) -> Any:
    db.set_technician_pin("Tech One", "4821")
    return db.authenticate("Tech One", "4821")

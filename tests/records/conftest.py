"""Fixtures for the records tests: a fresh history on SQLite always, and on PostgreSQL when
TRUCKLOC_TEST_PG_URL names a server (``scripts/start-postgres.sh`` starts one)."""

from __future__ import annotations

import os
from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sqlalchemy as sa

from truckloc_gui.records import schema
from truckloc_gui.records.database import HistoryDatabase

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


def make_result(
    length: float = 12.96, width: float = 2.55, *, ok: bool = True, seed: int = 7, count: int = 5
) -> dict[str, Any]:
    """A result JSON dict as the contract writes it, plus the overlay and levelling extras."""
    if not ok:
        return {
            "schema_version": 1,
            "ok": False,
            "error": "no rear panel found",
            "corners": None,
            "corners_site": None,
            "length": None,
            "width": None,
            "sampling_points": None,
            "quality": {},
            "timings": {"total": 0.5},
        }
    c_site = np.array([[0.0, 0.0], [width, 0.0], [0.0, length], [width, length]])
    corners = np.column_stack([c_site + np.array([3.0, 4.0]), np.full(4, -2.1)])
    rng = np.random.default_rng(seed)
    sp_site = rng.uniform([0.2, 0.2], [width - 0.2, length - 0.2], size=(count, 2))
    sampling = np.column_stack([sp_site + np.array([3.0, 4.0]), np.full(count, -2.1)])
    outline = c_site[[0, 1, 3, 2]]
    return {
        "schema_version": 1,
        "ok": True,
        "error": None,
        "corners": corners.tolist(),
        "corners_site": c_site.tolist(),
        "length": length,
        "width": width,
        "sampling_points": sampling.tolist(),
        "sampling_points_arm": (sampling * 1000).tolist(),
        "seed": seed,
        "quality": {"side_line_rms": 0.021, "rear_line_rms": 0.018, "inliers": 5321},
        "timings": {"total": 1.23},
        "overlay": {
            "outline": outline,
            "safe_zone": outline * 0.9 + [0.1, 0.1],
            "corners": c_site,
            "sampling": sp_site,
            "roi": np.array([[-1, -1], [width + 1, -1], [width + 1, length + 1], [-1, length + 1]]),
        },
        "levelling": {"rotation": np.eye(3), "translation": np.array([-3.0, -4.0, 2.1])},
    }


T0 = datetime(2026, 6, 1, 8, 0, tzinfo=UTC)

"""Which truck a run sampled: the id's rules, the history keeping and filtering it (SQLite and
PostgreSQL), CSV and JSON carrying it, and an older history gaining the column in place."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest
import sqlalchemy as sa
from recordsdata import T0, make_result

from core.errors import InputError
from records import RunFilter, export_csv, get_run, list_runs, record_run, schema
from records.database import HistoryDatabase
from records.migrate import ADDITIONS, missing_additions
from records.truck_id import TRUCK_ID_MAX, normalize_truck_id
from truckloc_gui.cli import main

OLD_DB = Path(__file__).parent / "data" / "history-v1.sqlite3"  # written by truckloc before ids


@pytest.mark.parametrize(
    ("typed", "stored"),
    [
        ("  京a 12345 ", "京A 12345"),  # a Chinese plate: province character, letters, digits
        ("ab-12/3", "AB-12/3"),
        ("TK_0001.2", "TK_0001.2"),
        ("鲁B·D1234", "鲁B·D1234"),
        ("a \t  b", "A B"),
        ("", None),
        ("   ", None),
        (None, None),
        ("x" * TRUCK_ID_MAX, "X" * TRUCK_ID_MAX),
    ],
)
def test_truck_id_as_stored(typed: str | None, stored: str | None) -> None:
    assert normalize_truck_id(typed) == stored


@pytest.mark.parametrize(
    ("typed", "message"),
    [
        ("x" * (TRUCK_ID_MAX + 1), r"is 33 characters long; at most 32 are allowed"),
        ("AB;12", r"holds ';': only letters, digits, spaces and - _ \. / · are allowed"),
        ("AB12'--", r"holds \"'\""),
        ("a\nb\x00", r"holds '\\x00'"),
    ],
)
def test_a_bad_truck_id_is_one_line(typed: str, message: str) -> None:
    with pytest.raises(InputError, match=message) as err:
        normalize_truck_id(typed)
    assert "\n" not in str(err.value)


def test_runs_keep_and_filter_the_truck_id(db: HistoryDatabase, tmp_path: Path) -> None:
    ids = []
    for i, truck in enumerate(["京A 12345", "tk-7", None, "京a 12345"]):
        ids.append(
            record_run(
                db,
                make_result(11.0 + i),
                station="lane",
                site_text="s",
                decision="sent",
                operator="op",
                truck_id=truck,
            )
        )
    assert [get_run(db, i).truck_id for i in ids] == ["京A 12345", "TK-7", None, "京A 12345"]
    same = list_runs(db, RunFilter(truck_id=" 京a  12345"))
    assert sorted(r.id for r in same) == [ids[0], ids[3]]
    assert all(r.truck_id == "京A 12345" for r in same)
    assert list_runs(db, RunFilter(truck_id="TK-8")) == []
    with pytest.raises(InputError, match="only letters"):
        list_runs(db, RunFilter(truck_id="x%"))
    with pytest.raises(InputError, match="only letters"):
        record_run(
            db, make_result(), station="l", site_text="s", decision="sent", operator="o",
            truck_id="bad!",
        )  # fmt: skip
    out = tmp_path / "runs.csv"
    export_csv(db, ids, out)
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    assert [r["truck_id"] for r in rows] == ["京A 12345", "TK-7", "", "京A 12345"]


def _old_history(tmp_path: Path) -> Path:
    path = tmp_path / "old.sqlite3"
    shutil.copy(OLD_DB, path)
    return path


def test_an_old_sqlite_history_gains_the_column(tmp_path: Path) -> None:
    path = _old_history(tmp_path)
    engine = sa.create_engine(f"sqlite:///{path}")
    with engine.connect() as conn:
        assert [a.column for a in missing_additions(conn)] == ["truck_id"]
        before = conn.execute(sa.text("SELECT id, operator, length FROM runs ORDER BY id")).all()
    engine.dispose()
    assert len(before) == 2

    with HistoryDatabase(path, scan_dir=tmp_path / "scans") as db:
        with db.connect() as conn:
            assert missing_additions(conn) == []
            indexes = {ix["name"] for ix in sa.inspect(conn).get_indexes("runs")}
        assert "ix_runs_truck_id" in indexes
        old = get_run(db, 1)
        assert (old.operator, old.truck_id, old.decision) == ("Old Op", None, "sent")
        assert [p.status for p in old.arm_points] == ["sampled"] * 3
        new = record_run(
            db, make_result(), station="lane-1", site_text="s", decision="sent", operator="New",
            truck_id="TK-1", started_at=T0,
        )  # fmt: skip
        assert [r.id for r in list_runs(db, RunFilter(truck_id="tk-1"))] == [new]
        assert len(list_runs(db)) == 3
    with HistoryDatabase(path, scan_dir=tmp_path / "scans") as again:  # nothing left to do
        assert get_run(again, new).truck_id == "TK-1"
        with again.connect() as conn:
            version = conn.execute(
                sa.select(schema.settings.c.value).where(schema.settings.c.key == "schema_version")
            ).scalar_one()
        assert json.loads(version) == schema.SCHEMA_VERSION  # an addition keeps older lanes going


def test_a_history_without_the_column_is_migrated_on_either_backend(db: HistoryDatabase) -> None:
    """The column dropped from a fresh history (as an old one lacks it), then reopened."""
    run = record_run(db, make_result(), station="l", site_text="s", decision="sent", operator="o")
    with db.begin() as conn:
        conn.execute(sa.text("DROP INDEX ix_runs_truck_id"))
        conn.execute(sa.text("ALTER TABLE runs DROP COLUMN truck_id"))
    db.close()
    with db.connect() as conn:
        assert [a.column for a in missing_additions(conn)] == [a.column for a in ADDITIONS]
    reopened = HistoryDatabase(db.url, scan_dir=db.scan_dir)
    try:
        assert get_run(reopened, run).truck_id is None
        second = HistoryDatabase(db.url, scan_dir=db.scan_dir)  # a second lane: no error
        second.close()
        new = record_run(
            reopened, make_result(), station="l", site_text="s", decision="sent", operator="o",
            truck_id="AB 1",
        )  # fmt: skip
        assert [r.id for r in list_runs(reopened, RunFilter(truck_id="ab 1"))] == [new]
    finally:
        reopened.close()


def test_history_command_filters_by_truck_and_shows_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _old_history(tmp_path)
    with HistoryDatabase(path, scan_dir=tmp_path / "scans") as db:
        for truck in ("京A 12345", "TK-7"):
            record_run(
                db, make_result(), station="lane-1", site_text="s", decision="sent",
                operator="op", truck_id=truck, started_at=T0,
            )  # fmt: skip
    assert main(["history", "--db", str(path)]) == 0
    out = capsys.readouterr().out
    assert "truck" in out.splitlines()[0] and "京A 12345" in out and "TK-7" in out
    assert main(["history", "--db", str(path), "--truck-id", "京a 12345", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["truck_id"] for r in rows] == ["京A 12345"]
    assert main(["history", "--db", str(path), "--json"]) == 0
    assert [r["truck_id"] for r in json.loads(capsys.readouterr().out)] == [
        "TK-7",
        "京A 12345",
        None,
        None,
    ]
    assert main(["history", "--db", str(path), "--truck-id", "a;b"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "only letters, digits" in err

"""History round trip, filters, CSV export and scan retention, on SQLite and PostgreSQL."""

from __future__ import annotations

import csv
import json
import threading
from datetime import UTC, datetime, timedelta
from pathlib import Path

import numpy as np
import pytest
import sqlalchemy as sa
from recordsdata import T0, make_result

from core.errors import InputError
from hardware.protocols import PlanOutcome, PlanProgress
from records import (
    Actor,
    ArmPointReport,
    PermissionDeniedError,
    RunFilter,
    arm_points_from_plan,
    count_runs,
    delete_runs,
    export_csv,
    get_run,
    list_audit,
    list_runs,
    prune_scans,
    record_run,
    schema,
    site_hash,
)
from records.database import HistoryDatabase

SITE = "schema_version = 1\n[ground]\npatch = [[0,0,0],[1,0,0],[0,1,0]]\n"


def _record(db: HistoryDatabase, i: int = 0, **kw: object) -> int:
    args: dict[str, object] = {
        "station": "lane-1",
        "site_text": SITE,
        "decision": "sent",
        "operator": "Ann",
        "started_at": T0 + timedelta(hours=i),
    }
    args.update(kw)
    result = args.pop("result", make_result())
    return record_run(db, result, **args)  # type: ignore[arg-type]


def test_round_trip_keeps_every_field(db: HistoryDatabase, tmp_path: Path) -> None:
    scan = tmp_path / "scan.pcd"
    scan.write_bytes(b"# .PCD fake body for keeping\n" * 10)
    result = make_result(12.96, 2.55, seed=123456789012345678901234567890)
    pts_arm = np.asarray(result["sampling_points_arm"])
    start = datetime.now(UTC).replace(microsecond=0)  # recent: inside the 90-day retention
    t = [start + timedelta(seconds=s) for s in range(4)]
    progress = [
        (t[0], PlanProgress(9, 1, 0, 5)),
        (t[1], PlanProgress(9, 2, 1, 5)),
        (t[2], PlanProgress(9, 2, 3, 5)),
        (t[3], PlanProgress(9, 4, 3, 5)),
    ]
    reports = arm_points_from_plan(pts_arm, progress, PlanOutcome(9, 4, 3, 5))
    run_id = _record(
        db,
        result=result,
        scan_path=scan,
        site_path="/etc/site.toml",
        arm_points=reports,
        plan_id=9,
        arm_state=4,
        decision="aborted",
        started_at=start,
    )

    r = get_run(db, run_id)
    assert (r.station, r.operator, r.decision, r.ok) == ("lane-1", "Ann", "aborted", True)
    assert r.started_at == start
    assert r.length == pytest.approx(12.96) and r.width == pytest.approx(2.55)
    np.testing.assert_allclose(r.corners, result["corners"])
    np.testing.assert_allclose(r.corners_site, result["corners_site"])
    np.testing.assert_allclose(r.sampling_points, result["sampling_points"])
    np.testing.assert_allclose(r.sampling_points_arm, pts_arm)
    assert r.seed == 123456789012345678901234567890
    assert r.quality["inliers"] == 5321
    assert "overlay" not in r.result and r.result["timings"] == {"total": 1.23}
    np.testing.assert_allclose(r.overlay["outline"], result["overlay"]["outline"])
    assert r.levelling is not None
    np.testing.assert_allclose(r.levelling["translation"], [-3.0, -4.0, 2.1])
    assert r.site_text == SITE and r.site_hash == site_hash(SITE)
    assert r.site_path == "/etc/site.toml" and (r.plan_id, r.arm_state) == (9, 4)
    assert r.scan_path is not None and Path(r.scan_path).parent == db.scan_dir
    assert Path(r.scan_path).read_bytes() == scan.read_bytes()
    assert [p.status for p in r.arm_points] == ["sampled"] * 3 + ["aborted"] * 2
    assert [p.reported_at for p in r.arm_points] == [t[1], t[2], t[2], None, None]
    np.testing.assert_allclose([p.xyz for p in r.arm_points], pts_arm)


def test_failed_run_and_site_versions_shared(db: HistoryDatabase) -> None:
    a = _record(db, 0, result=make_result(ok=False), decision="failed")
    b = _record(db, 1)
    ra, rb = get_run(db, a), get_run(db, b)
    assert not ra.ok and ra.error == "no rear panel found" and ra.length is None
    assert ra.corners is None and ra.sampling_points is None and ra.arm_points == []
    assert ra.site_hash == rb.site_hash


def test_filters_and_paging(db: HistoryDatabase) -> None:
    for i in range(12):
        _record(
            db,
            i,
            result=make_result(10.0 + i * 0.5, 2.4 + (i % 3) * 0.1, seed=i),
            decision=("sent", "refused", "aborted")[i % 3],
            operator=f"op{i}",
        )
    assert count_runs(db) == 12
    newest = list_runs(db, limit=5)
    assert [r.operator for r in newest] == [f"op{i}" for i in (11, 10, 9, 8, 7)]
    assert [r.operator for r in list_runs(db, offset=10)] == ["op1", "op0"]
    since = RunFilter(since=T0 + timedelta(hours=6))
    assert count_runs(db, since) == 6
    until = RunFilter(until=T0 + timedelta(hours=2))
    assert {r.operator for r in list_runs(db, until)} == {"op0", "op1"}
    assert count_runs(db, RunFilter(min_length=14.0, max_length=15.0)) == 3
    assert count_runs(db, RunFilter(min_width=2.55)) == 4
    refused = list_runs(db, RunFilter(decisions=("refused",)))
    assert {r.decision for r in refused} == {"refused"} and len(refused) == 4
    assert count_runs(db, RunFilter(decisions=("sent", "aborted"), min_length=15.0)) == 1


def test_bad_records_are_refused_and_leave_nothing(db: HistoryDatabase, tmp_path: Path) -> None:
    with pytest.raises(InputError, match="decision must be one of"):
        _record(db, decision="maybe")
    with pytest.raises(InputError, match="not localized cannot have been sent"):
        _record(db, result=make_result(ok=False), decision="sent")
    with pytest.raises(InputError, match="operator"):
        _record(db, operator="  ")
    with pytest.raises(InputError, match="not found"):
        _record(db, scan_path=tmp_path / "missing.pcd")
    bad = [ArmPointReport(k=0, xyz=(1.0, 2.0, 3.0), status="teleported")]
    with pytest.raises(InputError, match="arm point status"):
        _record(db, arm_points=bad)
    with pytest.raises(InputError, match="no run 99"):
        get_run(db, 99)
    assert count_runs(db) == 0
    assert not db.scan_dir.exists() or list(db.scan_dir.iterdir()) == []


def test_csv_export_of_selected_runs(db: HistoryDatabase, tmp_path: Path) -> None:
    ids = [_record(db, i, result=make_result(11.0 + i, 2.5, seed=i)) for i in range(4)]
    out = tmp_path / "runs.csv"
    assert export_csv(db, [ids[1], ids[3]], out) == 2
    rows = list(csv.DictReader(out.open(newline="")))
    assert [int(r["id"]) for r in rows] == [ids[1], ids[3]]
    assert [float(r["length"]) for r in rows] == [12.0, 14.0]
    assert rows[0]["seed"] == "1" and rows[0]["decision"] == "sent"
    assert np.asarray(json.loads(rows[0]["corners"])).shape == (4, 3)
    assert not list(tmp_path.glob(".*.part"))


def test_retention_by_days_and_by_runs(db: HistoryDatabase, tmp_path: Path) -> None:
    db.set_technician_pin("T", "1234")
    tech = db.authenticate("T", "1234")
    db.update_settings(tech, retention_days=30, retention_runs=None)
    scans = []
    for i in range(4):
        f = tmp_path / f"in{i}.pcd"
        f.write_bytes(b"x" * 100)
        scans.append(f)
    now = datetime.now(UTC)
    old = _record(db, scan_path=scans[0], started_at=now - timedelta(days=40))
    recent = [
        _record(db, scan_path=scans[i], started_at=now - timedelta(days=3 - i)) for i in (1, 2, 3)
    ]
    assert get_run(db, old).scan_pruned  # pruned when the newer runs were recorded
    assert all(scans[i].exists() for i in range(4))  # the operator's own files stay
    db.update_settings(tech, retention_runs=2)
    assert prune_scans(db, now=now) == 1
    kept = [get_run(db, i) for i in recent]
    assert [r.scan_pruned for r in kept] == [True, False, False]
    assert kept[0].scan_path is None and Path(kept[2].scan_path or "").is_file()
    assert len(list(db.scan_dir.iterdir())) == 2
    assert list_runs(db)[0].scan_kept and not list_runs(db)[-1].scan_kept


def test_only_a_technician_removes_runs_and_it_is_audited(db: HistoryDatabase) -> None:
    ids = [_record(db, i) for i in range(3)]
    with pytest.raises(PermissionDeniedError):
        delete_runs(db, Actor.operator("Olga"), [ids[0]], reason="mistake")
    db.set_technician_pin("T", "1234")
    tech = db.authenticate("T", "1234")
    with pytest.raises(InputError, match="reason"):
        delete_runs(db, tech, [ids[0]], reason=" ")
    assert delete_runs(db, tech, [ids[0]], reason="test truck, not a delivery") == 1
    assert count_runs(db) == 2
    entry = next(e for e in list_audit(db) if e.action == "run-removed")
    assert entry.target == str(ids[0]) and entry.who == "T" and entry.old["operator"] == "Ann"
    assert entry.new["reason"] == "test truck, not a delivery"


def test_lanes_opening_one_history_at_once(db: HistoryDatabase, tmp_path: Path) -> None:
    """Several lanes start together on one (fresh) database and all record into it."""
    url = db.url
    db.close()
    if db.is_sqlite:
        Path(sa.make_url(url).database or "").unlink()
    else:
        schema.metadata.drop_all(sa.create_engine(url))
    errors: list[BaseException] = []
    opened: list[HistoryDatabase] = []

    def lane(i: int) -> None:
        try:
            h = HistoryDatabase(url, scan_dir=tmp_path / "scans")
            opened.append(h)
            _record(h, i, station=f"lane-{i}")
        except BaseException as err:  # reported below
            errors.append(err)

    threads = [threading.Thread(target=lane, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    assert errors == []
    assert count_runs(opened[0]) == 4
    for h in opened:
        h.close()

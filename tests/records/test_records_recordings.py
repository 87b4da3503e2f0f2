"""A scan's raw recording is kept beside the run's kept scan, named by the run's record, listed
with it, and pruned (or removed) with the scan; a recording left without its scan is an orphan."""

from __future__ import annotations

import os
import time
from datetime import UTC, datetime, timedelta
from pathlib import Path

from recordsdata import make_result

from records import HistoryDatabase, get_run, list_runs, prune_scans
from records.history import record_run
from records.scans import recording_of

SITE = "schema_version = 1\n"


def _recording(tmp_path: Path, name: str) -> Path:
    d = tmp_path / name
    d.mkdir()
    (d / "lidar.pcap").write_bytes(b"\xd4\xc3\xb2\xa1" + b"x" * 200)
    (d / "encoder.csv").write_text("t_start,t_end,counts\n1.0,1.01,5\n")
    (d / "recording.json").write_text('{"format": "truckloc-recording", "version": 1}\n')
    return d


def _run(db: HistoryDatabase, tmp_path: Path, i: int, started: datetime, rec: bool) -> int:
    scan = tmp_path / f"scan{i}.pcd"
    scan.write_bytes(b"# fake pcd\n" * 20)
    return record_run(
        db, make_result(), station="lane-1", site_text=SITE, decision="sent", operator="Ann",
        scan_path=scan, started_at=started,
        recording_path=_recording(tmp_path, f"rec{i}") if rec else None,
    )  # fmt: skip


def test_the_recording_is_kept_with_the_scan_and_pruned_with_it(
    db: HistoryDatabase, tmp_path: Path
) -> None:
    db.set_technician_pin("T", "1234")
    tech = db.authenticate("T", "1234")
    now = datetime.now(UTC)
    ids = [_run(db, tmp_path, i, now - timedelta(hours=3 - i), rec=i != 1) for i in range(3)]
    records = [get_run(db, i) for i in ids]
    assert records[1].recording_path is None  # a run without one
    kept = Path(records[0].recording_path or "")
    assert kept == recording_of(records[0].scan_path or "") and kept.parent == db.scan_dir
    assert sorted(p.name for p in kept.iterdir()) == ["encoder.csv", "lidar.pcap",
                                                       "recording.json"]  # fmt: skip
    assert not (tmp_path / "rec0").exists()  # moved, not copied
    assert [r.recording_kept for r in list_runs(db)] == [True, False, True]
    db.update_settings(tech, retention_runs=1)
    assert prune_scans(db, now=now) == 2
    assert get_run(db, ids[0]).recording_path is None and not kept.exists()
    assert Path(get_run(db, ids[2]).recording_path or "").is_dir()
    assert sorted(p.suffix for p in db.scan_dir.iterdir()) == [".pcd", ".recording"]


def test_a_recording_without_its_scan_is_an_orphan(db: HistoryDatabase, tmp_path: Path) -> None:
    db.scan_dir.mkdir(parents=True, exist_ok=True)
    stray = _recording(db.scan_dir, "20260101T000000Z-deadbeef.recording")
    old = time.time() - 7200
    os.utime(stray, (old, old))
    young = _recording(db.scan_dir, "20260101T000001Z-cafecafe.recording")
    prune_scans(db)
    assert not stray.exists() and young.exists()

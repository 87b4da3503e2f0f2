"""Kept scan files: placed in the history's own folder when a run is recorded and pruned by the
depot's retention setting, so disks do not fill while the run records stay."""

from __future__ import annotations

import os
import secrets
import shutil
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import sqlalchemy as sa

from core.errors import InputError
from records import schema
from records.database import HistoryDatabase
from records.runs import RunRecord

ORPHAN_GRACE = timedelta(hours=1)
RECORDING_SUFFIX = ".recording"


def recording_of(scan_path: str | os.PathLike[str]) -> Path:
    """Where a kept scan's raw recording (hardware.recording) lives: beside it, same name."""
    p = Path(scan_path)
    return p.with_name(p.name.split(".")[0] + RECORDING_SUFFIX)


def keep_recording_dir(recording: str | os.PathLike[str], kept_scan: Path) -> Path | None:
    """Move a scan's raw recording beside its kept scan; None when it cannot be (the run stays
    recorded; only the raw data is not kept)."""
    src, dst = Path(recording), recording_of(kept_scan)
    if not src.is_dir() or dst.exists():
        return None
    try:
        os.replace(src, dst)
    except OSError:
        try:
            shutil.copytree(src, dst)
        except OSError:
            shutil.rmtree(dst, ignore_errors=True)
            return None
        shutil.rmtree(src, ignore_errors=True)
    return dst


def remove_kept_scan(path: Path) -> None:
    """A kept scan file and its raw recording, if any."""
    path.unlink(missing_ok=True)
    shutil.rmtree(recording_of(path), ignore_errors=True)


def keep_scan_file(db: HistoryDatabase, scan_path: str | os.PathLike[str], when: datetime) -> Path:
    """Place the scan in the history's scan folder (hard link, else copy), atomically."""
    src = Path(scan_path)
    if not src.is_file():
        raise InputError(f"scan file to keep not found: {src}")
    db.scan_dir.mkdir(parents=True, exist_ok=True)
    name = f"{when.astimezone(UTC):%Y%m%dT%H%M%SZ}-{secrets.token_hex(4)}{''.join(src.suffixes)}"
    dst = db.scan_dir / name
    tmp = db.scan_dir / f".{name}.part"
    try:
        try:
            os.link(src, tmp)
        except OSError:
            shutil.copy2(src, tmp)
        os.replace(tmp, dst)
    except OSError as err:
        tmp.unlink(missing_ok=True)
        raise InputError(f"cannot keep the scan file in {db.scan_dir}: {err.strerror}") from err
    return dst


def prune_scans(db: HistoryDatabase, *, now: datetime | None = None) -> int:
    """Delete kept scan files outside the retention setting (and stray ones); return the count.

    Only files inside the history's own scan folder are ever deleted; the runs keep their
    records, marked as having their scan pruned.
    """
    now = now or datetime.now(UTC)
    s = db.settings()
    c = schema.runs.c
    live = sa.and_(c.scan_path.is_not(None), c.scan_pruned.is_(False))
    conds = []
    if s.retention_days is not None:
        conds.append(c.started_at < now - timedelta(days=s.retention_days))
    if s.retention_runs is not None:
        newest = (
            sa.select(c.id)
            .where(live)
            .order_by(c.started_at.desc(), c.id.desc())
            .limit(s.retention_runs)
        )
        conds.append(c.id.not_in(newest.scalar_subquery()))
    removed = 0
    root = db.scan_dir.resolve()
    with db.begin() as conn:
        if conds:
            rows = conn.execute(sa.select(c.id, c.scan_path).where(live, sa.or_(*conds))).all()
            for r in rows:
                path = Path(r.scan_path)
                if path.resolve().parent == root:
                    remove_kept_scan(path)
                    removed += 1
            ids = [r.id for r in rows if Path(r.scan_path).resolve().parent == root]
            for i in range(0, len(ids), 500):
                conn.execute(
                    sa.update(schema.runs)
                    .where(c.id.in_(ids[i : i + 500]))
                    .values(scan_pruned=True)
                )
        removed += _remove_orphans(conn, root, now)
    return removed


def _remove_orphans(conn: sa.Connection, root: Path, now: datetime) -> int:
    """Scan files left by a run that crashed before its record was written."""
    if not root.is_dir():
        return 0
    referenced = {
        Path(p).name
        for (p,) in conn.execute(
            sa.select(schema.runs.c.scan_path).where(schema.runs.c.scan_path.is_not(None))
        )
    }
    removed = 0
    cutoff = (now - ORPHAN_GRACE).timestamp()
    scans = {name.split(".")[0] for name in referenced}
    for entry in root.iterdir():
        if entry.is_file() and entry.name not in referenced and entry.stat().st_mtime < cutoff:
            entry.unlink(missing_ok=True)
            removed += 1
        elif (
            entry.is_dir()
            and entry.name.endswith(RECORDING_SUFFIX)
            and entry.name.split(".")[0] not in scans
            and entry.stat().st_mtime < cutoff
        ):
            shutil.rmtree(entry, ignore_errors=True)  # a recording whose scan is gone
            removed += 1
    return removed


def load_run_scan(record: RunRecord) -> Any | None:
    """The run's kept scan as a ``core.cloud.Cloud``, to show it again; None once pruned."""
    if not record.scan_path or not Path(record.scan_path).is_file():
        return None
    from core.formats import load_cloud

    return load_cloud(record.scan_path)

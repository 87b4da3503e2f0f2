"""Recording runs and reading them back: one transaction per run, so a crash loses at most the
run in progress, and kept scan files pruned by the depot's retention setting."""

from __future__ import annotations

import hashlib
import json
import operator
import os
from collections.abc import Iterable, Mapping, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import sqlalchemy as sa

from core.errors import InputError
from records import schema
from records.database import HistoryDatabase
from records.runs import (
    ARM_STATUSES,
    DECISIONS,
    ArmPointReport,
    RunFilter,
    RunRecord,
    RunSummary,
    array_or_none,
    decision_of,
    stored_decisions,
    to_json_text,
)
from records.scans import (
    keep_recording_dir,
    keep_scan_file,
    prune_scans,
    recording_of,
    remove_kept_scan,
)
from records.truck_id import normalize_truck_id

_OPS = {">=": operator.ge, "<": operator.lt, "<=": operator.le, "==": operator.eq}


def site_hash(text: str) -> str:
    """The site file version: SHA-256 of its text."""
    return hashlib.sha256(text.encode()).hexdigest()


def _result_parts(result: Any) -> tuple[dict[str, Any], Any, Any, Any]:
    """The result JSON, overlay, levelling and seed of a LocateResult or of a result-JSON dict."""
    if isinstance(result, Mapping):
        data = {k: v for k, v in result.items() if k not in ("overlay", "levelling")}
        return data, result.get("overlay"), result.get("levelling"), result.get("seed")
    data = result.to_json_dict()
    lev = getattr(result, "levelling", None)
    levelling = None
    if lev is not None:
        # Sample the map itself so no rotation convention is assumed: p_site = R p + t.
        eye = np.vstack([np.zeros(3), np.eye(3)])
        image = np.asarray(lev.to_site(eye), dtype=float).reshape(4, 3)
        levelling = {"rotation": (image[1:] - image[0]).T, "translation": image[0]}
    return data, getattr(result, "overlay", None), levelling, getattr(result, "seed", None)


def record_run(
    db: HistoryDatabase,
    result: Any,
    *,
    station: str,
    site_text: str,
    decision: str,
    operator: str,
    site_path: str | os.PathLike[str] | None = None,
    scan_path: str | os.PathLike[str] | None = None,
    keep_scan: bool = True,
    started_at: datetime | None = None,
    arm_points: Sequence[ArmPointReport] = (),
    plan_id: int | None = None,
    arm_state: int | None = None,
    recording_path: str | os.PathLike[str] | None = None,
    truck_id: str | None = None,
) -> int:
    """Record one run (a LocateResult or its JSON dict) and return its id; all or nothing.

    ``decision`` is sent, refused (by the operator, or by the method's checks when the truck
    could not be localized) or aborted; the old spelling "failed" is filed as "refused". With
    ``keep_scan`` the scan file is kept in the history's scan folder and old
    kept scans are pruned by the retention setting. ``recording_path``, the scan's raw
    recording (a directory), is kept beside the kept scan and pruned with it. ``truck_id`` is
    the truck's registration or ticket number (records.truck_id normalizes it; None: not typed).
    """
    decision = decision_of(decision)
    if decision not in DECISIONS:
        raise InputError(f"decision must be one of {', '.join(DECISIONS)}, not {decision!r}")
    if not operator.strip():
        raise InputError("the operator's name is needed to record a run")
    for p in arm_points:
        if p.status not in ARM_STATUSES:
            raise InputError(f"arm point status must be one of {', '.join(ARM_STATUSES)}")
    truck = normalize_truck_id(truck_id)
    data, overlay, levelling, seed = _result_parts(result)
    if not data.get("ok") and decision == "sent":
        raise InputError("a run whose truck was not localized cannot have been sent to the arm")
    now = datetime.now(UTC)
    started = started_at or now
    kept = keep_scan_file(db, scan_path, started) if scan_path and keep_scan else None
    h = site_hash(site_text)
    ok = bool(data.get("ok"))
    row = {
        "started_at": started,
        "recorded_at": now,
        "station": station,
        "site_hash": h,
        "site_path": os.fspath(site_path) if site_path else None,
        "scan_path": os.fspath(kept or scan_path) if (kept or scan_path) else None,
        "scan_pruned": False,
        "ok": ok,
        "error": data.get("error"),
        "length": _float_or_none(data.get("length")),
        "width": _float_or_none(data.get("width")),
        "corners": to_json_text(data.get("corners")),
        "corners_site": to_json_text(data.get("corners_site")),
        "sampling_points": to_json_text(data.get("sampling_points")),
        "sampling_points_arm": to_json_text(data.get("sampling_points_arm")),
        "seed": None if seed is None else str(int(seed)),
        "result_json": to_json_text(data),
        "overlay_json": to_json_text(overlay),
        "levelling_json": to_json_text(levelling),
        "decision": decision,
        "operator": operator.strip(),
        "truck_id": truck,
        "plan_id": plan_id,
        "arm_state": arm_state,
        "arm_points_expected": len(arm_points),
    }
    try:
        with db.begin() as conn:
            _insert_site_version(conn, h, site_text, now)
            run_id = int(conn.execute(sa.insert(schema.runs).values(**row)).inserted_primary_key[0])
            if arm_points:
                conn.execute(
                    sa.insert(schema.arm_points),
                    [
                        {
                            "run_id": run_id,
                            "k": p.k,
                            "x": float(p.xyz[0]),
                            "y": float(p.xyz[1]),
                            "z": float(p.xyz[2]),
                            "status": p.status,
                            "reported_at": p.reported_at,
                            "fault": int(p.fault),
                        }
                        for p in arm_points
                    ],
                )
    except BaseException:
        if kept is not None:
            kept.unlink(missing_ok=True)
        raise
    if kept is not None:
        if recording_path:
            keep_recording_dir(recording_path, kept)
        prune_scans(db, now=now)
    return run_id


def _recording_path(row: Any) -> str | None:
    """The run's kept raw recording (beside its kept scan), None if none or pruned."""
    if not row.scan_path or row.scan_pruned:
        return None
    rec = recording_of(row.scan_path)
    return str(rec) if rec.is_dir() else None


def _float_or_none(v: Any) -> float | None:
    return None if v is None else float(v)


def _where(f: RunFilter | None) -> list[Any]:
    c = schema.runs.c
    if f is None:
        return []
    bounds = (
        (f.since, c.started_at, ">="),
        (f.until, c.started_at, "<"),
        (f.min_length, c.length, ">="),
        (f.max_length, c.length, "<="),
        (f.min_width, c.width, ">="),
        (f.max_width, c.width, "<="),
        (f.ok, c.ok, "=="),
        (f.station, c.station, "=="),
    )
    clauses: list[Any] = [
        col.operate(_OPS[op], value) for value, col, op in bounds if value is not None
    ]
    if f.decisions is not None:
        clauses.append(c.decision.in_(stored_decisions(f.decisions)))
    truck = normalize_truck_id(f.truck_id)
    if truck is not None:
        clauses.append(c.truck_id == truck)
    return clauses


SUMMARY_COLUMNS = (
    "id",
    "started_at",
    "station",
    "operator",
    "decision",
    "ok",
    "length",
    "width",
    "seed",
    "scan_path",
    "scan_pruned",
    "truck_id",
)


def count_runs(db: HistoryDatabase, flt: RunFilter | None = None) -> int:
    q = sa.select(sa.func.count()).select_from(schema.runs).where(*_where(flt))
    with db.connect() as conn:
        return int(conn.execute(q).scalar_one())


def list_runs(
    db: HistoryDatabase, flt: RunFilter | None = None, *, offset: int = 0, limit: int | None = None
) -> list[RunSummary]:
    """Runs newest first, one page at a time when ``limit`` is given."""
    c = schema.runs.c
    q = (
        sa.select(*(getattr(c, n) for n in SUMMARY_COLUMNS))
        .where(*_where(flt))
        .order_by(c.started_at.desc(), c.id.desc())
        .offset(offset)
    )
    if limit is not None:
        q = q.limit(limit)
    with db.connect() as conn:
        rows = conn.execute(q).all()
    return [
        RunSummary(
            id=r.id,
            started_at=r.started_at,
            station=r.station,
            operator=r.operator,
            decision=decision_of(r.decision),
            ok=r.ok,
            length=r.length,
            width=r.width,
            seed=None if r.seed is None else int(r.seed),
            scan_kept=bool(r.scan_path) and not r.scan_pruned,
            recording_kept=bool(r.scan_path)
            and not r.scan_pruned
            and recording_of(r.scan_path).is_dir(),
            truck_id=r.truck_id,
        )
        for r in rows
    ]


def get_run(db: HistoryDatabase, run_id: int) -> RunRecord:
    """The whole record of one run; InputError when there is no such run."""
    r_, sv, ap = schema.runs, schema.site_versions, schema.arm_points
    if not 0 < int(run_id) < 2**63:  # no such id can exist; the database would overflow on it
        raise InputError(f"no run {run_id} in the history at {db.display_url}")
    with db.connect() as conn:
        row = conn.execute(
            sa.select(r_, sv.c.text.label("site_text"))
            .join(sv, sv.c.hash == r_.c.site_hash)
            .where(r_.c.id == int(run_id))
        ).first()
        if row is None:
            raise InputError(f"no run {run_id} in the history at {db.display_url}")
        points = conn.execute(sa.select(ap).where(ap.c.run_id == row.id).order_by(ap.c.k)).all()
    overlay = {
        k: np.asarray(v, dtype=float)
        for k, v in json.loads(row.overlay_json or "{}").items()
        if v is not None
    }
    lev = json.loads(row.levelling_json) if row.levelling_json else None
    return RunRecord(
        id=row.id,
        started_at=row.started_at,
        recorded_at=row.recorded_at,
        station=row.station,
        operator=row.operator,
        decision=decision_of(row.decision),
        ok=row.ok,
        error=row.error,
        length=row.length,
        width=row.width,
        corners=array_or_none(row.corners),
        corners_site=array_or_none(row.corners_site),
        sampling_points=array_or_none(row.sampling_points),
        sampling_points_arm=array_or_none(row.sampling_points_arm),
        seed=None if row.seed is None else int(row.seed),
        result=json.loads(row.result_json),
        overlay=overlay,
        levelling=None if lev is None else {k: np.asarray(v, dtype=float) for k, v in lev.items()},
        site_hash=row.site_hash,
        site_text=row.site_text,
        site_path=row.site_path,
        scan_path=None if row.scan_pruned else row.scan_path,
        scan_pruned=row.scan_pruned,
        recording_path=_recording_path(row),
        plan_id=row.plan_id,
        arm_state=row.arm_state,
        arm_points=[
            ArmPointReport(
                k=p.k,
                xyz=(p.x, p.y, p.z),
                status=p.status,
                reported_at=p.reported_at,
                fault=p.fault,
            )
            for p in points
        ],
        truck_id=row.truck_id,
    )


def delete_runs(db: HistoryDatabase, actor: Any, run_ids: Iterable[int], *, reason: str) -> int:
    """Remove runs from the history (technician only, with a reason); each removal is audited."""
    tech = db.require_technician(actor, "remove runs from the history")
    if not reason.strip():
        raise InputError("give a reason for removing runs from the history")
    ids = sorted({int(i) for i in run_ids})
    records = [get_run(db, i) for i in ids]
    now = datetime.now(UTC)
    with db.begin() as conn:
        for r in records:
            conn.execute(sa.delete(schema.arm_points).where(schema.arm_points.c.run_id == r.id))
            conn.execute(
                sa.update(schema.verifications)
                .where(schema.verifications.c.run_id == r.id)
                .values(run_id=None)
            )
            conn.execute(sa.delete(schema.runs).where(schema.runs.c.id == r.id))
            conn.execute(
                sa.insert(schema.audit).values(
                    at=now,
                    who=tech.name,
                    role=tech.role.value,
                    action="run-removed",
                    target=str(r.id),
                    key="run",
                    old_value=to_json_text(
                        {
                            "started_at": r.started_at.isoformat(),
                            "station": r.station,
                            "operator": r.operator,
                            "truck_id": r.truck_id,
                            "decision": r.decision,
                            "length": r.length,
                            "width": r.width,
                            "result": r.result,
                        }
                    ),
                    new_value=to_json_text({"removed": True, "reason": reason.strip()}),
                )
            )
    for r in records:
        if r.scan_path and Path(r.scan_path).resolve().parent == db.scan_dir.resolve():
            remove_kept_scan(Path(r.scan_path))
    return len(records)


def _insert_site_version(conn: Any, digest: str, text: str, now: Any) -> None:
    """Store a site text once: two lanes recording the same new version at the same moment
    must not make one of them fail on the unique hash (check-then-insert would race)."""
    if conn.dialect.name == "postgresql":
        from sqlalchemy.dialects.postgresql import insert
    else:
        from sqlalchemy.dialects.sqlite import insert
    stmt = insert(schema.site_versions).values(hash=digest, text=text, first_seen=now)
    conn.execute(stmt.on_conflict_do_nothing(index_elements=["hash"]))

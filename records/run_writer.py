"""One run written to the history as the window writes it: the scan kept (the opened file, or
the scanned cloud saved as PCD) and the record, so the window and ``truckloc scan`` / ``truckloc
locate --record`` file a run the same way (no Qt here: the command line imports it)."""

from __future__ import annotations

import secrets
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from records.audit import diff_sites
from records.database import HistoryDatabase
from records.history import record_run
from records.runs import arm_points_from_plan


@dataclass
class PendingRun:
    """A located truck whose decision is not known yet."""

    result: Any
    cloud: Any
    site: Any
    site_path: Path | None
    started_at: datetime
    progress: list[tuple[datetime, Any]] = field(default_factory=list)  # (time, PlanProgress)
    sent: bool = False
    abort_pressed: bool = False
    recording: Path | None = None  # the scan's raw recording (real scanner), kept with the scan
    truck_id: str | None = None


@dataclass(frozen=True)
class RunToRecord:
    """Everything one record needs, gathered on the UI thread (objects are not mutated later)."""

    pending: PendingRun
    decision: str
    operator: str
    location: Any  # where and as which station: .station, .keep_scans
    outcome: Any | None  # the arm's PlanOutcome, None when not sent


def site_text(site: Any, path: Path | None) -> str:
    """The site version used: the file's own text when the site in use is what it holds."""
    from core.site import load_site, render_site

    if path is not None and path.is_file():
        text = path.read_text(encoding="utf-8")
        try:
            if not diff_sites(load_site(path), site):
                return text
        except Exception:  # an unreadable file is replaced by the site actually used
            pass
        return render_site(site, text)
    return render_site(site)


def write_record(db: HistoryDatabase, run: RunToRecord) -> int:
    """Keep the scan (the opened file, or the scanned cloud saved as PCD) and record the run."""
    from core.pcd import save_pcd

    p = run.pending
    scan_path: Path | None = None
    temp: Path | None = None
    if run.location.keep_scans and p.cloud is not None:
        source = Path(p.cloud.source) if getattr(p.cloud, "source", None) else None
        if source is not None and source.is_file():
            scan_path = source
        else:
            db.scan_dir.mkdir(parents=True, exist_ok=True)
            temp = db.scan_dir / f".unrecorded-{secrets.token_hex(6)}.pcd"
            save_pcd(temp, p.cloud)
            scan_path = temp
    points = []
    if p.sent and p.result.sampling_points_arm is not None:
        points = arm_points_from_plan(p.result.sampling_points_arm, p.progress, run.outcome)
    try:
        return record_run(
            db,
            p.result,
            station=run.location.station,
            site_text=site_text(p.site, p.site_path),
            site_path=p.site_path,
            scan_path=scan_path,
            decision=run.decision,
            operator=run.operator,
            started_at=p.started_at,
            arm_points=points,
            plan_id=None if run.outcome is None else run.outcome.plan_id,
            arm_state=None if run.outcome is None else run.outcome.state,
            recording_path=p.recording if scan_path is not None else None,
            truck_id=p.truck_id,
        )
    finally:
        if temp is not None:
            temp.unlink(missing_ok=True)

"""Follows the window's operator flow and records each located truck once its fate is known:
sent (with the arm's report point by point), aborted, or refused (by the operator or by the
method's checks).
Writing the scan and the record happens in a worker; the UI thread only gathers references."""

from __future__ import annotations

import secrets
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from PySide6.QtCore import QObject, Signal, Slot

from hardware.protocols import PlanOutcome, PlanProgress
from records import HistoryDatabase, arm_points_from_plan, diff_sites, record_run
from truckloc_gui.controllers.flow import Step
from truckloc_gui.controllers.jobs import Job, JobOwner
from truckloc_gui.records_view.location import HistoryLocation

# Leaving the review for one of these steps, without sending, is the operator's refusal.
LEFT_REVIEW = (Step.READY, Step.SCANNING, Step.SCANNED, Step.LOCATING)


@dataclass
class PendingRun:
    """A located truck whose decision is not known yet."""

    result: Any
    cloud: Any
    site: Any
    site_path: Path | None
    started_at: datetime
    progress: list[tuple[datetime, PlanProgress]] = field(default_factory=list)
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
    location: HistoryLocation
    outcome: PlanOutcome | None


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


def outcome_from_progress(progress: list[tuple[datetime, PlanProgress]]) -> PlanOutcome | None:
    """The last thing the arm said, when the link failed before the plan ended."""
    if not progress:
        return None
    last = progress[-1][1]
    return PlanOutcome(
        plan_id=last.plan_id,
        state=last.state,
        done_count=last.done_count,
        count=last.count,
        fault=last.fault,
    )


class RunRecorder(QObject):
    """Listens to the window's flow, locate and arm signals; one record per located truck."""

    recorded = Signal(int)  # run id
    failed = Signal(object)  # exception from recording

    def __init__(
        self,
        window: Any,
        database: Callable[[], tuple[HistoryDatabase | None, HistoryLocation | None]],
        operator: Callable[[], str],
    ) -> None:
        super().__init__(window)
        self._window = window
        self._database = database
        self._operator = operator
        self._jobs = JobOwner()
        self.pending: PendingRun | None = None
        self.last_run_id: int | None = None
        self.last_result: Any = None  # the LocateResult of the last recorded run
        window.flow.changed.connect(self._on_step)
        window.locate_ctl.result.connect(self._on_located)
        window.arm_ctl.progress.connect(self._on_progress)
        window.arm_ctl.finished.connect(self._on_plan_finished)
        window.arm_ctl.failed.connect(self._on_plan_failed)
        window.operator.abort_button.clicked.connect(self._on_abort_pressed)

    @property
    def busy(self) -> bool:
        return self._jobs.busy

    @Slot(object)
    def _on_located(self, result: Any) -> None:
        # The window has adopted the result already (its slot was connected first).
        self._settle("refused")
        w = self._window
        self.pending = PendingRun(
            result=result,
            cloud=w.flow.cloud,
            site=w.site,
            site_path=w.site_path,
            started_at=datetime.now(UTC),
            recording=w.scan_ctl.recording_for(w.flow.cloud),
            truck_id=getattr(w.flow, "truck_id", None),
        )
        if not result.ok:  # refused by the method's checks: filed as the window says it
            self._settle("refused")

    @Slot(object)
    def _on_step(self, step: Step) -> None:
        p = self.pending
        if p is None:
            return
        if step == Step.SENDING:
            p.sent = True
        elif not p.sent and step in LEFT_REVIEW:
            self._settle("refused")

    @Slot()
    def _on_abort_pressed(self) -> None:
        if self.pending is not None and self.pending.sent:
            self.pending.abort_pressed = True

    @Slot(object)
    def _on_progress(self, progress: PlanProgress) -> None:
        if self.pending is not None and self.pending.sent:
            self.pending.progress.append((datetime.now(UTC), progress))

    @Slot(object)
    def _on_plan_finished(self, outcome: PlanOutcome) -> None:
        if self.pending is not None and self.pending.sent:
            self._settle("aborted" if outcome.state == 4 else "sent", outcome)

    @Slot(object)
    def _on_plan_failed(self, _err: object) -> None:
        p = self.pending
        if p is not None and p.sent:
            outcome = outcome_from_progress(p.progress)
            self._settle("aborted" if p.abort_pressed else "sent", outcome)

    def _settle(
        self, decision: str, outcome: PlanOutcome | None = None, *, wait: bool = False
    ) -> None:
        """Record the pending run with ``decision`` (in a worker unless ``wait``)."""
        p, self.pending = self.pending, None
        if p is None:
            return
        db, location = self._database()
        if db is None or location is None:
            return
        run = RunToRecord(p, decision, self._operator(), location, outcome)
        if wait:
            try:
                self._on_done((write_record(db, run), p.result))
            except Exception as err:  # recorded as a message; closing must go on
                self.failed.emit(err)
            return
        job = Job("record-run", lambda report: (write_record(db, run), p.result))
        job.done.connect(self._on_done)
        job.error.connect(self.failed)
        self._jobs.start(job)

    @Slot(object)
    def _on_done(self, payload: object) -> None:
        run_id, self.last_result = payload  # type: ignore[misc]
        self.last_run_id = int(run_id)
        self.recorded.emit(self.last_run_id)

    def shutdown(self) -> None:
        """Record a truck still under review (refused) or being sampled (aborted by closing),
        then wait for every write."""
        p = self.pending
        if p is not None and p.sent:
            self._settle("aborted", outcome_from_progress(p.progress), wait=True)
        self._settle("refused", wait=True)
        self._jobs.shutdown(120_000)

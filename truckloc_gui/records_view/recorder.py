"""Follows the window's operator flow and records each located truck once its fate is known:
sent (with the arm's report point by point), aborted, or refused (by the operator or by the
method's checks).
Writing the scan and the record happens in a worker; the UI thread only gathers references."""

from __future__ import annotations

from collections.abc import Callable
from datetime import UTC, datetime
from typing import Any

from PySide6.QtCore import QObject, Signal, Slot

from hardware.protocols import PlanOutcome, PlanProgress
from records import HistoryDatabase
from records.run_writer import PendingRun, RunToRecord, site_text, write_record
from truckloc_gui.controllers.flow import Step
from truckloc_gui.controllers.jobs import Job, JobOwner
from truckloc_gui.records_view.location import HistoryLocation

__all__ = ["PendingRun", "RunRecorder", "RunToRecord", "site_text", "write_record"]

# Leaving the review for one of these steps, without sending, is the operator's refusal.
LEFT_REVIEW = (Step.READY, Step.SCANNING, Step.SCANNED, Step.LOCATING)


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

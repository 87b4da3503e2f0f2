"""Past runs in the window: one opened from the history into the view (its scan read in a
worker) and its PDF report saved (a mixin of ``RecordsUi``)."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import Slot
from PySide6.QtWidgets import QFileDialog

from core.errors import TruckLocError
from records import get_run, load_run_scan
from records.report import render_report
from records.report_text import verification_at
from truckloc_gui.controllers.flow import Step
from truckloc_gui.controllers.jobs import Job
from truckloc_gui.overlays import draw_result, draw_site
from truckloc_gui.records_view.recorded import recorded_plan, recorded_result, sampled_count

# While a truck is being scanned, located, reviewed or sampled, a past run cannot replace it.
BUSY_STEPS = (Step.SCANNING, Step.LOCATING, Step.PASSED, Step.SENDING)


class PastRuns:
    """Open a recorded run, save its report; mixed into RecordsUi (a QObject)."""

    def selected_run_id(self) -> int | None:
        if self.history is None:
            return None
        ids = self.history.selected_run_ids()
        if ids:
            return ids[0]
        index = self.history.view.currentIndex()
        return self.history.model.run_id(index.row()) if index.isValid() else None

    @Slot(int)
    def open_run(self, run_id: int) -> Job | None:
        """Show a past run's scan and result in the view (the scan is read in a worker)."""
        w = self.window
        if w.flow.step in BUSY_STEPS or self.db is None:
            w.statusBar().showMessage(
                self.tr("Finish the current truck first (send it, or press Next truck)."), 8000
            )
            return None
        try:
            record = get_run(self.db, run_id)
        except TruckLocError as err:
            w.reporter.report(err)
            return None
        job = Job("open-run", lambda report: (record, load_run_scan(record)))
        job.done.connect(self._on_run_loaded)
        job.error.connect(self._on_job_error)
        return self._jobs.start(job)

    @Slot(object)
    def _on_run_loaded(self, payload: object) -> None:
        record, cloud = payload  # type: ignore[misc]
        w = self.window
        if self._closing or w.flow.step in BUSY_STEPS:
            return
        shown = recorded_result(record)
        w.view.clear_overlays()
        if cloud is not None:
            w.show_cloud(cloud)
            w.flow.set_cloud(cloud)
        else:
            w.view.clear_cloud()
            draw_site(w.view, w.site)
            w.flow.next_truck()
        draw_result(w.view, shown)
        w.view.view_top()
        w.operator.show_verdict(shown)
        # a past run is a record, not a truck ready to sample: say so on the verdict
        w.operator.verdict.setText(
            (self.tr("Run %d: PASS, %s") if shown.ok else self.tr("Run %d: REFUSED, %s"))
            % (record.id, self.decision_text(record.decision))
        )
        points, heights = recorded_plan(record)
        w.operator.show_plan(points, sampled_count(record), heights=heights)
        self.shown_run = record
        when = f"{record.started_at:%Y-%m-%d %H:%M}"
        if cloud is not None:
            message = self.tr("Run %d of %s (%s) shown; Locate runs it again.") % (
                record.id,
                when,
                self.decision_text(record.decision),
            )
        else:
            message = self.tr("Run %d of %s (%s) shown without its scan (pruned).") % (
                record.id,
                when,
                self.decision_text(record.decision),
            )
        w.flow.go(w.flow.step, message)

    def decision_text(self, decision: str) -> str:
        names = {
            "sent": self.tr("sent"),
            "refused": self.tr("refused"),
            "aborted": self.tr("aborted"),
            "located": self.tr("located"),  # located, then the next truck: never sent
            "failed": self.tr("failed"),
        }
        return names.get(decision, decision)

    @Slot(object)
    def _on_job_error(self, err: BaseException) -> None:
        if not self._closing:
            self.window.reporter.report(err)

    @Slot()
    def save_report_dialog(self) -> None:
        run_id = self.selected_run_id()
        if run_id is None and self.shown_run is not None:
            run_id = self.shown_run.id
        if run_id is None:
            run_id = self.recorder.last_run_id
        if run_id is None:
            self.window.statusBar().showMessage(self.tr("Select a run in the history first."), 8000)
            return
        path, _ = QFileDialog.getSaveFileName(
            self.window, self.tr("Save the run's report"), f"run-{run_id}.pdf", "PDF (*.pdf)"
        )
        if path:
            self.save_report(run_id, Path(path))

    def save_report(self, run_id: int, path: Path) -> Job | None:
        """Render the run's PDF report in the window's language, in a worker (it reads and
        draws the kept scan)."""
        from truckloc_gui.report_i18n import report_translator, window_language

        db = self.db
        if db is None:
            return None
        code = window_language()

        def work(report: object) -> Path:
            record = get_run(db, run_id)
            state = verification_at(db, record.started_at)
            translate = report_translator(code)
            return render_report(record, path, verification=state, translate=translate)

        job = Job("run-report", work)
        job.done.connect(self._on_report_saved)
        job.error.connect(self._on_job_error)
        return self._jobs.start(job)

    @Slot(object)
    def _on_report_saved(self, path: object) -> None:
        if self._closing:
            return
        self.window.statusBar().showMessage(self.tr("Report saved to %s") % path, 8000)

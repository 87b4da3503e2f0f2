"""The technician's station check page: the same steps as ``truckloc station check`` run in a
worker thread, each shown PASS or FAIL with what to do next as it completes; the report is
saved (JSON, text) and printed to PDF for the depot's commissioning file."""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Any

from PySide6.QtCore import Qt, Signal, Slot
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QCheckBox,
    QFileDialog,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from truckloc_gui.controllers.jobs import Job, JobOwner

COLORS = {"PASS": "#1b7f3b", "FAIL": "#b00020", "SKIP": "#777777"}


class StationCheckTab(QWidget):
    """``finished`` carries the CheckReport once every step has run."""

    finished = Signal(object)
    failed = Signal(object)

    def __init__(self, context: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.context = context  # .station, .station_path, .scan_ctl, .arm_ctl
        self._jobs = JobOwner()
        self._job: Job | None = None
        self.report: Any = None
        lay = QVBoxLayout(self)
        hint = QLabel(
            self.tr(
                "Checks each device of the station on its own, then a test scan: the LiDAR, "
                "the motor drive (it turns), one scan, and the arm controller (no plan is sent). "
                "The window's devices are let go for the check; connect them again afterwards."
            )
        )
        hint.setWordWrap(True)
        lay.addWidget(hint)
        self.scan_box = QCheckBox(self.tr("Include a test scan (one motor revolution)"))
        self.scan_box.setChecked(True)
        lay.addWidget(self.scan_box)
        row = QHBoxLayout()
        self.run_button = QPushButton(self.tr("Run check"))
        self.stop_button = QPushButton(self.tr("Stop"))
        self.save_button = QPushButton(self.tr("Save report…"))
        for b in (self.run_button, self.stop_button, self.save_button):
            row.addWidget(b)
        lay.addLayout(row)
        self.steps = QListWidget()
        self.steps.setWordWrap(True)
        lay.addWidget(self.steps, 1)
        self.summary = QLabel(self.tr("Not run yet."))
        self.summary.setWordWrap(True)
        lay.addWidget(self.summary)
        self.run_button.clicked.connect(self.run_check)
        self.stop_button.clicked.connect(self.stop)
        self.save_button.clicked.connect(self._ask_save)
        self._set_running(False)

    def _set_running(self, running: bool) -> None:
        self.run_button.setEnabled(not running)
        self.stop_button.setEnabled(running)
        self.save_button.setEnabled(not running and self.report is not None)

    @property
    def running(self) -> bool:
        return self._job is not None

    @Slot()
    def run_check(self) -> None:
        ctx = self.context
        if self._job is not None:
            return
        station = getattr(ctx, "station", None)
        if station is None:
            self.summary.setText(self.tr("No station file is loaded: load one first."))
            return
        scan_ctl, arm_ctl = getattr(ctx, "scan_ctl", None), getattr(ctx, "arm_ctl", None)
        if (scan_ctl is not None and scan_ctl.scanning) or (
            arm_ctl is not None and arm_ctl.sending
        ):
            self.summary.setText(self.tr("A scan or a plan is running: wait until it ends."))
            return
        devices = [c.device for c in (scan_ctl, arm_ctl) if c is not None and c.device]
        include_scan = self.scan_box.isChecked()
        self.steps.clear()
        self.report = None
        self.summary.setText(self.tr("Checking…"))

        def work(report: Any) -> Any:
            from hardware.check.run import run_check

            for device in devices:  # a port held by the window would fail the check
                with contextlib.suppress(Exception):
                    device.disconnect()
            return run_check(station, on_step=report, stop=job.stop, scan=include_scan)

        job = Job("station-check", work)
        job.progress.connect(self._on_step)
        job.done.connect(self._on_done)
        job.error.connect(self._on_error)
        self._job = job
        self._set_running(True)
        self._jobs.start(job)

    @Slot()
    def stop(self) -> None:
        if self._job is not None:
            self._job.stop.set()

    @Slot(object)
    def _on_step(self, step: Any) -> None:
        item = QListWidgetItem(step.line())
        item.setForeground(QBrush(QColor(COLORS.get(step.outcome, "#000000"))))
        item.setData(Qt.ItemDataRole.UserRole, step.outcome)
        self.steps.addItem(item)
        self.steps.scrollToBottom()

    @Slot(object)
    def _on_done(self, report: Any) -> None:
        self._job = None
        path = getattr(self.context, "station_path", None)
        report.station = str(path or report.station)
        self.report = report
        fails = report.failures()
        if fails:
            first = fails[0]
            self.summary.setText(
                self.tr("%d step(s) FAILED. First: %s %s — %s")
                % (len(fails), first.device, first.name, first.advice)
            )
        else:
            self.summary.setText(self.tr("All steps passed."))
        self._set_running(False)
        self._sync_devices()
        self.finished.emit(report)

    @Slot(object)
    def _on_error(self, err: object) -> None:
        self._job = None
        self.summary.setText(self.tr("The check stopped: %s") % err)
        self._set_running(False)
        self._sync_devices()
        self.failed.emit(err)

    def _sync_devices(self) -> None:
        for name in ("scan_ctl", "arm_ctl"):
            ctl = getattr(self.context, name, None)
            if ctl is not None and hasattr(ctl, "sync_state"):
                ctl.sync_state()

    def save_to(self, folder: str | Path) -> list[Path]:
        """Write the report as JSON, text and PDF into ``folder``."""
        from hardware.check.report import write_pdf

        if self.report is None:
            return []
        js, txt = self.report.save(folder)
        pdf = write_pdf(self.report, Path(folder) / "station-check.pdf")
        self.summary.setText(self.summary.text() + "\n" + self.tr("Saved in %s") % folder)
        return [js, txt, pdf]

    @Slot()
    def _ask_save(self) -> None:
        folder = QFileDialog.getExistingDirectory(self, self.tr("Save the station check report"))
        if folder:
            try:
                self.save_to(folder)
            except OSError as err:
                self.summary.setText(self.tr("Could not save the report: %s") % err)

    def shutdown(self) -> None:
        self.stop()
        self._jobs.shutdown()
        self._job = None

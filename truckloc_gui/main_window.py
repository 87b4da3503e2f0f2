"""The station's main window: the 3-D view in the middle, the operator's panel on the right,
technician mode behind a technician's sign-in, a status bar with each device's state."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from PySide6.QtCore import QEvent, QSize, Qt, Slot
from PySide6.QtGui import QCloseEvent
from PySide6.QtWidgets import QApplication, QMainWindow, QMessageBox

from core.errors import InputError
from core.reasons import M_ROI_EMPTY
from hardware.protocols import DeviceState
from truckloc_gui import prefs
from truckloc_gui.controllers.arm import ArmController, depth_note
from truckloc_gui.controllers.flow import OperatorFlow, Step
from truckloc_gui.controllers.jobs import JobOwner
from truckloc_gui.controllers.locate import LocateController
from truckloc_gui.controllers.scan import ScanController, SliceBatch
from truckloc_gui.errors_ui import ErrorReporter
from truckloc_gui.i18n import current_language, install_translators, refusal_text
from truckloc_gui.overlays import draw_result, draw_sampling_progress, draw_site
from truckloc_gui.plan_rows import plan_heights as _plan_heights
from truckloc_gui.plan_rows import plan_points as _plan_points
from truckloc_gui.records_view import attach_records
from truckloc_gui.refusal_advice import refused_message
from truckloc_gui.retranslate import retranslate_tree, say_again
from truckloc_gui.view3d import CloudView
from truckloc_gui.widgets.operator_panel import OperatorPanel
from truckloc_gui.widgets.result_figures import measured_outline
from truckloc_gui.widgets.technician import TechnicianPanel
from truckloc_gui.window_arm import WindowArm
from truckloc_gui.window_files import WindowFiles
from truckloc_gui.window_frame import WindowFrame
from truckloc_gui.window_preview import WindowPreview

STATUS_AGAIN_MS = 8000  # a status message said again after a switch: as long as a new one


class MainWindow(WindowFrame, WindowFiles, WindowPreview, WindowArm, QMainWindow):
    """One truck at a time. ``site`` and ``station`` are the loaded calibration files."""

    def __init__(self, *, dialogs: bool = True) -> None:
        super().__init__()
        self.setWindowTitle(self.tr("truckloc — grain truck sampling station"))
        self.resize(QSize(1440, 900))
        self.site: Any = None
        self.site_path: Path | None = None
        self.station: Any = None
        self.station_path: Path | None = None
        self._site_label = ""
        self.site_problem: BaseException | None = None  # why the last site file is not in use
        self._last_batch: SliceBatch | None = None
        self._jobs = JobOwner()
        self.reporter = ErrorReporter(self, dialogs=dialogs)

        self.view = CloudView(self)
        self.setCentralWidget(self.view)
        self.flow = OperatorFlow(self)
        self.scan_ctl = ScanController(self)
        self.locate_ctl = LocateController(self)
        self.arm_ctl = ArmController(self)

        self.operator = OperatorPanel()
        self._dock(
            "operator", self.tr("Operator"), self.operator, Qt.DockWidgetArea.RightDockWidgetArea
        )
        self.technician = TechnicianPanel(self.view, self)
        self.tech_dock = self._dock(
            "technician",
            self.tr("Technician"),
            self.technician,
            Qt.DockWidgetArea.LeftDockWidgetArea,
        )
        self.tech_dock.hide()
        self.view.before_frame.append(self._show_live_progress)
        self._build_actions()
        self._build_status_bar()
        self._wire()
        self._build_preview()
        self._build_arm_watch()
        self._on_step(self.flow.step)
        self.language = current_language()
        self.records = attach_records(self)

    # ---- context the technician tabs use ----
    @property
    def cloud(self) -> Any:
        return self.flow.cloud

    def to_site(self, points: np.ndarray) -> np.ndarray:
        """Scanner-frame points to the site frame, levelled exactly as ``locate`` levels."""
        from core.locate import level

        if self.site is None or self.flow.cloud is None:
            raise ValueError(self.tr("Open or scan a cloud and load a site first."))
        levelling, _ = level(self.flow.cloud, self.site)
        return np.asarray(levelling.to_site(np.asarray(points, dtype=np.float64)))

    # ---- devices, site, station ----
    def set_devices(self, scanner: Any, arm: Any) -> None:
        self.scan_ctl.set_scanner(scanner)
        self.arm_ctl.set_arm(arm)
        self.scan_ctl.sync_state()
        self.arm_ctl.sync_state()

    def set_site(self, site: Any, path: Path | None = None, *, simulated: bool = False) -> None:
        self.site = site
        if site is not None:
            self.site_problem = None
        if path is not None:
            self.site_path = Path(path)
            prefs.set_last_site(self.site_path)
        if simulated:
            self.site_path = None
            self._site_label = self.tr("simulated")
        elif self.site_path is not None:
            self._site_label = self.site_path.name
        elif not self._site_label:
            self._site_label = self.tr("(unsaved)")
        self.site_status.setText(self.tr("site: %s") % self._site_label)
        self.technician.settings.load()
        if site is not None:
            self.view.set_home(np.vstack([site.roi.corners, site.ground.patch]))
            self.view.set_ground_plane(*_display_plane(site))
        draw_site(self.view, site)
        if self.flow.cloud is None and self.view.live_points == 0:
            self.view.reset_camera()  # show the parking area even before the first scan
        self._on_step(self.flow.step)  # the next action may wait on a site no longer

    @Slot(object)
    def _on_station_edited(self, station: Any) -> None:
        """New serial ports: reopen the devices on them (the site stays as it is)."""
        from truckloc_gui.session import open_station

        if self.flow.step in (Step.SCANNING, Step.SENDING):
            self.reporter.report(InputError(self.tr("Finish or abort the current step first.")))
            return
        site, path, label = self.site, self.site_path, self._site_label
        try:
            open_station(self, self.station_path, station=station, keep_site=True)
        except InputError as err:
            self.reporter.report(err)
            return
        self.site, self.site_path, self._site_label = site, path, label
        self.statusBar().showMessage(
            self.tr("Ports applied; save the station file to keep them."), 8000
        )

    @Slot()
    def connect_devices(self) -> None:
        self.scan_ctl.connect_device()
        self.arm_ctl.connect_device()

    @Slot(object)
    def _on_scanner_state(self, state: DeviceState) -> None:
        self._show_device(self.scanner_status, self.tr("Scanner"), state)
        self.operator.scanner_state.setText(self.scanner_status.text().split(":", 1)[1].strip())

    @Slot(object)
    def _on_arm_state(self, state: DeviceState) -> None:
        self._show_device(self.arm_status, self.tr("Arm"), state)
        if state != DeviceState.DISCONNECTED and self.arm_lamp_suffix():
            self.arm_status.setText(
                f"  {self.tr('Arm')}: {self._state_name(state)}{self.arm_lamp_suffix()}  "
            )
        self.arm_status.setToolTip(self.depth_advice())
        self.operator.arm_state.setText(self.arm_status.text().strip())

    # ---- the operator's flow ----
    @Slot(object)
    def _on_step(self, step: Step) -> None:
        allowed = {a for a in ("scan", "locate", "send", "next", "abort") if self.flow.allowed(a)}
        if self.previewing:
            allowed.discard("send")  # what the table shows is a preview, not the plan
        no_site = self.site is None and self.flow.primary() in ("scan", "locate")
        self.operator.show_step(step, allowed, None if no_site else self.flow.primary())
        self.open_action.setEnabled(self.flow.allowed("open"))
        self.save_action.setEnabled(self.flow.allowed("save"))
        if self.previewing:
            self.operator.status_line.setText(self.preview_status())
        elif no_site:
            self.operator.status_line.setText(self.no_site_message())
        elif self.flow.message:
            self.operator.status_line.setText(self.flow.message)

    def _take_truck_id(self) -> bool:
        """Keep the typed truck id for this truck; a bad one stops the step with its message."""
        try:
            self.flow.truck_id = self.operator.truck_id()
        except InputError as err:
            self.reporter.report(err)
            self.operator.truck_id_edit.setFocus()
            return False
        return True

    @Slot()
    def start_scan(self) -> None:
        self.flow.require("scan")
        if not self._take_truck_id():
            return
        if self.scan_ctl.scanner is None:
            self.reporter.report(
                InputError(self.tr("No scanner is configured; load a station file."))
            )
            return
        self.operator.show_verdict(None)
        self.operator.show_plan(None, 0)
        self.flow.cloud = None
        self.flow.result = None
        self.view.clear_overlays()
        self.view.begin_live()
        draw_site(self.view, self.site)
        self.scan_ctl.start()
        self.flow.go(Step.SCANNING, self.tr("Scanning... keep the area clear."))

    @Slot(object)
    def _on_batch(self, b: SliceBatch) -> None:
        self.view.append_live(b.xyz, b.intensity, b.progress)
        self._last_batch = b

    def _show_live_progress(self) -> None:
        """Called just before a 3-D frame: every repaint composes the whole GL window, so the
        panel's labels are updated with the frame (a few times a second), not per batch."""
        b, self._last_batch = self._last_batch, None
        if b is not None:
            self.operator.show_scan_progress(b.progress, b.motor_angle, b.points_total)

    @Slot(object)
    def _on_scan_finished(self, cloud: Any) -> None:
        self.operator.show_scan_progress(1.0, self.scan_ctl_angle(), len(cloud))
        self.show_cloud(cloud)
        self.flow.set_cloud(cloud)
        self.flow.go(
            Step.SCANNED, self.tr("Scan complete: %s points. Press Locate.") % f"{len(cloud):,}"
        )

    def scan_ctl_angle(self) -> float:
        return 2.0 * np.pi

    @Slot(object)
    def _on_scan_failed(self, err: BaseException) -> None:
        self.view.end_live()
        self.flow.go(Step.STOPPED, self.tr("The scan did not complete."))
        self.reporter.report(err, self.tr("Scanner"))

    @Slot()
    def _on_scan_stopped(self) -> None:
        self.view.end_live()
        self.flow.go(Step.STOPPED, self.tr("Scan aborted."))

    def show_cloud(self, cloud: Any) -> None:
        self.view.set_cloud(cloud.xyz, cloud.fields)
        draw_site(self.view, self.site)

    @Slot()
    def start_locate(self) -> None:
        self.flow.require("locate")
        if self.site is None:
            self.reporter.report(
                InputError(self.tr("No site file is loaded; a technician must load one."))
            )
            return
        if not self._take_truck_id():
            return
        self.view.clear_overlays()
        draw_site(self.view, self.site)
        self.operator.show_verdict(None)
        self.locate_ctl.run(self.flow.cloud, self.site)
        self.flow.go(Step.LOCATING, self.tr("Locating the compartment..."))

    @Slot(str)
    def _on_locate_stage(self, stage: str) -> None:
        self.operator.status_line.setText(self.tr("Locating: %s") % stage)

    @Slot(object)
    def _on_located(self, result: Any) -> None:
        self.flow.set_result(result)
        self.operator.show_verdict(result)
        draw_result(self.view, result)
        self.view.view_top(measured_outline(result)[0])
        self.operator.show_plan(_plan_points(result), 0, heights=_plan_heights(result))
        self.flow.say = self.review_line if result.ok else lambda: self._refused_message(result)
        self.flow.message = self.flow.say()
        self._on_step(self.flow.step)

    def _refused_message(self, result: Any) -> str:
        return refused_message(getattr(result, "error_id", None), refusal_text(result))

    @Slot(object)
    def _on_locate_failed(self, err: BaseException) -> None:
        if getattr(err, "msg_id", None) == M_ROI_EMPTY:
            self.flow.needs_technician = True
            self.flow.go(Step.STOPPED, say=self._roi_misses_line)
        else:
            self.flow.go(Step.STOPPED, self.tr("Locate failed."))
        self.reporter.report(err)

    def _roi_misses_line(self) -> str:
        return self.tr(
            "Locate failed: the parking rectangle does not cover this scan. Call a technician: "
            "they set it in Technician mode → ROI, then press Locate again."
        )

    @Slot()
    def send_to_arm(self) -> None:
        result = self.flow.check_sendable()
        self.arm_ctl.send(result)
        self.flow.go(Step.SENDING, self.tr("The arm is sampling. Keep clear of the arm."))

    @Slot(object)
    def _on_plan_progress(self, p: Any) -> None:
        self.flow.done_count = p.done_count
        self.operator.show_plan(
            _plan_points(self.flow.result), p.done_count, p.state, _plan_heights(self.flow.result)
        )
        draw_sampling_progress(self.view, self.flow.result, p.done_count, p.state)

    @Slot(object)
    def _on_plan_finished(self, outcome: Any) -> None:
        self.flow.done_count = outcome.done_count
        self.operator.show_plan(
            _plan_points(self.flow.result),
            outcome.done_count,
            heights=_plan_heights(self.flow.result),
        )
        draw_sampling_progress(self.view, self.flow.result, outcome.done_count, outcome.state)
        if outcome.done:
            self.flow.go(Step.DONE, say=lambda: self._plan_finished_line(outcome))
        else:
            self.flow.go(Step.STOPPED, say=lambda: self._plan_finished_line(outcome))

    def _plan_finished_line(self, outcome: Any) -> str:
        """How the plan ended and what to do, with what became of its depth limits."""
        note = depth_note(outcome)
        if outcome.done:
            return self.tr("All %d points sampled. Press Next truck.") % outcome.count + note
        if outcome.state == 4:
            return (
                self.tr("Sampling aborted after %d of %d points.")
                % (outcome.done_count, outcome.count)
                + note
            )
        return (
            self.tr("The arm reported fault %d after %d of %d points; clear it on the arm's panel.")
            % (outcome.fault, outcome.done_count, outcome.count)
            + note
        )

    @Slot()
    def abort(self) -> None:
        step = self.flow.step
        if step == Step.SCANNING:
            self.scan_ctl.stop()
            self.operator.status_line.setText(self.tr("Stopping the scan..."))
        elif step == Step.LOCATING:
            self.locate_ctl.cancel()
            self.flow.go(Step.STOPPED, self.tr("Locate aborted."))
        elif step == Step.SENDING:
            self.arm_ctl.abort()
            self.operator.status_line.setText(self.tr("Aborting the plan..."))

    @Slot()
    def next_truck(self) -> None:
        self.flow.require("next")
        self.view.clear_cloud()
        self.view.clear_overlays()
        draw_site(self.view, self.site)
        self.operator.show_verdict(None)
        self.operator.show_plan(None, 0)
        self.operator.show_scan_progress(0.0, 0.0, 0)
        self.operator.clear_truck_id()
        self.flow.next_truck()
        self.flow.go(Step.READY, self.tr("Waiting for a truck."))

    # ---- technician mode, language ----
    @Slot()
    def toggle_technician(self) -> None:
        if self.tech_dock.isVisible():
            self.technician.cancel_picking()
            self.technician.settings.load()  # what was not applied is dropped
            self.tech_dock.hide()
            self.refresh_preview()
            self.tech_action.setChecked(False)
            return
        if self.unlock_technician():
            self.tech_dock.show()
            self.tech_action.setChecked(True)
        else:
            self.tech_action.setChecked(False)

    def unlock_technician(self) -> bool:
        """Technician mode opens for a technician signed in with their own name and PIN from
        the history; the same name audits what they save."""
        if self.records.db is None:
            self.reporter.report(
                InputError(
                    self.tr(
                        "Technician mode needs the history's technician accounts, and the "
                        "history is not open: %s"
                    )
                    % self.records.unavailable.text()
                )
            )
            return False
        ok = self.records.sign_in() is not None
        if not ok:
            self.statusBar().showMessage(
                self.tr("Not signed in: technician mode stays locked."), 5000
            )
        return ok

    def set_language(self, code: str) -> None:
        """Switch the language now (and keep it for the next start): Qt sends LanguageChange."""
        prefs.set_language(code)
        app = QApplication.instance()
        if isinstance(app, QApplication) and code != current_language():
            install_translators(app, code)

    def changeEvent(self, event: QEvent) -> None:
        if event.type() == QEvent.Type.LanguageChange:
            self.retranslate()
        super().changeEvent(event)

    def retranslate(self) -> None:
        """Say everything the window shows again in the language just installed."""
        old, new = self.language, current_language()
        if old == new:
            return
        self.language = new
        retranslate_tree(self, old, new)
        say = self.flow.say
        self.flow.message = say() if say is not None else say_again(self.flow.message, old, new)
        bar = self.statusBar()
        if bar.currentMessage():
            bar.showMessage(say_again(bar.currentMessage(), old, new), STATUS_AGAIN_MS)
        result = self.flow.result
        if result is not None:  # the reason and quality line, put together again from figures
            self.operator.show_verdict(result)
        if self.flow.cut_at is not None:
            self.operator.show_plan_cut(*self.flow.cut_at)
        self.operator.retranslate_plan()
        if result is not None and not result.ok and self.flow.step == Step.REFUSED:
            self.flow.message = self._refused_message(result)
        if self.flow.step not in (Step.LOCATING, Step.SENDING):  # those lines follow the work
            self._on_step(self.flow.step)
        self._on_scanner_state(self.scan_ctl.state)  # the lamps are put together from parts
        self._on_arm_state(self.arm_ctl.state)
        self.view.retranslate()
        self.reporter.retranslate(lambda device: say_again(device, old, new))
        for a in self.language_actions:
            a.setChecked(a.data() == new)

    # ---- shutdown ----
    def shutdown(self) -> None:
        """Stop every worker, timer and VTK object this window owns."""
        self.scan_ctl.shutdown()
        self.locate_ctl.shutdown()
        self.preview_ctl.shutdown()
        self.arm_ctl.shutdown()
        self.technician.shutdown()
        self._jobs.shutdown()
        self.reporter.uninstall()
        self.statusBar().clearMessage()
        self.view.shutdown()

    def closeEvent(self, event: QCloseEvent) -> None:
        """Asks before a running plan is aborted; a window with no one to ask (headless, tests)
        aborts it, since a modal question there would wait forever."""
        if self.flow.step == Step.SENDING and self.reporter.dialogs:
            answer = QMessageBox.question(
                self, self.tr("Quit"), self.tr("The arm is sampling. Abort the plan and quit?")
            )
            if answer != QMessageBox.StandardButton.Yes:
                event.ignore()
                return
        self.shutdown()
        event.accept()


def _display_plane(site: Any) -> tuple[np.ndarray | None, float]:
    """The ground plane for colouring by height: the calibrated one, else a fit to the picks."""
    g = site.ground
    if g.normal is not None and g.offset is not None:
        return np.asarray(g.normal, dtype=np.float64), float(g.offset)
    patch = np.asarray(g.patch, dtype=np.float64)
    if len(patch) < 3:
        return None, 0.0
    c = patch.mean(axis=0)
    n = np.linalg.svd(patch - c)[2][-1]
    return n, float(-n @ c)

"""The main window's frame: docks, actions, toolbar, menus and the status bar's device lamps,
built once and wired to the window's slots (a mixin of ``MainWindow``)."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QDockWidget, QLabel, QScrollArea, QToolBar, QWidget

from hardware.protocols import DeviceState
from truckloc_gui.i18n import LANGUAGES, current_language

STATE_COLORS = {
    DeviceState.DISCONNECTED: "#9e9e9e",
    DeviceState.CONNECTED: "#66bb6a",
    DeviceState.BUSY: "#42a5f5",
    DeviceState.FAULT: "#ef5350",
}


class WindowFrame:
    """Builds the window's chrome; mixed into MainWindow (a QMainWindow)."""

    def _dock(self, name: str, title: str, widget: QWidget, area: Qt.DockWidgetArea) -> QDockWidget:
        dock = QDockWidget(title, self)
        dock.setObjectName(name)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(widget)
        dock.setWidget(scroll)
        dock.setFeatures(QDockWidget.DockWidgetFeature.DockWidgetMovable)
        dock.setMinimumWidth(420)
        self.addDockWidget(area, dock)
        return dock

    def _action(self, text: str, slot: Any, shortcut: str | None = None) -> QAction:
        a = QAction(text, self)
        a.triggered.connect(slot)
        if shortcut:
            a.setShortcut(QKeySequence(shortcut))
        return a

    def _build_actions(self) -> None:
        self.open_action = self._action(self.tr("Open scan..."), self.open_scan_dialog, "Ctrl+O")
        self.save_action = self._action(self.tr("Save scan..."), self.save_scan_dialog, "Ctrl+S")
        self.top_action = self._action(self.tr("Top view"), self.view.view_top, "T")
        self.persp_action = self._action(self.tr("Perspective"), self.view.view_perspective, "P")
        self.reset_action = self._action(self.tr("Fit view"), self.view.reset_camera, "F")
        self.tech_action = self._action(self.tr("Technician mode"), self.toggle_technician)
        self.tech_action.setCheckable(True)
        color_group = QActionGroup(self)
        self.height_action = self._action(
            self.tr("Colour by height"), lambda: self.view.set_color_mode("height")
        )
        self.intensity_action = self._action(
            self.tr("Colour by intensity"), lambda: self.view.set_color_mode("intensity")
        )
        for a in (self.height_action, self.intensity_action):
            a.setCheckable(True)
            color_group.addAction(a)
        self.height_action.setChecked(True)

        bar = QToolBar(self.tr("Main"))
        bar.setObjectName("main_toolbar")
        bar.setMovable(False)
        bar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        for a in (self.open_action, self.save_action):
            bar.addAction(a)
        bar.addSeparator()
        for a in (self.top_action, self.persp_action, self.reset_action):
            bar.addAction(a)
        bar.addSeparator()
        bar.addAction(self.height_action)
        bar.addAction(self.intensity_action)
        bar.addSeparator()
        bar.addAction(self.tech_action)
        self.addToolBar(bar)

        m = self.menuBar()
        file_menu = m.addMenu(self.tr("&File"))
        file_menu.addAction(self.open_action)
        file_menu.addAction(self.save_action)
        file_menu.addSeparator()
        file_menu.addAction(self._action(self.tr("Quit"), self.close, "Ctrl+Q"))
        view_menu = m.addMenu(self.tr("&View"))
        for a in (
            self.top_action,
            self.persp_action,
            self.reset_action,
            self.height_action,
            self.intensity_action,
        ):
            view_menu.addAction(a)
        tech_menu = m.addMenu(self.tr("&Technician"))
        tech_menu.addAction(self.tech_action)
        lang_menu = m.addMenu(self.tr("&Language"))
        lang_group = QActionGroup(self)
        self.language_actions: list[QAction] = []
        for code, label in LANGUAGES.items():
            a = self._action(label, lambda checked=False, c=code: self.set_language(c))
            a.setCheckable(True)
            a.setData(code)
            a.setChecked(current_language() == code)
            lang_group.addAction(a)
            lang_menu.addAction(a)
            self.language_actions.append(a)

    def _build_status_bar(self) -> None:
        sb = self.statusBar()
        self.scanner_status = QLabel()
        self.arm_status = QLabel()
        self.site_status = QLabel()
        for w in (self.scanner_status, self.arm_status, self.site_status):
            w.setMargin(2)
            sb.addPermanentWidget(w)
        self._show_device(self.scanner_status, self.tr("Scanner"), DeviceState.DISCONNECTED)
        self._show_device(self.arm_status, self.tr("Arm"), DeviceState.DISCONNECTED)
        self.site_status.setText(self.tr("no site file"))
        self._on_scanner_state(DeviceState.DISCONNECTED)
        self._on_arm_state(DeviceState.DISCONNECTED)

    def _wire(self) -> None:
        op = self.operator
        op.scan_button.clicked.connect(self.start_scan)
        op.locate_button.clicked.connect(self.start_locate)
        op.send_button.clicked.connect(self.send_to_arm)
        op.next_button.clicked.connect(self.next_truck)
        op.abort_button.clicked.connect(self.abort)
        op.connect_button.clicked.connect(self.connect_devices)
        self.flow.changed.connect(self._on_step)
        self.scan_ctl.state_changed.connect(self._on_scanner_state)
        self.scan_ctl.batch.connect(self._on_batch)
        self.scan_ctl.finished.connect(self._on_scan_finished)
        self.scan_ctl.failed.connect(self._on_scan_failed)
        self.scan_ctl.stopped.connect(self._on_scan_stopped)
        self.locate_ctl.stage.connect(self._on_locate_stage)
        self.locate_ctl.result.connect(self._on_located)
        self.locate_ctl.failed.connect(self._on_locate_failed)
        self.arm_ctl.state_changed.connect(self._on_arm_state)
        self.arm_ctl.progress.connect(self._on_plan_progress)
        self.arm_ctl.finished.connect(self._on_plan_finished)
        self.arm_ctl.failed.connect(self._on_plan_failed)
        self.scan_ctl.connect_failed.connect(
            lambda err: self.reporter.report(err, self.tr("Scanner"))
        )
        self.arm_ctl.connect_failed.connect(
            lambda err: self.reporter.report(err, self.tr("Sampling arm"))
        )
        self.technician.site_edited.connect(self._on_site_edited)
        self.technician.settings.station_applied.connect(self._on_station_edited)
        f = self.technician.files
        f.load_site_button.clicked.connect(self.load_site_dialog)
        f.save_site_button.clicked.connect(lambda: self.save_site(self.site_path))
        f.save_site_as_button.clicked.connect(self.save_site_as_dialog)
        f.load_station_button.clicked.connect(self.load_station_dialog)
        f.save_station_button.clicked.connect(lambda: self.save_station(self.station_path))

    def _state_name(self, state: DeviceState) -> str:
        names = {
            DeviceState.DISCONNECTED: self.tr("disconnected"),
            DeviceState.CONNECTED: self.tr("connected"),
            DeviceState.BUSY: self.tr("busy"),
            DeviceState.FAULT: self.tr("fault"),
        }
        return names[state]

    def _show_device(self, label: QLabel, name: str, state: DeviceState) -> None:
        label.setText(f"  {name}: {self._state_name(state)}  ")
        label.setStyleSheet(f"background:{STATE_COLORS[state]}; color:black; border-radius:3px;")

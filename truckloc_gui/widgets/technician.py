"""Technician mode: calibration tabs behind a technician's sign-in (ground, ROI, settings, arm
transform, files), so an operator cannot change the calibration by accident."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import Signal, Slot
from PySide6.QtWidgets import (
    QInputDialog,
    QLabel,
    QLineEdit,
    QPushButton,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from truckloc_gui.view3d import CloudView
from truckloc_gui.widgets.arm_transform import ArmTransformTab
from truckloc_gui.widgets.ground_tab import GroundTab
from truckloc_gui.widgets.pick_panel import PickPanel
from truckloc_gui.widgets.settings_tab import SettingsTab
from truckloc_gui.widgets.station_check import StationCheckTab


class TechnicianPanel(QTabWidget):
    """All calibration tabs. ``site_edited`` carries a new Site for the window to adopt."""

    site_edited = Signal(object)

    def __init__(self, view: CloudView, context: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.context = context
        self.ground = GroundTab(view, context)
        self.roi_picker = PickPanel(
            "roi",
            view=view,
            min_picks=4,
            max_picks=4,
            original=lambda: None if context.site is None else context.site.roi.corners,
            hint=self.tr(
                "Click the four corners of the parking rectangle in order around it. "
                "Drag a numbered corner to move it; Cancel keeps the old ROI."
            ),
        )
        roi_page = QWidget()
        rl = QVBoxLayout(roi_page)
        rl.addWidget(self.roi_picker)
        rl.addStretch(1)
        self.settings = SettingsTab(context)
        self.arm = ArmTransformTab(view, context)
        self.files = FilesTab()
        self.check = StationCheckTab(context)
        self.addTab(self.ground, self.tr("Ground"))
        self.addTab(roi_page, self.tr("ROI"))
        self.addTab(self.settings, self.tr("Settings"))
        self.addTab(self.arm, self.tr("Arm"))
        self.addTab(self.files, self.tr("Files"))
        self.addTab(self.check, self.tr("Station check"))
        self.ground.accepted.connect(self._on_ground)
        self.roi_picker.applied.connect(self._on_roi)
        self.settings.applied.connect(self.site_edited)
        self.arm.applied.connect(self._on_arm)

    def pickers(self) -> list[PickPanel]:
        return [self.ground.picker, self.roi_picker, self.arm.picker]

    def cancel_picking(self) -> None:
        for p in self.pickers():
            if p.session is not None:
                p.cancel()

    def _edited(self) -> Any:
        import copy

        return copy.deepcopy(self.context.site)

    @Slot(object)
    def _on_ground(self, ground: object) -> None:
        site = self._edited()
        site.ground = ground
        self.site_edited.emit(site)

    @Slot(object)
    def _on_roi(self, corners: object) -> None:
        import numpy as np

        site = self._edited()
        site.roi.corners = np.asarray(corners, dtype=np.float64)
        self.site_edited.emit(site)

    @Slot(object)
    def _on_arm(self, transform: object) -> None:
        site = self._edited()
        site.arm.transform = transform
        self.site_edited.emit(site)

    def shutdown(self) -> None:
        self.cancel_picking()
        self.ground.shutdown()
        self.check.shutdown()


class FilesTab(QWidget):
    """Load and save the site and station files (atomic, last version kept as .bak), PIN."""

    pin_entered = Signal(str)  # the signed-in technician's new PIN, asked twice

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        lay = QVBoxLayout(self)
        self.site_label = QLabel("-")
        self.site_label.setWordWrap(True)
        self.station_label = QLabel("-")
        self.station_label.setWordWrap(True)
        self.load_site_button = QPushButton(self.tr("Load site file..."))
        self.save_site_button = QPushButton(self.tr("Save site file"))
        self.save_site_as_button = QPushButton(self.tr("Save site file as..."))
        self.load_station_button = QPushButton(self.tr("Load station file..."))
        self.save_station_button = QPushButton(self.tr("Save station file"))
        self.pin_button = QPushButton(self.tr("Change technician PIN..."))
        lay.addWidget(QLabel(self.tr("Site file:")))
        lay.addWidget(self.site_label)
        for b in (self.load_site_button, self.save_site_button, self.save_site_as_button):
            lay.addWidget(b)
        lay.addWidget(QLabel(self.tr("Station file:")))
        lay.addWidget(self.station_label)
        for b in (self.load_station_button, self.save_station_button):
            lay.addWidget(b)
        lay.addWidget(QLabel(self.tr("Every save keeps the previous file as <name>.bak.")))
        lay.addStretch(1)
        lay.addWidget(self.pin_button)
        self.pin_button.clicked.connect(self.change_pin)

    @Slot()
    def change_pin(self) -> None:
        """Ask for the signed-in technician's new PIN twice; ``pin_entered`` carries it to the
        records, where technicians' PINs live."""
        pin, ok = QInputDialog.getText(
            self,
            self.tr("New PIN"),
            self.tr("New technician PIN (4 or more digits):"),
            QLineEdit.EchoMode.Password,
        )
        if not ok:
            return
        again, ok = QInputDialog.getText(
            self, self.tr("New PIN"), self.tr("Repeat the new PIN:"), QLineEdit.EchoMode.Password
        )
        if not ok:
            return
        if pin != again or len(pin) < 4 or not pin.isdigit():
            self.site_label.window().statusBar().showMessage(  # type: ignore[attr-defined]
                self.tr("PIN not changed: the two entries differ or are not 4+ digits."), 8000
            )
            return
        self.pin_entered.emit(pin)

"""Site settings a technician may change: layout, the sampling pattern and the probe's room
(previewed on the last scan), the ROI's minimum height and every method parameter (the form is
built from core's MethodConfig dataclass)."""

from __future__ import annotations

import copy
import dataclasses
from typing import Any

from PySide6.QtCore import QCoreApplication, Signal, Slot
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QScrollArea,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from hardware.modbus_line import machine_ports
from truckloc_gui.method_labels import method_label
from truckloc_gui.widgets.sampling_form import SamplingForm, SettingError

METHOD_CONTEXT = "MethodParameters"  # the catalogue's context of the method parameters' names


def method_labels() -> tuple[str, ...]:
    """Every method parameter's label, for the translation catalogue."""
    from core.site import MethodConfig

    return tuple(method_label(f.name) for f in dataclasses.fields(MethodConfig))


class SettingsTab(QWidget):
    """``applied`` carries a new Site (a copy of the context's, with the form's values)."""

    applied = Signal(object)
    cancelled = Signal()
    sampling_changed = Signal()  # a person edited a [sampling] field
    station_applied = Signal(object)  # a Station with new ports

    def __init__(self, context: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.context = context
        outer = QVBoxLayout(self)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        inner = QWidget()
        lay = QVBoxLayout(inner)
        scroll.setWidget(inner)
        outer.addWidget(scroll)

        layout_box = QGroupBox(self.tr("Layout"))
        lf = QFormLayout(layout_box)
        self.side = QComboBox()
        self.side.addItem(self.tr("automatic"), None)
        self.side.addItem(self.tr("left"), "left")
        self.side.addItem(self.tr("right"), "right")
        self.rear = QComboBox()
        self.rear.addItem(self.tr("automatic"), None)
        self.rear.addItem(self.tr("near"), "near")
        self.rear.addItem(self.tr("far"), "far")
        lf.addRow(self.tr("Side facing the scanner:"), self.side)
        lf.addRow(self.tr("Rear panel:"), self.rear)
        self.min_height = _dspin(0.0, 5.0, 0.05, 2)
        lf.addRow(self.tr("ROI minimum height (m):"), self.min_height)
        lay.addWidget(layout_box)

        self.sampling = SamplingForm()
        f = self.sampling
        self.margin, self.count, self.seed, self.pattern = f.margin, f.count, f.seed, f.pattern
        self.rows, self.columns, self.positions = f.rows, f.columns, f.positions
        self.count_table, self.probe_radius = f.count_table, f.probe_radius
        self.obstacle_clearance, self.floor_clearance = f.obstacle_clearance, f.floor_clearance
        self.preview_note = QLabel("")
        self.preview_note.setWordWrap(True)
        self.preview_note.setObjectName("preview_note")
        f.form.addRow(self.preview_note)
        lay.addWidget(f)

        method_box = QGroupBox(self.tr("Method parameters"))
        self.method_form = QFormLayout(method_box)
        # a long name puts its value on the line under it rather than squeezing either
        self.method_form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
        self.method_fields: dict[str, QWidget] = {}
        lay.addWidget(method_box)
        self.ports_box = QGroupBox(self.tr("Serial ports (station file)"))
        self.ports_form = QFormLayout(self.ports_box)
        self.arm_port = _port_combo()
        self.motor_port = _port_combo()
        self.refresh_ports_button = QPushButton(self.tr("Refresh the list of ports"))
        self.ports_form.addRow(self.tr("Sampling arm:"), self.arm_port)
        self.ports_form.addRow(self.tr("Scanner motor:"), self.motor_port)
        self.ports_form.addRow(self.refresh_ports_button)
        self.apply_ports_button = QPushButton(self.tr("Apply ports and reconnect"))
        self.ports_form.addRow(self.apply_ports_button)
        lay.addWidget(self.ports_box)
        lay.addStretch(1)

        self.apply_button = QPushButton(self.tr("Apply settings"))
        self.cancel_button = QPushButton(self.tr("Cancel changes"))
        buttons = QHBoxLayout()
        buttons.addWidget(self.apply_button, 2)
        buttons.addWidget(self.cancel_button, 1)
        outer.addLayout(buttons)
        self.apply_button.clicked.connect(self.apply)
        self.cancel_button.clicked.connect(self.cancel)
        self.sampling.changed.connect(self._on_sampling_changed)
        self.refresh_ports_button.clicked.connect(self.load_ports)
        self.apply_ports_button.clicked.connect(self.apply_ports)
        self._build_method_form()
        self.load()

    def _build_method_form(self) -> None:
        from core.site import MethodConfig

        defaults = MethodConfig()
        for f in dataclasses.fields(MethodConfig):
            value = getattr(defaults, f.name)
            if isinstance(value, bool):
                w: QWidget = QCheckBox()
            elif isinstance(value, int):
                w = QSpinBox()
                w.setRange(0, 1_000_000)
            elif isinstance(value, float):
                w = _dspin(-1e6, 1e6, 0.01, 4)
            else:
                w = QLineEdit()
            self.method_fields[f.name] = w
            w.setToolTip(f"[method] {f.name}")  # the site file's key, in every language
            label = QCoreApplication.translate(METHOD_CONTEXT, method_label(f.name))
            w.setMinimumWidth(110)
            self.method_form.addRow(label, w)

    @Slot()
    def load_ports(self) -> None:
        """The machine's serial ports, plus the simulator, with the station's current choice."""
        station = getattr(self.context, "station", None)
        self.ports_box.setEnabled(station is not None)
        if station is None:
            return
        ports = machine_ports()
        for combo, current, extra in (
            (self.arm_port, station.arm.port, ("sim",)),
            (self.motor_port, station.motor.port, ("sim", "none")),
        ):
            combo.clear()
            for name in (*extra, *ports):
                combo.addItem(name)
            if combo.findText(current) < 0:
                combo.addItem(current)
            combo.setCurrentText(current)

    @Slot()
    def apply_ports(self) -> None:
        station = getattr(self.context, "station", None)
        if station is None:
            return
        edited = copy.deepcopy(station)
        edited.arm.port = self.arm_port.currentText().strip()
        edited.motor.port = self.motor_port.currentText().strip()
        self.station_applied.emit(edited)

    def load(self) -> None:
        """Show the context's site (and station ports) in the form."""
        self.load_ports()
        site = self.context.site
        self.apply_button.setEnabled(site is not None)
        if site is None:
            return
        self.side.setCurrentIndex(max(0, self.side.findData(site.layout.side)))
        self.rear.setCurrentIndex(max(0, self.rear.findData(site.layout.rear)))
        self.min_height.setValue(site.roi.min_height)
        self.sampling.load(site.sampling)
        for name, w in self.method_fields.items():
            value = getattr(site.method, name)
            if isinstance(w, QCheckBox):
                w.setChecked(bool(value))
            elif isinstance(w, (QSpinBox, QDoubleSpinBox)):
                w.setValue(value)
            elif isinstance(w, QLineEdit):
                w.setText(str(value))

    def edited_site(self) -> Any:
        """A copy of the site with the form's values; raises ValueError for a bad seed."""
        site = copy.deepcopy(self.context.site)
        site.layout.side = self.side.currentData()
        site.layout.rear = self.rear.currentData()
        site.roi.min_height = float(self.min_height.value())
        site.sampling = self.sampling.edited(site.sampling)
        for name, w in self.method_fields.items():
            if isinstance(w, QCheckBox):
                value: Any = w.isChecked()
            elif isinstance(w, (QSpinBox, QDoubleSpinBox)):
                value = w.value()
            else:
                value = w.text()  # type: ignore[attr-defined]
            setattr(site.method, name, value)
        return site

    def edited_sampling(self) -> Any:
        """The form's [sampling] on the site's, its problem shown on its row (None when the
        form is not valid, or there is no site)."""
        if self.context.site is None:
            return None
        try:
            cfg = self.sampling.edited(self.context.site.sampling)
        except SettingError as problem:
            self.sampling.show_problem(problem)
            return None
        self.sampling.show_problem(None)
        return cfg

    def sampling_dirty(self) -> bool:
        """The form's [sampling] differs from the site's in use (or is not valid)."""
        if self.context.site is None:
            return False
        try:
            return self.sampling.edited(self.context.site.sampling) != self.context.site.sampling
        except SettingError:
            return True

    @Slot()
    def _on_sampling_changed(self) -> None:
        self.edited_sampling()
        self.sampling_changed.emit()

    @Slot()
    def apply(self) -> None:
        """The form's values in use; a setting the site file would refuse stays on its row."""
        try:
            site = self.edited_site()
        except SettingError as problem:
            self.sampling.show_problem(problem)
            return
        self.applied.emit(site)

    @Slot()
    def cancel(self) -> None:
        """Every field back to the site in use; the preview ends."""
        self.load()
        self.cancelled.emit()


def _dspin(lo: float, hi: float, step: float, decimals: int) -> QDoubleSpinBox:
    w = QDoubleSpinBox()
    w.setRange(lo, hi)
    w.setSingleStep(step)
    w.setDecimals(decimals)
    return w


def _port_combo() -> QComboBox:
    c = QComboBox()
    c.setEditable(True)  # a pyserial URL (socket://, rfc2217://) can be typed too
    return c

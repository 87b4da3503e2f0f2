"""Site settings a technician may change: layout, sampling margin and count, the ROI's minimum
height and every method parameter (the form is built from core's MethodConfig dataclass)."""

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
    QLineEdit,
    QPushButton,
    QScrollArea,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

METHOD_CONTEXT = "MethodParameters"  # the catalogue's context of the method parameters' names


def method_label(name: str) -> str:
    """A method parameter's name as the form shows it in English (its key, spaced)."""
    return name.replace("_", " ")


def method_labels() -> tuple[str, ...]:
    """Every method parameter's label, for the translation catalogue."""
    from core.site import MethodConfig

    return tuple(method_label(f.name) for f in dataclasses.fields(MethodConfig))


class SettingsTab(QWidget):
    """``applied`` carries a new Site (a copy of the context's, with the form's values)."""

    applied = Signal(object)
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

        sampling_box = QGroupBox(self.tr("Sampling"))
        sf = QFormLayout(sampling_box)
        self.margin = _dspin(0.0, 2.0, 0.05, 2)
        self.count = QSpinBox()
        self.count.setRange(1, 32)
        self.seed = QLineEdit()
        self.seed.setPlaceholderText(self.tr("random each truck"))
        sf.addRow(self.tr("Margin from the walls (m):"), self.margin)
        sf.addRow(self.tr("Number of points:"), self.count)
        sf.addRow(self.tr("Seed:"), self.seed)
        self.pattern = QComboBox()
        for name in ("random", "stratified", "five-point", "grid", "custom"):
            self.pattern.addItem(self.tr(name), name)
        self.rows, self.columns = QSpinBox(), QSpinBox()
        self.rows.setRange(1, 32)
        self.columns.setRange(1, 32)
        self.probe_radius = _dspin(0.01, 1.0, 0.01, 3)
        self.obstacle_clearance = _dspin(0.0, 2.0, 0.05, 2)
        self.floor_clearance = _dspin(0.0, 2.0, 0.05, 2)
        sf.addRow(self.tr("Pattern:"), self.pattern)
        sf.addRow(self.tr("Grid rows x columns:"), _pair(self.rows, self.columns))
        sf.addRow(self.tr("Probe radius (m):"), self.probe_radius)
        sf.addRow(self.tr("Clearance from obstacles (m):"), self.obstacle_clearance)
        sf.addRow(self.tr("Clearance above the floor (m):"), self.floor_clearance)
        lay.addWidget(sampling_box)

        method_box = QGroupBox(self.tr("Method parameters"))
        self.method_form = QFormLayout(method_box)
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
        outer.addWidget(self.apply_button)
        self.apply_button.clicked.connect(self.apply)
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
        self.margin.setValue(site.sampling.margin)
        self.count.setValue(site.sampling.count)
        self.seed.setText("" if site.sampling.seed is None else str(site.sampling.seed))
        s = site.sampling
        self.pattern.setCurrentIndex(max(0, self.pattern.findData(s.pattern)))
        self.rows.setValue(s.rows or 1)
        self.columns.setValue(s.columns or 1)
        self.probe_radius.setValue(s.probe_radius)
        self.obstacle_clearance.setValue(s.obstacle_clearance)
        self.floor_clearance.setValue(s.floor_clearance)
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
        site.sampling.margin = float(self.margin.value())
        site.sampling.count = int(self.count.value())
        text = self.seed.text().strip()
        if text and not text.isdigit():
            raise ValueError(self.tr("The seed must be a whole number or empty."))
        site.sampling.seed = int(text) if text else None
        self._edit_pattern(site.sampling)
        for name, w in self.method_fields.items():
            if isinstance(w, QCheckBox):
                value: Any = w.isChecked()
            elif isinstance(w, (QSpinBox, QDoubleSpinBox)):
                value = w.value()
            else:
                value = w.text()  # type: ignore[attr-defined]
            setattr(site.method, name, value)
        return site

    def _edit_pattern(self, s: Any) -> None:
        """The pattern and the probe's room from the form; ValueError for what the site file
        would refuse (so a saved site always loads again)."""
        s.pattern = self.pattern.currentData()
        s.rows = int(self.rows.value()) if s.pattern == "grid" else None
        s.columns = int(self.columns.value()) if s.pattern == "grid" else None
        if s.pattern == "grid" and s.rows * s.columns > 32:
            raise ValueError(self.tr("A grid takes at most 32 points (rows x columns)."))
        if s.pattern == "custom" and not s.positions:
            raise ValueError(self.tr("A custom pattern's positions are set in the site file."))
        if s.pattern != "custom":
            s.positions = None
        if s.count_by_length and s.pattern not in ("random", "stratified"):
            raise ValueError(
                self.tr("The site's count-by-length table applies to random and stratified only.")
            )
        s.probe_radius = float(self.probe_radius.value())
        if s.probe_radius >= s.margin:
            raise ValueError(self.tr("The probe radius must be less than the margin."))
        s.obstacle_clearance = float(self.obstacle_clearance.value())
        s.floor_clearance = float(self.floor_clearance.value())

    @Slot()
    def apply(self) -> None:
        self.applied.emit(self.edited_site())


def _pair(a: QWidget, b: QWidget) -> QWidget:
    w = QWidget()
    row = QHBoxLayout(w)
    row.setContentsMargins(0, 0, 0, 0)
    row.addWidget(a)
    row.addWidget(b)
    return w


def _dspin(lo: float, hi: float, step: float, decimals: int) -> QDoubleSpinBox:
    w = QDoubleSpinBox()
    w.setRange(lo, hi)
    w.setSingleStep(step)
    w.setDecimals(decimals)
    return w


def machine_ports() -> list[str]:
    """Serial ports this machine has (pyserial's list), by device name."""
    from serial.tools import list_ports

    return sorted(p.device for p in list_ports.comports())


def _port_combo() -> QComboBox:
    c = QComboBox()
    c.setEditable(True)  # a pyserial URL (socket://, rfc2217://) can be typed too
    return c

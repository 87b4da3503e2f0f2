"""The site's [sampling] as a technician edits it: pattern, count, count-by-length table, grid,
custom fractions, margin, probe radius and clearances, each refused on its own row with a
one-line reason (what the site file would refuse), so a preview never waits on a dialog."""

from __future__ import annotations

import copy
import math
from typing import Any

from PySide6.QtCore import QCoreApplication, Signal
from PySide6.QtWidgets import (
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QSpinBox,
    QWidget,
)

from truckloc_gui.i18n import FIGURE_CONTEXT

MAX_POINTS = 32  # the arm's plan size (core.sampling_config.MAX_POINTS)
PROBLEM_STYLE = "color:#ff6b6b;"


class SettingError(ValueError):
    """A setting the site file would refuse: ``key`` names its row in the form."""

    def __init__(self, key: str, message: str) -> None:
        super().__init__(message)
        self.key = key


class SettingRowsError(SettingError):
    """Every bad row at once; the first one's key and message stand for them all."""

    def __init__(self, problems: list[SettingError]) -> None:
        super().__init__(problems[0].key, str(problems[0]))
        self.problems = problems


class SamplingForm(QGroupBox):
    """``changed`` fires on every edit a person makes (not while the form is loaded)."""

    changed = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(self.tr("Sampling"), parent)
        self.form = QFormLayout(self)
        self.problems: dict[str, QLabel] = {}
        self.idle: list[SettingError] = []  # bad rows the pattern does not use
        self._loading = False
        self.margin = _dspin(0.0, 2.0, 0.05, 2)
        self.count = QSpinBox()
        self.count.setRange(1, MAX_POINTS)
        self.seed = QLineEdit()
        self.seed.setPlaceholderText(self.tr("random each truck"))
        self.pattern = QComboBox()
        for name in ("random", "stratified", "five-point", "grid", "custom"):
            self.pattern.addItem(QCoreApplication.translate(FIGURE_CONTEXT, name), name)
        self.count_table = QLineEdit()
        self.count_table.setPlaceholderText(self.tr("e.g. 8: 5; 14: 7"))
        self.rows, self.columns = QSpinBox(), QSpinBox()
        self.rows.setRange(1, MAX_POINTS)
        self.columns.setRange(1, MAX_POINTS)
        self.positions = QLineEdit()
        self.positions.setPlaceholderText(self.tr("e.g. 0.25 0.5; 0.75 0.5"))
        self.probe_radius = _dspin(0.01, 1.0, 0.01, 3)
        self.obstacle_clearance = _dspin(0.0, 2.0, 0.05, 2)
        self.floor_clearance = _dspin(0.0, 2.0, 0.05, 2)
        rows: list[tuple[str, str, QWidget]] = [
            ("margin", self.tr("Margin from the walls (m):"), self.margin),
            ("count", self.tr("Number of points:"), self.count),
            ("seed", self.tr("Seed:"), self.seed),
            ("pattern", self.tr("Pattern:"), self.pattern),
            ("count_by_length", self.tr("Count by length:"), self.count_table),
            ("grid", self.tr("Grid rows x columns:"), _pair(self.rows, self.columns)),
            ("positions", self.tr("Custom positions (fractions):"), self.positions),
            ("probe_radius", self.tr("Probe radius (m):"), self.probe_radius),
            ("obstacle_clearance", self.tr("Clearance from obstacles (m):"),
             self.obstacle_clearance),
            ("floor_clearance", self.tr("Clearance above the floor (m):"), self.floor_clearance),
        ]  # fmt: skip
        for key, label, widget in rows:
            self.form.addRow(label, widget)
            problem = QLabel("")
            problem.setWordWrap(True)
            problem.setStyleSheet(PROBLEM_STYLE)
            problem.setObjectName(f"problem_{key}")
            self.form.addRow(problem)
            self.form.setRowVisible(problem, False)
            self.problems[key] = problem
        self.count_table.setToolTip(
            self.tr("[[sampling.count_by_length]] rows: up_to metres and its count, in order")
        )
        self.positions.setToolTip(
            self.tr(
                "Fractions 0..1 of the length (from the rear) and the width (from the scanned side)"
            )
        )
        for spin in (self.margin, self.count, self.rows, self.columns, self.probe_radius,
                     self.obstacle_clearance, self.floor_clearance):  # fmt: skip
            spin.valueChanged.connect(self._edited)
        for line in (self.seed, self.count_table, self.positions):
            line.textChanged.connect(self._edited)
        self.pattern.currentIndexChanged.connect(self._edited)

    def _edited(self) -> None:
        if not self._loading:
            self.changed.emit()

    def load(self, s: Any) -> None:
        """Show a SamplingConfig; no ``changed`` is sent for it."""
        self._loading = True
        try:
            self.margin.setValue(s.margin)
            self.count.setValue(s.count)
            self.seed.setText("" if s.seed is None else str(s.seed))
            self.pattern.setCurrentIndex(max(0, self.pattern.findData(s.pattern)))
            self.count_table.setText(
                "; ".join(f"{c.up_to:g}: {c.count}" for c in s.count_by_length)
            )
            self.rows.setValue(s.rows or 1)
            self.columns.setValue(s.columns or 1)
            self.positions.setText("; ".join(f"{a:g} {b:g}" for a, b in s.positions or ()))
            self.probe_radius.setValue(s.probe_radius)
            self.obstacle_clearance.setValue(s.obstacle_clearance)
            self.floor_clearance.setValue(s.floor_clearance)
        finally:
            self._loading = False
        self.idle = []
        self.show_problem(None)
        self._show_pattern_rows()

    def _show_pattern_rows(self) -> None:
        pattern = self.pattern.currentData()
        self.count.setEnabled(pattern in ("random", "stratified"))
        self.count_table.setEnabled(pattern in ("random", "stratified"))
        self.rows.setEnabled(pattern == "grid")
        self.columns.setEnabled(pattern == "grid")
        self.positions.setEnabled(pattern == "custom")

    def show_problem(self, problem: SettingError | None) -> None:
        """Every bad row's reason on its row (a row the pattern does not use says so too),
        every other row's cleared."""
        said: dict[str, str] = {}
        for p in [*getattr(problem, "problems", [problem] if problem else []), *self.idle]:
            said.setdefault(p.key, str(p))
        for key, label in self.problems.items():
            label.setText(said.get(key, ""))
            self.form.setRowVisible(label, key in said)

    def edited(self, base: Any) -> Any:
        """A copy of the SamplingConfig ``base`` with the form's values; SettingError (every
        bad row of those in use, ``problems``) for what the site file would refuse, so a saved
        site always loads again. A bad row the pattern does not use is kept in ``idle``."""
        self._show_pattern_rows()
        s = copy.deepcopy(base)
        bad: list[SettingError] = []

        def check(step: Any) -> Any:
            try:
                return step()
            except SettingError as problem:
                bad.append(problem)
                return None

        s.margin = float(self.margin.value())
        s.count = int(self.count.value())
        s.seed = check(self._seed)
        s.pattern = self.pattern.currentData()
        s.rows = int(self.rows.value()) if s.pattern == "grid" else None
        s.columns = int(self.columns.value()) if s.pattern == "grid" else None
        if s.pattern == "grid" and s.rows * s.columns > MAX_POINTS:
            bad.append(
                SettingError("grid", self.tr("A grid takes at most 32 points (rows x columns)."))
            )
        positions = check(self._positions) if s.pattern == "custom" else None
        s.positions = positions
        counted = s.pattern in ("random", "stratified")
        s.count_by_length = (check(self._count_table) or []) if counted else []
        s.probe_radius = float(self.probe_radius.value())
        if s.probe_radius >= s.margin:
            bad.append(
                SettingError(
                    "probe_radius", self.tr("The probe radius must be less than the margin.")
                )
            )
        s.obstacle_clearance = float(self.obstacle_clearance.value())
        s.floor_clearance = float(self.floor_clearance.value())
        self.idle = self._idle_problems(s.pattern)
        if bad:
            raise SettingRowsError(bad)
        return s

    def _idle_problems(self, pattern: str) -> list[SettingError]:
        """Bad text left in a row this pattern does not use: marked, not saved, not blocking."""
        idle: list[SettingError] = []
        rows = []
        if pattern != "custom" and self.positions.text().strip():
            rows.append(self._positions)
        if pattern not in ("random", "stratified") and self.count_table.text().strip():
            rows.append(self._count_table)
        for step in rows:
            try:
                step()
            except SettingError as problem:
                note = self.tr("%s (Not used by this pattern: it is not saved.)") % problem
                idle.append(SettingError(problem.key, note))
        return idle

    def _seed(self) -> int | None:
        text = self.seed.text().strip()
        if text and not text.isdigit():
            raise SettingError("seed", self.tr("The seed must be a whole number or empty."))
        return int(text) if text else None

    def _positions(self) -> list[tuple[float, float]]:
        parts = [p for p in self.positions.text().replace(",", " ").split(";") if p.strip()]
        if not parts:
            raise SettingError(
                "positions",
                self.tr(
                    "A custom pattern needs positions: length and width fractions, e.g. 0.5 0.5."
                ),
            )
        if len(parts) > MAX_POINTS:
            raise SettingError("positions", self.tr("At most 32 custom positions."))
        out = []
        for n, part in enumerate(parts, start=1):
            try:
                a, b = (float(v) for v in part.split())
            except ValueError:
                raise SettingError(
                    "positions",
                    self.tr("Position %d must be two numbers (length width), got '%s'.")
                    % (n, part.strip()),
                ) from None
            if not all(math.isfinite(v) and 0.0 <= v <= 1.0 for v in (a, b)):
                raise SettingError(
                    "positions",
                    self.tr("Position %d: fractions must lie within 0..1, got %s %s.")
                    % (n, f"{a:g}", f"{b:g}"),
                )
            out.append((a, b))
        return out

    def _count_table(self) -> list[Any]:
        from core.sampling_config import CountStep

        steps: list[Any] = []
        for n, part in enumerate((p for p in self.count_table.text().split(";") if p.strip()), 1):
            try:
                up_to_text, count_text = part.split(":")
                up_to, count = float(up_to_text), int(count_text)
            except ValueError:
                raise SettingError(
                    "count_by_length",
                    self.tr("Row %d must read 'up to metres: count', got '%s'.")
                    % (n, part.strip()),
                ) from None
            if not (math.isfinite(up_to) and up_to > 0 and 1 <= count <= MAX_POINTS):
                raise SettingError(
                    "count_by_length",
                    self.tr("Row %d: the length must be above 0 and the count 1 to 32.") % n,
                )
            if steps and up_to <= steps[-1].up_to:
                raise SettingError(
                    "count_by_length",
                    self.tr("Row %d: the lengths must go up (%s m follows %s m).")
                    % (n, f"{up_to:g}", f"{steps[-1].up_to:g}"),
                )
            steps.append(CountStep(up_to=up_to, count=count))
        return steps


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

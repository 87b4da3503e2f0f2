"""The operator's side panel: the step strip, the scanner, the one action to take next, the
result to review (PASS or REFUSED with the reason) and the arm's progress point by point."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt
from PySide6.QtWidgets import (
    QFormLayout,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QProgressBar,
    QPushButton,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from core.errors import InputError
from records.truck_id import TRUCK_ID_MAX, disallowed_characters, normalize_truck_id
from truckloc_gui.controllers.flow import Step
from truckloc_gui.errors_ui import TypedValueError
from truckloc_gui.i18n import refusal_text
from truckloc_gui.widgets.result_figures import (
    measured_outline,
    panel_table,
    quality_text,
    quality_tooltip,
    set_row,
)

STEP_ORDER = (
    (Step.READY, Step.SCANNING),
    (Step.SCANNED, Step.LOCATING),
    (Step.PASSED, Step.REFUSED),
    (Step.SENDING,),
    (Step.DONE,),
)

TRUCK_ID_TITLE = QT_TRANSLATE_NOOP("Errors", "Truck id not accepted")
PRIMARY_STYLE = "QPushButton:enabled { background: #1f6feb; color: white; font-weight: bold; }"
PREVIEW_STYLE = "background:#6a1b9a; color:white; font-weight:bold; padding:4px;"
REFUSED_FIGURE_STYLE = "color:#ff8a80;"
PLAN_CUT = -1  # show_plan state: the link was lost mid-plan, the rest is not sampled
ABORT_STYLE = "QPushButton:enabled { background: #b3261e; color: white; font-weight: bold; }"


class OperatorPanel(QWidget):
    """Buttons are owned here; the main window connects them and calls ``show_step``."""

    STATUS_COLUMN = 3  # of points_table

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        root = QVBoxLayout(self)
        root.setContentsMargins(6, 6, 6, 6)

        self.steps: list[QLabel] = []
        strip = QGridLayout()
        names = (
            self.tr("1 Scan"),
            self.tr("2 Locate"),
            self.tr("3 Review"),
            self.tr("4 Sample"),
            self.tr("5 Done"),
        )
        for i, name in enumerate(names):
            lab = QLabel(name)
            lab.setAlignment(Qt.AlignmentFlag.AlignCenter)
            lab.setObjectName("step")
            strip.addWidget(lab, 0, i)
            self.steps.append(lab)
        root.addLayout(strip)

        scan_box = QGroupBox(self.tr("Scanner"))
        sf = QFormLayout(scan_box)  # three rows: the sampling table below needs the height
        self.scanner_state = QLabel("-")
        self.connect_button = QPushButton(self.tr("Connect"))
        state_row = QHBoxLayout()
        state_row.addWidget(self.scanner_state, 1)
        state_row.addWidget(self.connect_button)
        sf.addRow(self.tr("State:"), state_row)
        self.scan_progress = QProgressBar()
        self.scan_progress.setRange(0, 1000)
        self.scan_progress.setFormat("%p%")
        sf.addRow(self.tr("Progress:"), self.scan_progress)
        self.motor_angle = QLabel("-")
        self.points_label = QLabel("-")
        figures = QHBoxLayout()
        figures.addWidget(self.motor_angle, 1)
        figures.addWidget(QLabel(self.tr("Points:")))
        figures.addWidget(self.points_label, 1)
        sf.addRow(self.tr("Motor angle:"), figures)
        root.addWidget(scan_box)

        act = QGroupBox(self.tr("Next action"))
        grid = QGridLayout(act)
        truck = QFormLayout()
        self.truck_id_edit = QLineEdit()
        self.truck_id_edit.setObjectName("truck_id")
        self.truck_id_edit.setPlaceholderText(self.tr("registration or ticket number"))
        self.truck_id_edit.setMaxLength(4 * TRUCK_ID_MAX)  # longer is said, not cut silently
        self.truck_id_edit.setClearButtonEnabled(True)
        self.truck_id_message = QLabel("")
        self.truck_id_message.setWordWrap(True)
        self.truck_id_message.setStyleSheet("color:#ff6b6b;")
        self.truck_id_message.hide()
        truck.addRow(self.tr("Truck id:"), self.truck_id_edit)
        truck.addRow(self.truck_id_message)
        grid.addLayout(truck, 0, 0, 1, 3)
        self.truck_id_edit.textChanged.connect(self._show_truck_id_problem)
        self.truck_id_edit.returnPressed.connect(self._truck_id_entered)
        self._primary: str | None = None
        self.scan_button = QPushButton(self.tr("Scan"))
        self.locate_button = QPushButton(self.tr("Locate"))
        self.send_button = QPushButton(self.tr("Send to arm"))
        self.next_button = QPushButton(self.tr("Next truck"))
        self.abort_button = QPushButton(self.tr("Abort"))
        self.abort_button.setStyleSheet(ABORT_STYLE)
        for i, b in enumerate((self.scan_button, self.locate_button, self.send_button)):
            b.setMinimumHeight(40)
            grid.addWidget(b, 1, i)
        self.next_button.setMinimumHeight(40)
        self.abort_button.setMinimumHeight(40)
        grid.addWidget(self.next_button, 2, 0, 1, 2)
        grid.addWidget(self.abort_button, 2, 2)
        self.status_line = QLabel(self.tr("Waiting for a truck."))
        self.status_line.setWordWrap(True)
        grid.addWidget(self.status_line, 3, 0, 1, 3)
        root.addWidget(act)

        res = QGroupBox(self.tr("Result"))
        rf = QVBoxLayout(res)
        self.verdict = QLabel("")
        self.verdict.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.verdict.setWordWrap(True)
        self.verdict.setMinimumHeight(48)
        rf.addWidget(self.verdict)
        form = QFormLayout()
        self.length_label = QLabel("-")
        self.width_label = QLabel("-")
        self.quality_label = QLabel("-")
        self.quality_label.setWordWrap(True)
        form.addRow(self.tr("Length:"), self.length_label)
        form.addRow(self.tr("Width:"), self.width_label)
        form.addRow(self.tr("Quality:"), self.quality_label)
        rf.addLayout(form)
        self.corners_table = panel_table([self.tr("Corner"), "x (m)", "y (m)", "z (m)"], 4)
        self.corners_button = QToolButton()  # folded: the corners are drawn in the view
        self.corners_button.setText(self.tr("Corner coordinates"))
        self.corners_button.setCheckable(True)
        self.corners_button.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.corners_button.setArrowType(Qt.ArrowType.RightArrow)
        self.corners_button.setAutoRaise(True)
        self.corners_button.toggled.connect(self._fold_corners)
        self.corners_table.setVisible(False)
        rf.addWidget(self.corners_button)
        rf.addWidget(self.corners_table)
        root.addWidget(res)

        arm = QGroupBox(self.tr("Sampling"))
        af = QVBoxLayout(arm)
        self.arm_state = QLabel("-")
        af.addWidget(self.arm_state)
        self.arm_progress = QProgressBar()
        self.arm_progress.setFormat(self.tr("%v of %m points"))
        af.addWidget(self.arm_progress)
        self.points_table = panel_table(
            ["#", "x (m)", "y (m)", self.tr("Status"), self.tr("Surface (m)"),
             self.tr("Limit (m)")], 0,
        )  # fmt: skip
        self.points_table.horizontalHeader().setSectionResizeMode(
            QHeaderView.ResizeMode.ResizeToContents
        )
        self.points_table.horizontalHeader().setStretchLastSection(True)
        self.points_table.verticalHeader().setDefaultSectionSize(22)  # nine rows fit unscrolled
        self.points_table.setTextElideMode(Qt.TextElideMode.ElideNone)
        for col, tip in (
            (1, self.tr("Where the probe goes in (metres, the arm's frame when it is calibrated)")),
            (2, self.tr("Where the probe goes in (metres, the arm's frame when it is calibrated)")),
            (4, self.tr("Height of the grain surface under the point (m)")),
            (5, self.tr("Depth limit: the lowest height the probe may reach (m)")),
        ):
            self.points_table.horizontalHeaderItem(col).setToolTip(tip)
        self._plan: tuple[Any, ...] = (None, 0, 0, None)
        self._preview: tuple[Any, ...] | None = None
        self.preview_banner = QLabel("")
        self.preview_banner.setObjectName("preview_banner")
        self.preview_banner.setWordWrap(True)
        self.preview_banner.setStyleSheet(PREVIEW_STYLE)
        self.preview_banner.hide()
        af.addWidget(self.preview_banner)
        af.addWidget(self.points_table)
        root.addWidget(arm, 1)
        self.show_verdict(None)

    def _fold_corners(self, shown: bool) -> None:
        self.corners_table.setVisible(shown)
        self.corners_button.setArrowType(
            Qt.ArrowType.DownArrow if shown else Qt.ArrowType.RightArrow
        )

    # ---- the truck id ----
    def truck_id_problem(self, text: str | None = None) -> str | None:
        """What is wrong with the typed truck id (or ``text``), in the window's language; None
        when fine."""
        text = self.truck_id_edit.text() if text is None else text
        try:
            normalize_truck_id(text)
        except InputError:
            value = " ".join(text.split())
            if len(value) > TRUCK_ID_MAX:
                return self.tr("The truck id is %d characters long; at most %d are allowed.") % (
                    len(value),
                    TRUCK_ID_MAX,
                )
            return self.tr(
                "The truck id may not hold %s: only letters, digits, spaces and - _ . / · "
                "(correct it or clear it)."
            ) % repr(disallowed_characters(value))
        return None

    def truck_id(self) -> str | None:
        """The typed truck id as the history keeps it (None when empty); a TypedValueError
        that says what to type when it is bad."""
        text = self.truck_id_edit.text()
        if self.truck_id_problem(text) is not None:
            raise TypedValueError(
                lambda: self.truck_id_problem(text) or "",
                self.truck_id_advice,
                TRUCK_ID_TITLE,
            )
        return normalize_truck_id(text)

    def truck_id_advice(self) -> str:
        return (
            self.tr(
                "Type the truck's registration or the ticket number again: letters, digits, spaces "
                "and - _ . / · only, at most %d characters; or clear the field to go on without it."
            )
            % TRUCK_ID_MAX
        )

    def clear_truck_id(self) -> None:
        """Ready for the next truck: empty, and focused so a barcode reader types into it."""
        self.truck_id_edit.clear()
        self.truck_id_edit.setFocus()

    def _show_truck_id_problem(self) -> None:
        problem = self.truck_id_problem()
        self.truck_id_message.setText(problem or "")
        self.truck_id_message.setVisible(problem is not None)

    def _truck_id_entered(self) -> None:
        """Enter (typed, or sent by a barcode reader after the code) moves on to the next
        action's button; a bad id keeps the focus here with its message."""
        self._show_truck_id_problem()
        if self.truck_id_problem() is not None:
            return
        buttons = {"scan": self.scan_button, "locate": self.locate_button}
        button = buttons.get(self._primary or "")
        if button is not None and button.isEnabled():
            button.setFocus()

    # ---- updates ----
    def show_step(self, step: Step, allowed: set[str], primary: str | None) -> None:
        self._primary = primary
        buttons = {
            "scan": self.scan_button,
            "locate": self.locate_button,
            "send": self.send_button,
            "next": self.next_button,
            "abort": self.abort_button,
        }
        for action, button in buttons.items():
            button.setEnabled(action in allowed)
            if action != "abort":
                button.setStyleSheet(PRIMARY_STYLE if action == primary else "")
        self.connect_button.setStyleSheet(PRIMARY_STYLE if primary == "connect" else "")
        current = next(i for i, group in enumerate(STEP_ORDER) if step in group or i == 4)
        if step == Step.STOPPED:
            current = -1
        for i, lab in enumerate(self.steps):
            on = i == current
            done = current > i or step == Step.DONE
            lab.setStyleSheet(
                "padding:4px; border-radius:3px;"
                + (
                    "background:#1f6feb; color:white; font-weight:bold;"
                    if on
                    else "background:#2e7d32; color:white;"
                    if done
                    else "background:#3a3f47; color:#b0b0b0;"
                )
            )

    def show_scan_progress(self, progress: float, motor_angle: float, points: int) -> None:
        # setValue repaints at once (a full window composition with the GL view): defer it
        self.scan_progress.setUpdatesEnabled(False)
        self.scan_progress.setValue(round(1000 * min(max(progress, 0.0), 1.0)))
        self.scan_progress.setUpdatesEnabled(True)
        self.scan_progress.update()
        deg = math.degrees(motor_angle)
        self.motor_angle.setText(f"{deg if 0.0 <= deg <= 360.0 else deg % 360.0:6.1f}°")
        self.points_label.setText(f"{points:,}")

    def show_verdict(self, result: Any) -> None:
        """PASS in green, REFUSED in red with the reason, nothing before a locate."""
        if result is None:
            self.verdict.setText(self.tr("No result yet"))
            self.verdict.setStyleSheet("background:#3a3f47; color:#d0d0d0; padding:6px;")
            for lab in (self.length_label, self.width_label, self.quality_label):
                lab.setText("-")
                lab.setStyleSheet("")
            self.corners_table.clearContents()
            return
        if result.ok:
            self.verdict.setText(self.tr("PASS — ready to sample"))
            self.verdict.setStyleSheet(
                "background:#2e7d32; color:white; font-size:16pt; font-weight:bold; padding:6px;"
            )
        else:
            self.verdict.setText(self.tr("REFUSED: %s") % refusal_text(result))
            self.verdict.setStyleSheet(
                "background:#b3261e; color:white; font-size:12pt; font-weight:bold; padding:6px;"
            )
        self.quality_label.setText(quality_text(result.quality))
        self.quality_label.setToolTip(quality_tooltip(result.quality))
        self.fit_wrapped()
        self.corners_table.clearContents()
        corners, length, width = measured_outline(result)
        for lab, value in ((self.length_label, length), (self.width_label, width)):
            if value is None:
                lab.setText("-")
            elif result.ok:
                lab.setText(f"{value:.2f} m")
            else:  # what the refused outline measures: drawn, but not a result
                lab.setText(self.tr("%s m (refused)") % f"{value:.2f}")
            lab.setStyleSheet("" if result.ok else REFUSED_FIGURE_STYLE)
        if corners is not None:
            for i, c in enumerate(corners):
                set_row(self.corners_table, i, [f"c{i + 1}", *(f"{v:.3f}" for v in c)])

    def show_plan_cut(self, done: int, count: int) -> None:
        """The passed banner no longer holds: this truck is not fully sampled."""
        self.verdict.setText(
            self.tr("NOT FULLY SAMPLED: the arm link was lost after %d of %d points")
            % (done, count)
        )
        self.verdict.setStyleSheet(
            "background:#e65100; color:white; font-size:12pt; font-weight:bold; padding:6px;"
        )
        self.fit_wrapped()

    def fit_wrapped(self) -> None:
        """Room for every line of the wrapped verdict and quality: a layout sizes a wrapping
        label for one width, so a long refusal squeezed the corners table under it."""
        for lab, least in ((self.verdict, 48), (self.quality_label, 0)):
            lab.ensurePolished()
            width = lab.width() if lab.isVisible() else lab.sizeHint().width()
            lab.setMinimumHeight(max(least, lab.heightForWidth(max(width, 1))))

    def resizeEvent(self, event: Any) -> None:
        super().resizeEvent(event)
        self.fit_wrapped()

    def show_plan(
        self,
        points: np.ndarray | None,
        done: int,
        current_state: int = 0,
        heights: np.ndarray | None = None,
    ) -> None:
        """Each sampling point with its status (done, being sampled, waiting) and, when the
        plan has them, the grain surface and the depth limit under it (K, 2), site frame."""
        self._plan = (points, done, current_state, heights)
        if self._preview is not None:
            return  # shown again when the preview ends
        pts = np.empty((0, 3)) if points is None else np.asarray(points)
        self.points_table.setRowCount(len(pts))
        self.arm_progress.setRange(0, max(len(pts), 1))
        self.arm_progress.setFormat(self.tr("%v of %m points") if len(pts) else "")
        self.arm_progress.setValue(min(done, len(pts)))
        if current_state == PLAN_CUT and len(pts):
            self.arm_progress.setFormat(self.tr("plan cut after %v of %m points"))
        for i, p in enumerate(pts):
            if i < done:
                status = self.tr("sampled")
            elif current_state == PLAN_CUT:
                status = self.tr("not sampled (link lost)")
            elif i == done and current_state in (1, 2):
                status = self.tr("moving") if current_state == 1 else self.tr("sampling")
            else:
                status = self.tr("waiting")
            depth = ["", ""] if heights is None else [f"{v:.3f}" for v in heights[i]]
            set_row(
                self.points_table, i, [str(i + 1), *(f"{v:.3f}" for v in p[:2]), status, *depth]
            )
            self.points_table.item(i, 0).setToolTip(
                self.tr("point %d: x %.3f, y %.3f, z %.3f m (the ground plane under it)")
                % (i + 1, *p[:3])
            )

    def retranslate_plan(self) -> None:
        """The plan's status words and progress again, in the language just installed."""
        if self._preview is not None:
            self.show_preview(*self._preview)
        else:
            self.show_plan(*self._plan)

    @property
    def previewing(self) -> bool:
        return self._preview is not None

    def show_preview(
        self, points: np.ndarray | None, heights: np.ndarray | None, reason: str | None
    ) -> None:
        """A technician's preview in the table, under a banner saying it is one: never the
        plan the arm gets (that one comes back with ``end_preview``)."""
        self._preview = (points, heights, reason)
        if reason is not None:
            self.preview_banner.setText(self.tr("PREVIEW, not sent to the arm: %s") % reason)
        else:
            self.preview_banner.setText(
                self.tr("PREVIEW of the settings being edited: not sent to the arm")
            )
        self.preview_banner.show()
        pts = np.empty((0, 3)) if points is None else np.asarray(points)
        self.points_table.setRowCount(len(pts))
        self.arm_progress.setRange(0, max(len(pts), 1))
        self.arm_progress.setFormat("")
        self.arm_progress.setValue(0)
        for i, p in enumerate(pts):
            depth = ["", ""] if heights is None else [f"{v:.3f}" for v in heights[i]]
            set_row(
                self.points_table,
                i,
                [f"P{i + 1}", *(f"{v:.3f}" for v in p[:2]), self.tr("preview"), *depth],
            )

    def end_preview(self) -> None:
        """The plan of the located truck back in the table."""
        if self._preview is None:
            return
        self._preview = None
        self.preview_banner.hide()
        self.show_plan(*self._plan)

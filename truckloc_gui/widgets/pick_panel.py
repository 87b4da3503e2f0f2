"""A picking session's controls: start, the numbered picks, undo last, cancel (restores what was
there), apply (commits). Corners can be dragged in the view while the session is open."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PySide6.QtCore import Signal, Slot
from PySide6.QtGui import QFontDatabase
from PySide6.QtWidgets import (
    QHBoxLayout,
    QLabel,
    QListWidget,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from truckloc_gui.controllers.picking import PickSession
from truckloc_gui.view3d import CloudView

PICK_COLOR = "#ff00ff"


class PickPanel(QWidget):
    """Binds one PickSession to the view. ``applied`` carries the committed (K, 3) picks."""

    applied = Signal(object)
    closed = Signal()

    def __init__(
        self,
        purpose: str,
        *,
        view: CloudView,
        min_picks: int,
        max_picks: int | None,
        original: Callable[[], np.ndarray | None],
        closed_shape: bool = True,
        hint: str = "",
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.purpose = purpose
        self.view = view
        self.min_picks = min_picks
        self.max_picks = max_picks
        self._original = original
        self._closed_shape = closed_shape
        self.session: PickSession | None = None

        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.hint = QLabel(hint)
        self.hint.setWordWrap(True)
        lay.addWidget(self.hint)
        self.start_button = QPushButton(self.tr("Start picking"))
        lay.addWidget(self.start_button)
        self.list = QListWidget()
        self.list.setMaximumHeight(110)
        self.list.setFont(QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont))
        lay.addWidget(self.list)
        row = QHBoxLayout()
        self.undo_button = QPushButton(self.tr("Undo last"))
        self.cancel_button = QPushButton(self.tr("Cancel"))
        self.apply_button = QPushButton(self.tr("Apply"))
        for b in (self.undo_button, self.cancel_button, self.apply_button):
            row.addWidget(b)
        lay.addLayout(row)
        self.start_button.clicked.connect(self.start)
        self.undo_button.clicked.connect(self.undo)
        self.cancel_button.clicked.connect(self.cancel)
        self.apply_button.clicked.connect(self.apply)
        view.picked.connect(self._on_picked)
        view.dragged.connect(self._on_dragged)
        self._refresh()

    @property
    def active(self) -> bool:
        return self.session is not None and self.view.pick_mode == self.purpose

    @Slot()
    def start(self) -> None:
        self.session = PickSession(
            self.purpose,
            original=self._original(),
            min_picks=self.min_picks,
            max_picks=self.max_picks,
        )
        self.view.pick_mode = self.purpose
        self._refresh()

    @Slot(object)
    def _on_picked(self, point: object) -> None:
        if self.active and self.session is not None and self.session.add(np.asarray(point)):
            self._refresh()

    @Slot(int, object)
    def _on_dragged(self, index: int, point: object) -> None:
        if self.active and self.session is not None and 0 <= index < len(self.session):
            self.session.move(index, np.asarray(point))
            self._refresh()

    @Slot()
    def undo(self) -> None:
        if self.active and self.session is not None:
            self.session.undo()
            self._refresh()

    @Slot()
    def cancel(self) -> None:
        if self.session is not None:
            self.session.cancel()
        self._close()

    @Slot()
    def apply(self) -> None:
        if self.session is None or not self.session.can_apply:
            return
        picks = self.session.apply()
        self._close()
        self.applied.emit(picks)

    def _close(self) -> None:
        self.session = None
        if self.view.pick_mode == self.purpose:
            self.view.pick_mode = None
            self.view.handles = np.empty((0, 3))
        self.view.remove("picks")
        self.view.remove("picks_shape")
        self._refresh()
        self.closed.emit()

    def _refresh(self) -> None:
        s = self.session
        open_ = s is not None
        self.start_button.setEnabled(not open_)
        self.undo_button.setEnabled(open_ and len(s) > 0)  # type: ignore[arg-type]
        self.cancel_button.setEnabled(open_)
        self.apply_button.setEnabled(open_ and s.can_apply)  # type: ignore[union-attr]
        self.list.clear()
        if s is None:
            return
        picks = s.picks
        for i, p in enumerate(picks):
            self.list.addItem(f"{i + 1}:  {p[0]:8.3f}  {p[1]:8.3f}  {p[2]:8.3f}")
        need = self.min_picks - len(picks)
        if need > 0:
            self.list.addItem(self.tr("click %n more point(s) in the view", "", need))
        self.view.handles = picks
        self.view.set_markers(
            "picks", picks, color=PICK_COLOR, labels=[str(i + 1) for i in range(len(picks))]
        )
        if len(picks) >= 2:
            self.view.set_polyline(
                "picks_shape", picks, closed=self._closed_shape and len(picks) > 2, color=PICK_COLOR
            )
        else:
            self.view.remove("picks_shape")

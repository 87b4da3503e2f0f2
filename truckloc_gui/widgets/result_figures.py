"""The result panel's small parts: the measured outline of a result (refused ones too), the
compact tables, and the quality line an operator can judge (kept apart from the panel)."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import QAbstractItemView, QHeaderView, QTableWidget, QTableWidgetItem


def measured_outline(result: Any) -> tuple[np.ndarray | None, float | None, float | None]:
    """The corners (4, 3) scanner frame, length and width (m) of the outline the result draws:
    a passed result's, or the one a refused result found before a check refused it."""
    if result.corners is not None:
        return np.asarray(result.corners), result.length, result.width
    c = (getattr(result, "overlay", None) or {}).get("corners")
    if c is None or len(c) != 4:
        return None, None, None
    c = np.asarray(c, dtype=np.float64)[:, :2]
    ground = np.column_stack([c, np.zeros(4)])
    corners = np.asarray(result.levelling.to_scanner(ground))
    return corners, float(np.linalg.norm(c[2] - c[0])), float(np.linalg.norm(c[1] - c[0]))


def panel_table(headers: list[str], rows: int) -> QTableWidget:
    t = QTableWidget(rows, len(headers))
    t.setHorizontalHeaderLabels(headers)
    t.verticalHeader().setVisible(False)
    t.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    t.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
    if rows:
        t.setFixedHeight(t.horizontalHeader().sizeHint().height() + 26 * rows + 4)
        t.verticalHeader().setDefaultSectionSize(26)
    else:
        t.setMinimumHeight(150)
    return t


def set_row(table: QTableWidget, row: int, values: list[str]) -> None:
    for col, v in enumerate(values):
        item = QTableWidgetItem(v)
        item.setTextAlignment(Qt.AlignmentFlag.AlignCenter)
        table.setItem(row, col, item)


def quality_text(quality: dict[str, Any]) -> str:
    """The few figures an operator can judge, from the method's quality report."""
    parts = []
    if "roi_points" in quality:
        parts.append(
            QCoreApplication.translate("OperatorPanel", "ROI points %s")
            % f"{quality['roi_points']:,}"
        )
    for key, name in (
        ("side", QCoreApplication.translate("OperatorPanel", "side")),
        ("rear", QCoreApplication.translate("OperatorPanel", "rear")),
    ):
        q = quality.get(key)
        if isinstance(q, dict) and "line_rms" in q:
            frac = q.get("inlier_fraction")
            parts.append(
                QCoreApplication.translate("OperatorPanel", "%s line RMS %.0f mm")
                % (name, 1000.0 * q["line_rms"])
                + ("" if frac is None else f" ({100.0 * frac:.0f} %)")
            )
    if "corner_angle_deg" in quality:
        parts.append(
            QCoreApplication.translate("OperatorPanel", "corner angle %.1f°")
            % quality["corner_angle_deg"]
        )
    ground = quality.get("ground")
    if isinstance(ground, dict) and "tilt_deg" in ground:
        parts.append(
            QCoreApplication.translate("OperatorPanel", "ground tilt %.2f°") % ground["tilt_deg"]
        )
    return " · ".join(parts) or "-"


def quality_tooltip(quality: dict[str, Any]) -> str:
    return json.dumps(quality, indent=1, default=str)[:4000]

"""Helpers shared by the GUI tests: small constructed clouds and clicks at 3-D points."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPoint, Qt


def ground_and_box(spacing: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """A flat ground grid at z = -3 m (scanner frame) with a 10 x 2.5 x 2 m box on it."""
    gx, gy = np.meshgrid(np.arange(-4.0, 12.0, spacing), np.arange(-6.0, 10.0, spacing))
    ground = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, -3.0)])
    bx, bz = np.meshgrid(np.arange(2.0, 4.5, spacing), np.arange(-3.0, -1.0, spacing))
    box = np.column_stack([bx.ravel(), np.full(bx.size, -2.0), bz.ravel()])
    return np.vstack([ground, box]).astype(np.float32), ground.astype(np.float32)


def click_world(qtbot, view, point: np.ndarray) -> QPoint:  # type: ignore[no-untyped-def]
    """Click the rendered view where the 3-D ``point`` is drawn (VTK's own projection)."""
    view.render_now()
    ren = view.plotter.renderer
    ren.SetWorldPoint(float(point[0]), float(point[1]), float(point[2]), 1.0)
    ren.WorldToDisplay()
    x, y, _ = ren.GetDisplayPoint()
    height = view.plotter.GetRenderWindow().GetSize()[1]
    dpr = view.plotter.devicePixelRatioF()
    pos = QPoint(round(x / dpr), round((height - y) / dpr))
    qtbot.mouseClick(view.plotter, Qt.MouseButton.LeftButton, pos=pos)
    return pos

"""Picking in the 3-D view: world points to widget pixels, the drawn point under a click (hidden
points excluded by the depth buffer) and pick handles dragged (a mixin of ``CloudView``)."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QEvent, QObject, QPointF
from PySide6.QtGui import QMouseEvent

PICK_RADIUS_PX = 10.0
CLICK_SLOP_PX = 4.0
DEPTH_TOLERANCE = 2e-3  # window depth units: a point behind the drawn surface is hidden


class ViewPicking:
    """Projection and picking; mixed into CloudView (``plotter``, ``handles``, ``pick_mode``)."""

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points (N, 3) -> Qt widget coordinates (N, 2) in logical pixels, and depth (N,)
        in normalised device units (smaller is nearer the camera)."""
        ren = self.plotter.renderer
        w, h = ren.GetSize()
        cam = ren.GetActiveCamera()
        m = cam.GetCompositeProjectionTransformMatrix(w / max(h, 1), -1, 1)
        mat = np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        ph = p @ mat[:3, :3].T + mat[:3, 3]
        wh = p @ mat[3, :3] + mat[3, 3]
        ndc = ph / wh[:, None]
        dpr = self.plotter.devicePixelRatioF()
        x0, y0 = ren.GetOrigin()
        xd = (ndc[:, 0] + 1.0) * 0.5 * w + x0
        yd = (ndc[:, 1] + 1.0) * 0.5 * h + y0
        full_h = self.plotter.GetRenderWindow().GetSize()[1]
        xy = np.column_stack([xd / dpr, (full_h - yd) / dpr])
        depth = np.where(wh > 0, ndc[:, 2], np.inf)
        return xy, depth

    def point_at(self, x: float, y: float) -> np.ndarray | None:
        """The drawn point nearest the camera within PICK_RADIUS_PX of widget position (x, y)."""
        pts = self.displayed_points()
        if len(pts) == 0:
            return None
        xy, depth = self.project(pts)
        d2 = (xy[:, 0] - x) ** 2 + (xy[:, 1] - y) ** 2
        near = np.flatnonzero((d2 <= PICK_RADIUS_PX**2) & (np.abs(depth) <= 1.0))
        if len(near) == 0:
            return None
        visible = self._visible(xy[near], depth[near])
        pool = near[visible] if np.any(visible) else near
        best = pool[np.argmin(d2[pool])]
        return pts[best].astype(np.float64)

    def _visible(self, xy: np.ndarray, depth: np.ndarray) -> np.ndarray:
        """Which of these projected points the depth buffer shows (not hidden behind a nearer
        surface), so a click picks what the user sees."""
        z = self._depth_image()
        h, w = z.shape
        dpr = self.plotter.devicePixelRatioF()
        px = np.clip((xy[:, 0] * dpr).astype(int), 1, w - 2)
        py = np.clip((h - xy[:, 1] * dpr).astype(int), 1, h - 2)
        # a point's own pixel may hold a neighbour drawn nearer: take the farthest of its 3x3
        zb = np.max([z[py + dy, px + dx] for dy in (-1, 0, 1) for dx in (-1, 0, 1)], axis=0)
        return (depth + 1.0) * 0.5 <= zb + DEPTH_TOLERANCE

    def _depth_image(self) -> np.ndarray:
        """The depth buffer of the 3-D scene alone (labels, ruler and colour bar hidden, since
        2-D overlays write depth 0), cached while the camera and the cloud stay the same."""
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkCommonCore import vtkFloatArray

        rw = self.plotter.GetRenderWindow()
        ren = self.plotter.renderer
        w, h = rw.GetSize()
        key = (ren.GetActiveCamera().GetMTime(), self._scene_version, w, h)
        if self._depth_cache is not None and self._depth_cache[0] == key:
            return self._depth_cache[1]
        from vtkmodules.vtkRenderingCore import vtkActor2D

        props = ren.GetViewProps()
        shown = []
        for i in range(props.GetNumberOfItems()):
            a = props.GetItemAsObject(i)
            if isinstance(a, vtkActor2D) and a.GetVisibility():
                a.VisibilityOff()
                shown.append(a)
        self.plotter.render()
        self.plotter.makeCurrent()
        buf = vtkFloatArray()
        rw.GetZbufferData(0, 0, w - 1, h - 1, buf)
        z = vtk_to_numpy(buf).reshape(h, w).copy()
        for a in shown:
            a.VisibilityOn()
        self.request_render()
        self._depth_cache = (key, z)
        return z

    def _handle_at(self, x: float, y: float) -> int | None:
        if len(self.handles) == 0:
            return None
        xy, _ = self.project(self.handles)
        d2 = (xy[:, 0] - x) ** 2 + (xy[:, 1] - y) ** 2
        i = int(np.argmin(d2))
        return i if d2[i] <= PICK_RADIUS_PX**2 else None

    def eventFilter(self, obj: QObject, event: QEvent) -> bool:
        """Clicks pick, a press on a handle drags it; everything else goes to the camera."""
        if self.pick_mode is None or not isinstance(event, QMouseEvent):
            return False
        et = event.type()
        pos = event.position()
        if et == QEvent.Type.MouseButtonPress and event.button().name == "LeftButton":
            self._press = QPointF(pos)
            self._drag_index = self._handle_at(pos.x(), pos.y())
            return self._drag_index is not None
        if et == QEvent.Type.MouseMove and self._drag_index is not None:
            p = self.point_at(pos.x(), pos.y())
            if p is not None:
                self.dragged.emit(self._drag_index, p)
            return True
        if et == QEvent.Type.MouseButtonRelease and event.button().name == "LeftButton":
            press, self._press = self._press, None
            if self._drag_index is not None:
                i, self._drag_index = self._drag_index, None
                p = self.point_at(pos.x(), pos.y())
                if p is not None:
                    self.dragged.emit(i, p)
                self.drag_finished.emit(i)
                return True
            if press is not None and (pos - press).manhattanLength() <= CLICK_SLOP_PX:
                p = self.point_at(pos.x(), pos.y())
                if p is not None:
                    self.picked.emit(p)
        return False

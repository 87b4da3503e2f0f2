"""The 3-D view: the cloud coloured by height or intensity, the overlays drawn over it, and
picking by mouse, all on the GUI thread (VTK must never be touched from a worker)."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np
import pyvista as pv
from PySide6.QtCore import QCoreApplication, QPointF, QTimer, Signal, Slot
from PySide6.QtWidgets import QVBoxLayout, QWidget
from pyvistaqt import QtInteractor

from truckloc_gui.display import LiveCloud, stride_decimate
from truckloc_gui.live_actor import LiveChunkActor
from truckloc_gui.view_picking import ViewPicking
from truckloc_gui.view_style import (
    bar_args,
    camera_state,
    fit_ruler,
    place_every_label,
    restore_camera,
    robust_clim,
    use_cjk_font,
)

DISPLAY_BUDGET = 400_000  # points drawn for a finished scan (llvmpipe: ~0.2 s per million)
LIVE_BUDGET = 40_000  # points drawn while a scan streams in, so a frame stays short
LIVE_RENDER_INTERVAL_MS = 500  # fastest live refresh
LIVE_RENDER_MAX_MS = 1500  # slowest, on a loaded machine
LIVE_FRAME_SHARE = 0.08  # share of the event loop's time live frames may take
RENDER_INTERVAL_MS = 100

OVERLAY_STYLE: dict[str, tuple[str, float]] = {
    "roi": ("#ffd23f", 2.0),
    "ground": ("#3fa7ff", 2.0),
    "outline": ("#00e5ff", 3.0),
    "safe_zone": ("#42f56f", 2.0),
    "side_line": ("#ff5ad1", 2.0),
    "rear_line": ("#ff9f1c", 2.0),
    "picks": ("#ffffff", 2.0),
    "obstacles": ("#ff3b30", 3.0),
    "keep_out": ("#ff9500", 1.5),
    "preview_zone": ("#e040fb", 2.5),  # the technician's preview (overlays.PREVIEW_COLOR)
    "preview_obstacles": ("#ff3b30", 3.0),
    "preview_keep_out": ("#e040fb", 1.5),
}


class CloudView(ViewPicking, QWidget):
    """The cloud and its overlays. Emits ``picked`` for a click on a point in picking mode and
    ``dragged`` while a pick handle is dragged (index into ``handles``)."""

    picked = Signal(object)  # (3,) float64, scanner frame
    dragged = Signal(int, object)  # handle index, (3,) new position
    drag_finished = Signal(int)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.plotter = QtInteractor(self, multi_samples=0, auto_update=False)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.plotter)
        self.plotter.set_background("#1b1f24", top="#39424e")
        self.plotter.add_axes(line_width=2, labels_off=False)
        self.color_mode = "height"
        self.home: np.ndarray | None = None
        self._plane: tuple[np.ndarray, np.float32] | None = None
        self._scene_version = 0
        self.before_frame: list[Callable[[], None]] = []  # panel updates ride on the same repaint
        self._ruler: tuple[Any, np.ndarray, np.ndarray] | None = None  # actor and its ends
        self.plotter.renderer.AddObserver("StartEvent", self._fit_ruler)  # every frame, drags too
        self._depth_cache: tuple[tuple[int, ...], np.ndarray] | None = None
        self._cloud_xyz: np.ndarray | None = None
        self._cloud_fields: dict[str, np.ndarray] = {}
        self._clim: tuple[float, float] | None = None
        self._live: LiveCloud | None = None
        self._live_actors: list[LiveChunkActor] = []
        self._overlays: set[str] = set()
        self.pick_mode: str | None = None
        self.handles = np.empty((0, 3))
        self._press: QPointF | None = None
        self._drag_index: int | None = None
        self._dirty = False
        self._render_timer = QTimer(self)
        self._render_timer.setInterval(RENDER_INTERVAL_MS)
        self._render_timer.timeout.connect(self._render_if_dirty)
        self._render_timer.start()
        self.plotter.installEventFilter(self)

    # ---- cloud ----
    def set_cloud(self, xyz: np.ndarray, fields: dict[str, np.ndarray] | None = None) -> int:
        """Show a whole scan, stride-decimated to the display budget; returns points shown."""
        self.clear_live()
        idx = stride_decimate(len(xyz), DISPLAY_BUDGET)
        self._cloud_xyz = np.ascontiguousarray(xyz[idx], dtype=np.float32)
        self._cloud_fields = {
            k: np.ascontiguousarray(v[idx], dtype=np.float32)
            for k, v in (fields or {}).items()
            if k == "intensity"
        }
        self._clim = None
        self._draw_cloud()
        self.reset_camera()
        return len(self._cloud_xyz)

    def clear_cloud(self) -> None:
        self._scene_version += 1
        self._cloud_xyz = None
        self._cloud_fields = {}
        self.plotter.remove_actor("cloud", render=False)
        self.plotter.remove_scalar_bar() if self.plotter.scalar_bars else None
        self.clear_live()
        self.request_render()

    def set_color_mode(self, mode: str) -> None:
        """``"height"`` or ``"intensity"``."""
        self.color_mode = mode
        self._clim = None
        if self._cloud_xyz is not None:
            self._draw_cloud()

    def set_ground_plane(self, normal: np.ndarray | None, offset: float = 0.0) -> None:
        """Colour by height above this plane (n . p + d, n up) instead of the scanner's z."""
        if normal is None:
            self._plane = None
        else:
            n = np.asarray(normal, dtype=np.float64)
            norm = float(np.linalg.norm(n))
            sign = 1.0 if n[2] >= 0 else -1.0
            self._plane = ((sign * n / norm).astype(np.float32), np.float32(sign * offset / norm))
        self._clim = None
        if self._cloud_xyz is not None:
            self._draw_cloud()

    def _scalars(self, xyz: np.ndarray, fields: dict[str, np.ndarray]) -> np.ndarray:
        if self.color_mode == "intensity" and "intensity" in fields:
            return fields["intensity"]
        if self._plane is not None:
            return xyz @ self._plane[0] + self._plane[1]
        return xyz[:, 2]

    def _draw_cloud(self) -> None:
        assert self._cloud_xyz is not None
        self._scene_version += 1
        mesh = pv.PolyData(self._cloud_xyz)
        s = self._scalars(self._cloud_xyz, self._cloud_fields)
        mesh["value"] = s
        self._clim = self._clim or self._color_range(s, self._cloud_xyz)
        self.plotter.add_mesh(
            mesh,
            scalars="value",
            cmap="turbo" if self.color_mode == "height" else "gray",
            clim=self._clim,
            point_size=2,
            style="points",
            name="cloud",
            show_scalar_bar=True,
            scalar_bar_args=bar_args(self.color_mode, self._plane is not None),
            reset_camera=False,
            render=False,
        )
        bar = self.plotter.scalar_bars[bar_args(self.color_mode, self._plane is not None)["title"]]
        use_cjk_font(bar.GetTitleTextProperty(), str(bar.GetTitle()))
        self.request_render()

    # ---- live cloud while scanning ----
    def begin_live(self) -> None:
        self.clear_cloud()
        b = self._home_bounds()
        self._live = LiveCloud(LIVE_BUDGET, focus=None if b is None else (b[0], b[1], b[2], b[3]))
        self._render_timer.setInterval(LIVE_RENDER_INTERVAL_MS)

    def end_live(self) -> None:
        self._render_timer.setInterval(RENDER_INTERVAL_MS)

    def append_live(self, xyz: np.ndarray, intensity: np.ndarray, progress: float) -> None:
        """Add a batch of streamed points (scanner frame): buffered now, drawn on the next frame."""
        if self._live is None:
            self.begin_live()
        assert self._live is not None
        if self._live.append(xyz, intensity, progress):
            self._dirty = True

    def _sync_live(self) -> None:
        """Bring the live chunk actors up to the buffers (just before a frame)."""
        live = self._live
        if live is None:
            return
        first = not self._live_actors
        for k in range(len(self._live_actors), live.chunks):
            xyz_buf, _ = live.buffers(k)
            if self._clim is None:
                xyz, inten = live.chunk(k)
                self._clim = self._color_range(self._scalars(xyz, {"intensity": inten}), xyz)
            values = np.zeros(len(xyz_buf), np.float32)
            actor = LiveChunkActor(
                xyz_buf, values, "turbo" if self.color_mode == "height" else "gray", self._clim
            )
            self.plotter.renderer.AddActor(actor.actor)
            self._live_actors.append(actor)
        for k, actor in enumerate(self._live_actors):
            xyz, inten = live.chunk(k)
            n = len(xyz)
            if n > actor.n:
                sl = slice(actor.n, n)
                actor._values[sl] = self._scalars(xyz[sl], {"intensity": inten[sl]})
                actor.show(n)
                self._scene_version += 1
        if first and self._live_actors:
            self.reset_camera()

    def clear_live(self) -> None:
        for actor in self._live_actors:
            self.plotter.renderer.RemoveActor(actor.actor)
        self._live_actors.clear()
        self._live = None
        self.end_live()
        self.request_render()

    @property
    def live_points(self) -> int:
        return 0 if self._live is None else self._live.count

    def displayed_points(self) -> np.ndarray:
        """(N, 3) float32 of every point now drawn (what a click can pick)."""
        if self._cloud_xyz is not None:
            return self._cloud_xyz
        if self._live is not None:
            return self._live.all_points()
        return np.empty((0, 3), np.float32)

    # ---- overlays ----
    def set_polyline(
        self, name: str, points: np.ndarray, *, closed: bool = True, color: str | None = None
    ) -> None:
        """A named polyline (ROI, outline, fitted line...), replaced in place when redrawn."""
        pts = np.asarray(points, dtype=np.float64)
        if len(pts) < 2:
            self.remove(name)
            return
        style_color, width = OVERLAY_STYLE.get(name, ("#ffffff", 2.0))
        line = pv.lines_from_points(np.vstack([pts, pts[:1]]) if closed else pts)
        self.plotter.add_mesh(
            line,
            color=color or style_color,
            line_width=width,
            name=name,
            pickable=False,
            reset_camera=False,
            render=False,
        )
        self._overlays.add(name)
        self.request_render()

    def set_polylines(self, name: str, polylines: list[np.ndarray]) -> None:
        """Many closed polylines (obstacle footprints) as one named actor."""
        if not polylines:
            self.remove(name)
            return
        mesh = pv.MultiBlock([pv.lines_from_points(np.vstack([p, p[:1]])) for p in polylines])
        style_color, width = OVERLAY_STYLE.get(name, ("#ffffff", 2.0))
        self.plotter.add_mesh(
            mesh.combine(),
            color=style_color,
            line_width=width,
            name=name,
            pickable=False,
            reset_camera=False,
            render=False,
        )
        self._overlays.add(name)
        self.request_render()

    def set_markers(
        self,
        name: str,
        points: np.ndarray,
        *,
        color: str | list[str] = "#ff3b30",
        labels: list[str] | None = None,
        size: float = 14.0,
    ) -> None:
        """Named markers (corners, sampling points, picks), optionally labelled."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        self.remove(name)
        if len(pts) == 0:
            return
        mesh = pv.PolyData(pts)
        colors = [color] * len(pts) if isinstance(color, str) else color
        rgb = np.array([pv.Color(c).int_rgb for c in colors], dtype=np.uint8)
        mesh["rgb"] = rgb
        self.plotter.add_mesh(
            mesh,
            scalars="rgb",
            rgb=True,
            point_size=size,
            render_points_as_spheres=True,
            lighting=False,
            name=name,
            pickable=False,
            reset_camera=False,
            render=False,
        )
        self._overlays.add(name)
        if labels:
            actor = self.plotter.add_point_labels(
                pts,
                labels,
                font_size=14,
                text_color="white",
                shape_color="#20262e",
                shape_opacity=0.75,
                show_points=False,
                always_visible=True,
                name=f"{name}_labels",
                reset_camera=False,
                render=False,
            )
            place_every_label(actor)
            self._overlays.add(f"{name}_labels")
        self.request_render()

    def remove(self, name: str) -> None:
        for n in (name, f"{name}_labels"):
            if n in self._overlays:
                self.plotter.remove_actor(n, render=False)
                self._overlays.discard(n)
        self.request_render()

    def clear_overlays(self, keep: tuple[str, ...] = ()) -> None:
        for name in list(self._overlays):
            if name not in keep and name.removesuffix("_labels") not in keep:
                self.plotter.remove_actor(name, render=False)
                self._overlays.discard(name)
        self.request_render()

    @property
    def overlay_names(self) -> set[str]:
        return set(self._overlays)

    # ---- camera ----
    def view_top(self, focus: np.ndarray | None = None) -> None:
        """Straight down on the home region, or close on ``focus`` (a located outline: its
        numbered points get the room to be told apart)."""
        self.plotter.enable_parallel_projection()
        self.plotter.view_xy(render=False)
        if focus is None or len(focus) == 0:
            self.reset_camera()
            return
        pts = np.asarray(focus, dtype=np.float64).reshape(-1, 3)
        lo, hi = pts.min(axis=0) - 1.5, pts.max(axis=0) + 1.5
        lo[1] -= 1.2  # room below for the 5 m ruler and its title (1.5 m off the ROI's edge)
        self.plotter.reset_camera(render=False, bounds=(lo[0], hi[0], lo[1], hi[1], lo[2], lo[2]))
        self.request_render()

    def view_perspective(self) -> None:
        self.plotter.disable_parallel_projection()
        self.plotter.view_isometric(render=False)
        self.reset_camera()

    def set_home(self, points: np.ndarray | None) -> None:
        """Frame these points (the ROI) when the view is reset, rather than the whole scan."""
        self.home = None if points is None else np.asarray(points, dtype=np.float64).reshape(-1, 3)
        self._clim = None
        self._draw_scale()
        if self._cloud_xyz is not None:
            self._draw_cloud()

    def _draw_scale(self) -> None:
        """A 5 m ruler on the ground beside the home region: a scale that holds in any view."""
        self.plotter.remove_actor("scale", render=False)
        self._ruler = None
        b = self._home_bounds()
        if b is None:
            return
        lo = self.home.min(axis=0)  # type: ignore[union-attr]
        a = np.array([lo[0], lo[1] - 1.5, lo[2]])
        kept = camera_state(self.plotter.renderer.GetActiveCamera())  # add_ruler resets it
        ruler = self.plotter.add_ruler(
            a,
            a + np.array([5.0, 0.0, 0.0]),
            title=QCoreApplication.translate("CloudView", "5 m"),
            number_labels=6,
            label_format="%.0f",
            label_color="#e0e0e0",
            tick_color="#e0e0e0",
            font_size_factor=0.8,
        )
        ruler.GetProperty().SetColor(0.88, 0.88, 0.88)
        for prop in (ruler.GetTitleTextProperty(), ruler.GetLabelTextProperty()):
            prop.SetColor(0.88, 0.88, 0.88)
            prop.ItalicOff()
            prop.ShadowOff()
        use_cjk_font(ruler.GetTitleTextProperty(), str(ruler.GetTitle()))
        self.plotter.renderer.RemoveActor(ruler)
        self.plotter.add_actor(ruler, name="scale", reset_camera=False, render=False)
        self._ruler = (ruler, a, a + np.array([5.0, 0.0, 0.0]))
        restore_camera(self.plotter.renderer.GetActiveCamera(), kept)

    def _home_bounds(self) -> tuple[float, ...] | None:
        if self.home is None or len(self.home) == 0:
            return None
        lo, hi = self.home.min(axis=0), self.home.max(axis=0)
        pad = 0.15 * (hi - lo) + 1.0
        lo, hi = lo - pad, hi + pad
        hi[2] = max(hi[2], lo[2] + 5.0)
        return (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])

    def _color_range(self, s: np.ndarray, xyz: np.ndarray) -> tuple[float, float]:
        lo, hi = robust_clim(s[self._in_home(xyz)])
        if self.color_mode == "height" and self._plane is not None:
            return (-0.2, max(hi, 1.0))
        return (lo, hi)

    def _in_home(self, xyz: np.ndarray) -> np.ndarray:
        """Mask of points over the home region (so colours span the truck, not the far field)."""
        b = self._home_bounds()
        if b is None:
            return np.ones(len(xyz), bool)
        m = (xyz[:, 0] >= b[0]) & (xyz[:, 0] <= b[1]) & (xyz[:, 1] >= b[2]) & (xyz[:, 1] <= b[3])
        return m if np.count_nonzero(m) >= 100 else np.ones(len(xyz), bool)

    def reset_camera(self) -> None:
        self.plotter.reset_camera(render=False, bounds=self._home_bounds())
        self.request_render()

    # ---- rendering ----
    def request_render(self) -> None:
        self._dirty = True

    @Slot()
    def _render_if_dirty(self) -> None:
        if self._dirty:
            for callback in self.before_frame:
                callback()
            self.render_now()

    def _fit_ruler(self, *_: object) -> None:
        if self._ruler is not None:
            fit_ruler(self._ruler[0], self.plotter.renderer, *self._ruler[1:])

    def render_now(self) -> None:
        self._dirty = False
        self._sync_live()
        t0 = time.perf_counter()
        self.plotter.render()
        if self._live is not None:
            self._pace_live(time.perf_counter() - t0)

    def _pace_live(self, frame_s: float) -> None:
        """Space live frames so they take about LIVE_FRAME_SHARE of the event loop: a frame
        costs its render plus about as much again for Qt to compose the GL window."""
        interval = 2.0 * frame_s / LIVE_FRAME_SHARE * 1000.0
        ms = int(min(max(interval, LIVE_RENDER_INTERVAL_MS), LIVE_RENDER_MAX_MS))
        self._render_timer.setInterval(ms)

    def retranslate(self) -> None:
        """The 3-D labels (colour bar, ruler) drawn again in the language just installed."""
        if self.home is not None:
            self._draw_scale()
        if self._cloud_xyz is not None:
            for title in list(self.plotter.scalar_bars.keys()):
                self.plotter.remove_scalar_bar(title, render=False)
            self._draw_cloud()
        self.request_render()

    def screenshot(self, path: str) -> None:
        self.render_now()
        self.plotter.screenshot(path)

    def shutdown(self) -> None:
        """Stop the render timer and free every VTK object (no VTK object outlives the view)."""
        self._render_timer.stop()
        self.plotter.removeEventFilter(self)
        self.plotter.close()

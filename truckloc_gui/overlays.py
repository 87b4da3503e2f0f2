"""What is drawn over the cloud: the site's ROI and ground patch, and a result's lines,
outline, safe zone, corners and sampling points (site-frame 2-D overlays lifted back to the
scanner frame)."""

from __future__ import annotations

from typing import Any

import numpy as np

from truckloc_gui.view3d import CloudView

CORNER_COLOR = "#ff3b30"
POINT_COLORS = {"waiting": "#ffffff", "active": "#ffb300", "done": "#00e676"}
RESULT_LAYERS = ("outline", "safe_zone", "side_line", "rear_line")


def draw_site(view: CloudView, site: Any) -> None:
    """The ROI and the ground patch the technician picked (scanner frame)."""
    if site is None:
        view.remove("roi")
        view.remove("ground")
        return
    view.set_polyline("roi", np.asarray(site.roi.corners))
    view.set_polyline("ground", np.asarray(site.ground.patch))


def lift(result: Any, xy: np.ndarray) -> np.ndarray:
    """Site-frame ground points (K, 2) -> scanner frame (K, 3)."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    pts = np.column_stack([xy, np.zeros(len(xy))])
    return np.asarray(result.levelling.to_scanner(pts))


def draw_result(view: CloudView, result: Any) -> None:
    """Every drawing aid the result carries; a refused result shows what was found so far."""
    overlay = getattr(result, "overlay", None) or {}
    for name in RESULT_LAYERS:
        if name in overlay and len(overlay[name]) >= 2:
            view.set_polyline(name, lift(result, overlay[name]), closed=not name.endswith("_line"))
        else:
            view.remove(name)
    corners = result.corners
    if corners is None and len(overlay.get("corners", ())) == 4:  # a refused truck's outline
        corners = lift(result, overlay["corners"])
    if corners is not None:
        view.set_markers(
            "corners",
            np.asarray(corners),
            color=CORNER_COLOR,
            labels=[f"c{i + 1}" for i in range(len(corners))],
        )
    else:
        view.remove("corners")
    draw_sampling_progress(view, result, 0, 0)
    draw_obstacles(view, result)


def draw_obstacles(view: CloudView, result: Any) -> None:
    """What stands on the load (red) and the keep-out around it (orange), at the grain's height."""
    polys = getattr(result, "obstacles", None) or []
    info = (getattr(result, "quality", None) or {}).get("sampling", {})
    if not polys or not result.sampling:
        view.remove("obstacles")
        view.remove("keep_out")
        return
    z = float(np.median([e["surface_z"] for e in result.sampling]))
    lifted = [lift_at(result, p, z) for p in polys]
    view.set_polylines("obstacles", lifted)
    grow = float(info.get("keep_out", 0.0))
    view.set_polylines("keep_out", [lift_at(result, _grown(p, grow), z) for p in polys])


def lift_at(result: Any, xy: np.ndarray, z: float) -> np.ndarray:
    """Site-frame points (K, 2) at height z -> scanner frame (K, 3)."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    return np.asarray(result.levelling.to_scanner(np.column_stack([xy, np.full(len(xy), z)])))


def _grown(rect: np.ndarray, by: float) -> np.ndarray:
    """A footprint rectangle (4, 2) grown by ``by`` metres along its own sides."""
    c = rect.mean(axis=0)
    out = rect.copy()
    for k in range(4):
        a, b = rect[k] - rect[k - 1], rect[(k + 1) % 4] - rect[k]
        out[k] = (
            rect[k]
            - by * (a / max(np.linalg.norm(a), 1e-9))
            + by * (b / max(np.linalg.norm(b), 1e-9))
        )
    return np.where(np.isfinite(out), out, c)


def draw_sampling_progress(view: CloudView, result: Any, done: int, state: int) -> None:
    """Sampling points numbered, green once sampled, amber while the arm is at one."""
    if result is None or not result.ok or result.sampling_points is None:
        view.remove("sampling")
        return
    pts = np.asarray(result.sampling_points)
    colors = []
    for i in range(len(pts)):
        if i < done:
            colors.append(POINT_COLORS["done"])
        elif i == done and state in (1, 2):
            colors.append(POINT_COLORS["active"])
        else:
            colors.append(POINT_COLORS["waiting"])
    view.set_markers(
        "sampling", pts, color=colors, labels=[str(i + 1) for i in range(len(pts))], size=16.0
    )


PREVIEW_COLOR = "#e040fb"  # the technician's preview: never the colours of a plan to send
PREVIEW_LAYERS = ("preview_zone", "preview_points", "preview_obstacles", "preview_keep_out")
PLAN_LAYERS = ("safe_zone", "sampling", "obstacles", "keep_out")


def draw_preview(view: CloudView, outcome: Any) -> None:
    """A preview in place of the result's plan: its shrunk outline, its points numbered P1..
    and its keep-outs, in the preview's colour (nothing at all for a refused preview)."""
    for name in (*PLAN_LAYERS, *PREVIEW_LAYERS):
        view.remove(name)
    plan, result = outcome.plan, outcome.result
    if plan is None:
        return
    view.set_polyline("preview_zone", lift(result, plan.safe_zone))
    pts = lift(result, plan.points)
    labels = [f"P{i + 1}" for i in range(len(pts))]
    view.set_markers("preview_points", pts, color=PREVIEW_COLOR, labels=labels, size=16.0)
    if plan.obstacles:
        z = float(np.median(plan.surface_z))
        grow = float(plan.info.get("keep_out", 0.0))
        view.set_polylines("preview_obstacles", [lift_at(result, p, z) for p in plan.obstacles])
        keep = [lift_at(result, _grown(p, grow), z) for p in plan.obstacles]
        view.set_polylines("preview_keep_out", keep)


def end_preview_drawing(view: CloudView, result: Any) -> None:
    """The preview's layers gone and the result's own plan drawn again."""
    for name in PREVIEW_LAYERS:
        view.remove(name)
    if result is not None:
        draw_result(view, result)

"""How the 3-D view is dressed: the colour bar's words, the colour range, a CJK font for
translated labels, and the camera kept across a redraw of them."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from PySide6.QtCore import QCoreApplication


def camera_state(cam: object) -> tuple[object, ...]:
    """What frames the view: position, focal point, up, angle, parallel scale, projection."""
    c: Any = cam
    return (
        c.GetPosition(),
        c.GetFocalPoint(),
        c.GetViewUp(),
        c.GetViewAngle(),
        c.GetParallelScale(),
        c.GetParallelProjection(),
        c.GetClippingRange(),
    )


def restore_camera(cam: object, state: tuple[object, ...]) -> None:
    c: Any = cam
    position, focal, up, angle, scale, parallel, clipping = state
    c.SetPosition(*position)
    c.SetFocalPoint(*focal)
    c.SetViewUp(*up)
    c.SetViewAngle(angle)
    c.SetParallelScale(scale)
    c.SetParallelProjection(parallel)
    c.SetClippingRange(*clipping)


def robust_clim(values: np.ndarray) -> tuple[float, float]:
    if len(values) == 0:
        return (0.0, 1.0)
    sample = values[:: max(1, len(values) // 50_000)]
    lo, hi = np.percentile(sample, [1.0, 99.0])
    return (float(lo), float(hi if hi > lo else lo + 1.0))


def bar_args(mode: str, levelled: bool) -> dict[str, object]:
    if mode == "intensity":
        title = QCoreApplication.translate("CloudView", "intensity")
    else:
        title = (
            QCoreApplication.translate("CloudView", "height (m)")
            if levelled
            else QCoreApplication.translate("CloudView", "z (m)")
        )
    return {
        "title": title,
        "vertical": True,
        "position_x": 0.9,
        "position_y": 0.25,
        "height": 0.5,
        "width": 0.05,
        "color": "#d0d0d0",
        "fmt": "%.1f",
    }


VTK_FONT_FILE = 4  # vtkTextProperty: take the glyphs from SetFontFile
CJK_FONT_FILES = (
    "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc",
    "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/truetype/arphic/uming.ttc",
)


def use_cjk_font(prop: object, text: str) -> None:
    """VTK's built-in fonts have no Chinese glyphs: point a translated label at a CJK font file."""
    if text.isascii():
        return
    import os

    for path in CJK_FONT_FILES:
        if os.path.exists(path):
            prop.SetFontFamily(VTK_FONT_FILE)  # type: ignore[attr-defined]
            prop.SetFontFile(path)  # type: ignore[attr-defined]
            return


def place_every_label(actor: Any) -> None:
    """VTK's label placer drops a label that would overlap another or push the labels past 5 %
    of the window (P3 and P5 of a nine-point plan went unlabelled): every point keeps its label."""
    mapper = actor.GetMapper() if hasattr(actor, "GetMapper") else None
    if mapper is not None and hasattr(mapper, "SetPlaceAllLabels"):
        mapper.SetPlaceAllLabels(False)
        mapper.SetMaximumLabelFraction(1.0)


RULER_DIGITS_PX = 120  # a ruler shorter than this on screen shows only its ends' digits
RULER_NO_DIGITS_PX = 70  # and shorter than this none: its title says "5 m"


def fit_ruler(ruler: Any, renderer: Any, start: Any, end: Any) -> None:
    """Before a frame: the ruler reads left to right from 0 whatever side it is seen from (a
    scale bar, not a coordinate axis), and its digits thin out as it shrinks on screen rather
    than pile on one another."""
    ends = []
    for p in (start, end):
        renderer.SetWorldPoint(float(p[0]), float(p[1]), float(p[2]), 1.0)
        renderer.WorldToDisplay()
        ends.append(renderer.GetDisplayPoint()[:2])
    (x0, y0), (x1, y1) = ends
    first, second = (start, end) if x0 <= x1 else (end, start)
    ruler.GetPositionCoordinate().SetValue(*map(float, first))
    ruler.GetPosition2Coordinate().SetValue(*map(float, second))
    length = math.hypot(x1 - x0, y1 - y0)
    ruler.SetLabelVisibility(length >= RULER_NO_DIGITS_PX)
    ruler.SetNumberOfLabels(6 if length >= RULER_DIGITS_PX else 2)

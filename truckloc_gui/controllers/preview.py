"""The technician's sampling preview: core's plan re-run on the last located scan and outline
with the settings being edited, in a worker, debounced, the newest request winning. A preview
is a picture of the settings; it is never a plan the arm gets."""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

import numpy as np
from PySide6.QtCore import QObject, QTimer, Signal, Slot

from truckloc_gui.controllers.jobs import Job, JobOwner

DEBOUNCE_MS = 250  # a spin box held down asks many times a second: plan after it rests


@dataclass(frozen=True)
class PreviewOutcome:
    """One preview: ``plan`` (core's SamplingPlan3D) or ``reason`` (core's Reason), for the
    result it was planned on."""

    result: Any
    plan: Any = None
    reason: Any = None


def outline_of(result: Any) -> np.ndarray | None:
    """The located outline's corners c1..c4 (4, 2) site frame: a passed result's, or what a
    refused one found before its check refused it; None when no outline was found."""
    if result is None:
        return None
    corners = getattr(result, "corners_site", None)
    if corners is None:
        corners = (getattr(result, "overlay", None) or {}).get("corners")
    return None if corners is None else np.asarray(corners, dtype=np.float64)[:, :2]


def roi_points(cloud: Any, site: Any, result: Any) -> np.ndarray:
    """The ROI's scan points (N, 3) site frame, levelled as the result was."""
    from core.roi import crop_roi, roi_frame

    lev = result.levelling
    frame = roi_frame(lev.to_site(site.roi.corners)[:, :2])
    return crop_roi(cloud, lev, frame, site.roi.min_height, site.method.max_height).xyz


def plan_preview(site: Any, result: Any, xyz_site: np.ndarray) -> PreviewOutcome:
    """Core's sampling plan with ``site``'s [sampling] on the result's outline; the seed the
    result recorded when the settings leave it random, so only the settings move the points."""
    from core.density import returns_per_square_degree
    from core.sampling_plan import plan_sampling

    cfg = copy.deepcopy(site.sampling)
    if cfg.seed is None:  # a refused truck recorded none: any fixed one keeps it still
        cfg.seed = result.seed if result.seed is not None else 0
    scanner = result.levelling.to_site(np.zeros((1, 3)))[0]
    sampling = returns_per_square_degree(xyz_site, scanner)  # as locate had it, not rounded
    plan = plan_sampling(
        xyz_site, outline_of(result), cfg, returns_per_deg2=sampling, scanner=scanner
    )
    if hasattr(plan, "points"):
        return PreviewOutcome(result=result, plan=plan)
    return PreviewOutcome(result=result, reason=plan)


def _roi_key(cloud: Any, site: Any, result: Any) -> tuple[Any, ...]:
    """What the ROI's points depend on: the scan, the levelling and the ROI's bounds."""
    roi = np.asarray(site.roi.corners, dtype=np.float64).tobytes()
    return (cloud, result, roi, site.roi.min_height, site.method.max_height)


def _same_key(a: tuple[Any, ...], b: tuple[Any, ...]) -> bool:
    return a[0] is b[0] and a[1] is b[1] and a[2:] == b[2:]


class PreviewController(QObject):
    """``planned`` carries a PreviewOutcome for the newest request only."""

    planned = Signal(object)
    failed = Signal(object)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._jobs = JobOwner()
        self._request = 0
        self._pending: tuple[Any, Any, Any] | None = None
        self._roi_cache: tuple[tuple[Any, ...], np.ndarray] | None = None  # (key, xyz)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(DEBOUNCE_MS)
        self._timer.timeout.connect(self._start)

    @property
    def busy(self) -> bool:
        return self._timer.isActive() or self._jobs.busy

    def request(self, cloud: Any, site: Any, result: Any) -> None:
        """Plan again once the settings rest; an answer to an older request is dropped."""
        self._request += 1
        self._pending = (cloud, copy.deepcopy(site), result)
        self._timer.start()

    def cancel(self) -> None:
        """Forget every request: a running plan's answer, when it comes, is dropped."""
        self._request += 1
        self._pending = None
        self._timer.stop()

    @Slot()
    def _start(self) -> None:
        if self._pending is None:
            return
        cloud, site, result = self._pending
        self._pending = None
        request = self._request
        cache = self._roi_cache
        key = _roi_key(cloud, site, result)

        def work(report: Any) -> Any:
            try:
                same = cache is not None and _same_key(cache[0], key)
                xyz = cache[1] if same else roi_points(cloud, site, result)  # type: ignore[index]
                return request, key, xyz, plan_preview(site, result, xyz)
            except Exception as err:  # said on the GUI thread, unless a newer request came
                return request, None, None, err

        job = Job(f"preview-{request}", work)
        job.done.connect(self._on_done)
        job.error.connect(self._on_error)
        self._jobs.start(job)

    @Slot(object)
    def _on_done(self, payload: object) -> None:
        request, key, xyz, outcome = payload  # type: ignore[misc]
        if key is not None:
            self._roi_cache = (key, xyz)
        if request != self._request:
            return
        if isinstance(outcome, BaseException):
            self.failed.emit(outcome)
        else:
            self.planned.emit(outcome)

    @Slot(object)
    def _on_error(self, err: object) -> None:
        self.failed.emit(err)

    def shutdown(self) -> None:
        self.cancel()
        self._jobs.shutdown(30_000)
        self._roi_cache = None

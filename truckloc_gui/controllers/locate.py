"""Locate in a worker: the very ``core.locate.locate`` that ``truckloc locate`` runs, on an
immutable snapshot of the cloud and site, with a request id so a stale answer is dropped."""

from __future__ import annotations

import copy
from typing import Any

from PySide6.QtCore import QObject, Signal, Slot

from truckloc_gui.controllers.jobs import Job, JobOwner


class LocateController(QObject):
    """Runs one locate at a time; ``result`` carries (request id, LocateResult)."""

    stage = Signal(str)
    result = Signal(object)  # core.locate.LocateResult
    failed = Signal(object)  # exception (bad input: ROI with no points, ...)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._jobs = JobOwner()
        self._request = 0

    @property
    def busy(self) -> bool:
        return self._jobs.busy

    def run(self, cloud: Any, site: Any, *, seed: int | None = None) -> int:
        """Start locating ``cloud`` with ``site``; returns the request id."""
        from core.locate import locate

        self._request += 1
        request = self._request
        site_snapshot = copy.deepcopy(site)

        def work(report: Any) -> Any:
            import numpy as np

            rng = None if seed is None else np.random.default_rng(seed)
            return request, locate(cloud, site_snapshot, rng=rng, on_stage=report)

        job = Job(f"locate-{request}", work)
        job.progress.connect(self._on_stage)
        job.done.connect(self._on_done)
        job.error.connect(self._on_error)
        self._jobs.start(job)
        return request

    def cancel(self) -> None:
        """Forget the running request: its answer, when it comes, is dropped."""
        self._request += 1

    @Slot(object)
    def _on_stage(self, name: object) -> None:
        self.stage.emit(str(name))

    @Slot(object)
    def _on_done(self, payload: object) -> None:
        request, res = payload  # type: ignore[misc]
        if request == self._request:
            self.result.emit(res)

    @Slot(object)
    def _on_error(self, err: object) -> None:
        self.failed.emit(err)

    def shutdown(self) -> None:
        self.cancel()
        self._jobs.shutdown(60_000)

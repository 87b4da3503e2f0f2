"""One worker thread per long call (connect, locate, send a plan), reporting back through
signals that land on @Slot methods of GUI-thread QObjects, so no handler ever runs in a worker."""

from __future__ import annotations

import threading
import weakref
from collections.abc import Callable
from typing import Any, ClassVar

from PySide6.QtCore import QThread, Signal


class Job(QThread):
    """Runs ``fn(report)`` in its own thread; ``report(obj)`` emits ``progress``.

    ``done`` carries the return value, ``error`` the exception (a worker never raises into Qt).
    """

    progress = Signal(object)
    done = Signal(object)
    error = Signal(object)
    _all: ClassVar[weakref.WeakSet[Job]] = weakref.WeakSet()

    def __init__(
        self,
        name: str,
        fn: Callable[[Callable[[Any], None]], Any],
        stop: threading.Event | None = None,
    ) -> None:
        super().__init__()
        self.setObjectName(name)
        self._fn = fn
        self.stop = stop if stop is not None else threading.Event()
        Job._all.add(self)

    @classmethod
    def running(cls) -> list[Job]:
        """Every Job whose thread still runs (tests check none outlives them)."""
        return [j for j in list(cls._all) if j.isRunning()]

    def run(self) -> None:
        try:
            result = self._fn(self.progress.emit)
        except BaseException as err:  # handed to the GUI thread as a message, never lost
            self.error.emit(err)
        else:
            self.done.emit(result)


class JobOwner:
    """Keeps every Job a controller started until it ends, and stops them all on shutdown."""

    def __init__(self) -> None:
        self.jobs: list[Job] = []

    def start(self, job: Job) -> Job:
        self.jobs = [j for j in self.jobs if not j.isFinished()]
        self.jobs.append(job)
        job.start()
        return job

    @property
    def busy(self) -> bool:
        return any(j.isRunning() for j in self.jobs)

    def shutdown(self, timeout_ms: int = 10_000) -> None:
        for job in self.jobs:
            job.stop.set()
        for job in self.jobs:
            job.wait(timeout_ms)
        self.jobs.clear()

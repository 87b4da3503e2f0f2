"""Scanning without freezing the window: the device thread puts slices into a bounded queue and
a GUI timer drains it at 15 Hz, so the event loop's load stays bounded however fast the LiDAR."""

from __future__ import annotations

import contextlib
import queue
import shutil
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from PySide6.QtCore import QObject, QTimer, Signal, Slot

from core.errors import DeviceDisconnected, DeviceError, ScanError
from core.scan_messages import M_SCANNER_NO_POINTS
from hardware.protocols import DeviceState, Scanner
from hardware.scanslice import ScanSlice
from truckloc_gui.controllers.device import DeviceController
from truckloc_gui.controllers.jobs import Job

DRAIN_INTERVAL_MS = 66
QUEUE_SLICES = 256
DISPLAY_POINTS_PER_SLICE = 4_000


@dataclass(frozen=True)
class SliceBatch:
    """What the GUI needs of the slices drained in one tick (display points only)."""

    xyz: np.ndarray
    intensity: np.ndarray
    progress: float
    motor_angle: float
    t: float
    points_total: int


class ScanController(DeviceController):
    """Connects the scanner, runs one scan in a worker, hands the GUI live batches and the
    assembled cloud (every point, assembled by ``hardware.assembly``)."""

    batch = Signal(object)  # SliceBatch, on the GUI thread
    finished = Signal(object)  # core.cloud.Cloud
    failed = Signal(object)  # exception: the scan did not complete
    stopped = Signal()  # stopped by the user

    kind = "scanner"

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.scanner: Scanner | None = None
        self._queue: queue.Queue[Any] = queue.Queue(maxsize=QUEUE_SLICES)
        self._scan_job: Job | None = None
        self._points = 0
        self._drain_timer = QTimer(self)
        self._drain_timer.setInterval(DRAIN_INTERVAL_MS)
        self._drain_timer.timeout.connect(self.drain)
        self.assemble: Callable[[list[ScanSlice], dict[str, Any]], Any] | None = None
        self._recordings: list[tuple[Any, Any]] = []  # (cloud, raw recording dir) of each scan

    @property
    def device(self) -> Scanner | None:
        return self.scanner

    @property
    def scanning(self) -> bool:
        return self._scan_job is not None

    def set_scanner(self, scanner: Scanner | None) -> None:
        self.abort()
        self.scanner = scanner
        self._set_state(DeviceState.DISCONNECTED)

    # ---- connect ----
    def disconnect_device(self) -> None:
        self.abort()
        if self.scanner is not None:
            scanner = self.scanner
            self._jobs.start(Job("scanner-disconnect", lambda report: scanner.disconnect()))
        self._set_state(DeviceState.DISCONNECTED)

    # ---- scan ----
    def start(self) -> None:
        """Start one scan; the scanner must be connected."""
        if self.scanner is None or self._scan_job is not None:
            return
        scanner = self.scanner
        q: queue.Queue[Any] = queue.Queue(maxsize=QUEUE_SLICES)
        self._queue = q
        self._points = 0
        stop = threading.Event()
        assemble = self._assemble_fn()
        job = Job("scan", lambda report: _scan_worker(scanner, q, stop, assemble), stop)
        job.error.connect(self._on_worker_error)
        self._scan_job = job
        self._set_state(DeviceState.BUSY)
        self._jobs.start(job)
        self._drain_timer.start()

    def _assemble_fn(self) -> Callable[[list[ScanSlice], dict[str, Any]], Any]:
        if self.assemble is not None:
            return self.assemble
        from hardware.assembly import assemble_scan

        return assemble_scan

    def stop(self) -> None:
        """Ask the scan to stop; ``stopped`` follows once the worker has let go of the device."""
        if self._scan_job is not None:
            self._scan_job.stop.set()

    def abort(self) -> None:
        self.stop()

    @Slot()
    def drain(self) -> None:
        """Take everything queued now (bounded per tick) and pass it on as one batch."""
        items: list[Any] = []
        try:
            while len(items) < QUEUE_SLICES:
                items.append(self._queue.get_nowait())
        except queue.Empty:
            pass
        slices = [s for s in items if isinstance(s, ScanSlice)]
        if slices:
            self._points += sum(len(s) for s in slices)
            last = slices[-1]
            xyz = np.concatenate([_display(s.xyz) for s in slices])
            inten = np.concatenate([_display(s.intensity) for s in slices])
            self.batch.emit(
                SliceBatch(xyz, inten, last.progress, last.motor_angle, last.t, self._points)
            )
        for item in items:
            if isinstance(item, _End):
                self._finish(item)

    def _finish(self, end: _End) -> None:
        self._drain_timer.stop()
        self._scan_job = None
        if end.error is not None:
            if isinstance(end.error, DeviceDisconnected):
                self._set_state(DeviceState.DISCONNECTED)
            elif isinstance(end.error, DeviceError):
                self._set_state(DeviceState.FAULT)
            else:
                self._set_state(DeviceState.CONNECTED)
            self.failed.emit(end.error)
        elif end.cloud is None:
            self._set_state(DeviceState.CONNECTED)
            self.stopped.emit()
        else:
            self._set_state(DeviceState.CONNECTED)
            if end.recording is not None:
                self._recordings.append((end.cloud, end.recording))
                while len(self._recordings) > 4:  # long settled: their runs kept them or not
                    shutil.rmtree(self._recordings.pop(0)[1], ignore_errors=True)
            self.finished.emit(end.cloud)

    def recording_for(self, cloud: Any) -> Any:
        """The raw recording (a directory, hardware.recording) of the scan that gave ``cloud``,
        while it has not been kept elsewhere; None for a simulated scan or a file."""
        for c, path in reversed(self._recordings):
            if c is cloud:
                return path if path.is_dir() else None
        return None

    def _drop_recordings(self) -> None:
        """Raw recordings nobody kept (the run was not recorded) go with the window."""
        for _c, path in self._recordings:
            shutil.rmtree(path, ignore_errors=True)
        self._recordings = []

    @Slot(object)
    def _on_worker_error(self, err: object) -> None:
        self._queue.put(_End(None, err if isinstance(err, BaseException) else None))

    def shutdown(self) -> None:
        self.stop()
        self._jobs.shutdown()
        self._drain_timer.stop()
        self._scan_job = None
        self._drop_recordings()
        if self.scanner is not None:
            with contextlib.suppress(Exception):  # a dead link must not stop closing
                self.scanner.disconnect()


@dataclass(frozen=True)
class _End:
    cloud: Any
    error: BaseException | None
    recording: Any = None  # the scan's raw recording directory (real scanner)


def _display(a: np.ndarray) -> np.ndarray:
    step = (
        max(1, len(a) // DISPLAY_POINTS_PER_SLICE) if len(a) > 4 * DISPLAY_POINTS_PER_SLICE else 1
    )
    return a[::step] if step > 1 else a


def _put(q: queue.Queue[Any], item: Any, stop: threading.Event) -> None:
    """Queue a slice for display; when the GUI falls behind, wait a little, never block the scan."""
    deadline = time.monotonic() + 0.5
    while True:
        try:
            q.put(item, timeout=0.05)
            return
        except queue.Full:
            if stop.is_set() or time.monotonic() > deadline:
                return


def _scan_worker(
    scanner: Scanner,
    q: queue.Queue[Any],
    stop: threading.Event,
    assemble: Callable[[list[ScanSlice], dict[str, Any]], Any],
) -> None:
    """Worker thread: every slice is kept for the method, and offered to the GUI for drawing."""
    slices: list[ScanSlice] = []
    try:
        if scanner.state != DeviceState.CONNECTED:
            scanner.connect()
        for s in scanner.scan_slices(stop):
            slices.append(s)
            _put(q, s, stop)
        if stop.is_set():
            end = _End(None, None)
        elif not slices:
            end = _End(None, ScanError.of(M_SCANNER_NO_POINTS))
        else:
            meta = {"scanner": getattr(scanner, "name", "scanner"), "slices": len(slices)}
            end = _End(assemble(slices, meta), None, getattr(scanner, "recording", None))
    except BaseException as err:
        end = _End(None, err)
        leftover = getattr(scanner, "recording", None)  # a complete scan the checks refused
        if leftover is not None:
            shutil.rmtree(leftover, ignore_errors=True)
    while True:
        try:
            q.put(end, timeout=0.1)
            return
        except queue.Full:
            if stop.is_set():
                q.get_nowait()

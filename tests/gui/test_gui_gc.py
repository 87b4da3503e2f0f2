"""Python's garbage collector runs in the GUI thread only: a cycle made and dropped in a
worker thread is finalized in the GUI thread (a VTK plotter finalized in a worker deadlocked
against the GUI thread's rendering)."""

from __future__ import annotations

import gc
import threading
from typing import ClassVar

from truckloc_gui.app import make_app
from truckloc_gui.gui_gc import GuiThreadCollector


class _Cycle:
    finalized_in: ClassVar[list[str]] = []

    def __init__(self) -> None:
        self.me = self

    def __del__(self) -> None:
        _Cycle.finalized_in.append(threading.current_thread().name)


def test_cycles_dropped_in_a_worker_are_finalized_in_the_gui_thread(qtbot) -> None:  # type: ignore[no-untyped-def]
    app = make_app()
    collector = app._truckloc_collector  # type: ignore[attr-defined]
    assert isinstance(collector, GuiThreadCollector) and collector.active
    assert not gc.isenabled()
    gc.collect()
    _Cycle.finalized_in.clear()

    def churn() -> None:
        for _ in range(5 * collector.threshold[0]):  # far past the collector's first threshold
            _Cycle()

    worker = threading.Thread(target=churn, name="worker")
    worker.start()
    worker.join()
    assert _Cycle.finalized_in == []  # nothing collected in the worker
    qtbot.waitUntil(lambda: len(_Cycle.finalized_in) >= 20, timeout=5_000)  # by its timer
    assert set(_Cycle.finalized_in) == {threading.main_thread().name}

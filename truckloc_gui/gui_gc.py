"""Python's cyclic garbage collector run in the GUI thread only.

A collection starts in whichever thread happens to allocate past the threshold. Run in a
worker (a locate, a record being written), it finalizes whatever Qt or VTK objects are in the
garbage there, and a VTK plotter's finalizer in a worker deadlocks against the GUI thread's
rendering (seen in a test run: a plotter's ``__del__`` in the recorder's thread, the GUI
thread in ``render``). So automatic collection is off while the window runs, and the GUI
thread collects on a timer, generation by generation, at Python's own thresholds.
"""

from __future__ import annotations

import gc

from PySide6.QtCore import QCoreApplication, QObject, QTimer, Slot

INTERVAL_MS = 500  # how often the GUI thread looks at the collector's counts


class GuiThreadCollector(QObject):
    """Disables automatic collection and collects from a GUI-thread timer."""

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.threshold = gc.get_threshold()
        self._timer = QTimer(self)
        self._timer.setInterval(INTERVAL_MS)
        self._timer.timeout.connect(self.collect_due)
        self.active = False

    def start(self) -> None:
        gc.disable()
        self.active = True
        self._timer.start()

    def stop(self) -> None:
        self._timer.stop()
        self.active = False
        gc.enable()

    @Slot()
    def collect_due(self) -> int:
        """The generations past their thresholds, collected here; how many objects were freed."""
        c0, c1, c2 = gc.get_count()
        t0, t1, t2 = self.threshold
        if c0 <= t0:
            return 0
        gen = 2 if (c1 > t1 and c2 > t2) else 1 if c1 > t1 else 0
        return gc.collect(gen)


def install(app: QCoreApplication) -> GuiThreadCollector:
    """The application's collector, started once; stopped when the application quits."""
    existing = getattr(app, "_truckloc_collector", None)
    if isinstance(existing, GuiThreadCollector):
        if not existing.active:
            existing.start()
        return existing
    collector = GuiThreadCollector(app)
    app._truckloc_collector = collector  # type: ignore[attr-defined]
    app.aboutToQuit.connect(collector.stop)
    collector.start()
    return collector

"""The operator flow driven through the window's own buttons on the simulated station: scan,
locate, send to the simulated arm, follow to the last point. Used by ``run_demo``."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QEventLoop, QObject, QTimer, Slot

from truckloc_gui.controllers.flow import Step

EXIT_OK, EXIT_REFUSED, EXIT_DEVICE = 0, 3, 4
DEMO_TIMEOUT_S = 600


class FlowDriver(QObject):
    """Presses the next button each time the flow settles; stops on DONE, REFUSED or STOPPED."""

    def __init__(self, window: Any, on_end: Callable[[Step], None]) -> None:
        super().__init__(window)
        self.window = window
        self._on_end = on_end
        self.ended: Step | None = None
        window.flow.changed.connect(self._on_step)

    def start(self) -> None:
        QTimer.singleShot(300, self.window.operator.scan_button.click)

    @Slot(object)
    def _on_step(self, step: Step) -> None:
        op = self.window.operator
        if step == Step.SCANNED:
            QTimer.singleShot(200, op.locate_button.click)
        elif step == Step.PASSED:
            QTimer.singleShot(800, op.send_button.click)
        elif step in (Step.DONE, Step.REFUSED, Step.STOPPED) and self.ended is None:
            self.ended = step
            QTimer.singleShot(300, lambda: self._on_end(step))


def run_flow(out_dir: Path, *, headless: bool, make_app: Callable[[], Any]) -> int:
    """One truck through the window; headless, write result.json + screenshot.png and quit."""
    app = make_app()
    from truckloc_gui.errors_ui import setup_logging
    from truckloc_gui.main_window import MainWindow
    from truckloc_gui.session import open_station

    setup_logging()
    window = MainWindow(dialogs=not headless)
    window.reporter.install()
    from hardware.station import default_station_path, load_station

    path = default_station_path()
    station = load_station(path)
    if headless:
        # nobody is watching: scan as fast as the simulator goes, and a brisk simulated arm
        station.sim.realtime = 0.0
        station.sim.seconds_per_point = min(station.sim.seconds_per_point, 0.5)
    open_station(window, path, station=station)
    window.resize(1600, 960)
    window.show()
    loop = QEventLoop()
    outcome: dict[str, Step] = {}

    def finish(step: Step) -> None:
        outcome["step"] = step
        if headless:
            loop.quit()

    driver = FlowDriver(window, finish)
    driver.start()
    if headless:
        QTimer.singleShot(DEMO_TIMEOUT_S * 1000, loop.quit)
        loop.exec()
        code = _write_outputs(window, Path(out_dir), outcome.get("step"))
        window.close()
        app.processEvents()
        return code
    return int(app.exec())


def _write_outputs(window: Any, out_dir: Path, step: Step | None) -> int:
    from core.locate import write_result_json

    out_dir.mkdir(parents=True, exist_ok=True)
    result = window.flow.result
    if result is not None:
        write_result_json(result, out_dir / "result.json")
    shot = out_dir / "screenshot.png"
    window.view.render_now()
    window.grab().save(str(shot))
    errors = [m for _, m in window.reporter.history]
    if step == Step.DONE:
        code = EXIT_OK
        print(
            f"truckloc demo: located the truck, {result.length:.2f} m x {result.width:.2f} m; "
            f"the arm sampled all {window.flow.done_count} points"
        )
    elif step == Step.REFUSED:
        code = EXIT_REFUSED
        print(f"truckloc demo: refused: {result.error}")
    else:
        code = EXIT_DEVICE
        print("truckloc demo: did not complete: " + (errors[-1] if errors else "timed out"))
    print(f"  result:     {out_dir / 'result.json' if result is not None else '(none)'}")
    print(f"  screenshot: {shot}")
    return code

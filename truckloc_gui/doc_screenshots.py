"""The screenshots in docs/: the window at 1600 x 960 on a simulated truck with tarp bows and a
ladder, located, refused, and in technician mode with a sampling preview, made by the window's
own code so they show what an operator sees. ``python -m truckloc_gui.doc_screenshots DIR``
(under a display: ``xvfb-run -a``)."""

from __future__ import annotations

import copy
import os
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

SIZE = (1600, 960)
SCENE = ("random", 9105, ("tarp-bows", "ladder"))  # a truck the method passes at 30 % density
NAMES = ("located.png", "refused.png", "preview.png")


def make_screenshots(out_dir: Path) -> list[Path]:
    """Write NAMES into ``out_dir``; the history and settings live in a temporary folder."""
    from PySide6.QtCore import QSettings

    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        old_db = os.environ.get("TRUCKLOC_DB")
        os.environ["TRUCKLOC_DB"] = str(Path(tmp) / "history.sqlite3")
        QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, tmp)
        try:
            return _shoot(out_dir, Path(tmp))
        finally:
            if old_db is None:
                os.environ.pop("TRUCKLOC_DB", None)
            else:
                os.environ["TRUCKLOC_DB"] = old_db


def _shoot(out_dir: Path, tmp: Path) -> list[Path]:
    import numpy as np

    from core.locate import locate
    from core.site import load_site, save_site
    from hardware.sim import make_scene, simulate_scan
    from truckloc_gui.app import make_app
    from truckloc_gui.controllers.flow import Step
    from truckloc_gui.main_window import MainWindow

    app = make_app()
    w = MainWindow(dialogs=False)
    w.resize(*SIZE)
    w.show()
    pump = _pump(app)
    pump(lambda: w.isVisible())
    truck, seed, hard = SCENE
    sim = simulate_scan(make_scene(truck, seed, hard=hard), density=0.3)
    site = copy.deepcopy(sim.site)
    site.arm.transform = np.eye(4)
    site.sampling.pattern, site.sampling.count, site.sampling.seed = "stratified", 5, 11
    path = tmp / "site.toml"
    save_site(site, path)
    w.set_site(load_site(path), path)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    w.operator.truck_id_edit.setText("ZJ-A 12345")
    shots: list[Path] = []
    try:
        located = locate(sim.cloud, w.site)
        _show(w, located, Step)
        shots.append(_grab(w, out_dir / NAMES[0], pump))
        refusing = copy.deepcopy(w.site)
        refusing.method.max_length = round(located.length - 0.5, 1)  # refused, outline found
        _show(w, locate(sim.cloud, refusing), Step)
        shots.append(_grab(w, out_dir / NAMES[1], pump))
        _show(w, locate(sim.cloud, w.site), Step)
        w.records.sign_in_with("Tess", "2468")
        w.unlock_technician = lambda: True  # type: ignore[method-assign]
        w.toggle_technician()
        w.technician.setCurrentWidget(w.technician.settings)
        w.technician.settings.count.setValue(9)
        pump(lambda: w.operator.previewing and not w.preview_ctl.busy)
        shots.append(_grab(w, out_dir / NAMES[2], pump))
        w.technician.settings.cancel_button.click()
    finally:
        w.close()
        app.processEvents()
    return shots


def _show(w: object, result: object, step: object) -> None:
    w.flow.go(step.LOCATING)  # type: ignore[attr-defined]
    w.locate_ctl.result.emit(result)  # type: ignore[attr-defined]


def _grab(w: object, path: Path, pump: Callable[..., None]) -> Path:
    pump(lambda: False, seconds=0.5)
    w.view.render_now()  # type: ignore[attr-defined]
    if not w.grab().save(str(path)):  # type: ignore[attr-defined]
        raise OSError(f"could not write {path}")
    return path


def _pump(app: object) -> Callable[..., None]:
    def pump(done: Callable[[], bool], seconds: float = 20.0) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end and not done():
            app.processEvents()  # type: ignore[attr-defined]
            time.sleep(0.02)

    return pump


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    out = Path(args[0] if args else "docs")
    for p in make_screenshots(out):
        print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

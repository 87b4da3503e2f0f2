"""``truckloc-gui``: the station's window, on the simulated station out of the box or on the
real one by choosing its station file; ``run_demo`` runs the operator flow headless too."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from PySide6.QtWidgets import QApplication

from core.errors import TruckLocError


def make_app(argv: Sequence[str] = ()) -> QApplication:
    """The one QApplication, themed and translated by the language preference."""
    from truckloc_gui import prefs
    from truckloc_gui.i18n import install_translators, resolve_language
    from truckloc_gui.theme import apply_theme

    app = QApplication.instance()
    if app is None:
        app = QApplication([sys.argv[0] if sys.argv else "truckloc-gui", *argv])
    assert isinstance(app, QApplication)
    app.setOrganizationName(prefs.ORGANIZATION)
    app.setApplicationName(prefs.APPLICATION)
    apply_theme(app)
    if not getattr(app, "_truckloc_translators", None):
        app._truckloc_translators = install_translators(app, resolve_language(prefs.language()))  # type: ignore[attr-defined]
    from truckloc_gui import gui_gc

    gui_gc.install(app)
    return app


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="truckloc-gui", description="The truckloc station window.")
    p.add_argument("--station", type=Path, help="station file (default: the simulated station)")
    p.add_argument("--site", type=Path, help="site file (default: the station's)")
    p.add_argument("--scan", type=Path, help="open this recorded scan at start")
    p.add_argument("--lang", choices=("en", "zh_CN"), help="user-interface language (saved)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Open the window; errors while starting are one line, never a traceback."""
    args = build_parser().parse_args(argv)
    if args.lang:
        from truckloc_gui import prefs

        prefs.set_language(args.lang)
    app = make_app()
    from truckloc_gui.errors_ui import setup_logging
    from truckloc_gui.main_window import MainWindow
    from truckloc_gui.session import open_station

    setup_logging()
    window = MainWindow()
    window.reporter.install()
    try:
        open_station(window, args.station, site_path=args.site)
    except TruckLocError as err:
        window.reporter.report(err)
    if args.scan:
        window.open_scan(args.scan)
    window.show()
    return int(app.exec())


def _ensure_display() -> object | None:
    """VTK needs an X display: start a virtual one (Xvfb) when there is none."""
    if os.environ.get("DISPLAY") and os.environ.get("QT_QPA_PLATFORM", "xcb") != "offscreen":
        return None
    from pyvirtualdisplay import Display

    display = Display(visible=False, size=(1600, 1000), color_depth=24)
    display.start()
    os.environ["QT_QPA_PLATFORM"] = "xcb"
    return display


def run_demo(out_dir: Path, *, headless: bool) -> int:
    """Scan, locate and sample one simulated truck through the window's own buttons.

    Headless, it writes ``result.json`` and ``screenshot.png`` to ``out_dir``, prints a summary
    and returns 0 when every point was sampled, 3 when the truck was refused, 4 on a device error.
    With a display it then leaves the window open.
    """
    display = _ensure_display() if headless else None
    try:
        from truckloc_gui.demo import run_flow

        return run_flow(Path(out_dir), headless=headless, make_app=make_app)
    finally:
        if display is not None:
            display.stop()  # type: ignore[attr-defined]


if __name__ == "__main__":
    sys.exit(main())

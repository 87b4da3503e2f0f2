"""GUI test fixtures: a real window under Xvfb (pytest-xvfb), settings in a temp folder, and a
check that no worker thread, timer or VTK object outlives the test."""

from __future__ import annotations

import gc
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
from PySide6.QtCore import QSettings, QTimer

from truckloc_gui.controllers.jobs import Job


@pytest.fixture(autouse=True)
def _isolated_settings(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, str(tmp_path / "cfg"))
    monkeypatch.setenv("TRUCKLOC_DB", str(tmp_path / "history.sqlite3"))
    yield


@pytest.fixture
def window(qtbot, qapp):  # type: ignore[no-untyped-def]
    from truckloc_gui.app import make_app
    from truckloc_gui.main_window import MainWindow

    make_app()
    threads_before = {t.ident for t in threading.enumerate()}
    w = MainWindow(dialogs=False)
    w.resize(1400, 880)
    w.show()
    qtbot.waitExposed(w)
    yield w
    w.close()
    qapp.processEvents()
    assert Job.running() == [], "a worker thread outlived the test"
    timers = [t for t in w.findChildren(QTimer) if t.isActive()]
    assert timers == [], f"timers still running: {timers}"
    assert w.view.plotter.render_window is None, "the VTK render window was not freed"
    extra = [
        t
        for t in threading.enumerate()
        if t.ident not in threads_before and t.is_alive() and not t.daemon
    ]
    assert extra == [], f"threads outlived the test: {extra}"
    w.deleteLater()
    qapp.processEvents()
    del w
    gc.collect()  # the window's VTK objects finalized here, never later in some worker thread


@pytest.fixture
def english_after(qapp) -> Iterator[None]:  # type: ignore[no-untyped-def]
    """The application is shared by every test: leave it in English."""
    yield
    from truckloc_gui.i18n import install_translators

    install_translators(qapp, "en")

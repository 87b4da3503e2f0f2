"""The README's first command without a display: run_demo drives the window's own buttons on
the simulated station and writes the contract's result JSON and a screenshot."""

from __future__ import annotations

import json

import pytest
from PySide6.QtGui import QImage

from truckloc_gui.controllers.jobs import Job


@pytest.mark.slow
def test_run_demo_headless_writes_result_and_screenshot(qapp, tmp_path, capsys):  # type: ignore[no-untyped-def]
    from truckloc_gui.app import run_demo

    code = run_demo(tmp_path, headless=True)
    out = capsys.readouterr().out
    assert code == 0, out
    result = json.loads((tmp_path / "result.json").read_text())
    assert result["ok"] is True and result["schema_version"] == 1
    assert 12.0 < result["length"] < 14.0 and 2.2 < result["width"] < 2.9
    assert len(result["sampling_points_arm"]) == len(result["sampling_points"]) > 0
    img = QImage(str(tmp_path / "screenshot.png"))
    assert img.width() >= 1200 and img.height() >= 800
    assert "the arm sampled all" in out
    assert Job.running() == []

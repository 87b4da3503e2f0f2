"""The technician's station check page: run in a worker on the simulated station, every step
listed as it completes, all passing; the report saved as JSON, text and PDF."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from hardware.station_settings import Station


def test_station_check_page_runs_the_check_in_a_worker(window, qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    st = Station()
    st.sim = dataclasses.replace(st.sim, density=0.3, realtime=0.0)
    window.station = st
    window.unlock_technician = lambda: True
    window.toggle_technician()
    tab = window.technician.check
    window.technician.setCurrentWidget(tab)
    tab.run_check()
    assert tab.running and not tab.run_button.isEnabled()  # the window is not waiting on it
    qtbot.waitUntil(lambda: tab.report is not None, timeout=120_000)
    outcomes = [tab.steps.item(i).text().split()[0] for i in range(tab.steps.count())]
    assert len(outcomes) == 18 and outcomes.count("PASS") == 18
    assert "All steps passed" in tab.summary.text()
    window.records.sign_in_with("Li Wei", "4821")  # the document names who ran the check
    paths = tab.save_to(tmp_path / "report")
    assert [p.name for p in paths] == ["station-check.json", "station-check.txt",
                                       "station-check.pdf"]  # fmt: skip
    saved = json.loads(paths[0].read_text())
    assert saved["ok"] is True and saved["technician"] == "Li Wei"
    assert "technician Li Wei" in paths[1].read_text()


def test_station_check_page_without_a_station_says_so(window) -> None:  # type: ignore[no-untyped-def]
    window.station = None
    tab = window.technician.check
    tab.run_check()
    assert not tab.running and "No station file" in tab.summary.text()

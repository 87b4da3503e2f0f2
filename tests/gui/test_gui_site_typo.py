"""A site file with a typo opened with the station: the next action says there is no usable site
(the one-line reason, and where a technician loads one) and Scan is not the highlighted step;
loading a good site brings Scan back."""

from __future__ import annotations

from pathlib import Path

import pytest
from guihelpers import fast_station, passing_sim

from core.errors import InputError
from core.site import save_site
from truckloc_gui.controllers.flow import Step
from truckloc_gui.session import open_station
from truckloc_gui.widgets.operator_panel import PRIMARY_STYLE


def test_site_with_a_typo_is_the_next_action_not_scan(window, qtbot, tmp_path: Path):  # type: ignore[no-untyped-def]
    _seed, sim = passing_sim()
    good = tmp_path / "site.toml"
    save_site(sim.site, good)
    text = good.read_text()
    assert "margin = " in text
    bad = tmp_path / "typo.toml"
    bad.write_text(text.replace("margin = ", "margn = ", 1))
    window.flow.go(Step.READY, window.tr("Waiting for a truck."))
    with pytest.raises(InputError, match="margn"):
        open_station(window, station=fast_station(), site_path=bad)
    assert window.site is None
    line = window.operator.status_line.text()
    assert line.startswith("No usable site file (")
    assert "margn: unknown key; did you mean 'margin'?" in line
    assert "Technician mode → Files → Load site file..." in line
    assert window.operator.scan_button.styleSheet() != PRIMARY_STYLE
    window.load_site(good)
    assert window.site is not None
    assert window.operator.scan_button.styleSheet() == PRIMARY_STYLE
    assert "No usable site file" not in window.operator.status_line.text()

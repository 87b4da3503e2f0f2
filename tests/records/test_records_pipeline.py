"""The records fed by the real pipeline: a simulated truck, located, recorded, reported and used
for a verification."""

from __future__ import annotations

from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
from pypdf import PdfReader

from core.formats import load_cloud
from core.locate import locate
from hardware.sim import make_scene, simulate_scan, write_outputs
from hardware.sim.scene import LEGACY
from records import get_run, list_verifications, record_run
from records.database import HistoryDatabase
from records.report import cloud_site_xyz, render_report
from truckloc_gui.widgets.verification import VerificationDialog


@pytest.fixture(scope="module")
def scanned(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    # pinned to the flat load and the old parking: a located run to record, not a load test
    sim = simulate_scan(make_scene("table1-1", seed=0, **LEGACY), density=0.3, seed=0)
    return write_outputs(sim, tmp_path_factory.mktemp("sim"))


def test_located_run_recorded_and_reported(
    scanned: dict[str, Path], sqlite_db: HistoryDatabase, tmp_path: Path
) -> None:
    from core.site import load_site

    cloud = load_cloud(scanned["scan"])
    result = locate(cloud, load_site(scanned["site"]))
    assert result.ok
    run_id = record_run(
        sqlite_db,
        result,
        station="sim",
        site_text=scanned["site"].read_text(),
        site_path=scanned["site"],
        scan_path=scanned["scan"],
        decision="refused",
        operator="Ann",
        started_at=datetime.now(UTC),
    )
    rec = get_run(sqlite_db, run_id)
    expected = result.to_json_dict()
    assert rec.result == expected
    assert rec.length == pytest.approx(result.length, abs=1e-4) and rec.seed == result.seed
    np.testing.assert_allclose(rec.overlay["safe_zone"], result.overlay["safe_zone"])
    site_xyz = cloud_site_xyz(rec, cloud.xyz[:1000])
    assert site_xyz is not None
    np.testing.assert_allclose(site_xyz, result.levelling.to_site(cloud.xyz[:1000]), atol=1e-9)
    out = render_report(rec, tmp_path / "run.pdf")
    page = PdfReader(out).pages[0]
    assert len(page.images) >= 1
    assert f"Length {result.length:.2f} m" in page.extract_text()


def test_verification_from_a_scan_file(
    scanned: dict[str, Path], sqlite_db: HistoryDatabase, qtbot
) -> None:
    sqlite_db.set_technician_pin("Tech", "2468")
    tech = sqlite_db.authenticate("Tech", "2468")
    dlg = VerificationDialog(sqlite_db, tech)
    qtbot.addWidget(dlg)
    dlg.reference.setText("table1-1")
    dlg.tape_length.setValue(12.958)
    dlg.tape_width.setValue(2.544)
    dlg.use_scan.setChecked(True)
    dlg.scan_path.setText(str(scanned["scan"]))
    dlg.site_path.setText(str(scanned["site"]))
    dlg.measure()
    assert dlg.error_label.text() == "" and dlg.record_button.isEnabled()
    v = dlg.record()
    assert v is not None and v.scan_path == str(scanned["scan"]) and v.run_id is None
    assert v.deviation == pytest.approx(
        max(abs(v.measured_length - 12.958), abs(v.measured_width - 2.544))
    )
    assert v.passed == (v.deviation <= 0.098)
    assert list_verifications(sqlite_db)[0].id == v.id

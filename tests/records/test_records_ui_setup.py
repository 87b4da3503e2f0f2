"""The records' station settings, the simulated station's own history and the records'
translations: what the window's records need before any run is made."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from PySide6.QtCore import QSettings

from core.errors import SiteError
from hardware.station import default_station_path, load_station
from truckloc_gui.records_view.location import history_location


@pytest.fixture(autouse=True)
def _isolated(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """Settings and the default history in a temp folder: never the user's own."""
    QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, str(tmp_path / "cfg"))
    monkeypatch.setenv("TRUCKLOC_DB", str(tmp_path / "default" / "history.sqlite3"))
    yield


def test_station_records_table(tmp_path: Path) -> None:
    path = tmp_path / "station.toml"
    path.write_text(
        '[records]\nurl = "postgresql://u@depot/truckloc"\nkeep_scans = false\n'
        'station = "lane-2"\nscan_dir = "/srv/scans"\n'
    )
    st = load_station(path)
    loc = history_location(st, path)
    assert loc.url == "postgresql+psycopg://u@depot/truckloc"
    assert (loc.keep_scans, loc.station, loc.scan_dir) == (False, "lane-2", "/srv/scans")
    default = history_location(load_station(tmp_path / "station.toml"), None)
    assert default.station == "lane-2"
    path.write_text("[records]\nurl = ''\n\nkeep_scans = 'no'\n")
    with pytest.raises(SiteError, match=r"line 4: \[records\] keep_scans: must be true or false"):
        load_station(path)
    path.write_text("[lidar]\nsource = 'udp'\n[records]\n")
    loc = history_location(load_station(path), path)
    assert loc.station == "station" and loc.url.endswith("default/history.sqlite3")


def test_simulated_station_keeps_its_own_history(monkeypatch: pytest.MonkeyPatch) -> None:
    from records.database import default_data_dir

    monkeypatch.delenv("TRUCKLOC_DB")
    sim = history_location(load_station(default_station_path()), default_station_path())
    assert sim.url == f"sqlite:///{(default_data_dir() / 'history-sim.sqlite3').resolve()}"
    assert sim.station == "station_sim" and sim.keep_scans


def test_records_translation_ships(qapp) -> None:  # type: ignore[no-untyped-def]
    from PySide6.QtCore import QTranslator

    from truckloc_gui.i18n import I18N_DIR
    from truckloc_gui.i18n_zh import ZH_CN

    t = QTranslator()
    assert t.load(str(I18N_DIR / "truckloc_zh_CN.qm"))
    assert t.translate("RecordsUi", "History") == ZH_CN["History"]
    assert t.translate("PastRuns", "sent") == ZH_CN["sent"]  # RecordsUi finds it by its MRO
    assert (
        t.translate("VerificationBanner", "Verification due since ")
        == ZH_CN["Verification due since "]
    )
    # the window's dialog subclass finds its base class's texts (PySide6 tries each class)
    from truckloc_gui.i18n import install_translators
    from truckloc_gui.records_view.verify import WindowVerificationDialog

    install_translators(qapp, "zh_CN")
    try:
        assert WindowVerificationDialog.tr("Measure") == ZH_CN["Measure"]
    finally:
        install_translators(qapp, "en")


def test_truck_id_texts_are_translated(qapp) -> None:  # type: ignore[no-untyped-def]
    from PySide6.QtCore import QTranslator

    from truckloc_gui.i18n import I18N_DIR
    from truckloc_gui.i18n_zh import ZH_CN

    t = QTranslator()
    assert t.load(str(I18N_DIR / "truckloc_zh_CN.qm"))
    texts = [
        ("OperatorPanel", k)
        for k in ZH_CN
        if k.startswith(("Truck id:", "The truck id")) or k == "registration or ticket number"
    ]
    texts += [("HistoryModel", "Truck id"), ("HistoryWidget", "truck id")]
    assert len(texts) == 6
    assert [t.translate(c, k) for c, k in texts] == [ZH_CN[k] for _, k in texts]
    assert t.translate("WindowFrame", "Top view") == ZH_CN["Top view"]  # the window's kept

"""One technician identity: technician mode opens for a technician signed in with their own
name and PIN from the history (scrypt), the same name audits what they save; a wrong PIN keeps
it locked; the window's old QSettings PIN is migrated once into a technician account."""

from __future__ import annotations

import hashlib
import os

from PySide6.QtCore import QTimer

from core.site import GroundConfig, RoiConfig, Site, load_site, save_site
from records import list_audit
from truckloc_gui import prefs
from truckloc_gui.records_view.technician import MIGRATED_NAME

PATCH = [[-3.0, -5.0, -3.0], [-3.0, 8.0, -3.0], [-1.0, 8.0, -3.0]]
ROI = [[0.0, -4.0, -3.0], [10.0, -4.0, -3.0], [10.0, 4.0, -3.0], [0.0, 4.0, -3.0]]


def _site_file(window, tmp_path):  # type: ignore[no-untyped-def]
    path = tmp_path / "site.toml"
    save_site(Site(ground=GroundConfig(patch=PATCH), roi=RoiConfig(corners=ROI)), path)
    window.load_site(path)
    return path


def _answer(window, name: str, pin: str, repeat: str | None = None, check=None) -> list[str]:  # type: ignore[no-untyped-def]
    """Fill the sign-in dialog when it opens (it runs modal inside toggle_technician); returns
    the dialog's error line after OK (it stays open on a wrong PIN and is cancelled then)."""
    said: list[str] = []

    def fill() -> None:
        d = window.records.sign_in_dialog
        if d is None:
            QTimer.singleShot(20, fill)
            return
        if check is not None:
            check(d)
        d.name.setText(name)
        d.pin.setText(pin)
        if repeat is not None:
            d.repeat.setText(repeat)
        if d.sign_in() is None:
            said.append(d.error_label.text())
            d.reject()

    QTimer.singleShot(50, fill)
    return said


def _old_window_pin(pin: str) -> str:
    """The QSettings hash the window wrote before technician accounts (salt$digest)."""
    salt = os.urandom(16)
    digest = hashlib.scrypt(pin.encode(), salt=salt, n=2**14, r=8, p=1, dklen=32)
    return f"{salt.hex()}${digest.hex()}"


def test_technician_signs_in_to_technician_mode_and_saves_under_that_name(window, tmp_path):  # type: ignore[no-untyped-def]
    w, ui = window, window.records
    ui.interactive = True  # this window has no message boxes; the sign-in dialog is tested here
    path = _site_file(w, tmp_path)
    notes: list[str] = []
    _answer(w, "Tess", "2468", "2468", check=lambda d: notes.append(d.note.text()))
    w.toggle_technician()
    assert w.tech_dock.isVisible() and w.tech_action.isChecked()
    assert ui.technician is not None and ui.technician.name == "Tess"
    assert "1234" in notes[0]  # no old window PIN was ever set: said once, at first sign-in
    # the save asks for no second PIN: the technician in technician mode signs it
    w.technician.settings.count.setValue(9)
    w.technician.settings.apply_button.click()
    w.technician.files.save_site_button.click()
    assert load_site(path).sampling.count == 9
    changes = [e for e in list_audit(ui.db) if e.action == "site-change"]
    assert [(e.key, e.new, e.who) for e in changes] == [("sampling.count", 9, "Tess")]
    # leaving technician mode signs out; a wrong PIN keeps it locked
    w.toggle_technician()
    assert not w.tech_dock.isVisible() and ui.technician is None
    said = _answer(w, "Tess", "0000")
    w.toggle_technician()
    assert said == ["wrong technician name or PIN"]
    assert not w.tech_dock.isVisible() and not w.tech_action.isChecked()
    assert ui.technician is None
    _answer(w, "Tess", "2468")
    w.toggle_technician()
    assert w.tech_dock.isVisible() and ui.technician.name == "Tess"


def test_old_window_pin_becomes_a_technician_account_once(window, tmp_path):  # type: ignore[no-untyped-def]
    w, ui = window, window.records
    ui.interactive = True
    settings = prefs.settings()
    settings.setValue("technician/pin_hash", _old_window_pin("4711"))
    settings.sync()
    path = _site_file(w, tmp_path)
    notes: list[str] = []
    _answer(w, MIGRATED_NAME, "4711", check=lambda d: notes.append(d.note.text()))
    w.toggle_technician()
    assert w.tech_dock.isVisible() and ui.technician.name == MIGRATED_NAME
    assert f"'{MIGRATED_NAME}'" in notes[0]
    assert not prefs.settings().contains("technician/pin_hash")  # the old PIN is gone
    assert not prefs.legacy_pin_pending()
    pins = [e for e in list_audit(ui.db) if e.action == "pin"]
    assert [(e.who, e.new) for e in pins] == [(MIGRATED_NAME, "(migrated from the window's PIN)")]
    w.technician.settings.count.setValue(7)
    w.technician.settings.apply_button.click()
    w.save_site(path)
    changes = [e for e in list_audit(ui.db) if e.action == "site-change"]
    assert [(e.key, e.who) for e in changes] == [("sampling.count", MIGRATED_NAME)]
    # the same computer later: nothing is migrated again, and the dialog says nothing more
    w.toggle_technician()
    settings.setValue("technician/pin_hash", _old_window_pin("1111"))
    settings.sync()
    seen: list[bool] = []
    _answer(w, MIGRATED_NAME, "1111", check=lambda d: seen.append(hasattr(d, "note")))
    w.toggle_technician()
    assert seen == [False] and not w.tech_dock.isVisible()
    assert len([e for e in list_audit(ui.db) if e.action == "pin"]) == 1


def test_the_one_time_note_is_said_in_the_language_the_dialog_opens_in(
    window, qtbot, tmp_path, english_after
):  # type: ignore[no-untyped-def]
    from guihelpers import switch_language

    from truckloc_gui.i18n_zh import ZH_CN

    w, ui = window, window.records
    _site_file(w, tmp_path)
    ui.interactive = False
    assert ui.sign_in() is None  # asked once in English: the one-time note is kept for later
    switch_language(w, qtbot, "zh_CN")
    ui.interactive = True
    notes: list[str] = []
    _answer(w, "Tess", "2468", "2468", check=lambda d: notes.append(d.note.text()))
    w.toggle_technician()
    english = (
        "Technician mode now opens with a technician account of the history; the old "
        "window PIN (1234) no longer works. Create the first account here."
    )
    assert notes == [ZH_CN[english]]

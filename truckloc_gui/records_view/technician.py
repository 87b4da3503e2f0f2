"""The technician in the records: signed in by name and PIN, the site saved through the audit
trail under that name, the verification dialog opened for them (a mixin of ``RecordsUi``)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QCoreApplication, Slot

from core.errors import InputError, TruckLocError
from records import Actor, HistoryDatabase, save_site_audited
from truckloc_gui import prefs
from truckloc_gui.files import save_with_backup
from truckloc_gui.records_view.verify import WindowVerificationDialog
from truckloc_gui.widgets.signin import TechnicianSignInDialog


class TechnicianRecords:
    """Sign-in, audited site saves, verification; mixed into RecordsUi (a QObject)."""

    def sign_in_with(self, name: str, pin: str) -> Actor:
        """Sign a technician in without the dialog (scripts, tests); the first one is created,
        as the dialog does. Raises PermissionDeniedError on a wrong name or PIN."""
        db, _ = self.database()
        if db is None:
            raise InputError("no history is open")
        self.migration_note = migrate_window_pin(db) or self.migration_note
        if not db.has_technician():
            db.set_technician_pin(name, pin)
        self.technician = db.authenticate(name, pin)
        self._show_technician()
        return self.technician

    def sign_in(self, *, another: bool = False) -> Actor | None:
        """The signed-in technician, asking for a name and PIN when there is none (or when
        ``another`` technician takes over)."""
        db, _ = self.database()
        if db is None:
            return None
        if not another and self.technician is not None and db.is_technician(self.technician):
            return self.technician
        self.migration_note = migrate_window_pin(db) or self.migration_note
        if not self.interactive:
            self.window.statusBar().showMessage(
                self.tr("Sign in as a technician first (Records tab of technician mode)."), 8000
            )
            return None
        note = self.migration_note() if self.migration_note is not None else ""
        dialog = TechnicianSignInDialog(db, self.window, note=note)
        self.sign_in_dialog = dialog
        if dialog.exec() and dialog.actor is not None:
            self.technician = dialog.actor
            self.migration_note = None  # said once, to the first who signs in
        self.sign_in_dialog = None
        self._show_technician()
        return self.technician

    @Slot(str)
    def change_own_pin(self, pin: str) -> None:
        """The signed-in technician's new PIN, in the history (audited)."""
        db, tech = self.db, self.technician
        if db is None or tech is None:
            self.window.statusBar().showMessage(self.tr("Sign in as a technician first."), 8000)
            return
        try:
            db.set_technician_pin(tech.name, pin, by=tech)
        except TruckLocError as err:
            self.window.reporter.report(err)
            return
        self.technician = db.authenticate(tech.name, pin)
        self.window.statusBar().showMessage(self.tr("PIN of %s changed.") % tech.name, 8000)

    def save_site(self, path: Path | None) -> None:
        """The window's site save, with the changes audited under the technician's name."""
        w = self.window
        if w.site is None:
            return
        if path is None:
            w.save_site_as_dialog()
            return
        db, _ = self.database()
        if db is None:
            w.reporter.report(
                InputError(self.tr("The site was not saved: no history to audit it."))
            )
            return
        tech = self.sign_in()
        if tech is None:
            w.statusBar().showMessage(
                self.tr("Site not saved: a technician must sign in with a name and PIN."), 8000
            )
            return
        site = w.site
        try:
            changes: list[Any] = []
            save_with_backup(path, lambda p: changes.extend(save_site_audited(db, tech, site, p)))
        except (OSError, TruckLocError) as err:
            w.reporter.report(err)
            return
        w.set_site(site, Path(path))
        w.statusBar().showMessage(
            self.tr("Site saved to %s by %s; %d change(s) audited (previous kept as .bak)")
            % (path, tech.name, len(changes)),
            8000,
        )

    def save_site_sampling(self, path: Path, sampling: Any) -> list[Any] | None:
        """Only the site file's [sampling] replaced by ``sampling`` (every other table as the
        file has it, comments kept), audited under the technician's name; None when not saved
        (the reason is said)."""
        import copy

        from core.site import load_site

        w = self.window
        db, _ = self.database()
        if db is None:
            w.reporter.report(
                InputError(self.tr("The site was not saved: no history to audit it."))
            )
            return None
        tech = self.sign_in()
        if tech is None:
            w.statusBar().showMessage(
                self.tr("Site not saved: a technician must sign in with a name and PIN."), 8000
            )
            return None
        try:
            on_disk = load_site(path)
            on_disk.sampling = copy.deepcopy(sampling)
            changes: list[Any] = []
            save_with_backup(
                path, lambda p: changes.extend(save_site_audited(db, tech, on_disk, p))
            )
        except (OSError, TruckLocError) as err:
            w.reporter.report(err)
            return None
        return changes

    def open_verification(self, *, from_history: bool = False) -> WindowVerificationDialog | None:
        """The verification dialog, filled from the located truck (unless ``from_history``) or
        the run selected in the history."""
        tech = self.sign_in()
        db = self.db
        if tech is None or db is None:
            return None
        w = self.window
        dialog = WindowVerificationDialog(db, tech, parent=w)
        result = w.flow.result
        selected = self.selected_run_id()
        if (selected is None or not from_history) and result is not None and result.ok:
            source = getattr(w.flow.cloud, "source", None)
            dialog.use_current(
                result.length,
                result.width,
                run_id=self._result_runs.get(id(result)),
                scan_path=source,
                site_path=str(w.site_path) if w.site_path else None,
            )
        elif selected is not None:
            dialog.run_id.setValue(selected)
        dialog.verified.connect(self._on_verified)
        self.verification_dialog = dialog
        dialog.open()
        return dialog

    @Slot(object)
    def _on_verified(self, v: Any) -> None:
        self.update_banner()
        verdict = self.tr("PASS") if v.passed else self.tr("FAIL")
        self.window.statusBar().showMessage(
            self.tr("Verification recorded: %s, deviation %.1f cm.") % (verdict, v.deviation * 100),
            10000,
        )


MIGRATED_NAME = "technician"  # the account the window's old PIN becomes


def migrate_window_pin(db: HistoryDatabase) -> Callable[[], str] | None:
    """Once per computer: the window's old technician PIN (QSettings) becomes the history's
    first technician account, or is retired when the history has technicians already.
    Returns what to tell whoever signs in next, said in the language of that moment (None
    when there was nothing to do)."""
    if not prefs.legacy_pin_pending():
        return None
    legacy = prefs.legacy_pin_hash()
    if db.has_technician():
        prefs.retire_legacy_pin()
        return _note_own_accounts
    if legacy is None:
        prefs.retire_legacy_pin()
        return _note_create_first
    db.adopt_technician(MIGRATED_NAME, legacy)
    prefs.retire_legacy_pin()
    return _note_pin_adopted


def _note_own_accounts() -> str:
    return QCoreApplication.translate(
        "TechnicianRecords",
        "Technician mode now opens with your own name and PIN from the history; the "
        "window's old PIN no longer works.",
    )


def _note_create_first() -> str:
    return QCoreApplication.translate(
        "TechnicianRecords",
        "Technician mode now opens with a technician account of the history; the old "
        "window PIN (1234) no longer works. Create the first account here.",
    )


def _note_pin_adopted() -> str:
    return (
        QCoreApplication.translate(
            "TechnicianRecords",
            "The window's technician PIN is now the PIN of the account '%s': sign in with that "
            "name and your old PIN, then give each technician an account of their own.",
        )
        % MIGRATED_NAME
    )

"""The technician in the records: signed in by name and PIN, the site saved through the audit
trail under that name, the verification dialog opened for them (a mixin of ``RecordsUi``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtCore import Slot

from core.errors import InputError, TruckLocError
from records import Actor, save_site_audited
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
        if not db.has_technician():
            db.set_technician_pin(name, pin)
        self.technician = db.authenticate(name, pin)
        self._show_technician()
        return self.technician

    def sign_in(self) -> Actor | None:
        """The signed-in technician, asking for a name and PIN when there is none."""
        db, _ = self.database()
        if db is None:
            return None
        if self.technician is not None and db.is_technician(self.technician):
            return self.technician
        if not self.interactive:
            self.window.statusBar().showMessage(
                self.tr("Sign in as a technician first (Records tab of technician mode)."), 8000
            )
            return None
        dialog = TechnicianSignInDialog(db, self.window)
        self.sign_in_dialog = dialog
        if dialog.exec() and dialog.actor is not None:
            self.technician = dialog.actor
        self.sign_in_dialog = None
        self._show_technician()
        return self.technician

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

"""The verification dialog opened from the window: it can take the truck just located, so a
technician scans the reference truck, locates it and records the check without leaving."""

from __future__ import annotations

from truckloc_gui.widgets.verification import VerificationDialog


class WindowVerificationDialog(VerificationDialog):
    """``VerificationDialog`` that also accepts the window's current located result."""

    def use_current(
        self,
        length: float,
        width: float,
        *,
        run_id: int | None = None,
        scan_path: str | None = None,
        site_path: str | None = None,
    ) -> None:
        """Measured values from the current result (its run when already recorded)."""
        if run_id is not None:
            self.use_run.setChecked(True)
            self.run_id.setValue(run_id)
        else:
            self.use_scan.setChecked(True)
            self.scan_path.setText(scan_path or "")
            self.site_path.setText(site_path or "")
        self._measured, self._run_id = (float(length), float(width)), run_id
        self.measured_label.setToolTip(self.tr("from the truck located in the window"))
        self._show_result()

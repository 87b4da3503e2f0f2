"""The technician's live preview of the sampling settings on the last located truck, and their
Apply (written into the site file's [sampling]) or Cancel (a mixin of ``MainWindow``). While a
preview shows, Send is disabled: the arm only ever gets the located result's own plan."""

from __future__ import annotations

from typing import Any

import numpy as np
from PySide6.QtCore import Slot

from truckloc_gui.controllers.flow import Step
from truckloc_gui.controllers.preview import PreviewController, PreviewOutcome, outline_of
from truckloc_gui.i18n import translate_message
from truckloc_gui.overlays import draw_preview, end_preview_drawing, lift

PREVIEW_STEPS = (Step.PASSED, Step.REFUSED)  # a located truck not being sampled


class WindowPreview:
    """Mixed into MainWindow; ``previewing`` is True while the form differs from the site."""

    def _build_preview(self) -> None:
        self.previewing = False
        self.preview_ctl = PreviewController(self)
        s = self.technician.settings
        s.sampling_changed.connect(self.refresh_preview)
        s.cancelled.connect(self.refresh_preview)
        s.applied.connect(self._on_settings_applied)  # after the panel's site_edited
        self.preview_ctl.planned.connect(self._on_preview)
        self.preview_ctl.failed.connect(self._on_preview_failed)
        self.flow.changed.connect(self._preview_follows_step)

    @Slot()
    def refresh_preview(self) -> None:
        """Plan again with the form's [sampling] (debounced), or end the preview when the form
        says what the site says, technician mode is closed or no located truck is shown."""
        s = self.technician.settings
        if not self.tech_dock.isVisible() or not s.sampling_dirty():
            s.preview_note.setText("")
            self.end_preview()
            return
        result = self.flow.result
        if self.flow.step not in PREVIEW_STEPS or outline_of(result) is None:
            s.preview_note.setText(
                self.tr("Locate a truck to preview these settings on it before you apply them.")
            )
            self.end_preview()
            return
        self._set_previewing(True)
        cfg = s.edited_sampling()
        if cfg is None:  # the last preview is not left standing for settings it is not of
            self.preview_ctl.cancel()
            s.preview_note.setText(self.tr("No preview: correct the setting marked in red."))
            draw_preview(self.view, PreviewOutcome(result=result))
            self.operator.show_preview(
                None, None, self.tr("a sampling setting is not valid (technician mode).")
            )
            return
        import copy

        site = copy.deepcopy(self.site)
        site.sampling = cfg
        s.preview_note.setText(self.tr("Planning the preview on the last truck..."))
        self.preview_ctl.request(self.flow.cloud, site, result)

    def _set_previewing(self, on: bool) -> None:
        if on != self.previewing:
            self.previewing = on
            self._on_step(self.flow.step)  # Send follows
            if not on:
                self.operator.status_line.setText(self.flow.message)

    def preview_status(self) -> str:
        """The status line while a preview shows instead of the truck's plan; a refused truck
        is never sent, whatever the settings, so it is not offered."""
        if self.flow.step == Step.REFUSED:
            return self.tr(
                "A preview of new sampling settings is shown on this refused truck; it cannot be "
                "sent to the arm whatever the settings. Apply or Cancel them in technician mode."
            )
        return self.tr(
            "A preview of new sampling settings is shown: Apply or Cancel them in technician "
            "mode to see this truck's plan and send it."
        )

    @Slot(object)
    def _on_preview(self, outcome: Any) -> None:
        if not self.previewing or outcome.result is not self.flow.result:
            return
        draw_preview(self.view, outcome)
        s = self.technician.settings
        plan = outcome.plan
        if plan is None:
            r = outcome.reason
            reason = translate_message(r.id, dict(r.figures), r.text)
            self.operator.show_preview(None, None, reason)
            s.preview_note.setText(self.tr("Preview: these settings give no plan: %s") % reason)
            return
        points, heights = _preview_rows(self.site, outcome)
        self.operator.show_preview(points, heights, None)
        s.preview_note.setText(
            self.tr("Preview: %d point(s) on the last truck. Apply keeps these settings.")
            % len(points)
        )

    @Slot(object)
    def _on_preview_failed(self, err: BaseException) -> None:
        from truckloc_gui.i18n import error_text

        self.technician.settings.preview_note.setText(self.tr("No preview: %s") % error_text(err))

    @Slot(object)
    def _preview_follows_step(self, step: Step) -> None:
        if self.previewing and step not in PREVIEW_STEPS:
            self.end_preview()
        elif step in PREVIEW_STEPS and self.tech_dock.isVisible():
            self.refresh_preview()

    def end_preview(self) -> None:
        """The located truck's own plan back in the view and the table; Send as it was."""
        self.preview_ctl.cancel()
        if not self.previewing and not self.operator.previewing:
            return
        self.operator.end_preview()
        end_preview_drawing(self.view, self.flow.result)
        self._set_previewing(False)

    @Slot(object)
    def _on_site_edited(self, site: Any) -> None:
        """A technician's change (ground, ROI, arm, settings): in use at once, saved when they
        save the site."""
        self.set_site(site)
        self.site_status.setText(self.tr("site: %s (changed, not saved)") % self._site_label)
        self.refresh_preview()

    @Slot(object)
    def _on_settings_applied(self, site: Any) -> None:
        """Apply in the Settings tab (after ``_on_site_edited`` put the site in use): the site
        file's [sampling] is written when it differs from the form's, only that table."""
        from core.site import load_site, site_to_tables

        if self.site_path is None or not self.site_path.is_file():
            return
        try:
            on_disk = load_site(self.site_path)
        except Exception:  # an unreadable file is for Save site file to replace, said there
            return
        if on_disk.sampling == site.sampling:
            return
        if self.records.save_site_sampling(self.site_path, site.sampling) is None:
            return
        said = (
            self.tr("Sampling settings written to %s. Locate again to plan this truck with them.")
            if self.flow.result is not None
            else self.tr("Sampling settings written to %s.")
        )
        self.statusBar().showMessage(said % self.site_path.name, 8000)
        if site_to_tables(load_site(self.site_path)) == site_to_tables(self.site):
            self.site_status.setText(self.tr("site: %s") % self._site_label)


def _preview_rows(site: Any, outcome: Any) -> tuple[np.ndarray, np.ndarray]:
    """The preview's points (K, 3) and surface and depth limit (K, 2) for the table, in the
    frame the plan's own table uses: the arm's when it is calibrated, else the scanner's
    points beside site heights."""
    plan = outcome.plan
    ground = np.column_stack([plan.points, np.zeros(len(plan.points))])
    heights = np.column_stack([plan.surface_z, plan.depth_limit_z])
    if site.arm.transform is None:
        return lift(outcome.result, plan.points), heights
    t = np.asarray(site.arm.transform, dtype=np.float64)
    arm = ground @ t[:3, :3].T + t[:3, 3]
    surface = np.column_stack([plan.points, plan.surface_z]) @ t[:3, :3].T + t[:3, 3]
    limit = np.column_stack([plan.points, plan.depth_limit_z]) @ t[:3, :3].T + t[:3, 3]
    return arm, np.column_stack([surface[:, 2], limit[:, 2]])

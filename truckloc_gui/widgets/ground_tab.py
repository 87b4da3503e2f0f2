"""Ground calibration: click three or more ground points, see the fitted plane's tilt and RMS,
then accept it into the site or redo the picks."""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
from PySide6.QtCore import Signal, Slot
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QVBoxLayout, QWidget

from truckloc_gui.controllers.jobs import Job, JobOwner
from truckloc_gui.view3d import CloudView
from truckloc_gui.widgets.pick_panel import PickPanel


class GroundTab(QWidget):
    """``accepted`` carries the new GroundConfig once the technician accepts the fit."""

    accepted = Signal(object)
    failed = Signal(object)

    def __init__(self, view: CloudView, context: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.view = view
        self.context = context  # .site, .cloud
        self._jobs = JobOwner()
        self.candidate: Any = None
        self.fit: Any = None
        lay = QVBoxLayout(self)
        self.picker = PickPanel(
            "ground",
            view=view,
            min_picks=3,
            max_picks=None,
            original=lambda: None if context.site is None else context.site.ground.patch,
            hint=self.tr(
                "Click three or more points on bare ground around the parking area, "
                "then Apply to fit the ground plane."
            ),
        )
        lay.addWidget(self.picker)
        self.fit_label = QLabel(self.tr("No fit yet."))
        self.fit_label.setWordWrap(True)
        lay.addWidget(self.fit_label)
        row = QHBoxLayout()
        self.accept_button = QPushButton(self.tr("Accept fit"))
        self.redo_button = QPushButton(self.tr("Redo"))
        row.addWidget(self.accept_button)
        row.addWidget(self.redo_button)
        lay.addLayout(row)
        lay.addStretch(1)
        self.picker.applied.connect(self._on_picks)
        self.accept_button.clicked.connect(self.accept)
        self.redo_button.clicked.connect(self.redo)
        self._set_buttons(False)

    def _set_buttons(self, have_fit: bool) -> None:
        self.accept_button.setEnabled(have_fit)
        self.redo_button.setEnabled(have_fit)

    @Slot(object)
    def _on_picks(self, picks: object) -> None:
        """Fit the plane in a worker with the same ``calibrate_ground`` the CLI uses."""
        from core.ground import calibrate_ground
        from core.site import GroundConfig

        if self.context.site is None or self.context.cloud is None:
            self.fit_label.setText(self.tr("Open or scan a cloud and load a site first."))
            return
        site = copy.deepcopy(self.context.site)
        site.ground = GroundConfig(patch=np.asarray(picks, dtype=np.float64))
        cloud = self.context.cloud
        self.candidate = site.ground
        self.view.set_polyline("ground_candidate", site.ground.patch, color="#3fa7ff")
        self.fit_label.setText(self.tr("Fitting the ground plane..."))
        job = Job("ground-fit", lambda report: calibrate_ground(cloud, site))
        job.done.connect(self._on_fit)
        job.error.connect(self._on_fit_error)
        self._jobs.start(job)

    @Slot(object)
    def _on_fit(self, fit: object) -> None:
        self.fit = fit
        f: Any = fit
        self.fit_label.setText(
            self.tr("Tilt %.2f°, fit RMS %.1f mm over %d points.")
            % (f.tilt_deg, 1000.0 * f.rms, f.n_points)
        )
        self._set_buttons(True)

    @Slot(object)
    def _on_fit_error(self, err: object) -> None:
        self.fit_label.setText(self.tr("The fit failed: %s") % err)
        self.redo_button.setEnabled(True)
        self.view.remove("ground_candidate")
        self.failed.emit(err)

    @Slot()
    def accept(self) -> None:
        from core.site import GroundConfig

        if self.candidate is None or self.fit is None:
            return
        ground = GroundConfig(
            patch=self.candidate.patch,
            normal=np.asarray(self.fit.normal, dtype=np.float64),
            offset=float(self.fit.offset),
        )
        self._reset()
        self.accepted.emit(ground)

    @Slot()
    def redo(self) -> None:
        self._reset()
        self.picker.start()

    def _reset(self) -> None:
        self.candidate = None
        self.fit = None
        self.view.remove("ground_candidate")
        self._set_buttons(False)
        self.fit_label.setText(self.tr("No fit yet."))

    def shutdown(self) -> None:
        self._jobs.shutdown()

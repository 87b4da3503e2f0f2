"""The main window's files: recorded scans opened and saved in workers, the site and the
station file loaded and saved with a backup (a mixin of ``MainWindow``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtCore import Slot
from PySide6.QtWidgets import QFileDialog

from core.errors import InputError
from truckloc_gui.controllers.flow import Step
from truckloc_gui.controllers.jobs import Job
from truckloc_gui.files import save_with_backup

SCAN_FILTER = "Point clouds (*.pcd *.ply *.las *.laz *.npy *.npz);;All files (*)"


class WindowFiles:
    """Open and save what the window shows; mixed into MainWindow (a QMainWindow)."""

    @Slot()
    def open_scan_dialog(self) -> None:
        path, _ = QFileDialog.getOpenFileName(
            self, self.tr("Open a recorded scan"), "", SCAN_FILTER
        )
        if path:
            self.open_scan(Path(path))

    def open_scan(self, path: Path) -> None:
        """Load a recorded scan in a worker (a 12 M point file takes seconds)."""
        from core.formats import load_cloud

        self.operator.status_line.setText(self.tr("Opening %s...") % path.name)
        self._opening = path.name
        job = Job("open-scan", lambda report: load_cloud(path))
        job.done.connect(self._on_scan_opened)
        job.error.connect(self._on_open_failed)
        self._jobs.start(job)

    @Slot(object)
    def _on_open_failed(self, err: BaseException) -> None:
        """The status line says the scan was not opened (not "Opening..." for ever), and what
        the window still holds."""
        name = getattr(self, "_opening", "")
        if self.flow.cloud is None:
            said = self.tr("%s was not opened. Open another scan, or press Scan.") % name
        else:
            said = self.tr("%s was not opened; the scan shown before is still here.") % name
        self.flow.message = said
        self.operator.status_line.setText(said)
        self.reporter.report(err)

    @Slot(object)
    def _on_scan_opened(self, cloud: Any) -> None:
        self.view.clear_overlays()
        self.show_cloud(cloud)
        self.operator.show_verdict(None)
        self.operator.show_plan(None, 0)
        self.flow.set_cloud(cloud)
        self.flow.go(
            Step.SCANNED,
            self.tr("Opened %s (%s points). Press Locate.")
            % (Path(cloud.source or "").name, f"{len(cloud):,}"),
        )

    @Slot(object)
    def _on_file_error(self, err: BaseException) -> None:
        self.reporter.report(err)

    @Slot()
    def save_scan_dialog(self) -> None:
        if self.flow.cloud is None:
            return
        path, _ = QFileDialog.getSaveFileName(
            self, self.tr("Save the scan"), "scan.pcd", "PCD (*.pcd)"
        )
        if path:
            self.save_scan(Path(path))

    def save_scan(self, path: Path) -> Job:
        from core.pcd import save_pcd

        cloud = self.flow.cloud
        job = Job("save-scan", lambda report: save_pcd(path, cloud))
        job.done.connect(
            lambda _: self.statusBar().showMessage(self.tr("Scan saved to %s") % path, 8000)
        )
        job.error.connect(self._on_file_error)
        return self._jobs.start(job)

    @Slot()
    def load_site_dialog(self) -> None:
        path, _ = QFileDialog.getOpenFileName(
            self, self.tr("Load a site file"), "", "TOML (*.toml)"
        )
        if path:
            self.load_site(Path(path))

    def load_site(self, path: Path) -> None:
        from core.site import load_site

        try:
            self.set_site(load_site(path), path)
        except InputError as err:
            self.site_unusable(err)
            self.reporter.report(err)

    def site_unusable(self, err: BaseException) -> None:
        """Keep why the site file could not be used for the next action's line, when no site
        is loaded (a site loaded before stays in use)."""
        self.site_problem = err  # said in the language of the moment it is shown
        self._on_step(self.flow.step)

    def no_site_message(self) -> str:
        """What the operator reads instead of Scan's prompt while no site is usable."""
        from truckloc_gui.i18n import error_text

        where = self.tr("A technician loads one: Technician mode → Files → Load site file...")
        if self.site_problem:
            return self.tr("No usable site file (%s). %s") % (error_text(self.site_problem), where)
        return self.tr("No site file is loaded. %s") % where

    @Slot()
    def save_site_as_dialog(self) -> None:
        path, _ = QFileDialog.getSaveFileName(
            self, self.tr("Save the site file"), "site.toml", "TOML (*.toml)"
        )
        if path:
            self.save_site(Path(path))

    def save_site(self, path: Path | None) -> None:
        from core.site import save_site

        if self.site is None:
            return
        if path is None:
            self.save_site_as_dialog()
            return
        site = self.site
        try:
            save_with_backup(path, lambda p: save_site(site, p))
        except (OSError, InputError) as err:
            self.reporter.report(err)
            return
        self.set_site(site, Path(path))
        self.statusBar().showMessage(
            self.tr("Site saved to %s (previous kept as .bak)") % path, 8000
        )

    @Slot()
    def load_station_dialog(self) -> None:
        path, _ = QFileDialog.getOpenFileName(
            self, self.tr("Load a station file"), "", "TOML (*.toml)"
        )
        if path:
            from truckloc_gui.session import open_station

            try:
                open_station(self, Path(path))
            except InputError as err:
                self.reporter.report(err)

    def save_station(self, path: Path | None) -> None:
        """Save the station file; the shipped simulated station is never overwritten."""
        from hardware.station import default_station_path, save_station

        if self.station is None:
            return
        if path is None or Path(path).resolve() == default_station_path().resolve():
            chosen, _ = QFileDialog.getSaveFileName(
                self, self.tr("Save the station file"), "station.toml", "TOML (*.toml)"
            )
            if not chosen:
                return
            path = Path(chosen)
        station = self.station
        try:
            save_with_backup(path, lambda p: save_station(station, p))
        except (OSError, InputError) as err:
            self.reporter.report(err)
            return
        self.station_path = Path(path)
        self.technician.files.station_label.setText(str(path))
        self.statusBar().showMessage(
            self.tr("Station saved to %s (previous kept as .bak)") % path, 8000
        )

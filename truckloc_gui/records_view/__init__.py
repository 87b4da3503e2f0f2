"""Issue 6 in the station window: every located truck goes to the history, past runs open
again in the view, per-run PDF reports, technician verification and audited site saves.
The lead's one line: ``attach_records(self)`` at the end of ``MainWindow.__init__``."""

from truckloc_gui.records_view.ui import RecordsUi, attach_records

__all__ = ["RecordsUi", "attach_records"]

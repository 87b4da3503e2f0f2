"""Qt views of the records, for the main window to embed: the history table, the verification
dialog and banner, the technician sign-in. The only records modules that import Qt."""

from truckloc_gui.records.widgets.history_table import PAGE_SIZE, HistoryModel, HistoryWidget
from truckloc_gui.records.widgets.signin import TechnicianSignInDialog
from truckloc_gui.records.widgets.verification import VerificationBanner, VerificationDialog

__all__ = [
    "PAGE_SIZE",
    "HistoryModel",
    "HistoryWidget",
    "TechnicianSignInDialog",
    "VerificationBanner",
    "VerificationDialog",
]

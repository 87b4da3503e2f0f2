"""Which history a window writes to: the station file's [records] table, else the default
SQLite file in the platform data directory (``$TRUCKLOC_DB`` overrides the default); a
simulated station's default is a file of its own."""

from __future__ import annotations

import getpass

from records.database import SIM_HISTORY, resolve_url, sim_history_url  # noqa: F401
from records.location import HistoryLocation, history_location  # noqa: F401

OPERATOR_KEY = "records/operator"


def operator_name() -> str:
    """The operator recorded with each run: set in the Records menu, else the login name."""
    from truckloc_gui import prefs

    stored = str(prefs.settings().value(OPERATOR_KEY, "") or "").strip()
    if stored:
        return stored
    try:
        return getpass.getuser() or "operator"
    except (OSError, KeyError):
        return "operator"


def set_operator_name(name: str) -> None:
    from truckloc_gui import prefs

    s = prefs.settings()
    s.setValue(OPERATOR_KEY, name.strip())
    s.sync()

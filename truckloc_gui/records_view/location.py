"""Which history a window writes to: the station file's [records] table, else the default
SQLite file in the platform data directory (``$TRUCKLOC_DB`` overrides the default); a
simulated station's default is a file of its own."""

from __future__ import annotations

import getpass
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from records.database import SIM_HISTORY, resolve_url, sim_history_url  # noqa: F401

OPERATOR_KEY = "records/operator"


@dataclass(frozen=True)
class HistoryLocation:
    """Where the history is and what this station records into it."""

    url: str  # SQLAlchemy URL, resolved
    scan_dir: str | None  # None: the history's own default
    keep_scans: bool
    station: str


def history_location(station: Any, station_path: Path | None) -> HistoryLocation:
    """The history named by ``station`` (a ``hardware.station.Station`` or None)."""
    rec = getattr(station, "records", None)
    url = str(getattr(rec, "url", "") or "").strip()
    scan_dir = str(getattr(rec, "scan_dir", "") or "").strip()
    name = str(getattr(rec, "station", "") or "").strip()
    if not name:
        path = station_path or getattr(station, "path", None)
        name = Path(path).stem if path else "station"
    if not url and getattr(getattr(station, "lidar", None), "source", "") == "sim":
        # simulated trucks never mix with a real station's history
        url = sim_history_url()
    return HistoryLocation(
        url=resolve_url(url or None),
        scan_dir=str(Path(scan_dir).expanduser()) if scan_dir else None,
        keep_scans=bool(getattr(rec, "keep_scans", True)),
        station=name,
    )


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

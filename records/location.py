"""Which history a station records into: the station file's [records] table, else the default
SQLite file in the platform data directory (``$TRUCKLOC_DB`` overrides the default); a
simulated station's default is a file of its own. The window and the command line share it."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from records.database import resolve_url, sim_history_url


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

"""CSV export of chosen runs, for a depot's spreadsheet or an inspector."""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from core.errors import InputError
from records.database import HistoryDatabase
from records.history import get_run

CSV_COLUMNS = (
    "id",
    "started_at",
    "station",
    "operator",
    "decision",
    "ok",
    "error",
    "length",
    "width",
    "seed",
    "corners",
    "sampling_points",
    "sampling_points_arm",
    "site_hash",
    "scan_path",
    "truck_id",
)


def export_csv(db: HistoryDatabase, run_ids: Iterable[int], path: str | os.PathLike[str]) -> int:
    """Write the chosen runs to a CSV file (atomically) and return how many were written."""
    records = [get_run(db, i) for i in run_ids]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(CSV_COLUMNS)
    for r in records:
        w.writerow(
            [
                r.id,
                r.started_at.isoformat(),
                r.station,
                r.operator,
                r.decision,
                int(r.ok),
                r.error or "",
                _num(r.length),
                _num(r.width),
                "" if r.seed is None else r.seed,
                _arr(r.corners),
                _arr(r.sampling_points),
                _arr(r.sampling_points_arm),
                r.site_hash,
                r.scan_path or "",
                r.truck_id or "",
            ]
        )
    dst = Path(path)
    tmp = dst.with_name(f".{dst.name}.part")
    try:
        tmp.write_text(buf.getvalue(), encoding="utf-8", newline="")
        os.replace(tmp, dst)
    except OSError as err:
        with contextlib.suppress(OSError):  # e.g. the folder is a file: nothing to remove
            tmp.unlink()
        raise InputError(f"cannot write {dst}: {err.strerror}") from err
    return len(records)


def _num(v: float | None) -> str:
    return "" if v is None else f"{v:.4f}"


def _arr(a: np.ndarray | None) -> str:
    return "" if a is None else json.dumps(np.round(a, 4).tolist())

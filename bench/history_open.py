"""How long the history table takes to open with 100,000 recorded runs (target under 1 s).

    .venv/bin/python bench/history_open.py [--runs 100000] [--db URL]

Builds a history of realistic rows (full result JSON, overlay, 5 arm points each) in a temp
SQLite file (or the given database, whose records tables are replaced), then times: opening
the database, building and showing the HistoryWidget until the first rows are painted, a
filter change, and a jump to the last row.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from datetime import UTC, datetime, timedelta
from pathlib import Path

import numpy as np
import sqlalchemy as sa

from records import schema
from records.database import HistoryDatabase
from records.history import site_hash
from records.runs import RunFilter, to_json_text


def fill(url: str, n: int) -> float:
    """Write n runs in batches; returns seconds taken."""
    engine = sa.create_engine(url)
    schema.metadata.drop_all(engine)
    schema.metadata.create_all(engine)
    rng = np.random.default_rng(0)
    start = datetime.now(UTC) - timedelta(minutes=n * 5)
    site_text = "schema_version = 1\n" * 40
    h = site_hash(site_text)
    t0 = time.perf_counter()
    with engine.begin() as conn:
        conn.execute(
            sa.insert(schema.site_versions).values(hash=h, text=site_text, first_seen=start)
        )
    batch = 5000
    for b0 in range(0, n, batch):
        k = min(batch, n - b0)
        lengths = rng.uniform(6.0, 16.0, k)
        widths = rng.uniform(2.3, 2.6, k)
        rows, points = [], []
        for j in range(k):
            i = b0 + j
            corners = rng.normal(size=(4, 3)).round(4)
            sp = rng.normal(size=(5, 3)).round(4)
            result = {
                "schema_version": 1,
                "ok": True,
                "error": None,
                "corners": corners.tolist(),
                "length": float(lengths[j]),
                "width": float(widths[j]),
                "sampling_points": sp.tolist(),
                "quality": {"side_line_rms": 0.02, "rear_line_rms": 0.02, "inliers": 5000},
                "timings": {"total": 1.4},
            }
            rows.append(
                {
                    "id": i + 1,
                    "started_at": start + timedelta(minutes=5 * i),
                    "recorded_at": start + timedelta(minutes=5 * i),
                    "station": f"lane-{i % 3 + 1}",
                    "site_hash": h,
                    "scan_path": None,
                    "scan_pruned": False,
                    "ok": True,
                    "length": float(lengths[j]),
                    "width": float(widths[j]),
                    "corners": to_json_text(corners),
                    "sampling_points": to_json_text(sp),
                    "seed": str(i),
                    "result_json": json.dumps(result),
                    "overlay_json": to_json_text({"outline": corners[:, :2]}),
                    "decision": ("sent", "sent", "refused", "aborted")[i % 4],
                    "operator": f"operator {i % 17}",
                    "arm_points_expected": 5,
                }
            )
            points += [
                {
                    "run_id": i + 1,
                    "k": q,
                    "x": 1.0,
                    "y": 2.0,
                    "z": 3.0,
                    "status": "sampled",
                    "fault": 0,
                }
                for q in range(5)
            ]
        with engine.begin() as conn:
            conn.execute(sa.insert(schema.runs), rows)
            conn.execute(sa.insert(schema.arm_points), points)
    if engine.dialect.name == "postgresql":
        with engine.begin() as conn:
            conn.execute(
                sa.text("SELECT setval(pg_get_serial_sequence('runs', 'id'), :n)"), {"n": n}
            )
            conn.execute(sa.text("ANALYZE"))
    engine.dispose()
    return time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=100_000)
    ap.add_argument("--db", help="database URL (default: a temp SQLite file)")
    args = ap.parse_args()
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6.QtWidgets import QApplication

    from truckloc_gui.widgets.history_table import HistoryWidget

    tmp = tempfile.TemporaryDirectory()
    url = args.db or str(Path(tmp.name) / "history.sqlite3")
    from records.database import resolve_url

    url = resolve_url(url)
    print(f"filling {args.runs} runs into {sa.make_url(url).render_as_string()} ...")
    print(f"fill: {fill(url, args.runs):.1f} s")

    app = QApplication.instance() or QApplication([])
    t0 = time.perf_counter()
    db = HistoryDatabase(url, scan_dir=Path(tmp.name) / "scans")
    t1 = time.perf_counter()
    w = HistoryWidget(db)
    w.resize(1200, 700)
    w.show()
    app.processEvents()
    w.view.viewport().repaint()
    app.processEvents()
    t2 = time.perf_counter()
    assert w.model.rowCount() == args.runs + 0, w.model.rowCount()
    first = w.model.data(w.model.index(0, 0))
    print(f"open database: {(t1 - t0) * 1000:.0f} ms")
    print(
        f"history table open ({args.runs} runs, first rows painted): {(t2 - t0) * 1000:.0f} ms "
        f"(target < 1000 ms); newest run id {first}"
    )

    t3 = time.perf_counter()
    w.model.set_filter(RunFilter(decisions=("refused",), min_length=10.0))
    w.view.viewport().repaint()
    app.processEvents()
    t4 = time.perf_counter()
    print(
        f"filter refused & length >= 10 m -> {w.model.rowCount()} runs: {(t4 - t3) * 1000:.0f} ms"
    )

    t5 = time.perf_counter()
    w.model.set_filter(None)
    w.view.scrollToBottom()
    w.view.viewport().repaint()
    app.processEvents()
    t6 = time.perf_counter()
    print(f"clear filter and jump to the oldest run: {(t6 - t5) * 1000:.0f} ms")
    w.close()
    db.close()
    tmp.cleanup()
    return 0


if __name__ == "__main__":
    sys.exit(main())

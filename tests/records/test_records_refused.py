"""A truck the method refused is filed as "refused" (the window's and the report's word), old
"failed" rows read the same, and the report names the check that refused it."""

from __future__ import annotations

from pathlib import Path

import sqlalchemy as sa
from matplotlib.backends.backend_pdf import FigureCanvasPdf
from matplotlib.figure import Figure
from pypdf import PdfReader
from recordsdata import make_result

from records import RunFilter, get_run, list_runs, record_run, schema
from records.database import HistoryDatabase
from records.report import A4, LEFT, RIGHT, _header, render_report
from records.report_text import checks_table


def _refused(db: HistoryDatabase, decision: str = "refused", **quality: object) -> int:
    result = make_result(ok=False)
    result["error"] = (
        "The grain surface under sampling point 5 (stratified) was not seen anywhere in its "
        "cell; the plan is refused, and this sentence goes on long enough to need three lines."
    )
    result["quality"] = dict(quality)
    return record_run(db, result, station="l", site_text="x", decision=decision, operator="Bo")


def test_old_failed_rows_read_and_filter_as_refused(sqlite_db: HistoryDatabase) -> None:
    new = _refused(sqlite_db, "failed")  # the old spelling from a caller: filed as refused
    old = _refused(sqlite_db)
    with sqlite_db.engine.begin() as conn:  # a row written by an older truckloc
        runs = schema.runs
        conn.execute(sa.update(runs).where(runs.c.id == old).values(decision="failed"))
    found = list_runs(sqlite_db, RunFilter(decisions=("refused",)))
    assert sorted(r.id for r in found) == sorted([new, old])
    assert {r.decision for r in found} == {"refused"}
    assert get_run(sqlite_db, old).decision == "refused"


def test_the_refusing_check_is_a_failed_row(sqlite_db: HistoryDatabase) -> None:
    checks = [
        {"name": "sampling_density", "figure": 55.0, "threshold": 48.0, "fired": False},
        {"name": "side_line_rms", "figure": 0.01, "threshold": 0.05, "fired": False},
    ]
    run = get_run(sqlite_db, _refused(sqlite_db, checks=checks, refused_by="sampling"))
    _, _, rows = checks_table(run, lambda s: s)
    assert rows[-1] == ["sampling points", "-", "-", "did not pass"]
    assert [r[3] for r in rows[:-1]] == ["ok", "ok"]
    named = get_run(sqlite_db, _refused(sqlite_db, checks=checks, refused_by="side_line_rms"))
    _, _, rows = checks_table(named, lambda s: s)
    assert [r[3] for r in rows] == ["ok", "did not pass"]


def test_the_red_band_text_fits_the_band(sqlite_db: HistoryDatabase, tmp_path: Path) -> None:
    run = get_run(sqlite_db, _refused(sqlite_db))
    fig = Figure(figsize=A4)
    FigureCanvasPdf(fig)
    _header(fig, run, lambda s: s)
    renderer = fig._get_renderer()
    band = [t for t in fig.texts if t.get_color() == "white"]
    assert len(band) >= 2
    right = RIGHT * fig.bbox.width
    assert all(t.get_window_extent(renderer).x1 <= right for t in band)
    assert LEFT * fig.bbox.width < min(t.get_window_extent(renderer).x0 for t in band)
    pdf = render_report(run, tmp_path / "r.pdf")
    text = "\n".join(p.extract_text() for p in PdfReader(pdf).pages)
    assert "three lines" in text and "refused" in text

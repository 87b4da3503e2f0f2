"""The per-run PDF report: pages, the figures as text, and the top-down picture present."""

from __future__ import annotations

from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
from pypdf import PdfReader
from recordsdata import make_result

from core.cloud import make_cloud
from core.errors import InputError
from core.pcd import save_pcd
from records import ArmPointReport, get_run, load_run_scan, record_run
from records.database import HistoryDatabase
from records.report import height_image, render_report


def _truck_scan(path: Path, length: float, width: float) -> None:
    """Ground plus the four compartment walls, in the scanner frame of make_result's levelling."""
    rng = np.random.default_rng(0)
    ground = np.column_stack(
        [rng.uniform(-2, width + 2, 20000), rng.uniform(-2, length + 2, 20000), np.zeros(20000)]
    )
    t = rng.uniform(0, 1, 8000)
    h = rng.uniform(0, 2.2, 8000)
    walls = np.vstack(
        [
            np.column_stack([np.zeros(2000), t[:2000] * length, h[:2000]]),
            np.column_stack([np.full(2000, width), t[2000:4000] * length, h[2000:4000]]),
            np.column_stack([t[4000:6000] * width, np.zeros(2000), h[4000:6000]]),
            np.column_stack([t[6000:] * width, np.full(2000, length), h[6000:]]),
        ]
    )
    site = np.vstack([ground, walls])
    save_pcd(path, make_cloud(site - np.array([-3.0, -4.0, 2.1])))


def _text(pdf: Path) -> str:
    return "\n".join(page.extract_text() for page in PdfReader(pdf).pages)


def test_report_has_picture_dimensions_and_quality(
    sqlite_db: HistoryDatabase, tmp_path: Path
) -> None:
    scan = tmp_path / "scan.pcd"
    _truck_scan(scan, 12.96, 2.55)
    result = make_result(12.96, 2.55, seed=42)
    arm = [
        ArmPointReport(k=k, xyz=tuple(p), status="sampled")
        for k, p in enumerate(result["sampling_points_arm"])
    ]
    run_id = record_run(
        sqlite_db,
        result,
        station="lane-2",
        site_text="x",
        decision="sent",
        operator="Ann",
        scan_path=scan,
        arm_points=arm,
        started_at=datetime.now(UTC),
    )
    record = get_run(sqlite_db, run_id)
    cloud = load_run_scan(record)
    assert cloud is not None and len(cloud) == 28000  # the past run's cloud can be shown again
    out = render_report(record, tmp_path / "run.pdf")
    reader = PdfReader(out)
    assert len(reader.pages) == 1
    assert len(reader.pages[0].images) >= 1  # the top-down height picture
    text = _text(out)
    for needle in (
        "Length 12.96 m",
        "Width 2.55 m",
        "Seed 42",
        "lane-2",
        "Ann",
        "side_line_rms",
        "inliers: 5321",
        "sampled",
        "Decision sent",
        "compartment outline",
        "safe zone",
    ):
        assert needle in text, needle
    assert not list(tmp_path.glob(".*.part"))


def test_report_without_scan_and_for_a_failed_run(
    sqlite_db: HistoryDatabase, tmp_path: Path
) -> None:
    ok = record_run(
        sqlite_db, make_result(), station="l", site_text="x", decision="refused", operator="Bo"
    )
    failed = record_run(
        sqlite_db,
        make_result(ok=False),
        station="l",
        site_text="x",
        decision="failed",
        operator="Bo",
    )
    assert load_run_scan(get_run(sqlite_db, ok)) is None
    out = render_report(get_run(sqlite_db, ok), tmp_path / "a.pdf")
    assert "outline only" in _text(out) and len(PdfReader(out).pages[0].images) == 0
    out2 = render_report(get_run(sqlite_db, failed), tmp_path / "b.pdf")
    assert "Not localized: no rear panel found" in _text(out2)
    with pytest.raises(InputError, match=r"\.pdf"):
        render_report(get_run(sqlite_db, ok), tmp_path / "a.png")


def test_height_image_keeps_the_highest_point_per_cell() -> None:
    pts = np.array([[0.01, 0.01, 0.5], [0.02, 0.02, 1.5], [0.12, 0.01, 0.2]])
    img = height_image(pts, (0.0, 0.2, 0.0, 0.1), cell=0.1)
    assert img.shape == (1, 2)
    np.testing.assert_allclose(img, [[1.5, 0.2]])


def test_long_quality_wraps_onto_a_second_page(sqlite_db: HistoryDatabase, tmp_path: Path) -> None:
    result = make_result()
    result["quality"] = {f"figure_{i:02d}": {"rms": 0.01 * i, "note": "x" * 150} for i in range(40)}
    run_id = record_run(
        sqlite_db, result, station="l", site_text="x", decision="sent", operator="Bo"
    )
    out = render_report(get_run(sqlite_db, run_id), tmp_path / "long.pdf")
    reader = PdfReader(out)
    assert len(reader.pages) == 2
    text = _text(out)
    assert "figure_00" in text and "figure_39" in text

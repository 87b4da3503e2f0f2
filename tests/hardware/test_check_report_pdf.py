"""The station check's PDF is a commissioning document: title, station, date, technician, a
table of every step with its outcome, figure and advice wrapped inside its column, nothing past
the page's edge, pages that break between rows, and every word of the report on the pages."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg

from hardware.check.report import CheckReport, failed, passed, skipped, write_pdf
from hardware.check.report_pdf import COLUMNS, LEFT, RIGHT, report_figures

LONG_ADVICE = (
    "Check that the LiDAR's Ethernet cable is plugged into the port named in the station file "
    "(/etc/truckloc/a/very/long/path/to/station-commissioning-depot-north-gate-7.toml), that the "
    "sensor's web page shows a destination address of this computer, then run the check again."
)


def _report(steps: int = 4) -> CheckReport:
    report = CheckReport(
        station="/srv/depots/north-gate-7/configuration/station-commissioning.toml",
        technician="Li Wei",
    )
    report.steps.append(passed("lidar", "packets arriving", "1279 data packets over UDP"))
    report.steps.append(
        failed("lidar", "packet rate", "312 packets/s received, 754/s expected " * 3, LONG_ADVICE)
    )
    report.steps.append(skipped("scan", "test scan", "skipped: --no-scan was given"))
    for i in range(steps - 3):
        report.steps.append(passed("drive", f"step {i}", "at 1.5 rpm after 0.2 s " * (1 + i % 4)))
    return report


def _texts(fig):  # type: ignore[no-untyped-def]
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    return [(t, t.get_window_extent(renderer)) for t in fig.texts], fig.bbox


def test_every_text_inside_the_page_and_its_column() -> None:
    figures = report_figures(_report(steps=60))
    assert len(figures) >= 2  # 60 steps take more than one page
    edges = [LEFT]
    for _, w in COLUMNS:
        edges.append(edges[-1] + w)
    assert edges[-1] <= RIGHT + 1e-9
    for fig in figures:
        texts, page = _texts(fig)
        for text, box in texts:
            where = text.get_text()
            assert box.x0 >= page.x0 and box.x1 <= page.x1, f"past the page's edge: {where!r}"
            assert box.y0 >= page.y0 and box.y1 <= page.y1, f"past the page's edge: {where!r}"
            gid = text.get_gid() or ""
            if gid.startswith("cell "):
                j = int(gid.split()[1])
                assert box.x1 <= edges[j + 1] * page.width + 1, f"past its column: {where!r}"


def test_pages_carry_the_header_and_every_word(tmp_path: Path) -> None:
    report = _report(steps=40)
    figures = report_figures(report)
    words = " ".join(t.get_text() for fig in figures for t in fig.texts)
    assert "Station check: commissioning record" in words
    assert "Li Wei" in words
    assert report.started[:10] in words
    for outcome in ("PASS", "FAIL", "SKIP"):
        assert outcome in words
    assert "1 OF 40 STEPS FAILED" in words
    joined = re.sub(r"\s+", "", words)
    assert re.sub(r"\s+", "", LONG_ADVICE) in joined  # wrapped, not cut
    assert f"Page {len(figures)} of {len(figures)}" in words
    assert "Signature" in figures[-1].texts[-5].get_text() or any(
        t.get_text() == "Signature" for t in figures[-1].texts
    )
    out = write_pdf(report, tmp_path / "station-check.pdf")
    assert out.read_bytes().startswith(b"%PDF")
    assert not list(tmp_path.glob(".*.part"))


@pytest.mark.skipif(shutil.which("pdftotext") is None, reason="needs poppler-utils")
def test_pdf_text_reads_back(tmp_path: Path) -> None:
    report = _report(steps=5)
    report.technician = None
    pdf = write_pdf(report, tmp_path / "c.pdf")
    text = subprocess.run(
        ["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    assert "not signed in" in text
    assert "What to do next" in text and "FAIL" in text

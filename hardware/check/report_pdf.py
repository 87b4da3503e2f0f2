"""The station check as a commissioning document for the depot's file: a title, the station,
date, computer and technician, the overall result, a table of every step (device, step, PASS /
FAIL / SKIP in colour, the figure measured, what to do next) with each cell wrapped to its
column, pages that break between rows with the header repeated, and a line to sign."""

from __future__ import annotations

import os
import textwrap
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.figure import Figure

CheckReport = Any  # hardware.check.report's (which imports this module: no import back)
CheckStep = Any

A4 = (8.27, 11.69)
LEFT, RIGHT = 0.06, 0.95
TABLE_TOP, FIRST_TABLE_TOP, TABLE_BOTTOM = 0.90, 0.76, 0.12
SIGN_ROOM = 0.05  # below the table, for the signature line
FONT = 7.5  # pt, the table's text
LINE = 0.0125  # figure height of one line of table text
PAD = 0.006  # figure height above and below a row's text
CHARS_PER_WIDTH = 135  # DejaVu Sans at FONT pt: characters in the page's whole width, with room
INK, FAINT, RULE = "0.1", "0.45", "0.6"
OUTCOME_COLOURS = {"PASS": "#1b5e20", "FAIL": "#b3261e", "SKIP": "#8a6d00"}
COLUMNS = (  # title, width (figure fraction)
    ("Device", 0.08),
    ("Step", 0.19),
    ("Result", 0.075),
    ("Figure", 0.295),
    ("What to do next", 0.25),
)


@dataclass
class Row:
    """One step's cells, each wrapped to its column, and the row's height on the page."""

    outcome: str
    cells: list[list[str]]

    @property
    def height(self) -> float:
        return max(len(c) for c in self.cells) * LINE + 2 * PAD


def wrap_cell(text: str, width: float) -> list[str]:
    """``text`` in lines that fit a column ``width`` wide (long words, e.g. paths, broken)."""
    room = max(4, int(width * CHARS_PER_WIDTH))
    lines: list[str] = []
    for para in (text or "-").splitlines() or [""]:
        lines.extend(textwrap.wrap(para, room, break_on_hyphens=False) or [""])
    return lines


def step_row(step: CheckStep) -> Row:
    texts = (step.device, step.name, step.outcome, step.figure, step.advice or "-")
    return Row(step.outcome, [wrap_cell(t, w) for t, (_, w) in zip(texts, COLUMNS, strict=True)])


def paginate(rows: list[Row], first_top: float = FIRST_TABLE_TOP) -> list[list[Row]]:
    """Rows per page below the column titles (the first page's below the title block); a row
    never splits, and the last page keeps room for the signatures (a page of its own if not)."""
    pages: list[list[Row]] = [[]]
    y = first_top - LINE - 2 * PAD
    for row in rows:
        if pages[-1] and y - row.height < TABLE_BOTTOM:
            pages.append([])
            y = TABLE_TOP - LINE - 2 * PAD
        pages[-1].append(row)
        y -= row.height
    if y - SIGN_ROOM < TABLE_BOTTOM - 0.04:
        pages.append([])
    return pages


def _rule(fig: Figure, y: float, lw: float = 0.6, color: str = RULE) -> None:
    from matplotlib.lines import Line2D

    fig.add_artist(Line2D([LEFT, RIGHT], [y, y], transform=fig.transFigure, lw=lw, color=color))


def _title_block(fig: Figure, report: CheckReport) -> float:
    """Title, who-where-when and the overall result; returns where the table may start."""
    fig.text(LEFT, 0.962, "Station check: commissioning record", fontsize=16, weight="bold")
    _rule(fig, 0.952, lw=1.5, color="0.2")
    fields = (
        ("Station", report.station),
        ("Date (UTC)", report.started.replace("T", " ").removesuffix("+00:00")),
        ("Computer", report.computer),
        ("Technician", report.technician or "not signed in (write the name below)"),
    )
    y = 0.928
    for label, value in fields:
        fig.text(LEFT, y, label, fontsize=8, color=FAINT, va="top")
        lines = wrap_cell(value, RIGHT - LEFT - 0.16)
        for i, line in enumerate(lines):
            fig.text(LEFT + 0.16, y - i * 0.015, line, fontsize=10, color=INK, va="top")
        y -= 0.015 * len(lines) + 0.006
    from matplotlib.patches import Rectangle

    fails = report.failures()
    verdict = (
        f"ALL {len(report.steps)} STEPS PASSED OR SKIPPED"
        if report.ok
        else f"{len(fails)} OF {len(report.steps)} STEPS FAILED: "
        + ", ".join(f"{s.device} {s.name}" for s in fails)
    )
    lines = wrap_cell(verdict, (RIGHT - LEFT) * 0.8)[:3]
    top = min(y - 0.006, 0.84)
    height = 0.01 + 0.016 * len(lines)
    colour = OUTCOME_COLOURS["PASS" if report.ok else "FAIL"]
    fig.add_artist(
        Rectangle(
            (LEFT, top - height), RIGHT - LEFT, height, transform=fig.transFigure, color=colour
        )
    )
    for i, line in enumerate(lines):
        fig.text(
            LEFT + 0.012, top - 0.016 - 0.016 * i, line, fontsize=10, weight="bold", color="white"
        )
    return top - height - 0.035


def _table(fig: Figure, rows: list[Row], top: float, continued: bool) -> float:
    """The column titles and ``rows`` from ``top`` down; returns the y below the last row."""
    from matplotlib.patches import Rectangle

    xs = [LEFT]
    for _, w in COLUMNS[:-1]:
        xs.append(xs[-1] + w)
    if continued:
        fig.text(LEFT, top + 0.012, "Steps (continued)", fontsize=9, color=FAINT)
    for x, (title, _) in zip(xs, COLUMNS, strict=True):
        fig.text(x + 0.004, top - PAD, title, fontsize=FONT, weight="bold", color="0.25", va="top")
    y = top - LINE - 2 * PAD
    _rule(fig, y, lw=0.8, color="0.3")
    for i, row in enumerate(rows):
        if i % 2 == 1:
            band = Rectangle(
                (LEFT, y - row.height), RIGHT - LEFT, row.height, transform=fig.transFigure
            )
            band.set(color="0.95", lw=0)
            fig.add_artist(band)
        for j, (x, (_, w), lines) in enumerate(zip(xs, COLUMNS, row.cells, strict=True)):
            colour = INK
            if j == 2:  # the outcome, on its colour
                colour = "white"
                chip = Rectangle(
                    (x + 0.002, y - PAD - 0.0105), w - 0.012, 0.012, transform=fig.transFigure
                )
                chip.set(color=OUTCOME_COLOURS.get(row.outcome, "0.4"), lw=0)
                fig.add_artist(chip)
            for k, line in enumerate(lines):
                weight = "bold" if j == 2 else "normal"
                fig.text(
                    x + 0.006, y - PAD - k * LINE, line, fontsize=FONT, color=colour, va="top",
                    weight=weight, gid=f"cell {j}",
                )  # fmt: skip
        y -= row.height
        _rule(fig, y, lw=0.3, color="0.8")
    return y


def _footer(fig: Figure, report: CheckReport, page: int, pages: int) -> None:
    _rule(fig, 0.055)
    left = f"truckloc station check · {Path(report.station).name} · {report.started[:10]}"
    fig.text(LEFT, 0.04, left, fontsize=6.5, color=FAINT)
    fig.text(RIGHT, 0.04, f"Page {page} of {pages}", fontsize=6.5, color=FAINT, ha="right")


def _signatures(fig: Figure, y: float) -> None:
    for x, label in ((LEFT, "Technician"), (0.40, "Signature"), (0.72, "Date")):
        fig.text(x, y, label, fontsize=8, color=FAINT)
        end = x + (0.2 if label == "Date" else 0.27)
        from matplotlib.lines import Line2D

        line = Line2D([x + 0.09, end], [y - 0.003] * 2, transform=fig.transFigure, lw=0.6)
        line.set_color("0.3")
        fig.add_artist(line)


def report_figures(report: CheckReport) -> list[Figure]:
    """The document's pages, as matplotlib figures."""
    from matplotlib.figure import Figure

    first = Figure(figsize=A4)
    first_top = _title_block(first, report)
    pages = paginate([step_row(s) for s in report.steps], first_top)
    figures = []
    for n, rows in enumerate(pages, start=1):
        fig = first if n == 1 else Figure(figsize=A4)
        top = first_top if n == 1 else TABLE_TOP
        y = _table(fig, rows, top, n > 1) if rows or n == 1 else top
        if n == len(pages):
            _signatures(fig, max(y - 0.05, 0.075))
        _footer(fig, report, n, len(pages))
        figures.append(fig)
    return figures


def render_pdf(report: CheckReport, path: str | Path) -> Path:
    """Write the commissioning document as an A4 PDF, atomically (no half-written file)."""
    from matplotlib.backends.backend_pdf import PdfPages

    out = Path(path)
    figures = report_figures(report)
    tmp = out.with_name(f".{out.name}.part")
    try:
        with PdfPages(tmp) as pdf:
            for fig in figures:
                pdf.savefig(fig)
        os.replace(tmp, out)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return out

"""The per-truck PDF report, laid out as the record a depot's inspector files: who, where, when
and which truck; the verdict; the top view; each sampling point and what the arm did there; the
station's verification; the quality checks against their limits. In the caller's language: the
texts go through a translate function (the window's, or the command line's)."""

from __future__ import annotations

import contextlib
import logging
import os
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import matplotlib as mpl
import numpy as np
from matplotlib.backends.backend_pdf import FigureCanvasPdf, PdfPages
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from core.errors import InputError, ScanError
from records.report_text import (
    Translate,
    VerificationState,
    checks_table,
    decision_text,
    reason_text,
    sampling_table,
    verification_text,
)
from records.runs import RunRecord

MAX_REPORT_POINTS = 400_000
CELL = 0.05  # m, pixel of the top-down picture
A4 = (8.27, 11.69)
ROW = 0.0128  # figure height of one table row
LEFT, RIGHT = 0.06, 0.95
CJK_FAMILIES = ("WenQuanYi Micro Hei", "Noto Sans CJK SC", "Source Han Sans SC")
GOOD, BAD, INK, FAINT = "#1b5e20", "#b3261e", "0.1", "0.45"


def cloud_site_xyz(record: RunRecord, xyz: np.ndarray | None = None) -> np.ndarray | None:
    """The run's scan in the site frame, stride-decimated; None when it is not kept."""
    if xyz is None:
        if not record.scan_path or not Path(record.scan_path).is_file():
            return None
        from core.formats import load_cloud

        try:
            xyz = load_cloud(record.scan_path).xyz
        except ScanError:
            return None
    if record.levelling is None:
        return None
    step = max(1, int(np.ceil(len(xyz) / MAX_REPORT_POINTS)))
    pts = np.asarray(xyz[::step], dtype=np.float64)
    rot, trans = record.levelling["rotation"], record.levelling["translation"]
    return pts @ rot.T + trans


def _extent(record: RunRecord, site_xyz: np.ndarray | None) -> tuple[float, float, float, float]:
    shapes = [v for k, v in record.overlay.items() if k in ("roi", "outline", "safe_zone")]
    if shapes:
        allp = np.vstack([np.asarray(s).reshape(-1, 2) for s in shapes])
        lo, hi = allp.min(axis=0) - 1.0, allp.max(axis=0) + 1.0
    elif site_xyz is not None and len(site_xyz):
        lo, hi = site_xyz[:, :2].min(axis=0), site_xyz[:, :2].max(axis=0)
    else:
        lo, hi = np.array([-1.0, -1.0]), np.array([1.0, 1.0])
    return float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])


def height_image(
    site_xyz: np.ndarray, extent: tuple[float, float, float, float], cell: float = CELL
) -> np.ndarray:
    """Highest point per ground cell (NaN where empty), rows along +Y, vectorised."""
    x0, x1, y0, y1 = extent
    nx, ny = max(1, int(np.ceil((x1 - x0) / cell))), max(1, int(np.ceil((y1 - y0) / cell)))
    ix = np.floor((site_xyz[:, 0] - x0) / cell).astype(np.int64)
    iy = np.floor((site_xyz[:, 1] - y0) / cell).astype(np.int64)
    inside = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
    img = np.full(ny * nx, -np.inf)
    np.maximum.at(img, iy[inside] * nx + ix[inside], site_xyz[inside, 2])
    img[~np.isfinite(img)] = np.nan
    return img.reshape(ny, nx)


def _closed(poly: np.ndarray) -> np.ndarray:
    p = np.asarray(poly, dtype=float).reshape(-1, 2)
    return np.vstack([p, p[:1]])


@lru_cache(maxsize=1)
def font_families() -> tuple[str, ...]:
    """DejaVu Sans, then the first CJK font installed (fonts-wqy-microhei) for Chinese glyphs."""
    from matplotlib import font_manager

    names = {f.name for f in font_manager.fontManager.ttflist}
    return ("DejaVu Sans", *[n for n in CJK_FAMILIES if n in names][:1])


def _draw_plan(ax: Any, record: RunRecord, site_xyz: np.ndarray | None, t: Translate) -> bool:
    """The top view, its long side upright (x and y swapped when the plan lies wider than tall)."""
    x0, x1, y0, y1 = _extent(record, site_xyz)
    swap = (x1 - x0) > (y1 - y0)

    def xy(a: Any) -> np.ndarray:
        p = np.asarray(a, dtype=float).reshape(-1, 2)
        return p[:, ::-1] if swap else p

    extent = (y0, y1, x0, x1) if swap else (x0, x1, y0, y1)
    drew_cloud = False
    if site_xyz is not None and len(site_xyz):
        pts = site_xyz[:, [1, 0, 2]] if swap else site_xyz
        img = height_image(pts, extent)
        if np.isfinite(img).any():
            im = ax.imshow(
                img,
                origin="lower",
                extent=extent,
                cmap="viridis",
                interpolation="nearest",
                vmin=0.0,
                vmax=max(0.5, float(np.nanpercentile(img, 99))),
            )
            bar = ax.figure.colorbar(im, ax=ax, fraction=0.05, pad=0.03)
            bar.set_label(t("height above ground (m)"), fontsize=7)
            bar.ax.tick_params(labelsize=6)
            drew_cloud = True
    ov = record.overlay
    styles = {
        "roi": dict(color="0.5", ls=":", lw=1.0, label=t("parking rectangle")),
        "outline": dict(color="red", lw=1.8, label=t("compartment outline")),
        "safe_zone": dict(color="orange", ls="--", lw=1.4, label=t("safe zone")),
    }
    for key, style in styles.items():
        if key in ov:
            p = xy(_closed(ov[key]))
            ax.plot(p[:, 0], p[:, 1], **style)
    if "corners" in ov:
        for i, (x, y) in enumerate(xy(ov["corners"])):
            ax.annotate(
                f"c{i + 1}",
                (x, y),
                textcoords="offset points",
                xytext=(3, 3),
                fontsize=7,
                color="red",
            )
    if "sampling" in ov:
        sp = xy(ov["sampling"])
        ax.scatter(sp[:, 0], sp[:, 1], marker="x", s=40, color="white", linewidths=2.5, zorder=4)
        ax.scatter(
            sp[:, 0],
            sp[:, 1],
            marker="x",
            s=30,
            color="black",
            zorder=5,
            label=t("sampling points"),
        )
        for i, (x, y) in enumerate(sp):
            ax.annotate(str(i + 1), (x, y), textcoords="offset points", xytext=(4, -9), fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_xlabel(t("site y (m)") if swap else t("site x (m)"), fontsize=7)
    ax.set_ylabel(t("site x (m)") if swap else t("site y (m)"), fontsize=7)
    ax.tick_params(labelsize=6)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.07), fontsize=6, ncol=2)
    if not drew_cloud:
        ax.set_title(t("no scan file kept for this run: outline only"), fontsize=6, color=FAINT)
    return drew_cloud


@dataclass
class Table:
    """A titled table drawn as text rows; ``widths`` are figure fractions of each column."""

    title: str
    header: list[str]
    rows: list[list[str]]
    widths: Sequence[float]
    marks: dict[int, str] | None = None  # row -> colour of its last cell


def _rule(fig: Figure, y: float, x0: float, x1: float, lw: float = 0.6, color: str = "0.6") -> None:
    fig.add_artist(Line2D([x0, x1], [y, y], transform=fig.transFigure, lw=lw, color=color))


def draw_table(fig: Figure, table: Table, x: float, top: float, bottom: float) -> int:
    """Draw as many rows as fit between ``top`` and ``bottom``; returns how many were drawn."""
    fig.text(x, top, table.title, fontsize=10, weight="bold", color=INK, va="top")
    y = top - 0.022
    width = sum(table.widths)
    cols = np.concatenate([[x], x + np.cumsum(table.widths)[:-1]])
    for cx, h in zip(cols, table.header, strict=True):
        fig.text(cx + 0.004, y, h, fontsize=7.5, weight="bold", color="0.25", va="bottom")
    _rule(fig, y - 0.003, x, x + width, lw=0.8, color="0.3")
    y -= ROW
    drawn = 0
    for i, row in enumerate(table.rows):
        if y < bottom:
            break
        if i % 2 == 0:
            band = Rectangle(
                (x, y - 0.0032), width, ROW, transform=fig.transFigure, color="0.94", lw=0
            )
            fig.add_artist(band)
        for j, (cx, cell) in enumerate(zip(cols, row, strict=True)):
            color = INK
            if table.marks and j == len(row) - 1 and i in table.marks:
                color = table.marks[i]
            fig.text(cx + 0.004, y, cell, fontsize=7.5, color=color, va="bottom")
        y -= ROW
        drawn += 1
    return drawn


FIELD_CHARS = 22  # what a quarter of the page's width holds at 10 pt


def _field(fig: Figure, x: float, y: float, label: str, value: str) -> None:
    if len(value) > FIELD_CHARS:
        value = value[: FIELD_CHARS - 1] + "…"
    fig.text(x, y, label, fontsize=7, color=FAINT, va="bottom")
    fig.text(x, y - 0.0145, value, fontsize=10, color=INK, va="bottom")


def _wrap(text: str, room: int) -> list[str]:
    """Lines of about ``room`` Latin characters (a CJK character takes two)."""
    wide = sum(1 for c in text if ord(c) >= 0x2E80)
    if wide > len(text) // 4:
        room //= 2
    return textwrap.wrap(text, room) or [""]


def fit_lines(text: str, width_in: float, fontsize: float, weight: str = "normal") -> list[str]:
    """Lines of ``text`` each at most ``width_in`` inches wide in the report's font, measured
    (a guess by characters cut bold Latin text at the page edge)."""
    import re

    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import TextToPath

    prop = FontProperties(size=fontsize, weight=weight)
    measure = TextToPath()

    def wide(s: str) -> bool:
        return measure.get_text_width_height_descent(s, prop, ismath=False)[0] > width_in * 72

    lines: list[str] = []
    line = ""
    for token in re.findall(r"[\u2e80-\uffff]|[^\s\u2e80-\uffff]+\s*|\s+", text):
        if line and wide((line + token).rstrip()):
            lines.append(line.rstrip())
            line = token.lstrip()
        else:
            line += token
    if line.strip() or not lines:
        lines.append(line.rstrip())
    return lines


def _short(text: str, room: int = 44) -> str:
    return text if len(text) <= room else "..." + text[-(room - 3) :]


def _header(fig: Figure, record: RunRecord, t: Translate) -> float:
    """Title, the who-where-when fields, the verdict and the dimensions; returns the y below."""
    fig.text(LEFT, 0.962, t("Grain truck sampling record"), fontsize=16, weight="bold", color=INK)
    fig.text(RIGHT, 0.962, t("Run %d") % record.id, fontsize=13, ha="right", color=INK)
    _rule(fig, 0.952, LEFT, RIGHT, lw=1.5, color="0.2")
    scan = record.scan_path or (t("pruned") if record.scan_pruned else t("not kept"))
    seed = "-" if record.seed is None else str(record.seed)
    fields = [
        (t("Station"), record.station),
        (t("Time (UTC)"), f"{record.started_at:%Y-%m-%d %H:%M:%S}"),
        (t("Operator"), record.operator),
        (t("Truck id"), record.truck_id or t("not given")),
        (t("Decision"), decision_text(record.decision, t)),
        (t("Seed"), seed),
        (t("Site version"), record.site_hash[:12]),
        (t("Scan file"), _short(Path(scan).name if record.scan_path else scan, FIELD_CHARS)),
    ]
    for i, (label, value) in enumerate(fields):
        row, col = divmod(i, 4)
        _field(fig, LEFT + col * 0.225, 0.925 - row * 0.036, label, value)
    top = 0.846
    ok = bool(record.ok)
    if ok:
        verdict = t("PASS: the compartment was located and its points could be sampled")
    else:
        verdict = t("REFUSED: %s") % reason_text(record, t)
    lines = fit_lines(verdict, (RIGHT - LEFT - 0.024) * A4[0], 10, "bold")
    height = 0.012 + 0.015 * len(lines)
    box = Rectangle(
        (LEFT, top - height),
        RIGHT - LEFT,
        height,
        transform=fig.transFigure,
        color=GOOD if ok else BAD,
    )
    fig.add_artist(box)
    for i, line in enumerate(lines):
        fig.text(
            LEFT + 0.012, top - 0.017 - 0.015 * i, line, fontsize=10, weight="bold", color="white"
        )
    y = top - height - 0.028
    if record.length is not None and record.width is not None:
        dims = f"{t('Length')} {record.length:.2f} m    {t('Width')} {record.width:.2f} m"
        fig.text(LEFT, y, dims, fontsize=13, weight="bold", color=INK)
    return y - 0.02


def _footer(fig: Figure, record: RunRecord, t: Translate, page: int, pages: int) -> None:
    _rule(fig, 0.055, LEFT, RIGHT)
    total = record.result.get("timings", {}).get("total")
    left = f"truckloc · {t('Run %d') % record.id} · {record.started_at:%Y-%m-%d}"
    if total is not None:
        left += " · " + t("Processing time %.2f s") % float(total)
    if record.recording_path:
        left += " · " + t("raw recording %s (truckloc replay)") % _short(record.recording_path, 60)
    fig.text(LEFT, 0.04, left, fontsize=6.5, color=FAINT)
    fig.text(RIGHT, 0.04, t("Page %d of %d") % (page, pages), fontsize=6.5, color=FAINT, ha="right")


def _signatures(fig: Figure, y: float, t: Translate) -> None:
    for x, label in ((LEFT, t("Inspector")), (0.55, t("Signature"))):
        fig.text(x, y, label, fontsize=8, color=FAINT)
        _rule(fig, y - 0.003, x + 0.11, x + 0.38, lw=0.6, color="0.3")


def _verification(fig: Figure, x: float, y: float, width: float, state: Any, t: Translate) -> float:
    text, good = verification_text(state, t)
    fig.text(x, y, t("Station verification"), fontsize=10, weight="bold", color=INK, va="top")
    lines = _wrap(text, max(20, int(width * 118)))
    for i, line in enumerate(lines):
        fig.text(x, y - 0.022 - 0.013 * i, line, fontsize=7.5, color=GOOD if good else BAD)
    return y - 0.03 - 0.013 * len(lines)


def _tables(record: RunRecord, t: Translate) -> tuple[Table, Table]:
    header, rows = sampling_table(record, t)
    if len(header) == 6:
        widths: list[float] = [0.03, 0.07, 0.07, 0.095, 0.115, 0.12]
    else:
        widths = [0.04, 0.1, 0.1, 0.26]
    if not rows:
        rows = [["", t("no sampling points: the truck was not located"), "", ""][: len(header)]]
    sampling = Table(t("Sampling points"), header, rows, widths)
    title, cheader, crows = checks_table(record, t)
    cwidths = [0.28, 0.07, 0.08, 0.07] if len(cheader) == 4 else [0.35, 0.15]
    marks = {i: BAD for i, r in enumerate(crows) if len(r) == 4 and r[3] == t("did not pass")}
    return sampling, Table(title, cheader, crows, cwidths, marks)


def _continued(table: Table, done: int, t: Translate) -> Table:
    title = f"{table.title} {t('(continued)')}"
    marks = {i - done: c for i, c in (table.marks or {}).items() if i >= done}
    return Table(title, table.header, table.rows[done:], table.widths, marks)


def _pages(
    record: RunRecord, site_xyz: np.ndarray | None, state: Any, t: Translate
) -> list[Figure]:
    sampling, checks = _tables(record, t)
    fig = Figure(figsize=A4)
    FigureCanvasPdf(fig)
    y = _header(fig, record, t)
    split = 0.56  # the tables' column ends here; the top view stands right of it
    fig.text(split + 0.04, y, t("Top view"), fontsize=10, weight="bold", color=INK, va="top")
    ax = fig.add_axes((split + 0.08, 0.16, RIGHT - split - 0.1, y - 0.2))
    _draw_plan(ax, record, site_xyz, t)
    n = draw_table(fig, sampling, LEFT, y, 0.40)
    used = y - 0.022 - ROW * (n + 1) - 0.02
    cy = _verification(fig, LEFT, used, split - LEFT, state, t) - 0.01
    m = draw_table(fig, checks, LEFT, cy, 0.10) if checks.rows else 0
    _signatures(fig, 0.075, t)
    figs = [fig]
    left = [(sampling, n), (checks, m)]
    while any(d < len(tab.rows) for tab, d in left):
        more = Figure(figsize=A4)
        FigureCanvasPdf(more)
        top = 0.95
        new = []
        for tab, done in left:
            if done < len(tab.rows) and top > 0.12:
                rest = _continued(tab, done, t)
                k = max(1, draw_table(more, rest, LEFT, top, 0.08))
                top -= 0.022 + ROW * (k + 1) + 0.03
                done += k
            new.append((tab, done))
        left = new
        figs.append(more)
    for i, f in enumerate(figs, 1):
        _footer(f, record, t, i, len(figs))
    return figs


def render_report(
    record: RunRecord,
    out: str | os.PathLike[str],
    *,
    xyz: np.ndarray | None = None,
    verification: VerificationState | None = None,
    translate: Translate | None = None,
) -> Path:
    """Write the run's PDF report (atomically) and return its path.

    ``xyz`` is the scan in the scanner frame when the caller already has it loaded; otherwise
    the kept scan file is read. ``verification`` is the station's state at the run's time
    (records.report_text.verification_at). ``translate`` maps each English text of
    records.report_text to the reader's language (identity: English).
    """
    out = Path(out)
    if out.suffix.lower() != ".pdf":
        raise InputError(f"the report file must end in .pdf: {out}")
    t: Translate = translate or (lambda s: s)
    site_xyz = cloud_site_xyz(record, xyz)
    tmp = out.with_name(f".{out.name}.part")
    rc = {"pdf.fonttype": 42, "font.size": 8, "font.family": list(font_families())}
    quiet = logging.getLogger("matplotlib.font_manager")  # the CJK font has no bold: fine
    level = quiet.level
    quiet.setLevel(logging.ERROR)
    try:
        with mpl.rc_context(rc), PdfPages(tmp) as pdf:
            for fig in _pages(record, site_xyz, verification, t):
                pdf.savefig(fig)
            meta = pdf.infodict()
            meta["Title"] = f"truckloc run {record.id}"
            meta["Creator"] = "truckloc"
        os.replace(tmp, out)
    except OSError as err:
        with contextlib.suppress(OSError):  # e.g. the folder is a file: nothing to remove
            tmp.unlink()
        raise InputError(f"cannot write the report {out}: {err.strerror or err}") from err
    finally:
        quiet.setLevel(level)
    return out

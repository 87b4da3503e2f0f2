"""The per-truck PDF report: a top-down picture of the scan with the outline, safe zone and
sampling points, and the figures a depot shows when a sampling is questioned."""

from __future__ import annotations

import contextlib
import os
import textwrap
from pathlib import Path
from typing import Any

import matplotlib as mpl
import numpy as np
from matplotlib.backends.backend_pdf import FigureCanvasPdf, PdfPages
from matplotlib.figure import Figure

from core.errors import InputError, ScanError
from records.runs import RunRecord

MAX_REPORT_POINTS = 400_000
CELL = 0.05  # m, pixel of the top-down picture
A4 = (8.27, 11.69)
LINE_CHARS = 100
FIRST_PAGE_LINES = 30
MORE_PAGE_LINES = 78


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
        lo, hi = allp.min(axis=0) - 1.5, allp.max(axis=0) + 1.5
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


def _draw_plan(ax: Any, record: RunRecord, site_xyz: np.ndarray | None) -> bool:
    extent = _extent(record, site_xyz)
    drew_cloud = False
    if site_xyz is not None and len(site_xyz):
        img = height_image(site_xyz, extent)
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
            ax.figure.colorbar(im, ax=ax, fraction=0.04, pad=0.02, label="height above ground (m)")
            drew_cloud = True
    ov = record.overlay
    styles = {
        "roi": dict(color="0.5", ls=":", lw=1.0, label="parking rectangle"),
        "outline": dict(color="red", lw=1.8, label="compartment outline"),
        "safe_zone": dict(color="orange", ls="--", lw=1.4, label="safe zone"),
    }
    for key, style in styles.items():
        if key in ov:
            p = _closed(ov[key])
            ax.plot(p[:, 0], p[:, 1], **style)
    if "corners" in ov:
        for i, (x, y) in enumerate(np.asarray(ov["corners"]).reshape(-1, 2)):
            ax.annotate(
                f"c{i + 1}",
                (x, y),
                textcoords="offset points",
                xytext=(4, 4),
                fontsize=8,
                color="red",
            )
    if "sampling" in ov:
        sp = np.asarray(ov["sampling"]).reshape(-1, 2)
        ax.scatter(sp[:, 0], sp[:, 1], marker="x", s=50, color="white", linewidths=2.5, zorder=4)
        ax.scatter(
            sp[:, 0], sp[:, 1], marker="x", s=40, color="black", zorder=5, label="sampling points"
        )
        for i, (x, y) in enumerate(sp):
            ax.annotate(str(i + 1), (x, y), textcoords="offset points", xytext=(5, -10), fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_xlabel("site x (m)")
    ax.set_ylabel("site y (m)")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    if not drew_cloud:
        ax.text(
            0.5,
            0.02,
            "no scan file kept for this run: outline only",
            transform=ax.transAxes,
            ha="center",
            fontsize=8,
            color="0.4",
        )
    return drew_cloud


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, list | tuple):
        return ", ".join(_fmt(x) for x in v[:6]) + (" ..." if len(v) > 6 else "")
    if isinstance(v, dict):
        return "; ".join(f"{k}={_fmt(x)}" for k, x in v.items())
    return str(v)


def _short(text: str, room: int = 90) -> str:
    return text if len(text) <= room else text[: room // 3] + " ... " + text[-(2 * room // 3) :]


def report_lines(record: RunRecord) -> list[str]:
    """The text of the report, one line each (also what the tests look for)."""
    dims = (
        f"Length {record.length:.2f} m    Width {record.width:.2f} m"
        if record.length is not None and record.width is not None
        else f"Not localized: {record.error or 'no result'}"
    )
    lines = [
        f"truckloc run {record.id}  -  {record.started_at:%Y-%m-%d %H:%M:%S} UTC",
        f"Station {record.station}    Operator {record.operator}    Decision {record.decision}",
        dims,
        f"Sampling points {0 if record.sampling_points is None else len(record.sampling_points)}"
        f"    Seed {record.seed if record.seed is not None else '-'}",
        f"Site version {record.site_hash[:12]}    Site file {_short(record.site_path or '-')}",
        f"Scan file {_short(record.scan_path or ('pruned' if record.scan_pruned else '-'))}",
    ]
    if record.recording_path:
        lines.append(f"Raw recording {_short(record.recording_path)} (truckloc replay)")
    if record.quality:
        lines.append("Quality:")
        lines += [f"  {k}: {_fmt(v)}" for k, v in sorted(record.quality.items())]
    if record.sampling_points_arm is not None:
        lines.append("Arm points (mm, arm frame) and what the arm reported:")
        by_k = {p.k: p for p in record.arm_points}
        for k, xyz in enumerate(np.asarray(record.sampling_points_arm).reshape(-1, 3)):
            rep = by_k.get(k)
            status = rep.status if rep else "not sent"
            lines.append(f"  {k + 1}: {xyz[0]:.0f}, {xyz[1]:.0f}, {xyz[2]:.0f}  {status}")
    total = record.result.get("timings", {}).get("total")
    if total is not None:
        lines.append(f"Processing time {float(total):.2f} s")
    return [
        part
        for line in lines
        for part in textwrap.wrap(line, LINE_CHARS, subsequent_indent="      ") or [""]
    ]


def render_report(
    record: RunRecord, out: str | os.PathLike[str], *, xyz: np.ndarray | None = None
) -> Path:
    """Write the run's PDF report (atomically) and return its path.

    ``xyz`` is the scan in the scanner frame when the caller already has it loaded; otherwise
    the kept scan file is read.
    """
    out = Path(out)
    if out.suffix.lower() != ".pdf":
        raise InputError(f"the report file must end in .pdf: {out}")
    site_xyz = cloud_site_xyz(record, xyz)
    lines = report_lines(record)
    tmp = out.with_name(f".{out.name}.part")
    try:
        with mpl.rc_context({"pdf.fonttype": 42, "font.size": 9}), PdfPages(tmp) as pdf:
            fig = Figure(figsize=A4)
            FigureCanvasPdf(fig)
            ax = fig.add_axes((0.1, 0.42, 0.8, 0.52))
            ax.set_title(f"Run {record.id}: top view", fontsize=11)
            _draw_plan(ax, record, site_xyz)
            y = 0.38
            for line in lines[:FIRST_PAGE_LINES]:
                fig.text(0.08, y, line, fontsize=9, family="DejaVu Sans")
                y -= 0.0118
            pdf.savefig(fig)
            for start in range(FIRST_PAGE_LINES, len(lines), MORE_PAGE_LINES):
                fig2 = Figure(figsize=A4)
                FigureCanvasPdf(fig2)
                y = 0.95
                for line in lines[start : start + MORE_PAGE_LINES]:
                    fig2.text(0.08, y, line, fontsize=9)
                    y -= 0.0118
                pdf.savefig(fig2)
            meta = pdf.infodict()
            meta["Title"] = f"truckloc run {record.id}"
            meta["Creator"] = "truckloc"
        os.replace(tmp, out)
    except OSError as err:
        with contextlib.suppress(OSError):  # e.g. the folder is a file: nothing to remove
            tmp.unlink()
        raise InputError(f"cannot write the report {out}: {err.strerror}") from err
    return out

"""What the per-run report says, apart from how it is drawn: its labels (English source texts a
caller may translate: the records package knows no Qt), the sampling table, the checks table
and the station's verification state at the run's time."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any

import numpy as np
import sqlalchemy as sa

from records import schema
from records.database import HistoryDatabase
from records.runs import RunRecord
from records.verification import Verification

Translate = Callable[[str], str]

# Every text the report shows, as the translation's source texts (context "Report").
LABELS = (
    "Grain truck sampling record",
    "Run %d",
    "Station",
    "Time (UTC)",
    "Operator",
    "Truck id",
    "Decision",
    "Seed",
    "Site version",
    "Scan file",
    "pruned",
    "not kept",
    "not given",
    "PASS: the compartment was located and its points could be sampled",
    "REFUSED: %s",
    "no result",
    "Length",
    "Width",
    "Top view",
    "site x (m)",
    "site y (m)",
    "height above ground (m)",
    "parking rectangle",
    "compartment outline",
    "safe zone",
    "sampling points",
    "no scan file kept for this run: outline only",
    "Sampling points",
    "x (m)",
    "y (m)",
    "surface (m)",
    "depth limit (m)",
    "Arm",
    "no sampling points: the truck was not located",
    "Station verification",
    "verified %s by %s against %s: deviation %.1f cm (limit %.1f cm); valid until %s",
    "OVERDUE: the last passing verification (%s) expired on %s",
    "NOT VERIFIED: no passing verification before this run",
    "not known: the report was made without the station's history",
    "Quality checks",
    "Check",
    "Figure",
    "Limit",
    "Result",
    "ok",
    "did not pass",
    "Quality figures",
    "Processing time %.2f s",
    "raw recording %s (truckloc replay)",
    "Inspector",
    "Signature",
    "Page %d of %d",
    "(continued)",
    "sent",
    "refused",
    "aborted",
    "failed",
    "located",
    "sampled",
    "not sampled",
    "fault %d",
    "not sent",
)

# The checks of core.checks by name, in words an inspector reads (unknown names are shown as
# they are); the names whose figure must reach the limit from above ("at least").
CHECK_LABELS = {
    "sampling_density": "scanner returns per square degree",
    "side_line_inliers": "side panel: points on its line",
    "side_inlier_fraction": "side panel: share of points on its line",
    "side_line_rms": "side panel: line RMS (m)",
    "side_end_at_roi": "side panel: walk ends at the parking edge",
    "side_coverage": "side panel: covered share of its length",
    "side_bulge": "side panel: bulge (m)",
    "rear_line_inliers": "rear panel: points on its line",
    "rear_inlier_fraction": "rear panel: share of points on its line",
    "rear_line_rms": "rear panel: line RMS (m)",
    "rear_end_at_roi": "rear panel: walk ends at the parking edge",
    "rear_coverage": "rear panel: covered share of its length",
    "rear_bulge": "rear panel: bulge (m)",
    "corner_angle": "corner off a right angle (degrees)",
    "length_range": "length (m)",
    "width_range": "width (m)",
    "outside_roi": "corners outside the parking rectangle (m)",
    "side_continuation": "side panel: points past its end",
    "rear_continuation": "rear panel: points past its end",
    "front_face_conflict": "front panel against the side's end (m)",
    "top_step": "side panel: top edge off the top up to its end (m)",
    "cross_wall": "wall across the inside (m from the rear)",
    "facing_wall": "wall facing the scanner inside (m from the rear)",
    "rear_thickness": "rear panel thickness (m)",
    "rays_through_walls": "rays through a located panel",
}
AT_LEAST = {
    "sampling_density",
    "side_line_inliers",
    "side_inlier_fraction",
    "side_coverage",
    "rear_line_inliers",
    "rear_inlier_fraction",
    "rear_coverage",
    "length_range",
    "width_range",
}
ARM_STATUS_TEXT = {"sampled": "sampled", "not_sampled": "not sampled", "aborted": "aborted"}


def all_texts() -> tuple[str, ...]:
    """Every source text the report may pass to its translate function."""
    return (*LABELS, *CHECK_LABELS.values())


@dataclass(frozen=True)
class VerificationState:
    """The station's verification as it stood when the run was made."""

    last: Verification | None  # the last passing verification at or before the run
    valid_until: datetime | None
    current: bool  # the run fell inside the last passing verification's interval


def verification_at(db: HistoryDatabase, at: datetime) -> VerificationState:
    """The last passing verification at or before ``at``, and whether it was still valid."""
    v = schema.verifications
    q = (
        sa.select(v)
        .where(v.c.passed.is_(True), v.c.at <= at)
        .order_by(v.c.at.desc(), v.c.id.desc())
        .limit(1)
    )
    with db.connect() as conn:
        row = conn.execute(q).first()
    if row is None:
        return VerificationState(None, None, False)
    last = Verification(**row._asdict())
    until = last.at + timedelta(days=db.settings().verification_interval_days)
    return VerificationState(last, until, at < until)


def verification_text(state: VerificationState | None, t: Translate) -> tuple[str, bool]:
    """One sentence on the station's verification, and whether it is good."""
    if state is None:
        return t("not known: the report was made without the station's history"), False
    last = state.last
    if last is None:
        return t("NOT VERIFIED: no passing verification before this run"), False
    day = f"{last.at:%Y-%m-%d}"
    until = f"{state.valid_until:%Y-%m-%d}" if state.valid_until else "-"
    if not state.current:
        return t("OVERDUE: the last passing verification (%s) expired on %s") % (day, until), False
    text = t("verified %s by %s against %s: deviation %.1f cm (limit %.1f cm); valid until %s") % (
        day,
        last.technician,
        last.reference,
        100 * last.deviation,
        100 * last.limit,
        until,
    )
    return text, True


def arm_status_text(record: RunRecord, k: int, t: Translate) -> str:
    """What the arm reported for point k: sampled, not sampled, aborted, a fault or not sent."""
    rep = next((p for p in record.arm_points if p.k == k), None)
    if rep is None:
        return t("not sent")
    if rep.status == "fault":
        return t("fault %d") % rep.fault
    return t(ARM_STATUS_TEXT.get(rep.status, rep.status))


def _num(v: Any, digits: int = 2) -> str:
    return "-" if v is None else f"{float(v):.{digits}f}"


def sampling_positions(record: RunRecord) -> np.ndarray:
    """Site-frame (K, 2) positions: the result's ``sampling`` list, else the drawn overlay."""
    entries = record.result.get("sampling")
    if isinstance(entries, list) and entries and all("site" in e for e in entries):
        return np.asarray([e["site"][:2] for e in entries], dtype=float).reshape(-1, 2)
    sp = record.overlay.get("sampling")
    return np.empty((0, 2)) if sp is None else np.asarray(sp, dtype=float).reshape(-1, 2)


def sampling_table(record: RunRecord, t: Translate) -> tuple[list[str], list[list[str]]]:
    """Header and rows: #, x, y, surface and depth limit (when the result has them), arm."""
    entries = record.result.get("sampling")
    entries = entries if isinstance(entries, list) else []
    pos = sampling_positions(record)
    depth = bool(entries) and any("surface_z" in e or "depth_limit_z" in e for e in entries)
    header = ["#", t("x (m)"), t("y (m)")]
    if depth:
        header += [t("surface (m)"), t("depth limit (m)")]
    header.append(t("Arm"))
    rows = []
    for k, (x, y) in enumerate(pos.tolist()):
        row = [str(k + 1), f"{x:.2f}", f"{y:.2f}"]
        if depth:
            e = entries[k] if k < len(entries) else {}
            row += [_num(e.get("surface_z")), _num(e.get("depth_limit_z"))]
        row.append(arm_status_text(record, k, t))
        rows.append(row)
    return header, rows


def _fig(v: Any) -> str:
    if v is None:
        return "-"
    v = float(v)
    if v == int(v):
        return f"{int(v):d}"
    return f"{v:.4g}" if abs(v) < 1000 else f"{v:.0f}"


def refusing_checks(record: RunRecord) -> list[dict[str, Any]]:
    """``quality["checks"]`` with the check that refused the truck marked as not passed: the
    one ``quality["refused_by"]`` names (added as a row when the table does not hold it)."""
    quality = record.quality
    raw = quality.get("checks")
    checks = [dict(c) for c in raw if isinstance(c, Mapping)] if isinstance(raw, list) else []
    by = quality.get("refused_by")
    if record.ok or not by or any(c.get("fired") for c in checks):
        return checks
    for c in checks:
        if c.get("name") == by:
            c["fired"] = True
            return checks
    return [*checks, {"name": str(by), "figure": None, "threshold": None, "fired": True}]


def checks_table(record: RunRecord, t: Translate) -> tuple[str, list[str], list[list[str]]]:
    """Title, header and rows of the quality figures against their limits.

    The result's ``quality["checks"]`` (name, figure, threshold, fired) when present; for an
    older result, its plain top-level figures.
    """
    quality = record.quality
    checks = refusing_checks(record)
    if checks:
        header = [t("Check"), t("Figure"), t("Limit"), t("Result")]
        rows = []
        for c in checks:
            name = str(c.get("name", "?"))
            if c.get("figure") is None and c.get("threshold") is None and not c.get("fired"):
                continue  # a check with nothing to show (its evidence was absent)
            label = t(CHECK_LABELS[name]) if name in CHECK_LABELS else name
            if name == "sampling":  # the sampling plan refused the truck
                label = t("sampling points")
            limit = _fig(c.get("threshold"))
            if c.get("threshold") is not None:
                limit = ("≥ " if name in AT_LEAST else "≤ ") + limit
            verdict = t("did not pass") if c.get("fired") else t("ok")
            rows.append([label, _fig(c.get("figure")), limit, verdict])
        return t("Quality checks"), header, rows
    header = [t("Check"), t("Figure")]
    rows = [
        [str(k), _fig(v)]
        for k, v in sorted(quality.items())
        if isinstance(v, int | float) and not isinstance(v, bool)
    ]
    return t("Quality figures"), header, rows


def reason_text(record: RunRecord, t: Translate) -> str:
    """Why the run was refused: in the reader's language when ``t`` can say the result's
    registered reason (``t.reason(msg_id, figures, english)``), else the English sentence."""
    english = record.error or t("no result")
    say = getattr(t, "reason", None)
    msg_id = record.result.get("error_id")
    if say is None or not msg_id:
        return english
    return str(say(msg_id, dict(record.result.get("error_args") or {}), english))


def decision_text(decision: str, t: Translate) -> str:
    return t(decision) if decision in ("sent", "refused", "aborted", "located") else decision

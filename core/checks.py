"""The judge as a table: every check that can refuse a located compartment, in the order they
are asked, each one function from the evidence to a Reason or None, each naming the physical
evidence it reads, with its figure and threshold. A check reads the panels, the outline and the
rays the scanner cast, never the shape of the load."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from core.freespace import WallRays
from core.method_config import MethodConfig
from core.panel import PanelFit
from core.reasons import Reason, register
from core.roi import RoiFrame


@dataclass
class Evidence:
    """What the checks read: the two panel fits and walks, the outline, and the other readings."""

    side: PanelFit
    rear: PanelFit
    angle: float  # deg between the side and rear lines
    length: float
    width: float
    local: np.ndarray  # (4, 2) corners c1..c4 in the ROI frame
    frame: RoiFrame
    m: MethodConfig
    rear_far: bool
    cross_wall: float | None = None
    top_step: tuple[float, float] | None = None  # (m from the rear, m the edge is off the top)
    facing_wall: float | None = None
    rays: list[WallRays] = field(default_factory=list)


@dataclass(frozen=True)
class Outcome:
    """One check's answer: its figure and threshold, and the reason when it refuses."""

    figure: float | None
    threshold: float | None
    reason: Reason | None = None


@dataclass(frozen=True)
class Check:
    name: str
    evidence: str  # the physical evidence it reads
    run: Callable[[Evidence], Outcome]


def _fig(v: Any) -> float | None:
    if v is None:
        return None
    v = float(v)
    return round(v, 4) if np.isfinite(v) else None


R_INLIERS = register(
    "line_inliers",
    "Too few points on the {panel} panel ({inliers}, need {need}) to trust its line.",
)
R_FRACTION = register(
    "inlier_fraction",
    "The {panel} panel is not one straight face: only {percent:.0f}% of its points fit a line.",
)
R_RMS = register(
    "line_rms",
    "The {panel} panel is not straight enough (line RMS {rms_cm:.1f} cm, limit {limit_cm:.1f} cm).",
)
R_ROI_END = register(
    "end_at_roi",
    "The {panel} panel runs to the edge of the parking rectangle; its far end is not seen.",
)
R_COVERAGE = register(
    "coverage", "Only {percent:.0f}% of the {panel} panel is visible; something hides it."
)
R_BULGE = register("bulge", "The {panel} panel bulges by {bulge_cm:.0f} cm; the truck is deformed.")
R_ANGLE = register(
    "corner_angle",
    "The side and rear panels meet at {angle:.1f} deg, not at a right angle; the panels were "
    "not found reliably.",
)
R_LENGTH = register(
    "length_range", "The measured compartment length {length:.2f} m is outside {lo:g}..{hi:g} m."
)
R_WIDTH = register(
    "width_range", "The measured compartment width {width:.2f} m is outside {lo:g}..{hi:g} m."
)
R_OUTSIDE = register(
    "outside_roi",
    "The compartment reaches outside the parking rectangle; the truck is not parked in it.",
)
R_CONTINUATION = register(
    "continuation",
    "The {panel} panel goes on past the end found {end:.2f} m from the rear corner "
    "({percent:.0f}% of its points continue there); its end is not certain.",
)
R_FACE_CONFLICT = register(
    "front_face_conflict",
    "The side panel's end found by the walk ({walk:.2f} m from the rear) and the front panel's "
    "inner face ({face:.2f} m with the panel thickness) disagree by {apart_cm:.0f} cm "
    "(tolerance {tol_cm:.0f} cm); the compartment's end is not certain.",
)
R_TOP_STEP = register(
    "top_step",
    "The side panel's top edge changes by {step_cm:.0f} cm {at:.2f} m from the rear and stays "
    "so up to the end found {before:.2f} m on: the side may run on into a cab or a load close in "
    "front; the compartment's end is not certain.",
)
R_CROSS_WALL = register(
    "cross_wall",
    "A wall at panel height crosses the compartment {at:.2f} m from the rear, {before:.2f} m "
    "before the end found: the side panel may run on into a cab or a load close in front; the "
    "compartment's end is not certain.",
)
R_FACING_WALL = register(
    "facing_wall",
    "A wall facing the scanner crosses the compartment {at:.2f} m from the rear, {before:.2f} m "
    "before the end found: the side panel may run on into a cab or a load close in front; the "
    "compartment's end is not certain.",
)
R_RAYS = register(
    "rays_through_wall",
    "Rays from the scanner passed through the {wall} panel found, {at:.2f} m from its corner "
    "({percent:.0f}% of the rays that reached it there, limit {limit:.0f}%): no panel stands "
    "there; the compartment is not where it was found.",
)
R_LAYOUT = register(
    "rear_seen_from_behind",
    "The rear panel should be seen from inside (rear far) but the scanner stands behind it; "
    "the layout does not match this truck.",
)
R_STEP = register(
    "thickness_step",
    "The side panel runs on {step_cm:.1f} cm behind the rear panel's line, more than its "
    "thickness ({rim_cm:.1f} cm at its top rim); the rear corners are not certain.",
)
R_UNMEASURED = register(
    "thickness_unmeasured",
    "The rear panel is seen only from inside and its thickness could not be measured (one of "
    "its two estimates found no points); the rear corners are not certain.",
)
R_INCONSISTENT = register(
    "thickness_inconsistent",
    "The rear panel is seen only from inside and its thickness could not be measured "
    "consistently ({rough_cm:.1f} cm against {edge_cm:.1f} cm, tolerance {tol_cm:.0f} cm).",
)
R_SPARSE = register(
    "too_sparse",
    "The scan is too sparse to judge: {found:.1f} returns per square degree over the parking "
    "rectangle, the method is validated from {need:.0f}; check the scan's duration and the "
    "scanner's settings.",
)
R_THICKNESS = register(
    "thickness_range",
    "The measured panel thickness {thickness_cm:.1f} cm is outside {lo_cm:.0f}..{hi_cm:.0f} cm; "
    "the rear corners are not certain.",
)


def _panel_checks(name: str) -> list[Check]:
    def panel(ev: Evidence) -> PanelFit:
        return ev.side if name == "side" else ev.rear

    def inliers(ev: Evidence) -> Outcome:
        p, m = panel(ev), ev.m
        n = p.fit.n_inliers
        bad = n < m.min_line_inliers
        why = Reason(R_INLIERS, {"panel": name, "inliers": n, "need": m.min_line_inliers})
        return Outcome(float(n), float(m.min_line_inliers), why if bad else None)

    def fraction(ev: Evidence) -> Outcome:
        p, m = panel(ev), ev.m
        f = p.fit.n_inliers / max(p.n_band, 1)
        why = Reason(R_FRACTION, {"panel": name, "percent": 100 * f})
        return Outcome(_fig(f), m.min_inlier_fraction, why if f < m.min_inlier_fraction else None)

    def rms(ev: Evidence) -> Outcome:
        p, m = panel(ev), ev.m
        why = Reason(
            R_RMS, {"panel": name, "rms_cm": 100 * p.fit.rms, "limit_cm": 100 * m.max_line_rms}
        )
        return Outcome(_fig(p.fit.rms), m.max_line_rms, why if p.fit.rms > m.max_line_rms else None)

    def roi_end(ev: Evidence) -> Outcome:
        p = panel(ev)
        why = Reason(R_ROI_END, {"panel": name})
        return Outcome(None, None, why if p.stop == "roi" else None)

    def coverage(ev: Evidence) -> Outcome:
        p, m = panel(ev), ev.m
        bad = p.coverage < m.min_coverage
        why = Reason(R_COVERAGE, {"panel": name, "percent": 100 * p.coverage})
        return Outcome(_fig(p.coverage), m.min_coverage, why if bad else None)

    def bulge(ev: Evidence) -> Outcome:
        p, m = panel(ev), ev.m
        why = Reason(R_BULGE, {"panel": name, "bulge_cm": 100 * p.bulge})
        return Outcome(_fig(abs(p.bulge)), m.max_bulge, why if abs(p.bulge) > m.max_bulge else None)

    face = f"the {name} panel's outer face: its RANSAC line"
    return [
        Check(f"{name}_line_inliers", f"{face} inliers", inliers),
        Check(f"{name}_inlier_fraction", f"{face} inliers per point in its band", fraction),
        Check(f"{name}_line_rms", f"{face} RMS, m", rms),
        Check(f"{name}_end_at_roi", f"the {name} panel's walk reaching the ROI's edge", roi_end),
        Check(f"{name}_coverage", f"the {name} panel's occupied fraction of its length", coverage),
        Check(f"{name}_bulge", f"the {name} panel's middle against its end stretches, m", bulge),
    ]


def corner_angle(ev: Evidence) -> Outcome:
    off = abs(90.0 - ev.angle)
    why = Reason(R_ANGLE, {"angle": ev.angle})
    return Outcome(
        _fig(off), ev.m.max_corner_angle_error, why if off > ev.m.max_corner_angle_error else None
    )


def length_range(ev: Evidence) -> Outcome:
    m = ev.m
    bad = not m.min_length <= ev.length <= m.max_length
    why = Reason(R_LENGTH, {"length": ev.length, "lo": m.min_length, "hi": m.max_length})
    return Outcome(_fig(ev.length), m.min_length, why if bad else None)


def width_range(ev: Evidence) -> Outcome:
    m = ev.m
    bad = not m.min_width <= ev.width <= m.max_width
    why = Reason(R_WIDTH, {"width": ev.width, "lo": m.min_width, "hi": m.max_width})
    return Outcome(_fig(ev.width), m.min_width, why if bad else None)


def outside_roi(ev: Evidence) -> Outcome:
    a_out = np.abs(ev.local[:, 0]) - ev.frame.half_length
    b_out = np.abs(ev.local[:, 1]) - ev.frame.half_width
    out = float(max(a_out.max(), b_out.max()))
    why = Reason(R_OUTSIDE, {"outside": out})
    return Outcome(_fig(out), ev.m.roi_tolerance, why if out > ev.m.roi_tolerance else None)


def _continuation(name: str) -> Check:
    def run(ev: Evidence) -> Outcome:
        p, m = (ev.side if name == "side" else ev.rear), ev.m
        ratio = float(p.info.get("continuation", 0.0))
        counted = p.info.get("continuation_points", 0) >= m.continuation_min_points
        # an end at a gap the rays passed through is read on those rays: what follows the gap
        # (a cab's side close in front) is another body, not this panel going on
        counted &= p.stop != "gap"
        # nor at a front panel found across the inside: its side continues as another body's
        counted &= p.stop != "front_panel"
        why = Reason(R_CONTINUATION, {"panel": name, "end": p.end, "percent": 100 * ratio})
        return Outcome(
            _fig(ratio), m.max_continuation, why if counted and ratio > m.max_continuation else None
        )

    return Check(
        f"{name}_continuation",
        f"the {name} panel's upper-part points just past its end, per point just before it "
        "(not asked at a gap the rays passed through)",
        run,
    )


def front_face_conflict(ev: Evidence) -> Outcome:
    conflict = ev.side.info.get("front_face_conflict")
    m = ev.m
    if conflict is None:
        return Outcome(None, m.front_face_agreement)
    why = Reason(
        R_FACE_CONFLICT,
        {
            "walk": ev.side.end,
            "face": ev.side.end + conflict,
            "apart_cm": 100 * abs(conflict),
            "tol_cm": 100 * m.front_face_agreement,
        },
    )
    return Outcome(_fig(abs(conflict)), m.front_face_agreement, why)


def top_step(ev: Evidence) -> Outcome:
    if ev.top_step is None:
        return Outcome(None, ev.m.top_step)
    at, off = ev.top_step
    why = Reason(R_TOP_STEP, {"at": at, "before": ev.length - at, "step_cm": 100 * abs(off)})
    return Outcome(_fig(abs(off)), ev.m.top_step, why)


def cross_wall(ev: Evidence) -> Outcome:
    if ev.cross_wall is None:
        return Outcome(None, ev.m.wall_clearance)
    why = Reason(R_CROSS_WALL, {"at": ev.cross_wall, "before": ev.length - ev.cross_wall})
    return Outcome(_fig(ev.cross_wall), ev.m.wall_clearance, why)


def facing_wall(ev: Evidence) -> Outcome:
    if ev.facing_wall is None:
        return Outcome(None, ev.m.wall_clearance)
    why = Reason(R_FACING_WALL, {"at": ev.facing_wall, "before": ev.length - ev.facing_wall})
    return Outcome(_fig(ev.facing_wall), ev.m.wall_clearance, why)


def free_space(ev: Evidence) -> Outcome:
    m = ev.m
    if not ev.rays:
        return Outcome(None, m.max_carve_fraction)
    worst = max(ev.rays, key=lambda w: w.fraction)
    if worst.fraction <= m.max_carve_fraction:
        return Outcome(_fig(worst.fraction), m.max_carve_fraction)
    why = Reason(
        R_RAYS,
        {
            "wall": worst.wall.replace("_", " "),
            "at": worst.at,
            "percent": 100 * worst.fraction,
            "limit": 100 * m.max_carve_fraction,
            "through": worst.through,
        },
    )
    return Outcome(_fig(worst.fraction), m.max_carve_fraction, why)


def rear_thickness(ev: Evidence) -> Outcome:
    """Rear far: c1 and the width rest on the panel thickness (the side's top rim, else the
    outer face's step behind c1); refuse when it is not a panel's or the evidence disagrees."""
    m = ev.m
    info = ev.rear.info
    if not ev.rear_far:
        return Outcome(None, None)
    thickness = info.get("thickness", 0.0)
    return Outcome(_fig(thickness), m.max_thickness, thickness_reason(info, m))


def thickness_reason(info: dict[str, Any], m: MethodConfig) -> Reason | None:
    """The rear-far thickness evidence's refusal, or None."""
    if info.get("seen_from_inside") is False:
        return Reason(R_LAYOUT)
    rough, edge = info.get("thickness_rough"), info.get("thickness_edge")
    thickness = info.get("thickness", 0.0)
    rim = info.get("thickness_rim")
    if rim is not None:
        # the step behind a far corner holds few points and often comes out short; far longer
        # than the rim (beyond the bloom of the side's end edge at its range), the rear line is
        # not on the rear panel's inner face
        step = info.get("thickness_step", 0.0)
        bloom = 0.5e-3 * m.beam_divergence * info.get("step_range", 0.0)
        if step - rim > m.thickness_agreement + bloom:
            return Reason(R_STEP, {"step_cm": 100 * step, "rim_cm": 100 * rim})
    elif rough is None or edge is None:
        return Reason(R_UNMEASURED)
    elif abs(rough - edge) > m.thickness_agreement:
        return Reason(
            R_INCONSISTENT,
            {"rough_cm": 100 * rough, "edge_cm": 100 * edge, "tol_cm": 100 * m.thickness_agreement},
        )
    if not m.min_thickness <= thickness <= m.max_thickness:
        return Reason(
            R_THICKNESS,
            {
                "thickness_cm": 100 * thickness,
                "lo_cm": 100 * m.min_thickness,
                "hi_cm": 100 * m.max_thickness,
            },
        )
    return None


CHECKS: list[Check] = [
    *_panel_checks("side"),
    *_panel_checks("rear"),
    Check("corner_angle", "degrees the side and rear lines are off a right angle", corner_angle),
    Check("length_range", "the outline's length c1-c3, m", length_range),
    Check("width_range", "the outline's width c1-c2, m", width_range),
    Check("outside_roi", "m the outline's corners lie outside the parking rectangle", outside_roi),
    _continuation("side"),
    _continuation("rear"),
    Check(
        "front_face_conflict",
        "m between the side's walked end and the front panel's inner face plus the thickness",
        front_face_conflict,
    ),
    Check(
        "top_step",
        "m the side face's top edge stays off the compartment's top from where it steps to the "
        "end (at least top_step_length, wall_clearance from the rear)",
        top_step,
    ),
    Check(
        "cross_wall",
        "a thin line of points at the panel top across the inside, m from the rear",
        cross_wall,
    ),
    Check(
        "facing_wall",
        "a dense wall facing the scanner below the panel top inside the outline, m from the rear",
        facing_wall,
    ),
    Check(
        "rear_thickness",
        "rear far: the panel thickness from the rim and the step, m",
        rear_thickness,
    ),
    Check(
        "rays_through_walls",
        "rays that crossed a located panel's upper part and returned behind it, per ray that "
        "reached it there (worst 0.3 m of any panel)",
        free_space,
    ),
]


SPARSE_CHECK = "sampling_density"


def sampling_density(found: float, m: MethodConfig) -> tuple[dict[str, Any], Reason | None]:
    """Up front, before any panel is looked for: the scanner's sampling (returns per square
    degree of its view over the parking rectangle, core/density.py) against the sparsest the
    bench validates the method at (``min_returns_per_deg2``)."""
    need = m.min_returns_per_deg2
    # said to one decimal, rounded down: 39.96 must not read as "40.0 ..., validated from 40"
    shown = math.floor(found * 10) / 10
    why = Reason(R_SPARSE, {"found": shown, "need": need}) if found < need else None
    row = {
        "name": SPARSE_CHECK,
        "evidence": "returns per square degree of the scanner's view over the parking rectangle",
        "figure": _fig(found),
        "threshold": float(need),
        "fired": why is not None,
    }
    return row, why


def judge(
    ev: Evidence, checks: list[Check] | None = None
) -> tuple[list[dict[str, Any]], Check | None, Reason | None]:
    """Every check asked in order; the table of their answers, and the first that refused."""
    table: list[dict[str, Any]] = []
    first: Check | None = None
    reason: Reason | None = None
    for check in CHECKS if checks is None else checks:
        out = check.run(ev)
        fired = out.reason is not None
        table.append(
            {
                "name": check.name,
                "evidence": check.evidence,
                "figure": out.figure,
                "threshold": None if out.threshold is None else float(out.threshold),
                "fired": fired,
            }
        )
        if fired and first is None:
            first, reason = check, out.reason
    return table, first, reason

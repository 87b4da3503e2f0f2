"""The localization pipeline: a scan and a site in, the compartment's corners, dimensions and
sampling points out, with the evidence for them, or a refusal that says why."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from core.cloud import Cloud
from core.corners import (
    PanelFit,
    continuation_past_end,
    fit_panel,
    rear_extent,
    reference_line,
    refit_on_ends,
    walk_panel,
)
from core.errors import InputError
from core.ground import Levelling, calibrate_ground, levelling_for
from core.inside import (
    cross_wall_before_end,
    facing_wall_before_end,
    far_side_offset,
    front_face_position,
    interior_end,
)
from core.lines import LineModel, intersect
from core.reasons import Reason
from core.result import LocateResult, write_result_json
from core.roi import RoiFrame, crop_roi, derive_layout, roi_frame
from core.sampling_plan import plan_sampling, result_fields
from core.site import Site
from core.thickness import rim_width

__all__ = ["LocateResult", "locate", "write_result_json"]


class _Clock:
    def __init__(self, on_stage: Callable[[str], None] | None) -> None:
        self.timings: dict[str, float] = {}
        self.on_stage = on_stage

    @contextmanager
    def stage(self, name: str) -> Iterator[None]:
        if self.on_stage is not None:
            self.on_stage(name)
        start = time.perf_counter()
        try:
            yield
        finally:
            self.timings[name] = self.timings.get(name, 0.0) + time.perf_counter() - start


def level(cloud: Cloud, site: Site) -> tuple[Levelling, dict[str, Any]]:
    """The scanner -> site map: from the site's calibrated plane, else fitted on this scan."""
    if site.ground.normal is not None and site.ground.offset is not None:
        normal, offset = np.asarray(site.ground.normal), float(site.ground.offset)
        info: dict[str, Any] = {"source": "site"}
    else:
        fit = calibrate_ground(cloud, site)
        normal, offset = fit.normal, fit.offset
        info = {"source": "scan", "rms": round(fit.rms, 4), "points": fit.n_points}
    info["tilt_deg"] = round(float(np.degrees(np.arccos(min(1.0, abs(normal[2]))))), 3)
    return levelling_for(normal, offset, site.roi.corners), info


def locate(
    cloud: Cloud,
    site: Site,
    *,
    rng: np.random.Generator | None = None,
    on_stage: Callable[[str], None] | None = None,
) -> LocateResult:
    """Find the compartment in ``cloud``; InputError on bad input, ok=False when not confident."""
    clock = _Clock(on_stage)
    t0 = time.perf_counter()
    m = site.method
    quality: dict[str, Any] = {"points": len(cloud), "dropped_nonfinite": cloud.dropped_nonfinite}
    with clock.stage("level"):
        lev, ground_info = level(cloud, site)
    quality["ground"] = ground_info
    with clock.stage("roi"):
        roi_site = lev.to_site(site.roi.corners)
        frame = roi_frame(roi_site[:, :2])
        pts = crop_roi(cloud, lev, frame, site.roi.min_height, m.max_height)
        if pts.xyz.shape[0] == 0:
            raise InputError(
                f"the ROI holds no scan points higher than min_height = {site.roi.min_height} m "
                "above the ground: check [roi] corners and [ground] against this scan"
            )
        scanner_xy = lev.to_site(np.zeros((1, 3)))[0, :2]
        layout = derive_layout(frame, site.layout, scanner_xy)
        ab = frame.to_local(pts.xyz[:, :2])
        z = pts.xyz[:, 2]
    quality["roi_points"] = int(pts.xyz.shape[0])
    quality["layout"] = {"side": layout.side, "rear": layout.rear, "derived": layout.derived}
    overlay: dict[str, np.ndarray] = {"roi": frame.polygon.copy()}

    def refuse(reason: str) -> LocateResult:
        clock.timings["total"] = time.perf_counter() - t0
        quality["refused"] = reason
        return LocateResult(
            ok=False,
            error=reason,
            corners=None,
            corners_site=None,
            length=None,
            width=None,
            sampling_points=None,
            sampling_points_arm=None,
            seed=None,
            quality=quality,
            timings=clock.timings,
            levelling=lev,
            overlay=overlay,
        )

    ransac_rng = np.random.default_rng(m.ransac_seed)
    scanner = np.append(frame.to_local(scanner_xy[None, :])[0], lev.translation[2])
    with clock.stage("lines"):
        side = rear = None
        side_ref = reference_line(
            ab, np.array([1.0, 0.0]), layout.side_out, m.grid_min_points, ransac_rng
        )
        if side_ref is not None:
            side = fit_panel(ab, z, side_ref, layout.side_out, m, ransac_rng)
        if side is not None:
            # the rear panel, in the frame of the side line: rows across the truck, outward to
            # the rear, only as far in from the side as a compartment can be wide
            u = side.line.direction * np.sign(float(side.line.direction @ layout.rear_out) or 1)
            v = side.line.normal
            v_side = float(side.line.point @ v)
            rear_ref = reference_line(
                ab,
                v,
                u,
                m.grid_min_points,
                ransac_rng,
                row_range=(v_side - m.max_width - 0.2, v_side + 0.2),
            )
            if rear_ref is not None:
                rear = fit_panel(ab, z, rear_ref, u, m, ransac_rng)
    if side is None:
        return refuse("No side panel was found in the parking rectangle.")
    if rear is None:
        return refuse("No rear panel was found in the parking rectangle.")
    with clock.stage("corners"):
        c1 = intersect(side.line, rear.line)
        if c1 is None:
            return refuse("The side and rear panel lines are parallel; the panels were not found.")
        limits = (2 * frame.half_length + 1.0, 2 * frame.half_width + 1.0)
        walk_panel(side, c1, ab, z, scanner, limits[0], m)
        walk_panel(rear, c1, ab, z, scanner, limits[1], m)
        c1, c2, c3 = _refine(
            side, rear, c1, ab, z, scanner, limits, m, ransac_rng, rear_inside=layout.rear == "far"
        )
        for panel in (side, rear):
            ratio, past = continuation_past_end(panel, c1, ab, z, m)
            panel.info["continuation"] = round(ratio, 3)
            panel.info["continuation_points"] = past
        inward = (c2 - c1) / max(float(np.linalg.norm(c2 - c1)), 1e-9)
        inside_end, inside_last, inside_level = interior_end(
            ab, z, side, c1, inward, float(np.linalg.norm(c2 - c1)), limits[0], m
        )
        wall = cross_wall_before_end(ab, z, c1, c2, c3, side.height, m)
        facing = facing_wall_before_end(
            ab,
            z,
            side,
            c1,
            inward,
            float(np.linalg.norm(c2 - c1)),
            side.info.get("rim_height", side.height),
            m,
        )
    quality["interior"] = {
        "end": None if inside_end is None else round(inside_end, 3),
        "last_level": None if inside_last is None else round(inside_last, 3),
        "level": None if not np.isfinite(inside_level) else round(inside_level, 3),
        "cross_wall": None if wall is None else round(wall, 3),
        "facing_wall": None if facing is None else round(facing, 3),
    }
    c4 = c2 + c3 - c1
    local = np.array([c1, c2, c3, c4])
    corners_site = frame.to_site(local)
    overlay.update(
        corners=corners_site,
        outline=corners_site[[0, 1, 3, 2]],
        side_line=corners_site[[0, 2]],
        rear_line=corners_site[[0, 1]],
    )
    length = float(np.linalg.norm(c3 - c1))
    width = float(np.linalg.norm(c2 - c1))
    angle = float(
        np.degrees(np.arccos(np.clip(abs(side.line.direction @ rear.line.direction), 0, 1)))
    )
    quality.update(
        side=side.quality(),
        rear=rear.quality(),
        corner_angle_deg=round(angle, 3),
        thresholds={k: getattr(m, k) for k in _THRESHOLDS},
    )
    reason = _judge(side, rear, angle, length, width, local, frame, m)
    if reason is None:
        reason = _judge_continuation(side, rear, m)
    conflict = side.info.get("front_face_conflict")
    if reason is None and conflict is not None:
        reason = (
            f"The side panel's end found by the walk ({side.end:.2f} m from the rear) and the "
            f"front panel's inner face ({side.end + conflict:.2f} m with the panel thickness) "
            f"disagree by {100 * abs(conflict):.0f} cm (tolerance "
            f"{100 * m.front_face_agreement:.0f} cm); the compartment's end is not certain."
        )
    if reason is None and wall is not None:
        reason = (
            f"A wall at panel height crosses the compartment {wall:.2f} m from the rear, "
            f"{length - wall:.2f} m before the end found: the side panel may run on into a cab "
            "or a load close in front; the compartment's end is not certain."
        )
    if reason is None and facing is not None:
        reason = (
            f"A wall facing the scanner crosses the compartment {facing:.2f} m from the rear, "
            f"{length - facing:.2f} m before the end found: the side panel may run on into a cab "
            "or a load close in front; the compartment's end is not certain."
        )
    if reason is None and layout.rear == "far":
        reason = _judge_thickness(rear.info, m)
    if reason is None and inside_end is not None and side.end > inside_end + m.interior_after:
        reason = (
            f"The side panel ends {side.end:.2f} m from the rear, but the inside of the "
            f"compartment changes height at {inside_end:.2f} m (a cab or load close to it?);"
            " the compartment's end is not certain."
        )
    if (
        reason is None
        and inside_last is not None
        and side.end < inside_last - m.interior_before
        and side.stop not in ("gap", "density")
    ):
        reason = (
            f"The side panel ends {side.end:.2f} m from the rear, but the inside of the "
            f"compartment is seen level to {inside_last:.2f} m; the compartment's end is not"
            " certain."
        )
    if (
        reason is None
        and inside_last is not None
        and side.stop == "gap"
        and side.end < inside_last - m.gap_interior_after
    ):
        reason = (
            f"The side panel shows a gap {side.end:.2f} m from the rear, but the inside of the "
            f"compartment stays level to {inside_last:.2f} m; the compartment's end is not certain."
        )
    if reason is not None:
        return refuse(reason)
    with clock.stage("sampling"):
        plan = plan_sampling(pts.xyz, corners_site, site.sampling, rng=rng)
    if isinstance(plan, Reason):
        return refuse(plan.text)
    quality["sampling"] = plan.info
    overlay.update(safe_zone=plan.safe_zone, sampling=plan.points)
    corners_scanner = lev.to_scanner(np.column_stack([corners_site, np.zeros(4)]))
    ground_pts = np.column_stack([plan.points, np.zeros(len(plan.points))])
    sampling = lev.to_scanner(ground_pts)
    arm = None
    if site.arm.transform is not None:
        t = np.asarray(site.arm.transform, dtype=np.float64)
        arm = ground_pts @ t[:3, :3].T + t[:3, 3]
    clock.timings["total"] = time.perf_counter() - t0
    return LocateResult(
        ok=True,
        error=None,
        corners=corners_scanner,
        corners_site=corners_site,
        length=length,
        width=width,
        sampling_points=sampling,
        sampling_points_arm=arm,
        seed=plan.seed,
        quality=quality,
        timings=clock.timings,
        levelling=lev,
        overlay=overlay,
        **result_fields(plan, site.arm.transform),
    )


_THRESHOLDS = (
    "max_continuation",
    "front_face_agreement",
    "wall_clearance",
    "max_line_rms",
    "min_line_inliers",
    "min_inlier_fraction",
    "min_coverage",
    "max_corner_angle_error",
    "max_bulge",
    "thickness_agreement",
    "gap_interior_after",
    "min_thickness",
    "max_thickness",
    "roi_tolerance",
    "min_length",
    "max_length",
    "min_width",
    "max_width",
)


def _refine(
    side: PanelFit,
    rear: PanelFit,
    c1: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    limits: tuple[float, float],
    m: Any,
    rng: np.random.Generator,
    rear_inside: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Refit both lines on their end stretches (bulged panels), re-derive c1, walk again along
    the refined lines (a small angle error moves a far panel end a lot) and give c1, c2, c3;
    rear far, move c1 and c2 out to the outer faces; rear near, place the far end from the
    front panel's inner face when it is seen."""
    refit_on_ends(side, c1, m, rng)
    refit_on_ends(rear, c1, m, rng)
    new_c1 = intersect(side.line, rear.line)
    if new_c1 is None:
        new_c1 = c1
    walk_panel(side, new_c1, ab, z, scanner, limits[0], m)
    walk_panel(rear, new_c1, ab, z, scanner, limits[1], m)
    c3 = side.line.at(side.end, origin=new_c1)
    c2 = rear.line.at(rear.end, origin=new_c1)
    rim = rim_width(side, new_c1, scanner, m)
    side.info["thickness_rim"] = None if rim is None else round(rim, 4)
    if rear_inside:
        # the rear panel was seen from inside: c1 and c2 sit on its inner face and on the far
        # side's inner face; both move out by the panel thickness (the rim's, else the step the
        # side's outer face runs on behind c1), taken for the rear and the far side alike
        step = rear_extent(side, new_c1, scanner, m)
        thickness = rim if rim is not None else step
        rear.info["thickness_step"] = round(step, 4)
        rear.info["thickness_rim"] = None if rim is None else round(rim, 4)
        rear.info["seen_from_inside"] = bool(
            float((scanner[:2] - new_c1) @ side.line.direction) > 0.0
        )
        toward_rear = -side.line.direction  # the walk turned it from c1 to the front
        new_c1 = new_c1 + thickness * toward_rear
        c2 = c2 + thickness * toward_rear
        # the far side's face is read square to the side line, and c2 placed square to it: the
        # rear line, seen from inside at the far end, is the least certain direction here (a
        # tenth of a degree of it moves a face 6 m down the truck by a centimetre, and c2 by
        # half a centimetre)
        along_rear = rear.line.direction  # the walk turned it from c1 to the far side
        inward = side.line.normal * (np.sign(float(side.line.normal @ along_rear)) or 1.0)
        offset = far_side_offset(ab, z, side, new_c1, inward, float(np.linalg.norm(c3 - new_c1)), m)
        if offset is not None:
            c2 = new_c1 + (offset + thickness) * inward
            rear.info["far_side_offset"] = round(offset, 4)
        rear.end = float(np.linalg.norm(c2 - new_c1))
        side.end = float(np.linalg.norm(c3 - new_c1))
        rear.info["thickness"] = round(thickness, 4)
        rear.info["thickness_rough"] = side.info.get("thickness_rough")
        rear.info["thickness_edge"] = side.info.get("thickness_edge")
    elif rim is not None and not side.info.get("facing", True):
        # the side's far end is turned away: the front panel's inner face, seen from inside
        # across the whole width, plus the thickness places it
        width = float(np.linalg.norm(c2 - new_c1))
        inward = (c2 - new_c1) / max(width, 1e-9)
        top = side.info.get("rim_height", side.height)
        face = front_face_position(ab, z, side, new_c1, inward, width, top, m)
        if face is not None:
            side.info["front_face"] = round(face, 4)
            if abs(face + rim - side.end) <= m.front_face_agreement:
                side.info["end_walk"] = round(side.end, 4)
                side.end = face + rim
                c3 = side.line.at(side.end, origin=new_c1)
            else:  # two readings of one end that disagree: neither is taken
                side.info["front_face_conflict"] = round(face + rim - side.end, 4)
    return new_c1, c2, c3


def _judge_continuation(side: PanelFit, rear: PanelFit, m: Any) -> str | None:
    """Refuse an end that the panel runs on past: the walk stopped early (a bulge, a shadow)."""
    for name, p in (("side", side), ("rear", rear)):
        ratio = p.info.get("continuation", 0.0)
        if p.info.get("continuation_points", 0) >= m.continuation_min_points and (
            ratio > m.max_continuation
        ):
            return (
                f"The {name} panel goes on past the end found {p.end:.2f} m from the rear corner "
                f"({100 * ratio:.0f}% of its points continue there); its end is not certain."
            )
    return None


def _judge_thickness(info: dict[str, Any], m: Any) -> str | None:
    """Rear far: c1 and the width rest on the panel thickness (the side's top rim, else the
    outer face's step behind c1); refuse when it is not a panel's or the evidence disagrees."""
    if info.get("seen_from_inside") is False:
        return (
            "The rear panel should be seen from inside (rear far) but the scanner stands behind "
            "it; the layout does not match this truck."
        )
    rough, edge = info.get("thickness_rough"), info.get("thickness_edge")
    thickness = info.get("thickness", 0.0)
    rim = info.get("thickness_rim")
    if rim is not None:
        # the step behind a far corner holds few points and often comes out short; far longer
        # than the rim, the rear line is not on the rear panel's inner face
        step = info.get("thickness_step", 0.0)
        if step - rim > m.thickness_agreement:
            return (
                f"The side panel runs on {100 * step:.1f} cm behind the rear panel's line, more "
                f"than its thickness ({100 * rim:.1f} cm at its top rim); the rear corners are "
                "not certain."
            )
    elif rough is None or edge is None:
        return (
            "The rear panel is seen only from inside and its thickness could not be measured "
            "(one of its two estimates found no points); the rear corners are not certain."
        )
    elif abs(rough - edge) > m.thickness_agreement:
        return (
            "The rear panel is seen only from inside and its thickness could not be measured "
            f"consistently ({100 * rough:.1f} cm against {100 * edge:.1f} cm, tolerance "
            f"{100 * m.thickness_agreement:.0f} cm)."
        )
    if not m.min_thickness <= thickness <= m.max_thickness:
        return (
            f"The measured panel thickness {100 * thickness:.1f} cm is outside "
            f"{100 * m.min_thickness:.0f}..{100 * m.max_thickness:.0f} cm; the rear corners "
            "are not certain."
        )
    return None


def _foot(line: LineModel, p: np.ndarray) -> np.ndarray:
    return line.point + float((p - line.point) @ line.direction) * line.direction


def _judge(
    side: PanelFit,
    rear: PanelFit,
    angle: float,
    length: float,
    width: float,
    local: np.ndarray,
    frame: RoiFrame,
    m: Any,
) -> str | None:
    """The first named threshold the result breaks, as one sentence, or None."""
    for name, p in (("side", side), ("rear", rear)):
        if p.fit.n_inliers < m.min_line_inliers:
            return (
                f"Too few points on the {name} panel ({p.fit.n_inliers}, need "
                f"{m.min_line_inliers}) to trust its line."
            )
        if p.fit.n_inliers < m.min_inlier_fraction * p.n_band:
            return (
                f"The {name} panel is not one straight face: only "
                f"{100 * p.fit.n_inliers / max(p.n_band, 1):.0f}% of its points fit a line."
            )
        if p.fit.rms > m.max_line_rms:
            return (
                f"The {name} panel is not straight enough (line RMS {100 * p.fit.rms:.1f} cm, "
                f"limit {100 * m.max_line_rms:.1f} cm)."
            )
        if p.stop == "roi":
            return (
                f"The {name} panel runs to the edge of the parking rectangle; its far end "
                "is not seen."
            )
        if p.coverage < m.min_coverage:
            return (
                f"Only {100 * p.coverage:.0f}% of the {name} panel is visible; something hides it."
            )
        if abs(p.bulge) > m.max_bulge:
            return f"The {name} panel bulges by {100 * p.bulge:.0f} cm; the truck is deformed."
    if abs(90.0 - angle) > m.max_corner_angle_error:
        return (
            f"The side and rear panels meet at {angle:.1f} deg, not at a right angle; the "
            "panels were not found reliably."
        )
    if not m.min_length <= length <= m.max_length:
        return (
            f"The measured compartment length {length:.2f} m is outside "
            f"{m.min_length}..{m.max_length} m."
        )
    if not m.min_width <= width <= m.max_width:
        return (
            f"The measured compartment width {width:.2f} m is outside "
            f"{m.min_width}..{m.max_width} m."
        )
    a_out = np.abs(local[:, 0]) - frame.half_length
    b_out = np.abs(local[:, 1]) - frame.half_width
    if max(a_out.max(), b_out.max()) > m.roi_tolerance:
        return (
            "The compartment reaches outside the parking rectangle; the truck is not parked in it."
        )
    return None

"""The localization pipeline: a scan and a site in, the compartment's corners, dimensions and
sampling points out, with the evidence for them, or a refusal that says why."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from core.checks import Evidence, judge, sampling_density
from core.cloud import Cloud
from core.corners import (
    PanelFit,
    continuation_past_end,
    fit_panel,
    fit_rear,
    rear_extent,
    reference_line,
    refit_on_ends,
    walk_panel,
    walk_rear_rim,
)
from core.density import returns_per_square_degree
from core.errors import InputError
from core.freespace import rays_through_walls
from core.ground import Levelling, calibrate_ground, levelling_for
from core.inside import (
    cross_wall_before_end,
    facing_wall_before_end,
    far_side_offset,
    front_face_position,
    is_front_panel,
    straight_across,
)
from core.lines import intersect
from core.panel_rays import scene_sampling
from core.panel_top import top_profile, top_step_at
from core.rear_rim import RIM_REACH, outer_face_from_rim, panel_strip_coverage, rim_reach
from core.reasons import M_ROI_EMPTY, Reason, register
from core.result import LocateResult, write_result_json
from core.roi import crop_roi, derive_layout, roi_frame
from core.sampling_plan import plan_sampling, result_fields
from core.site import Site
from core.thickness import rim_width

__all__ = ["LocateResult", "locate", "write_result_json"]

EDGE_ON_SLIP = 0.01  # m: the rim's reading of the outer face that a grazing outer face allows

R_NO_SIDE = register("side_not_found", "No side panel was found in the parking rectangle.")
R_NO_REAR = register("rear_not_found", "No rear panel was found in the parking rectangle.")
R_PARALLEL = register(
    "lines_parallel", "The side and rear panel lines are parallel; the panels were not found."
)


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
            raise InputError.of(M_ROI_EMPTY, min_height=site.roi.min_height)
        scanner_xy = lev.to_site(np.zeros((1, 3)))[0, :2]
        layout = derive_layout(frame, site.layout, scanner_xy)
        ab = frame.to_local(pts.xyz[:, :2])
        z = np.ascontiguousarray(pts.xyz[:, 2])  # every mask over the heights reads it
    quality["roi_points"] = int(pts.xyz.shape[0])
    scanner_site = np.append(scanner_xy, lev.translation[2])
    found = returns_per_square_degree(pts.xyz, scanner_site)
    quality["returns_per_deg2"] = round(found, 1)
    density_row, sparse = sampling_density(found, m)
    quality["checks"] = [density_row]
    quality["layout"] = {"side": layout.side, "rear": layout.rear, "derived": layout.derived}
    overlay: dict[str, np.ndarray] = {"roi": frame.polygon.copy()}

    def refuse(reason: Reason) -> LocateResult:
        clock.timings["total"] = time.perf_counter() - t0
        quality["refused"] = reason.text
        return LocateResult(
            ok=False,
            error=reason.text,
            error_id=reason.id,
            error_args=dict(reason.figures),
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

    if sparse is not None:
        quality["refused_by"] = density_row["name"]
        return refuse(sparse)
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
            rear = fit_rear(ab, z, side, layout.rear_out, m, ransac_rng)
    if side is None:
        return refuse(Reason(R_NO_SIDE))
    if rear is None:
        return refuse(Reason(R_NO_REAR))
    with clock.stage("corners"):
        c1 = intersect(side.line, rear.line)
        if c1 is None:
            return refuse(Reason(R_PARALLEL))
        limits = (2 * frame.half_length + 1.0, 2 * frame.half_width + 1.0)
        per_deg2 = scene_sampling(ab, z, scanner)
        walk_panel(side, c1, ab, z, scanner, limits[0], m, per_deg2)
        walk_panel(rear, c1, ab, z, scanner, limits[1], m, per_deg2)
        if rear.end < m.min_width:
            walk_rear_rim(rear, side, c1, ab, z, scanner, limits[1], m, per_deg2)
        c1, c2, c3 = _refine(
            side, rear, c1, ab, z, scanner, limits, m, ransac_rng,
            rear_inside=layout.rear == "far", per_deg2=per_deg2,
        )  # fmt: skip
        for panel in (side, rear):
            ratio, past = continuation_past_end(panel, c1, ab, z, m)
            panel.info["continuation"] = round(ratio, 3)
            panel.info["continuation_points"] = past
        inward = (c2 - c1) / max(float(np.linalg.norm(c2 - c1)), 1e-9)
        profile = top_profile(side, c1, side.info.get("z_cut", -np.inf))
        stepped = top_step_at(profile, side.end, m)
        # the panel top where it is seen best, else its face's top edge over the rear half: the
        # walk's top is a high quantile of the face's heights, a tenth of the panel's height low
        top = side.info.get("rim_height", profile.top if np.isfinite(profile.top) else side.height)
        wall = cross_wall_before_end(ab, z, c1, c2, c3, top, m)
        facing = facing_wall_before_end(
            ab, z, side, c1, inward, float(np.linalg.norm(c2 - c1)), top, m
        )
    bands = {
        "cross_wall": (top - m.wall_band, top + m.wall_band),
        "facing_wall": (top - m.far_face_depth, top - 0.03),
    }
    for key, at in (("cross_wall", wall), ("facing_wall", facing)):
        if at is not None:
            straight = straight_across(ab, z, c1, c2, c3, at, *bands[key], m)
            quality[f"{key}_straight"] = round(straight, 3)
            if straight < m.wall_straight_fraction:
                # not straight and square across the width: the front of a heap of grain
                wall = None if key == "cross_wall" else wall
                facing = None if key == "facing_wall" else facing
    rim = side.info.get("thickness_rim")
    near = facing is not None and rim is not None and layout.rear == "near"
    if near and is_front_panel(ab, z, c1, c2, c3, facing, top, m):
        # the front panel's inner face, square across and joining both sides: the
        # compartment ends at its outer face; the walk ran on along a cab or load flush
        # with the side close in front of it
        side.info["end_walk"] = round(side.end, 4)
        side.info["end_at_front_panel"] = True
        side.info["front_face"] = round(facing, 4)
        side.end = facing + rim
        side.stop = "front_panel"
        c3 = side.line.at(side.end, origin=c1)
        facing = None
        stepped = None if stepped is None or stepped[0] >= side.end else stepped
        if wall is not None and wall > side.end - m.wall_clearance:
            wall = None  # the front panel's own top edge
    quality["side_top"] = {
        "top": _fig3(profile.top),
        "step_at": None if stepped is None else round(stepped[0], 3),
        "step": None if stepped is None else round(stepped[1], 3),
    }
    quality["interior"] = {
        "cross_wall": None if wall is None else round(wall, 3),
        "facing_wall": None if facing is None else round(facing, 3),
    }
    c4 = c2 + c3 - c1
    local = np.array([c1, c2, c3, c4])
    walk_top = side.info.get("rim_height", side.height)
    carve = rays_through_walls(
        ab, z, scanner, local, walk_top, side.info.get("z_cut", walk_top - 0.5), m
    )
    quality["free_space"] = [vars(w) for w in carve]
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
    evidence = Evidence(
        side=side,
        rear=rear,
        angle=angle,
        length=length,
        width=width,
        local=local,
        frame=frame,
        m=m,
        rear_far=layout.rear == "far",
        cross_wall=wall,
        top_step=stepped,
        facing_wall=facing,
        rays=carve,
    )
    table, failed, reason = judge(evidence)
    quality["checks"] = [density_row, *table]
    if failed is not None:
        quality["refused_by"] = failed.name
    if reason is not None:
        return refuse(reason)
    with clock.stage("sampling"):
        plan = plan_sampling(pts.xyz, corners_site, site.sampling, rng=rng,
                             returns_per_deg2=found, scanner=scanner_site)  # fmt: skip
    if isinstance(plan, Reason):
        quality["refused_by"] = "sampling"
        return refuse(plan)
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


def _fig3(v: float) -> float | None:
    return round(float(v), 3) if np.isfinite(v) else None


_THRESHOLDS = (
    "top_step",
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
    "min_returns_per_deg2",
    "max_carve_fraction",
    "carve_min_rays",
    "min_thickness",
    "max_thickness",
    "roi_tolerance",
    "min_length",
    "max_length",
    "min_width",
    "max_width",
)


def _refit_and_walk(
    side: PanelFit,
    rear: PanelFit,
    c1: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    limits: tuple[float, float],
    m: Any,
    rng: np.random.Generator,
    per_deg2: float | None = None,
) -> np.ndarray:
    """Refit both lines on their end stretches and walk again along them; c1 at their meeting.

    A first walk that stopped short (a dark span, a shadow, its line a few centimetres off)
    leaves end stretches a few decimetres apart, and a line fitted on so short a base is
    tenths of a degree off: centimetres at the panel's far end, where the top rim is read.
    When a walk then runs on past the stretches the line was fitted on, the line is fitted
    again on the panel's real ends and walked once more. A walk along that line that ends
    before the far stretch it was fitted on contradicts its own inliers (the face is there):
    that panel keeps the end the walk before found, along the new line.
    """
    ends = (side.end, rear.end)
    c1 = _refit_walk_once(side, rear, c1, ab, z, scanner, limits, m, rng, per_deg2)
    moved = [p.end - e for p, e in zip((side, rear), ends, strict=True)]
    if max(moved) <= m.end_stretch / 2.0:
        return c1
    before = [(p, _walk_state(p), p.line.at(p.end, origin=c1)) for p in (side, rear)]
    c1 = _refit_walk_once(side, rear, c1, ab, z, scanner, limits, m, rng, per_deg2)
    for (panel, state, far), grew in zip(before, moved, strict=True):
        panel.info["refit_after_walk"] = round(grew, 4)
        if panel.end >= state["end"] - m.end_stretch / 2.0:
            continue
        short = panel.end
        line = panel.line
        for name, value in state.items():
            setattr(panel, name, value)
        panel.line = line
        panel.end = float((far - c1) @ line.direction)
        panel.info["refit_walk_short"] = round(short, 4)
    return c1


def _refit_walk_once(
    side: PanelFit,
    rear: PanelFit,
    c1: np.ndarray,
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    limits: tuple[float, float],
    m: Any,
    rng: np.random.Generator,
    per_deg2: float | None = None,
) -> np.ndarray:
    refit_on_ends(side, c1, m, rng)
    refit_on_ends(rear, c1, m, rng)
    new_c1 = intersect(side.line, rear.line)
    c1 = c1 if new_c1 is None else new_c1
    walk_panel(side, c1, ab, z, scanner, limits[0], m, per_deg2)
    walk_panel(rear, c1, ab, z, scanner, limits[1], m, per_deg2)
    return c1


_WALK_FIELDS = ("end", "stop", "density_step", "coverage", "height", "bridged")


def _walk_state(panel: PanelFit) -> dict[str, Any]:
    """What a walk sets on a panel, to put back when a later walk is not taken."""
    state: dict[str, Any] = {name: getattr(panel, name) for name in _WALK_FIELDS}
    state["info"] = dict(panel.info)
    return state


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
    per_deg2: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Refit both lines on their end stretches (bulged panels), re-derive c1, walk again along
    the refined lines (a small angle error moves a far panel end a lot) and give c1, c2, c3;
    rear far, move c1 and c2 out to the outer faces; rear near, place the far end from the
    front panel's inner face when it is seen."""
    new_c1 = _refit_and_walk(side, rear, c1, ab, z, scanner, limits, m, rng, per_deg2)
    c3 = side.line.at(side.end, origin=new_c1)
    c2 = rear.line.at(rear.end, origin=new_c1)
    rim = rim_width(side, new_c1, scanner, m)
    side.info["thickness_rim"] = None if rim is None else round(rim, 4)
    toward_rear = -side.line.direction  # the walk turned it from c1 to the front
    inside_near = not rear_inside and float((scanner[:2] - new_c1) @ toward_rear) < 0.0
    rear.info["seen_from_inside"] = bool(inside_near) if not rear_inside else None
    edge_on = bool(rear.info.get("refit_away_from_side")) or inside_near
    if not rear_inside and not edge_on:
        # the scanner close behind the rear's plane sees its outer face at grazing rays, and
        # the outer face's upper points carried to the rim's height land within 1 cm of it
        top = side.info.get("rim_height", side.height)
        behind = float((scanner[:2] - new_c1) @ toward_rear)
        edge_on = behind * m.rim_layer <= EDGE_ON_SLIP * max(scanner[2] - top, 0.0)
        rear.info["edge_on"] = bool(edge_on)
    shift = None
    if not rear_inside and rim is not None and edge_on:
        # seen edge-on or from inside, the rear's top rim seen from above places its outer face
        line = rear.line
        shift = outer_face_from_rim(side, rear, new_c1, c2, ab, z, scanner, rim, m, rng)
        if rear.line is not line:  # refitted on the rim, through the outer face
            c2 = rear.line.at(rear.end, origin=new_c1) - shift * toward_rear
    if shift is None and inside_near and rim is not None:
        # no rim read: the rear panel is seen from inside, its line taken on the inner face
        shift = rim
    if shift is not None:
        # c1 and c2 move out to the outer face (c3 stays where it is)
        new_c1 = new_c1 + shift * toward_rear
        c2 = c2 + shift * toward_rear
        side.end += shift
        rear.info["thickness"] = round(rim, 4) if rim is not None else None
    if rear_inside:
        # the rear panel was seen from inside: c1 and c2 sit on its inner face and on the far
        # side's inner face; both move out by the panel thickness (the rim's, else the step the
        # side's outer face runs on behind c1), taken for the rear and the far side alike
        step = rear_extent(side, new_c1, scanner, m)
        thickness = rim if rim is not None else step
        rear.info["thickness_step"] = round(step, 4)
        corner = np.r_[new_c1, side.height if np.isfinite(side.height) else scanner[2]]
        rear.info["step_range"] = round(float(np.linalg.norm(corner - scanner)), 2)
        rear.info["thickness_rim"] = None if rim is None else round(rim, 4)
        rear.info["seen_from_inside"] = bool(
            float((scanner[:2] - new_c1) @ side.line.direction) > 0.0
        )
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
    if not rear_inside and rim is None and edge_on:
        # seen edge-on with no rim read, the rear's direction is still the least certain (a few
        # sparse points, dust beside them): c2 is placed square to the side line at its walk's end
        along_rear = (c2 - new_c1) / max(float(np.linalg.norm(c2 - new_c1)), 1e-9)
        inward = side.line.normal * (np.sign(float(side.line.normal @ along_rear)) or 1.0)
        c2 = new_c1 + rear.end * inward
        rear.info["square_to_side"] = True
    if not rear_inside and rim is not None and edge_on:
        # a rear seen edge-on or from inside holds few points and its line's direction is the
        # least certain:
        # the far side's inner face (long and dense) plus the thickness, square to the side
        # line, places c2
        along_rear = (c2 - new_c1) / max(float(np.linalg.norm(c2 - new_c1)), 1e-9)
        inward = side.line.normal * (np.sign(float(side.line.normal @ along_rear)) or 1.0)
        length = float(np.linalg.norm(c3 - new_c1))
        offset = far_side_offset(ab, z, side, new_c1, inward, length, m)
        agree = offset is not None and abs(offset + rim - rear.end) <= m.front_face_agreement
        if offset is not None and not agree and offset + rim > rear.end:
            # the walk ended short of the far side: its rim seen from above, unbroken up to the
            # far side's face, says the rear panel runs on to it
            z_rim = side.info.get("rim_height", side.height)
            span = (rear.end - m.rear_side_clearance, offset - m.rear_side_clearance)
            reach = rim_reach(ab, z, side, new_c1, inward, span, scanner, z_rim, rim, m)
            rear.info["rim_reach"] = round(reach, 3)
            agree = reach >= RIM_REACH
        if agree and offset is not None:
            rear.info["far_side_offset"] = round(offset, 4)
            rear.info["end_walk"] = round(rear.end, 4)
            c2 = new_c1 + (offset + rim) * inward
            rear.end = float(np.linalg.norm(c2 - new_c1))
        rear.info["coverage_face"] = round(rear.coverage, 3)
        z_rim = side.info.get("rim_height", side.height)
        strip = panel_strip_coverage(rear, ab, z, new_c1, z_rim, rim, m)
        rear.coverage = max(rear.coverage, strip)
    return new_c1, c2, c3

"""The localization method's parameters: every threshold and size, with defaults tuned on the
simulated station, read from the site's ``[method]`` table."""

from __future__ import annotations

from dataclasses import dataclass

VALIDATED_RETURNS_PER_DEG2 = 48.0  # a tenth under the sparsest 30 % scan the bench validates on


@dataclass
class MethodConfig:
    """Every parameter of the localization method, with defaults tuned on the simulated station."""

    # clipping
    max_height: float = 6.0  # m above ground: points higher are not the truck
    grid_min_points: int = 2  # points a 5 cm cell needs to count for the reference lines
    # reference lines and RANSAC (paper section 2.D)
    line_band: float = 0.25  # d: half-width of the band around a reference line, m
    ransac_iterations: int = 200
    ransac_seed: int = 1
    ransac_tolerance: float = 0.04  # inlier distance to a candidate line, m
    ransac_sample: int = 10  # points drawn per RANSAC candidate
    end_tolerance: float = 0.012  # m: points this close to the face fix a panel's end
    end_fraction: float = 0.5  # ends are read above this fraction of the panel's height (wheels
    # stand out past the end under it)
    end_reach: float = 0.06  # m inside a far end where its count-preserving estimate starts
    end_reference: float = 0.6  # m of panel before that whose density the estimate uses
    face_min_depth: float = 0.02  # m behind the outer face where an end face's points are read
    face_window: float = 0.06  # m either side of the end where its end face is looked for
    face_min_points: int = 10  # end-face points needed to place a facing end from its face
    end_stretch: float = 1.0  # m at each panel end used to refit the line (bulged panels)
    # density walk (paper section 2.D)
    cell: float = 0.3  # l, m
    density_drop: float = 0.6  # relative density variation (delta rho) that ends the walk
    lookahead: int = 3  # m: following cells that must all show the drop
    walk_band: float = 0.1  # m each side of the panel line counted by the density walk
    # past the paper: 3-D and occlusion evidence
    height_step: float = 0.25  # m: sustained change of the panel's top height ends it (a cab)
    top_step: float = 0.04  # m: the side face's top edge off the compartment's top by more than
    # this up to the walk's end is another body's side flush with the panel (a cab, a load)
    top_step_length: float = 0.9  # m it must stay off the top before the end for that
    min_gap: float = 0.04  # m: shortest hole in a panel that ends it (a cab close behind)
    gap_points: float = 15.0  # a hole must also be long enough to miss this many points
    hole_fraction: float = 0.3  # a hole: fine density below this fraction of the panel's own
    gap_through: float = 0.2  # a gap lets through at least this fraction of the rays the panel
    # would have caught there (a shadow or a scan-line stripe lets none through)
    interior_margin: float = 0.3  # m inside the panels where the compartment's inside is read
    # retired: the inside's height profile no longer judges the end (a load poured in heaps
    # changes height every few metres); kept so a site file that sets them still loads
    interior_step: float = 0.15
    interior_min_points: int = 10
    interior_after: float = 0.9
    interior_before: float = 1.2
    gap_interior_after: float = 3.5
    far_face_depth: float = 0.4  # m below the panel top where the far side's inner face is read
    front_face_window: float = 0.5  # m before the side's far end where the front panel's inner
    # face is looked for (rear near)
    front_face_agreement: float = 0.15  # m the front face (plus the thickness) may lie from the
    # walk's far end for it to place the end
    # free-space carving: rays through the located panels refute them
    carve_top_margin: float = 0.1  # m under the panel top where a claimed wall's band ends
    carve_clearance: float = 0.2  # m in from a wall's corners where its rays are counted
    carve_depth: float = 0.15  # m behind a wall a return must lie to have passed through it
    carve_window: float = 0.3  # m of wall over which rays through are counted
    carve_min_rays: float = 8.0  # subsampled rays through a window before its fraction counts
    max_carve_fraction: float = 0.5  # rays through a wall per ray that reached it there
    # refusal thresholds (ok = false beyond them)
    min_returns_per_deg2: float = VALIDATED_RETURNS_PER_DEG2  # the scan's sampling
    # (core/density.py); sparser is refused up front. The bench at 30 % density reads 53-76 with
    # the simulated VLP-16 (20 %: 41-45, 10 %: ~20, full: 175-210)
    max_line_rms: float = 0.05  # m
    min_line_inliers: int = 50
    min_inlier_fraction: float = 0.15
    min_coverage: float = 0.5  # occupied fraction of a panel's length
    coverage_points: float = 4.0  # a coverage bin holds this many of the panel's points on
    # average (at least 2 cm): a sparse panel (a rim seen edge-on, a dark face) is not hidden
    coverage_max_bin: float = 0.15  # m: the longest coverage bin; a longer hole is hidden
    max_corner_angle_error: float = 3.0  # deg from a right angle between side and rear
    rear_side_clearance: float = 0.2  # m from the side line: a rear fit along the side is looked
    # for again on the points farther from it (a rear seen edge-on or from inside)
    rear_top_depth: float = 0.3  # m under the side panel's top where the rear is looked for again
    face_top_fraction: float = 0.4  # of the side face's returns per 5 cm of height (upper
    # quartile): a thinner fringe above the face is grain heaped over the rim, not the panel
    max_bulge: float = 0.3  # m
    thickness_agreement: float = 0.03  # m: rear far, the two panel-thickness estimates must agree
    beam_divergence: float = 3.0  # mrad, the scanner's full beam divergence (VLP-16 datasheet):
    # an edge's last returns spread out by half the beam's footprint at its range
    min_thickness: float = 0.02  # m: rear far, a measured panel thickness below this is refused
    max_thickness: float = 0.1  # m: and above this
    rim_stretch: float = 3.0  # m of the side panel nearest the scanner where its top rim is read
    rim_layer: float = 0.03  # m either side of the rim's height that holds its points
    rim_min_points: int = 100  # rim points needed to measure the thickness from it
    rim_passes: int = 4  # passes that re-read the rim's height from the rim's own points
    rim_settle: float = 0.005  # m the last two passes may differ by
    max_continuation: float = 0.3  # upper-panel points past an end, per point before it
    continuation_min_points: int = 10  # past the end, needed before that ratio counts
    continuation_window: float = 0.2  # m past (and before) the end where they are counted
    continuation_band: float = 0.12  # m either side of the panel line
    continuation_depth: float = 0.3  # m below the panel top: its upper part
    wall_clearance: float = 1.0  # m from the rear and the far end where no cross wall may stand
    wall_band: float = 0.04  # m about the panel top where a cross wall's top edge is read
    wall_min_points: int = 30  # points a 10 cm slice needs to be a cross wall
    wall_contrast: float = 4.0  # times the slices around it
    wall_span: float = 0.8  # fraction of the inside's width it must cross
    wall_window: float = 0.3  # m either side of a wall found where its straightness is read
    wall_straightness: float = 0.05  # m: a 20 cm strip's densest bin this near the wall is on it
    wall_straight_fraction: float = 0.6  # of the inside's strips a wall must cross straight
    roi_tolerance: float = 0.3  # m a corner may lie outside the ROI
    min_length: float = 2.0  # m
    max_length: float = 20.0  # m
    min_width: float = 1.5  # m
    max_width: float = 3.2  # m
    ground_band: float = (
        0.1  # m: patch points farther than this from the picks' plane are not ground
    )
    ground_smoothing: float = 0.3  # m: Gaussian sigma of the ground patch smoothing

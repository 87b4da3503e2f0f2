"""The method parameters as a technician reads them in Settings: a plain name and its unit for
each ``[method]`` key (the key itself stays the field's tooltip), so the form speaks like the
Sampling rows above it. A key not listed here (a new parameter) shows its key, spaced."""

from __future__ import annotations

M, DEG, FRACTION, COUNT, PER_DEG2, TIMES = "m", "deg", "fraction", "count", "per_deg2", "times"
MRAD = "mrad"

# key -> (English name, unit)
METHOD_LABELS: dict[str, tuple[str, str]] = {
    "max_height": ("Highest point kept above the ground", M),
    "grid_min_points": ("Points a 5 cm cell needs for the reference lines", COUNT),
    "line_band": ("Half-width of the band around a reference line", M),
    "ransac_iterations": ("RANSAC line tries", COUNT),
    "ransac_seed": ("RANSAC random seed", COUNT),
    "ransac_tolerance": ("RANSAC inlier distance to a line", M),
    "ransac_sample": ("Points drawn per RANSAC try", COUNT),
    "end_tolerance": ("Distance to the face that fixes a panel's end", M),
    "end_fraction": ("Panel height above which its ends are read", FRACTION),
    "end_reach": ("Depth inside a far end where its estimate starts", M),
    "end_reference": ("Panel length before the end whose density the estimate uses", M),
    "face_min_depth": ("Depth behind the outer face where end-face points are read", M),
    "face_window": ("Window either side of the end for its end face", M),
    "face_min_points": ("End-face points needed to place an end", COUNT),
    "end_stretch": ("Length at each panel end used to refit its line", M),
    "cell": ("Density walk cell length", M),
    "density_drop": ("Density drop that ends the walk", FRACTION),
    "lookahead": ("Cells after it that must all show the drop", COUNT),
    "walk_band": ("Band each side of the panel line for the density walk", M),
    "height_step": ("Lasting change of the panel top that ends it (a cab)", M),
    "top_step": ("Top-edge offset that marks another body flush with the side", M),
    "top_step_length": ("Length the top edge must stay offset before the end", M),
    "min_gap": ("Shortest hole in a panel that ends it", M),
    "gap_points": ("Points a hole must miss to count", COUNT),
    "hole_fraction": ("Density that makes a hole, of the panel's own", FRACTION),
    "gap_through": ("Rays a gap must let through, of those the panel would catch", FRACTION),
    "interior_margin": ("Margin inside the panels where the inside is read", M),
    "interior_step": ("Inside height step (retired)", M),
    "interior_min_points": ("Inside points needed (retired)", COUNT),
    "interior_after": ("Inside distance after the end (retired)", M),
    "interior_before": ("Inside distance before the end (retired)", M),
    "gap_interior_after": ("Inside distance after a gap (retired)", M),
    "far_face_depth": ("Depth under the panel top where the far inner face is read", M),
    "front_face_window": ("Window before the far end where the front panel's face is sought", M),
    "front_face_agreement": ("Largest gap between the front face and the walk's end", M),
    "carve_top_margin": ("Depth under the panel top where a wall's ray band ends", M),
    "carve_clearance": ("Distance in from a wall's corners where its rays count", M),
    "carve_depth": ("Depth behind a wall for a ray to have passed through it", M),
    "carve_window": ("Wall length over which rays through are counted", M),
    "carve_min_rays": ("Rays through a window before its share counts", COUNT),
    "max_carve_fraction": ("Largest share of rays through a wall", FRACTION),
    "min_returns_per_deg2": ("Sparsest scan accepted", PER_DEG2),
    "max_line_rms": ("Largest panel line RMS", M),
    "min_line_inliers": ("Fewest points on a panel line", COUNT),
    "min_inlier_fraction": ("Smallest share of panel points on its line", FRACTION),
    "min_coverage": ("Smallest visible share of a panel's length", FRACTION),
    "coverage_points": ("Points a coverage bin holds on average", COUNT),
    "coverage_max_bin": ("Longest coverage bin", M),
    "max_corner_angle_error": ("Largest corner angle error from 90°", DEG),
    "rear_side_clearance": ("Distance from the side line for a rear fit along the side", M),
    "rear_top_depth": ("Depth under the side top where the rear is sought again", M),
    "face_top_fraction": ("Side face density that marks its upper edge", FRACTION),
    "max_bulge": ("Largest panel bulge", M),
    "thickness_agreement": ("Largest gap between the two panel-thickness estimates", M),
    "beam_divergence": ("Scanner's full beam divergence", MRAD),
    "min_thickness": ("Thinnest panel accepted", M),
    "max_thickness": ("Thickest panel accepted", M),
    "rim_stretch": ("Side length nearest the scanner where the top rim is read", M),
    "rim_layer": ("Layer either side of the rim's height", M),
    "rim_min_points": ("Rim points needed to measure the thickness", COUNT),
    "rim_passes": ("Passes that re-read the rim's height", COUNT),
    "rim_settle": ("Largest change between the last two rim passes", M),
    "max_continuation": ("Largest share of panel points going on past an end", FRACTION),
    "continuation_min_points": ("Points past the end before that share counts", COUNT),
    "continuation_window": ("Window past and before the end for that count", M),
    "continuation_band": ("Band either side of the panel line for that count", M),
    "continuation_depth": ("Depth below the panel top counted as its upper part", M),
    "wall_clearance": ("Distance from the rear and far end free of cross walls", M),
    "wall_band": ("Band about the panel top where a cross wall's edge is read", M),
    "wall_min_points": ("Points a 10 cm slice needs to be a cross wall", COUNT),
    "wall_contrast": ("Cross wall density against the slices around it", TIMES),
    "wall_span": ("Share of the inside's width a cross wall must cross", FRACTION),
    "wall_window": ("Window either side of a wall where its straightness is read", M),
    "wall_straightness": ("Distance from the wall for a strip to be on it", M),
    "wall_straight_fraction": ("Share of strips a wall must cross straight", FRACTION),
    "roi_tolerance": ("Distance a corner may lie outside the ROI", M),
    "min_length": ("Shortest compartment accepted", M),
    "max_length": ("Longest compartment accepted", M),
    "min_width": ("Narrowest compartment accepted", M),
    "max_width": ("Widest compartment accepted", M),
    "ground_band": ("Ground patch band about the picked plane", M),
    "ground_smoothing": ("Ground patch smoothing (Gaussian sigma)", M),
}

UNIT_SUFFIX: dict[str, str] = {  # how each unit is said after the name, in English
    M: " (m):",
    DEG: " (°):",
    FRACTION: " (0..1):",
    COUNT: ":",
    PER_DEG2: " (returns per square degree):",
    TIMES: " (times):",
    MRAD: " (mrad):",
}


def method_label(key: str) -> str:
    """A method parameter's English label with its unit; a key not listed, spaced."""
    named = METHOD_LABELS.get(key)
    if named is None:
        return key.replace("_", " ")
    name, unit = named
    return name + UNIT_SUFFIX[unit]

"""The site file's own messages (its TOML, tables, keys, values, the parking rectangle, the
layout and the ground patch) as registered ids, so the window says them in the operator's
language while the CLI keeps the English sentence, word for word as before they had ids."""

from __future__ import annotations

from core.reasons import register

# the file as a whole
M_SITE_NOT_FOUND = register("site_not_found", "{path}: site file not found")
M_SITE_FOLDER = register("site_is_folder", "{path}: is a folder, not a site file")
M_SITE_UNREADABLE = register("site_unreadable", "{path}: cannot read site file ({detail})")
M_SITE_NOT_UTF8 = register("site_not_utf8", "{path}: site file is not UTF-8 text")
M_NOT_TOML_AT = register("site_not_toml_at_line", "{path}, line {line}: not valid TOML ({detail})")
M_NOT_TOML = register("site_not_toml", "{path}: not valid TOML ({detail})")
M_MISSING_TABLE = register("site_missing_table", "{path}: missing table [{table}]")
M_MISSING_KEY_AT = register(
    "site_missing_key_at_line", "{path}, line {line}: [{table}] is missing the required key {key!r}"
)
M_MISSING_KEY = register(
    "site_missing_key", "{path}: [{table}] is missing the required key {key!r}"
)

# what is wrong with one key's value (the detail of core.reasons' site_error_at[_line])
M_NOT_A_TABLE = register("site_not_a_table", "must be a table ([{table}])")
M_NOT_FINITE = register("site_not_finite", "must be a finite number")
M_NOT_WHOLE = register("site_not_whole", "must be a whole number, got {kind} {value!r}")
M_AT_LEAST = register("site_at_least", "must be at least {minimum}, got {value}")
M_NEGATIVE = register("site_negative", "must not be negative, got {value}")
M_METHOD_RANGE = register(
    "site_method_range", "must be between {low:g} and {high:g} (default {default:g}), got {value:g}"
)
M_SCHEMA_NEWER = register(
    "site_schema_newer",
    "version {version} is newer than this truckloc ({supported}); update truckloc",
)
M_NOT_POINTS = register("site_not_points", "must be a list of [{coords}] points")
M_POINT_SIZE = register("site_point_size", "each point must be {dims} numbers, got {got!r}")
M_POINTS_NOT_FINITE = register("site_points_not_finite", "holds a non-finite number")
M_POINTS_EXACTLY = register("site_points_exactly", "must hold exactly {rows} points, got {count}")
M_POINTS_AT_LEAST = register(
    "site_points_at_least", "must hold at least {min_rows} points, got {count}"
)
M_NOT_NORMAL = register("site_not_normal", "must be [nx, ny, nz]")
M_ZERO_NORMAL = register("site_zero_normal", "must not be zero")
M_NORMAL_OFFSET = register("site_normal_offset", "normal and offset must be given together")
M_LAST_ROW = register("site_arm_last_row", "last row must be [0, 0, 0, 1]")
M_NOT_ROTATION = register(
    "site_arm_not_rotation", "the 3x3 part must be a rotation (a rigid transform)"
)

# the [sampling] table
M_ONLY_FOR_PATTERN = register("site_only_for_pattern", "applies only to pattern = {file_pattern!r}")
M_PROBE_NO_ROOM = register(
    "site_probe_no_room",
    "probe_radius = {probe_radius} m leaves no room inside margin = {margin} m:"
    " the probe would touch the panels",
)
M_COUNT_AT_MOST = register(
    "site_count_at_most", "must be at most {max_points} (the arm's plan size), got {count}"
)
M_GRID_NEEDS = register("site_grid_needs", "pattern = 'grid' needs {key} = N")
M_GRID_TOO_MANY = register(
    "site_grid_too_many", "rows x columns must be at most {max_points} (the arm's plan size)"
)
M_CUSTOM_NEEDS = register("site_custom_needs", "pattern = 'custom' needs positions = [[l, w], ...]")
M_POSITIONS_LIST = register("site_positions_list", "must be a list of [length, width] fractions")
M_POSITIONS_AT_MOST = register("site_positions_at_most", "must hold at most {max_points} positions")
M_POSITION_NUMBERS = register(
    "site_position_numbers", "each position must be two numbers, got {got!r}"
)
M_POSITION_RANGE = register(
    "site_position_range", "fractions must lie within 0..1 of length and width, got {got!r}"
)
M_STEPS_TABLES = register("site_steps_tables", "must be [[sampling.count_by_length]] tables")
M_STEPS_ONLY = register("site_steps_only", "applies only to random and stratified")
M_STEP_MISSING = register("site_step_missing", "is missing {key}")
M_STEPS_GO_UP = register(
    "site_steps_go_up", "rows must go up in length: {up_to:g} m follows {before:g} m"
)

# the site's values against the scan's geometry (core.roi, core.ground)
M_ROI_AREA = register(
    "roi_area",
    "the [roi] corners span {area:.2f} square metres: pick the parking rectangle's corners",
)
M_LAYOUT_CONTRADICTS = register(
    "layout_contradicts",
    "[layout] side = {side!r} contradicts rear = {rear!r}: with the scanner where it stands and "
    "the rear {rear}, it faces the truck's {implied} side",
)
M_PATCH_PICKS = register(
    "ground_patch_picks", "the ground patch needs at least three picked points"
)
M_PATCH_POINTS = register(
    "ground_patch_points",
    "only {count} scan points lie on the ground patch (need at least 3): "
    "re-pick [ground] patch on bare ground in this scan",
)

"""The scan readers' messages (PCD, PLY, LAS/LAZ, NumPy, and a file that cannot be replaced) as
registered ids, so the window says them in the operator's language while the CLI keeps the
English sentence, word for word as before they had ids."""

from __future__ import annotations

from core.reasons import register

# the file as a whole (core.formats, core.fileio)
M_SCAN_FOLDER_HINT = register(
    "scan_folder_hint", "{path} is a folder, not a scan file; did you mean {inside}?"
)
M_SCAN_FOLDER = register("scan_folder", "{path} is a folder, not a scan file")
M_SCAN_IS_FOLDER = register("scan_is_folder", "{path}: is a folder, not a scan file")
M_SCAN_FORMAT = register(
    "scan_unknown_format",
    "{path}: unknown scan format {suffix!r} (use .pcd .ply .las .laz .npy or .npz)",
)
M_SCAN_UNREADABLE = register("scan_unreadable", "{path}: cannot read scan file ({detail})")
M_SCAN_MALFORMED = register(
    "scan_malformed", "{path}: malformed scan file ({error_type}: {detail})"
)
M_SCAN_NO_FINITE = register("scan_no_finite", "{path}: scan holds no finite points")
M_NOT_REGULAR = register(
    "file_not_regular", "{path} is not a regular file (a folder, device or pipe)"
)

M_SCANNER_NO_POINTS = register(
    "scanner_no_points", "the scanner returned no points; check the LiDAR"
)

# columns and arrays (core.cloud, core.formats' NumPy readers)
M_POINTS_SHAPE = register(
    "scan_points_shape", "scan points must be an (N, 3) array, got shape {shape}"
)
M_POINTS_TYPE = register("scan_points_type", "scan coordinates must be numbers, got {dtype}")
M_FIELD_LENGTH = register(
    "scan_field_length", "field {field!r} has {got} values for {count} points"
)
M_NO_XYZ = register("scan_no_xyz", "scan has no {missing} field (fields: {names})")
M_ARRAY_SHAPE = register("npy_shape", "array must be N x 3 or more columns, got shape {shape}")
M_ARRAY_TYPE = register("npy_type", "array must hold real numbers, got {dtype}")
M_NOT_NPY = register(
    "npy_not_array",
    "not a valid .npy array file (a NumPy array of numbers, N x 3 or more, is expected)",
)
M_NPZ_NO_XYZ = register("npz_no_xyz", "npz has no array named 'xyz' or 'points' (has: {names})")

# PLY
M_NOT_PLY = register("ply_not_ply", "not a PLY file (no 'ply' magic or no end_header)")
M_PLY_HEADER_CUT = register("ply_header_cut", "truncated PLY header")
M_PLY_PROPERTY = register("ply_property", "PLY property line not understood: {text!r}")
M_PLY_FORMAT = register("ply_format", "PLY format {fmt!r} is not ascii or binary")
M_PLY_NO_VERTEX = register("ply_no_vertex", "PLY file does not start with a vertex element")
M_PLY_VERTEX_PROPS = register("ply_vertex_props", "PLY vertex element has list or no properties")
M_PLY_NEGATIVE = register("ply_negative_count", "PLY vertex count is negative")
M_PLY_TRUNCATED = register(
    "ply_truncated", "truncated PLY: header says {count} vertices, file holds {available}"
)
M_PLY_VALUES = register("ply_values", "PLY vertex lines do not hold one value per property")

# LAS / LAZ
M_NOT_LAS = register("las_not_las", "not a LAS file (no LASF header)")
M_LAS_TRUNCATED = register(
    "las_truncated",
    "truncated LAS: header announces {vlrs} variable-length records and points from byte "
    "{offset}, the file has {size} bytes",
)

# PCD
M_PCD_NO_DATA = register("pcd_no_data", "truncated PCD header (no DATA line)")
M_PCD_NO_KEY = register("pcd_no_key", "PCD header has no {keyword} line")
M_PCD_LENGTHS = register("pcd_lengths", "PCD header FIELDS, SIZE, TYPE and COUNT differ in length")
M_PCD_NOT_INTEGER = register(
    "pcd_not_integer", "PCD header has a non-integer SIZE, COUNT, WIDTH, HEIGHT or POINTS"
)
M_PCD_NEGATIVE = register("pcd_negative", "PCD header has a negative POINTS or a COUNT below 1")
M_PCD_FIELD_TYPE = register(
    "pcd_field_type", "PCD field {field!r} has unsupported TYPE {pcd_type} SIZE {size}"
)
M_PCD_DATA = register(
    "pcd_data_kind", "PCD DATA {data!r} is not ascii, binary or binary_compressed"
)
M_PCD_HEADER_LONG = register("pcd_header_long", "PCD header runs past {mib} MiB with no DATA line")
M_PCD_EXTRA = register(
    "pcd_extra_records",
    "PCD header says {count} points, but the file holds {holds}: the header's POINTS or "
    "WIDTH/HEIGHT is wrong",
)
M_PCD_NO_SIZE_WORDS = register(
    "pcd_no_size_words", "truncated PCD: binary_compressed data has no size words"
)
M_PCD_SIZE_MISMATCH = register(
    "pcd_size_mismatch",
    "PCD binary_compressed size {size} does not match {count} points of {itemsize} bytes",
)
M_PCD_COMPRESSED_CUT = register(
    "pcd_compressed_cut", "truncated PCD: compressed data is shorter than its size word says"
)
M_PCD_DECOMPRESS = register(
    "pcd_decompress", "PCD binary_compressed data does not decompress to the stated size"
)

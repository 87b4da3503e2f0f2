"""The station file's messages as registered ids, so the window says them in the operator's
language while the CLI keeps the English sentence, word for word as before they had ids."""

from __future__ import annotations

import difflib
from typing import Any

from core.reasons import Reason, register

M_AT_LINE = register("station_error_at_line", "station file {path}, line {line}: {where}: {detail}")
M_AT = register("station_error_at", "station file {path}: {where}: {detail}")
M_TOP_AT_LINE = register("station_top_error_at_line", "station file {path}, line {line}: {detail}")
M_TOP_AT = register("station_top_error_at", "station file {path}: {detail}")
M_NOT_FOUND = register("station_not_found", "station file {path} does not exist")
M_UNREADABLE = register("station_unreadable", "station file {path} cannot be read: {detail}")
M_NOT_TOML = register("station_not_toml", "station file {path} is not valid TOML: {detail}")
M_SCHEMA = register(
    "station_schema",
    "station file {path}: schema_version {version!r} is not supported "
    "(this truckloc reads {supported})",
)

M_NOT_A_TABLE = register("station_not_a_table", "must be a table")
M_NOT_BOOL = register("station_not_bool", "must be true or false")
M_NOT_WHOLE = register("station_not_whole", "must be a whole number, got {value!r}")
M_NOT_POSITIVE = register("station_not_positive", "must be positive, got {value}")
M_OUT_OF_RANGE = register("station_out_of_range", "must be {low}..{high}, got {value}")
M_NOT_A_NUMBER = register("station_not_a_number", "must be a number, got {value!r}")
M_NOT_FINITE = register("station_not_finite", "must be finite")
M_NOT_A_STRING = register("station_not_a_string", "must be a string, got {value!r}")
M_NOT_A_LIST = register("station_not_a_list", "must be a list")
M_NOT_OFFSET = register("station_not_offset", "must be three numbers [x, y, z] in metres")
M_NOT_STRINGS = register("station_not_strings", "must be a list of strings")
M_UNSUPPORTED = register("station_unsupported", "unsupported value")

_ONE = "; did you mean {close!r}?"
_TWO = "; did you mean {close!r} or {other!r}?"


def _near_miss_ids(name: str, head: str, tail: str) -> tuple[str, str, str]:
    """One message three ways: with no near miss, with one, with two (did_you_mean's hint)."""
    return (
        register(name, head + tail),
        register(name + "_close", head + _ONE + tail),
        register(name + "_close2", head + _TWO + tail),
    )


M_UNKNOWN_KEY = _near_miss_ids("station_unknown_key", "unknown key", " (known: {known})")
M_UNKNOWN_TABLE = _near_miss_ids(
    "station_unknown_table", "unknown table or key {name!r}", " (known: {known})"
)
M_UNKNOWN_TRUCK = _near_miss_ids(
    "station_unknown_truck", "unknown truck {name!r}", " (choose one of: {known})"
)
M_UNKNOWN_CASE = _near_miss_ids(
    "station_unknown_case", "unknown hard case {name!r}", " (choose from: {known})"
)


def near_miss(ids: tuple[str, str, str], word: str, among: Any, **figures: Any) -> Reason:
    """The message of ``ids`` for ``word``, naming up to two close matches ``among`` them."""
    close = difflib.get_close_matches(word, sorted(among), n=2, cutoff=0.6)
    if len(close) == 2:
        return Reason(ids[2], {**figures, "close": close[0], "other": close[1]})
    if close:
        return Reason(ids[1], {**figures, "close": close[0]})
    return Reason(ids[0], figures)

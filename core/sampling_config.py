"""The site's ``[sampling]`` table: which pattern places the points, how many, and the probe's
size and clearances, read strictly so a depot's typo is named with its line, never ignored."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from core.reasons import M_NOT_POSITIVE, M_UNKNOWN_KEY, Reason
from core.site_messages import (
    M_COUNT_AT_MOST,
    M_CUSTOM_NEEDS,
    M_GRID_NEEDS,
    M_GRID_TOO_MANY,
    M_NEGATIVE,
    M_ONLY_FOR_PATTERN,
    M_POSITION_NUMBERS,
    M_POSITION_RANGE,
    M_POSITIONS_AT_MOST,
    M_POSITIONS_LIST,
    M_PROBE_NO_ROOM,
    M_STEP_MISSING,
    M_STEPS_GO_UP,
    M_STEPS_ONLY,
    M_STEPS_TABLES,
)
from core.site_reader import check_keys as _check_keys
from core.site_reader import choice as _choice
from core.site_reader import integer as _integer
from core.site_reader import number as _number
from core.site_reader import site_error

PATTERNS = ("random", "stratified", "five-point", "grid", "custom")
NEW_SITE_PATTERN = "stratified"  # written into new sites; a file without `pattern` means random
MAX_POINTS = 32  # the arm's plan size


@dataclass
class CountStep:
    """One row of ``[[sampling.count_by_length]]``: ``count`` points up to ``up_to`` metres."""

    up_to: float
    count: int


@dataclass
class SamplingConfig:
    """How sampling points are placed inside the compartment outline, and the probe's room."""

    margin: float = 0.2
    count: int = 5
    pattern: str = "random"
    seed: int | None = None
    rows: int | None = None  # grid: along the length
    columns: int | None = None  # grid: across the width
    positions: list[tuple[float, float]] | None = None  # custom: (length, width) fractions
    count_by_length: list[CountStep] = field(default_factory=list)
    corner_inset: float = 0.5  # five-point: from each corner of the sampling zone, m
    max_move: float = 0.5  # five-point, grid, custom: how far a point may move to keep clear, m
    probe_radius: float = 0.05  # the probe's footprint, m
    obstacle_clearance: float = 0.10  # beyond the probe's radius, m
    floor_clearance: float = 0.10  # the probe stops this far above the floor, m
    floor_height: float | None = None  # the floor's top above the ground, m, when known
    floor_above_edge: float = 0.20  # the floor's top above the side panel's lower edge, m

    def count_for(self, length: float) -> int:
        """Points for a compartment ``length`` m long: the table's first row that reaches it."""
        if self.pattern == "five-point":
            return 5
        if self.pattern == "grid":
            return int(self.rows or 1) * int(self.columns or 1)
        if self.pattern == "custom":
            return len(self.positions or ())
        for step in self.count_by_length:
            if length <= step.up_to:
                return step.count
        return self.count


KEYS = [
    "margin",
    "count",
    "pattern",
    "seed",
    "rows",
    "columns",
    "positions",
    "count_by_length",
    "corner_inset",
    "max_move",
    "probe_radius",
    "obstacle_clearance",
    "floor_clearance",
    "floor_height",
    "floor_above_edge",
]
_ONLY_FOR = {"rows": "grid", "columns": "grid", "positions": "custom", "corner_inset": "five-point"}
_LENGTHS = ("margin", "corner_inset", "max_move", "probe_radius")
_NONNEGATIVE = ("obstacle_clearance", "floor_clearance", "floor_height", "floor_above_edge")
TABLE = "sampling"
STEP_TABLE = "sampling.count_by_length"


def parse_sampling(r: Any, data: dict[str, Any]) -> SamplingConfig:
    """``[sampling]`` as a SamplingConfig; SiteError (via the reader ``r``) naming key and line."""
    _check_keys(r, TABLE, data, KEYS)
    out = SamplingConfig()
    if "pattern" in data:
        out.pattern = _choice(r, TABLE, "pattern", data["pattern"], PATTERNS)
    for key, pattern in _ONLY_FOR.items():
        if key in data and out.pattern != pattern:
            raise r.fail(TABLE, key, Reason(M_ONLY_FOR_PATTERN, {"file_pattern": pattern}))
    for key in _LENGTHS:
        if key in data:
            value = _number(r, TABLE, key, data[key])
            if value < 0 or (key != "margin" and value == 0):
                need = M_NEGATIVE if key == "margin" else M_NOT_POSITIVE
                raise r.fail(TABLE, key, Reason(need, {"value": value}))
            setattr(out, key, value)
    for key in _NONNEGATIVE:
        if key in data:
            value = _number(r, TABLE, key, data[key])
            if value < 0:
                raise r.fail(TABLE, key, Reason(M_NEGATIVE, {"value": value}))
            setattr(out, key, value)
    if out.probe_radius >= out.margin:
        # the default radius counts too: a margin written alone may leave the probe no room
        key = "probe_radius" if "probe_radius" in data else "margin"
        room = {"probe_radius": out.probe_radius, "margin": out.margin}
        raise r.fail(TABLE, key, Reason(M_PROBE_NO_ROOM, room))
    if "count" in data:
        out.count = _count(r, TABLE, "count", data["count"], _integer)
    if "seed" in data:
        out.seed = _integer(r, TABLE, "seed", data["seed"], minimum=0)
    if out.pattern == "grid":
        _parse_grid(r, data, out, _integer)
    if out.pattern == "custom":
        out.positions = _parse_positions(r, data.get("positions"))
    if "count_by_length" in data:
        if out.pattern not in ("random", "stratified"):
            raise _StepReader(r, 0).fail_key(None, Reason(M_STEPS_ONLY))
        out.count_by_length = _parse_steps(r, data["count_by_length"], _integer, _number)
    return out


def _count(r: Any, table: str, key: str, value: Any, integer: Any) -> int:
    count = integer(r, table, key, value, minimum=1)
    if count > MAX_POINTS:
        most = {"max_points": MAX_POINTS, "count": count}
        raise r.fail(table, key, Reason(M_COUNT_AT_MOST, most))
    return int(count)


def _parse_grid(r: Any, data: dict[str, Any], out: SamplingConfig, integer: Any) -> None:
    for key in ("rows", "columns"):
        if key not in data:
            raise r.fail(TABLE, "pattern", Reason(M_GRID_NEEDS, {"key": key}))
        setattr(out, key, integer(r, TABLE, key, data[key], minimum=1))
    if int(out.rows or 0) * int(out.columns or 0) > MAX_POINTS:
        most = Reason(M_GRID_TOO_MANY, {"max_points": MAX_POINTS})
        raise r.fail(TABLE, "columns", most)


def _parse_positions(r: Any, value: Any) -> list[tuple[float, float]]:
    if value is None:
        raise r.fail(TABLE, "pattern", Reason(M_CUSTOM_NEEDS))
    if not isinstance(value, list) or not value or not all(isinstance(p, list) for p in value):
        raise r.fail(TABLE, "positions", Reason(M_POSITIONS_LIST))
    if len(value) > MAX_POINTS:
        most = Reason(M_POSITIONS_AT_MOST, {"max_points": MAX_POINTS})
        raise r.fail(TABLE, "positions", most)
    out = []
    for p in value:
        ok = len(p) == 2 and all(
            not isinstance(c, bool) and isinstance(c, (int, float)) and math.isfinite(c) for c in p
        )
        if not ok:
            raise r.fail(TABLE, "positions", Reason(M_POSITION_NUMBERS, {"got": p}))
        if not all(0.0 <= c <= 1.0 for c in p):
            raise r.fail(TABLE, "positions", Reason(M_POSITION_RANGE, {"got": p}))
        out.append((float(p[0]), float(p[1])))
    return out


def _parse_steps(r: Any, value: Any, integer: Any, number: Any) -> list[CountStep]:
    if not isinstance(value, list) or not all(isinstance(s, dict) for s in value):
        raise r.fail(TABLE, "count_by_length", Reason(M_STEPS_TABLES))
    steps: list[CountStep] = []
    for n, raw in enumerate(value):
        where = _StepReader(r, n)
        for key in raw:
            if key not in ("up_to", "count"):
                raise where.fail_key(key, Reason(M_UNKNOWN_KEY, {"known": "up_to, count"}))
        for key in ("up_to", "count"):
            if key not in raw:
                raise where.fail_key(None, Reason(M_STEP_MISSING, {"key": key}))
        up_to = number(where, STEP_TABLE, "up_to", raw["up_to"], positive=True)
        count = _count(where, STEP_TABLE, "count", raw["count"], integer)
        if steps and up_to <= steps[-1].up_to:
            up = {"up_to": up_to, "before": steps[-1].up_to}
            raise where.fail_key("up_to", Reason(M_STEPS_GO_UP, up))
        steps.append(CountStep(up_to=up_to, count=count))
    return steps


class _StepReader:
    """The reader's ``fail`` aimed at the n-th ``[[sampling.count_by_length]]`` row."""

    def __init__(self, r: Any, n: int) -> None:
        self.r, self.n = r, n

    def fail(self, table: str | None, key: str | None, message: str | Reason) -> Any:
        return self.fail_key(key, message)

    def fail_key(self, key: str | None, message: str | Reason) -> Any:
        where = f"{STEP_TABLE}[{self.n + 1}]{'.' + key if key else ''}"
        return site_error(self.r.path, self._line(key), where, message)

    def _line(self, key: str | None) -> int | None:
        seen, inside = -1, False
        for number, raw in enumerate(self.r.lines, start=1):
            line = raw.strip()
            if line.startswith("["):
                inside = line.replace(" ", "").startswith(f"[[{STEP_TABLE}]]")
                seen += inside
                if inside and seen == self.n and key is None:
                    return number
                continue
            if inside and seen == self.n and key and line.split("=", 1)[0].strip() == key:
                return number
        return self.r.line_of(TABLE, "count_by_length")


def sampling_table(cfg: SamplingConfig) -> dict[str, Any]:
    """Plain values for the site file's ``[sampling]``; None means absent."""
    defaults = SamplingConfig()
    out: dict[str, Any] = {
        "margin": float(cfg.margin),
        "count": int(cfg.count),
        "pattern": cfg.pattern,
        "seed": None if cfg.seed is None else int(cfg.seed),
        "rows": None if cfg.rows is None else int(cfg.rows),
        "columns": None if cfg.columns is None else int(cfg.columns),
        "positions": None if cfg.positions is None else [list(p) for p in cfg.positions],
        "count_by_length": [{"up_to": s.up_to, "count": s.count} for s in cfg.count_by_length]
        or None,
        "floor_height": None if cfg.floor_height is None else float(cfg.floor_height),
    }
    for key in (
        "corner_inset",
        "max_move",
        "probe_radius",
        "obstacle_clearance",
        "floor_clearance",
        "floor_above_edge",
    ):
        value = getattr(cfg, key)
        out[key] = None if value == getattr(defaults, key) else float(value)
    return out

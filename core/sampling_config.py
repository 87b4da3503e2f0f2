"""The site's ``[sampling]`` table: which pattern places the points, how many, and the probe's
size and clearances, read strictly so a depot's typo is named with its line, never ignored."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from core.errors import SiteError
from core.site_reader import check_keys as _check_keys
from core.site_reader import choice as _choice
from core.site_reader import integer as _integer
from core.site_reader import number as _number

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
            raise r.fail(TABLE, key, f"applies only to pattern = {pattern!r}")
    for key in _LENGTHS:
        if key in data:
            value = _number(r, TABLE, key, data[key])
            if value < 0 or (key != "margin" and value == 0):
                need = "not be negative" if key == "margin" else "be greater than 0"
                raise r.fail(TABLE, key, f"must {need}, got {value}")
            setattr(out, key, value)
    for key in _NONNEGATIVE:
        if key in data:
            value = _number(r, TABLE, key, data[key])
            if value < 0:
                raise r.fail(TABLE, key, f"must not be negative, got {value}")
            setattr(out, key, value)
    if out.probe_radius >= out.margin:
        # the default radius counts too: a margin written alone may leave the probe no room
        key = "probe_radius" if "probe_radius" in data else "margin"
        raise r.fail(
            TABLE,
            key,
            f"probe_radius = {out.probe_radius} m leaves no room inside margin = {out.margin} m:"
            " the probe would touch the panels",
        )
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
            raise _StepReader(r, 0).fail_key(None, "applies only to random and stratified")
        out.count_by_length = _parse_steps(r, data["count_by_length"], _integer, _number)
    return out


def _count(r: Any, table: str, key: str, value: Any, integer: Any) -> int:
    count = integer(r, table, key, value, minimum=1)
    if count > MAX_POINTS:
        raise r.fail(table, key, f"must be at most {MAX_POINTS} (the arm's plan size), got {count}")
    return int(count)


def _parse_grid(r: Any, data: dict[str, Any], out: SamplingConfig, integer: Any) -> None:
    for key in ("rows", "columns"):
        if key not in data:
            raise r.fail(TABLE, "pattern", f"pattern = 'grid' needs {key} = N")
        setattr(out, key, integer(r, TABLE, key, data[key], minimum=1))
    if int(out.rows or 0) * int(out.columns or 0) > MAX_POINTS:
        raise r.fail(
            TABLE, "columns", f"rows x columns must be at most {MAX_POINTS} (the arm's plan size)"
        )


def _parse_positions(r: Any, value: Any) -> list[tuple[float, float]]:
    if value is None:
        raise r.fail(TABLE, "pattern", "pattern = 'custom' needs positions = [[l, w], ...]")
    if not isinstance(value, list) or not value or not all(isinstance(p, list) for p in value):
        raise r.fail(TABLE, "positions", "must be a list of [length, width] fractions")
    if len(value) > MAX_POINTS:
        raise r.fail(TABLE, "positions", f"must hold at most {MAX_POINTS} positions")
    out = []
    for p in value:
        ok = len(p) == 2 and all(
            not isinstance(c, bool) and isinstance(c, (int, float)) and math.isfinite(c) for c in p
        )
        if not ok:
            raise r.fail(TABLE, "positions", f"each position must be two numbers, got {p!r}")
        if not all(0.0 <= c <= 1.0 for c in p):
            raise r.fail(
                TABLE, "positions", f"fractions must lie within 0..1 of length and width, got {p!r}"
            )
        out.append((float(p[0]), float(p[1])))
    return out


def _parse_steps(r: Any, value: Any, integer: Any, number: Any) -> list[CountStep]:
    if not isinstance(value, list) or not all(isinstance(s, dict) for s in value):
        raise r.fail(TABLE, "count_by_length", "must be [[sampling.count_by_length]] tables")
    steps: list[CountStep] = []
    for n, raw in enumerate(value):
        where = _StepReader(r, n)
        for key in raw:
            if key not in ("up_to", "count"):
                raise where.fail_key(key, "unknown key (known: up_to, count)")
        for key in ("up_to", "count"):
            if key not in raw:
                raise where.fail_key(None, f"is missing {key}")
        up_to = number(where, STEP_TABLE, "up_to", raw["up_to"], positive=True)
        count = _count(where, STEP_TABLE, "count", raw["count"], integer)
        if steps and up_to <= steps[-1].up_to:
            raise where.fail_key(
                "up_to",
                f"rows must go up in length: {up_to:g} m follows {steps[-1].up_to:g} m",
            )
        steps.append(CountStep(up_to=up_to, count=count))
    return steps


class _StepReader:
    """The reader's ``fail`` aimed at the n-th ``[[sampling.count_by_length]]`` row."""

    def __init__(self, r: Any, n: int) -> None:
        self.r, self.n = r, n

    def fail(self, table: str | None, key: str | None, message: str) -> Any:
        return self.fail_key(key, message)

    def fail_key(self, key: str | None, message: str) -> Any:
        number = self._line(key)
        at = f", line {number}" if number else ""
        return SiteError(
            f"{self.r.path}{at}: {STEP_TABLE}[{self.n + 1}]{'.' + key if key else ''}: {message}"
        )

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

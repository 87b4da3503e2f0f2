"""The site file: a technician's calibration of one station (ground, parking rectangle, layout,
sampling, arm, method settings), read strictly so a typo is named with its line, never ignored."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from core.errors import SiteError
from core.method_config import MethodConfig
from core.reasons import Reason
from core.sampling_config import SamplingConfig, parse_sampling, sampling_table
from core.site_messages import (
    M_LAST_ROW,
    M_METHOD_RANGE,
    M_MISSING_KEY,
    M_MISSING_KEY_AT,
    M_MISSING_TABLE,
    M_NEGATIVE,
    M_NORMAL_OFFSET,
    M_NOT_A_TABLE,
    M_NOT_NORMAL,
    M_NOT_POINTS,
    M_NOT_ROTATION,
    M_NOT_TOML,
    M_NOT_TOML_AT,
    M_POINT_SIZE,
    M_POINTS_AT_LEAST,
    M_POINTS_EXACTLY,
    M_POINTS_NOT_FINITE,
    M_SCHEMA_NEWER,
    M_SITE_FOLDER,
    M_SITE_NOT_FOUND,
    M_SITE_NOT_UTF8,
    M_SITE_UNREADABLE,
    M_ZERO_NORMAL,
)
from core.site_reader import SiteReader as _Reader
from core.site_reader import check_keys as _check_keys
from core.site_reader import choice as _choice
from core.site_reader import integer as _integer
from core.site_reader import number as _number

SCHEMA_VERSION = 1


@dataclass
class GroundConfig:
    """Ground patch picks (K, 3) scanner frame; normal/offset written by calibrate-ground."""

    patch: np.ndarray
    normal: np.ndarray | None = None
    offset: float | None = None


@dataclass
class RoiConfig:
    """The parking rectangle's four picked corners (4, 3) scanner frame."""

    corners: np.ndarray
    min_height: float = 0.3


@dataclass
class LayoutConfig:
    """Which truck side faces the scanner, and whether the rear panel is near or far."""

    side: str | None = None
    rear: str | None = None


@dataclass
class ArmConfig:
    """Rigid transform site frame -> arm frame, when the arm has been registered."""

    transform: np.ndarray | None = None


@dataclass
class Site:
    """Everything truckloc knows about one station, as stored in the site TOML file."""

    ground: GroundConfig
    roi: RoiConfig
    layout: LayoutConfig = field(default_factory=LayoutConfig)
    sampling: SamplingConfig = field(default_factory=SamplingConfig)
    arm: ArmConfig = field(default_factory=ArmConfig)
    method: MethodConfig = field(default_factory=MethodConfig)
    schema_version: int = SCHEMA_VERSION


# ---------------------------------------------------------------- reading


def _parsed_toml(text: str, path: str) -> dict[str, Any]:
    """The file's values: read by the standard library's parser (importing tomlkit and its
    first parse were 10-20 ms of every ``truckloc locate``); text it refuses goes to tomlkit,
    which accepted and refused, and worded its errors, as the site reader always has."""
    import tomllib

    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        pass
    import tomlkit
    from tomlkit.exceptions import ParseError

    try:
        doc = tomlkit.parse(text)
    except ParseError as err:
        raise SiteError.of(M_NOT_TOML_AT, path=path, line=err.line, detail=str(err)) from err
    except Exception as err:  # tomlkit raises a few other types on odd input
        raise SiteError.of(M_NOT_TOML, path=path, detail=str(err)) from err
    return _plain(doc)


def _plain(value: Any) -> Any:
    """tomlkit items -> plain Python values."""
    if hasattr(value, "unwrap"):
        return value.unwrap()
    return value


def _points(
    r: _Reader,
    table: str,
    key: str,
    value: Any,
    *,
    dims: int,
    rows: int | None = None,
    min_rows: int = 1,
) -> np.ndarray:
    if not isinstance(value, list) or not all(isinstance(p, list) for p in value):
        raise r.fail(table, key, Reason(M_NOT_POINTS, {"coords": ", ".join("xyz"[:dims])}))
    for p in value:
        if len(p) != dims or any(isinstance(c, bool) or not isinstance(c, (int, float)) for c in p):
            raise r.fail(table, key, Reason(M_POINT_SIZE, {"dims": dims, "got": p}))
    arr = np.array(value, dtype=np.float64).reshape(-1, dims)
    if not np.isfinite(arr).all():
        raise r.fail(table, key, Reason(M_POINTS_NOT_FINITE))
    if rows is not None and arr.shape[0] != rows:
        got = {"rows": rows, "count": arr.shape[0]}
        raise r.fail(table, key, Reason(M_POINTS_EXACTLY, got))
    if arr.shape[0] < min_rows:
        got = {"min_rows": min_rows, "count": arr.shape[0]}
        raise r.fail(table, key, Reason(M_POINTS_AT_LEAST, got))
    return arr


def _table(r: _Reader, doc: dict[str, Any], name: str, *, required: bool) -> dict[str, Any]:
    if name not in doc:
        if required:
            raise SiteError.of(M_MISSING_TABLE, path=r.path, table=name)
        return {}
    value = doc[name]
    if not isinstance(value, dict):
        raise r.fail(None, name, Reason(M_NOT_A_TABLE, {"table": name}))
    return value


def _required(r: _Reader, table: str, data: dict[str, Any], key: str) -> Any:
    if key not in data:
        number = r.line_of(table, None)
        if number:
            raise SiteError.of(M_MISSING_KEY_AT, path=r.path, line=number, table=table, key=key)
        raise SiteError.of(M_MISSING_KEY, path=r.path, table=table, key=key)
    return data[key]


def _parse_ground(r: _Reader, data: dict[str, Any]) -> GroundConfig:
    _check_keys(r, "ground", data, ["patch", "normal", "offset"])
    patch = _points(r, "ground", "patch", _required(r, "ground", data, "patch"), dims=3, min_rows=3)
    normal = None
    if "normal" in data:
        value = data["normal"]
        if not isinstance(value, list):
            raise r.fail("ground", "normal", Reason(M_NOT_NORMAL))
        normal = _points(r, "ground", "normal", [value], dims=3, rows=1)[0]
        length = float(np.linalg.norm(normal))
        if length < 1e-6:
            raise r.fail("ground", "normal", Reason(M_ZERO_NORMAL))
        normal = normal / length
    offset = _number(r, "ground", "offset", data["offset"]) if "offset" in data else None
    if (normal is None) != (offset is None):
        raise r.fail(
            "ground",
            "normal" if normal is None else "offset",
            Reason(M_NORMAL_OFFSET),
        )
    return GroundConfig(patch=patch, normal=normal, offset=offset)


def _parse_roi(r: _Reader, data: dict[str, Any]) -> RoiConfig:
    _check_keys(r, "roi", data, ["corners", "min_height"])
    corners = _points(r, "roi", "corners", _required(r, "roi", data, "corners"), dims=3, rows=4)
    min_height = RoiConfig.__dataclass_fields__["min_height"].default
    if "min_height" in data:
        min_height = _number(r, "roi", "min_height", data["min_height"])
        if min_height < 0:
            raise r.fail("roi", "min_height", Reason(M_NEGATIVE, {"value": min_height}))
    return RoiConfig(corners=corners, min_height=float(min_height))


def _parse_layout(r: _Reader, data: dict[str, Any]) -> LayoutConfig:
    _check_keys(r, "layout", data, ["side", "rear"])
    side = _choice(r, "layout", "side", data["side"], ("left", "right")) if "side" in data else None
    rear = _choice(r, "layout", "rear", data["rear"], ("near", "far")) if "rear" in data else None
    return LayoutConfig(side=side, rear=rear)


def _parse_sampling(r: _Reader, data: dict[str, Any]) -> SamplingConfig:
    return parse_sampling(r, data)


def _parse_arm(r: _Reader, data: dict[str, Any]) -> ArmConfig:
    _check_keys(r, "arm", data, ["transform"])
    if "transform" not in data:
        return ArmConfig()
    m = _points(r, "arm", "transform", data["transform"], dims=4, rows=4)
    rot = m[:3, :3]
    if not np.allclose(m[3], [0, 0, 0, 1], atol=1e-9):
        raise r.fail("arm", "transform", Reason(M_LAST_ROW))
    if not np.allclose(rot @ rot.T, np.eye(3), atol=1e-4) or np.linalg.det(rot) < 0:
        raise r.fail("arm", "transform", Reason(M_NOT_ROTATION))
    return ArmConfig(transform=m)


def _parse_method(r: _Reader, data: dict[str, Any]) -> MethodConfig:
    fields = {f.name: f for f in dataclasses.fields(MethodConfig)}
    _check_keys(r, "method", data, list(fields))
    out = MethodConfig()
    for key, value in data.items():
        default = fields[key].default
        if isinstance(default, int) and not isinstance(default, bool):
            number: float = _integer(r, "method", key, value, minimum=1)
        else:
            number = _number(r, "method", key, value, positive=True)
        if key not in UNBOUNDED_METHOD_KEYS:
            _check_method_range(r, key, number, default)
        setattr(out, key, number)
    return out


# A method parameter may be tuned far from its default, but not so far that the method's grids
# or loops grow without bound (cell = 1e-9 would ask for terabytes): within these factors.
METHOD_RANGE_FACTOR = 1000.0
UNBOUNDED_METHOD_KEYS = frozenset({"ransac_seed"})


def _check_method_range(r: _Reader, key: str, value: float, default: float) -> None:
    low, high = default / METHOD_RANGE_FACTOR, default * METHOD_RANGE_FACTOR
    if isinstance(default, int):
        low = max(1, math.ceil(low))
    if not low <= value <= high:
        span = {"low": low, "high": high, "default": default, "value": value}
        raise r.fail("method", key, Reason(M_METHOD_RANGE, span))


def parse_site(text: str, path: str = "<site>") -> Site:
    """Parse site TOML text; raise SiteError naming the key and its line on any problem."""
    data = _parsed_toml(text, path)
    r = _Reader(text, path)
    _check_keys(
        r, None, data, ["schema_version", "ground", "roi", "layout", "sampling", "arm", "method"]
    )
    version = SCHEMA_VERSION
    if "schema_version" in data:
        version = _integer(r, None, "schema_version", data["schema_version"], minimum=1)
        if version > SCHEMA_VERSION:
            raise r.fail(
                None,
                "schema_version",
                Reason(M_SCHEMA_NEWER, {"version": version, "supported": SCHEMA_VERSION}),
            )
    return Site(
        ground=_parse_ground(r, _table(r, data, "ground", required=True)),
        roi=_parse_roi(r, _table(r, data, "roi", required=True)),
        layout=_parse_layout(r, _table(r, data, "layout", required=False)),
        sampling=_parse_sampling(r, _table(r, data, "sampling", required=False)),
        arm=_parse_arm(r, _table(r, data, "arm", required=False)),
        method=_parse_method(r, _table(r, data, "method", required=False)),
        schema_version=version,
    )


def load_site(path: str | Path) -> Site:
    """Read and validate a site file; raise SiteError (exit 2) naming the key and the line."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError as err:
        raise SiteError.of(M_SITE_NOT_FOUND, path=str(path)) from err
    except IsADirectoryError as err:
        raise SiteError.of(M_SITE_FOLDER, path=str(path)) from err
    except OSError as err:
        detail = str(err.strerror or err)
        raise SiteError.of(M_SITE_UNREADABLE, path=str(path), detail=detail) from err
    try:
        text = raw.decode("utf-8-sig")  # Windows editors may start the file with a BOM
    except UnicodeDecodeError as err:
        raise SiteError.of(M_SITE_NOT_UTF8, path=str(path)) from err
    return parse_site(text, str(path))


# ---------------------------------------------------------------- writing


def _floats(arr: np.ndarray) -> list[Any]:
    return np.round(np.asarray(arr, dtype=np.float64), 9).tolist()


def site_to_tables(site: Site) -> dict[str, dict[str, Any]]:
    """Plain values per table; None means 'absent' (removed from an existing file)."""
    defaults = MethodConfig()
    method = {
        f.name: getattr(site.method, f.name)
        for f in dataclasses.fields(MethodConfig)
        if getattr(site.method, f.name) != getattr(defaults, f.name)
    }
    return {
        "ground": {
            "patch": _floats(site.ground.patch),
            "normal": None if site.ground.normal is None else _floats(site.ground.normal),
            "offset": None if site.ground.offset is None else float(site.ground.offset),
        },
        "roi": {"corners": _floats(site.roi.corners), "min_height": float(site.roi.min_height)},
        "layout": {"side": site.layout.side, "rear": site.layout.rear},
        "sampling": sampling_table(site.sampling),
        "arm": {"transform": None if site.arm.transform is None else _floats(site.arm.transform)},
        "method": method,
    }


def _array(value: list[Any]) -> Any:
    import tomlkit

    if value and isinstance(value[0], list):
        arr = tomlkit.array()
        for row in value:
            arr.append(row)
        arr.multiline(len(value) > 1)
        return arr
    return value


def render_site(site: Site, existing: str | None = None) -> str:
    """The site as TOML text; when ``existing`` is given, update it in place keeping comments."""
    import tomlkit

    doc = tomlkit.parse(existing) if existing else tomlkit.document()
    if not existing:
        doc.add(tomlkit.comment("truckloc site file; see docs/method.md and contract.md"))
    doc["schema_version"] = int(site.schema_version)
    for name, values in site_to_tables(site).items():
        if name not in doc or not isinstance(doc[name], dict):
            if all(v is None for v in values.values()) and name not in ("ground", "roi"):
                if name in doc:
                    del doc[name]
                continue
            doc[name] = tomlkit.table()
        table = doc[name]
        for key, value in values.items():
            if value is None:
                if key in table:
                    del table[key]
            else:
                table[key] = _array(value) if isinstance(value, list) else value
        if name == "method":
            for key in list(table):
                if key not in values and key in MethodConfig.__dataclass_fields__:
                    del table[key]
        if name not in ("ground", "roi") and len(table) == 0:
            del doc[name]
    return tomlkit.dumps(doc)


def save_site(site: Site, path: str | Path) -> None:
    """Write the site atomically; an existing file keeps its comments and other keys."""
    from core.fileio import atomic_write

    path = Path(path)
    existing = None
    if path.exists():
        try:
            existing = path.read_text(encoding="utf-8")
            import tomlkit

            tomlkit.parse(existing)
        except Exception:
            existing = None  # unreadable old file: replaced whole rather than half-merged
    text = render_site(site, existing)
    atomic_write(path, lambda fh: fh.write(text.encode("utf-8")))

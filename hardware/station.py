"""The station file: the station's settings (hardware.station_settings) in one TOML file a
technician edits, read and written here; typos are named with key and line."""

from __future__ import annotations

import dataclasses
import math
import os
import tempfile
import tomllib
from pathlib import Path
from typing import Any

import tomlkit

from core.errors import SiteError
from core.reasons import M_NOT_A_CHOICE, Reason
from core.site_messages import M_NEGATIVE
from hardware import station_messages as sm
from hardware.station_messages import near_miss
from hardware.station_settings import (
    DEPTH_BLOCK_MODES,
    LIDAR_MODELS,
    LIDAR_SOURCES,
    PARITIES,
    SCHEMA_VERSION,
    Station,
)

CHOICES: dict[tuple[str, str], tuple[str, ...]] = {
    ("lidar", "source"): LIDAR_SOURCES,
    ("lidar", "model"): LIDAR_MODELS,
    ("motor", "parity"): PARITIES,
    ("arm", "parity"): PARITIES,
    ("arm", "depth_block"): DEPTH_BLOCK_MODES,
    ("sim", "side"): ("", "left", "right"),
    ("sim", "rear"): ("", "near", "far"),
    ("sim", "load"): ("", "flat", "heaps", "part", "empty", "above-rim"),  # LOAD_KINDS
    ("sim", "dark"): ("", "yes", "no"),
    ("sim", "parking"): ("drivers", "legacy"),
}
# whole-number keys with a range: a Modbus unit id answers only in 1..247 (0 is broadcast), and
# no serial adapter runs past 12 Mbaud
RANGES: dict[str, tuple[int, int]] = {"unit": (1, 247), "baud": (1, 12_000_000)}
POSITIVE = {
    "baud",
    "speed_rpm",
    "timeout",
    "poll_s",
    "heartbeat_s",
    "counts_per_rev",
    "speed_scale",
    "ack_timeout",
    "plan_timeout",
    "density",
    "seconds_per_point",
}


def default_station_path() -> Path:
    """The default station: simulated scanner and simulated arm (resources/station_sim.toml)."""
    return Path(__file__).resolve().parent.parent / "resources" / "station_sim.toml"


def _line_of(text: str, table: str, key: str | None) -> int | None:
    """Line number of ``key`` inside ``[table]`` (or of the table header), for messages."""
    current = ""
    for no, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if line.startswith("[") and not line.startswith("[["):
            current = line.strip("[]").strip()
            if key is None and current == table:
                return no
            continue
        if current == table and key is not None and line.split("=", 1)[0].strip() == key:
            return no
    return None


class _Reader:
    def __init__(self, text: str, path: str) -> None:
        self.text = text
        self.path = path

    def fail(self, table: str, key: str | None, why: Reason) -> SiteError:
        line = _line_of(self.text, table, key)
        where = f"[{table}]" + (f" {key}" if key else "")
        if line:
            return SiteError.of(sm.M_AT_LINE, path=self.path, line=line, where=where, detail=why)
        return SiteError.of(sm.M_AT, path=self.path, where=where, detail=why)

    def fill(self, obj: Any, table: str, data: dict[str, Any]) -> Any:
        fields = {f.name: f for f in dataclasses.fields(obj) if f.name != "path"}
        for key, value in data.items():
            if key not in fields:
                known = ", ".join(sorted(fields))
                raise self.fail(table, key, near_miss(sm.M_UNKNOWN_KEY, key, fields, known=known))
            current = getattr(obj, key)
            if dataclasses.is_dataclass(current):
                if not isinstance(value, dict):
                    raise self.fail(table, key, Reason(sm.M_NOT_A_TABLE))
                self.fill(current, f"{table}.{key}", value)
                continue
            setattr(obj, key, self.convert(table, key, current, value))
        return obj

    def convert(self, table: str, key: str, current: Any, value: Any) -> Any:
        if isinstance(current, bool):
            if not isinstance(value, bool):
                raise self.fail(table, key, Reason(sm.M_NOT_BOOL))
            return value
        if isinstance(current, int):
            if isinstance(value, bool) or not isinstance(value, int):
                raise self.fail(table, key, Reason(sm.M_NOT_WHOLE, {"value": value}))
            if value < 0 or (key in POSITIVE and value <= 0):
                raise self.fail(table, key, Reason(sm.M_NOT_POSITIVE, {"value": value}))
            low, high = RANGES.get(key, (value, value))
            if not low <= value <= high:
                span = {"low": low, "high": high, "value": value}
                raise self.fail(table, key, Reason(sm.M_OUT_OF_RANGE, span))
            return value
        if isinstance(current, float):
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise self.fail(table, key, Reason(sm.M_NOT_A_NUMBER, {"value": value}))
            if not math.isfinite(value):
                raise self.fail(table, key, Reason(sm.M_NOT_FINITE))
            if key in POSITIVE and value <= 0:
                raise self.fail(table, key, Reason(sm.M_NOT_POSITIVE, {"value": value}))
            if key not in POSITIVE and not key.endswith("_deg") and value < 0:
                raise self.fail(table, key, Reason(M_NEGATIVE, {"value": value}))
            return float(value)
        if isinstance(current, str):
            if not isinstance(value, str):
                raise self.fail(table, key, Reason(sm.M_NOT_A_STRING, {"value": value}))
            choices = CHOICES.get((table, key))
            if choices is not None and value not in choices:
                said = {"choices": ", ".join(map(repr, choices)), "value": value}
                raise self.fail(table, key, Reason(M_NOT_A_CHOICE, said))
            return value
        if isinstance(current, list):
            if not isinstance(value, list):
                raise self.fail(table, key, Reason(sm.M_NOT_A_LIST))
            if key == "offset":
                if len(value) != 3 or not all(
                    isinstance(v, int | float) and not isinstance(v, bool) for v in value
                ):
                    raise self.fail(table, key, Reason(sm.M_NOT_OFFSET))
                return [float(v) for v in value]
            if not all(isinstance(v, str) for v in value):
                raise self.fail(table, key, Reason(sm.M_NOT_STRINGS))
            return list(value)
        raise self.fail(table, key, Reason(sm.M_UNSUPPORTED))


def load_station(path: str | Path) -> Station:
    """Read a station file; SiteError (exit 2) names the key and the line of any mistake."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError as err:
        raise SiteError.of(sm.M_NOT_FOUND, path=str(p)) from err
    except (OSError, UnicodeDecodeError) as err:
        raise SiteError.of(sm.M_UNREADABLE, path=str(p), detail=str(err)) from err
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SiteError.of(sm.M_NOT_TOML, path=str(p), detail=str(err)) from err
    reader = _Reader(text, str(p))
    station = Station(path=p)
    version = data.pop("schema_version", SCHEMA_VERSION)
    if version != SCHEMA_VERSION:
        raise SiteError.of(sm.M_SCHEMA, path=str(p), version=version, supported=SCHEMA_VERSION)
    tables = {f.name for f in dataclasses.fields(Station)} - {"schema_version", "path"}
    for name, value in data.items():
        if name not in tables:
            line = _line_of(text, name, None)
            known = ", ".join(sorted(tables))
            why = near_miss(sm.M_UNKNOWN_TABLE, name, tables, name=name, known=known)
            if line:
                raise SiteError.of(sm.M_TOP_AT_LINE, path=str(p), line=line, detail=why)
            raise SiteError.of(sm.M_TOP_AT, path=str(p), detail=why)
        if not isinstance(value, dict):
            raise reader.fail(name, None, Reason(sm.M_NOT_A_TABLE))
        reader.fill(getattr(station, name), name, value)
    if isinstance(data.get("sim"), dict):
        _check_sim(reader, station.sim, data["sim"])
    return station


def _check_sim(reader: _Reader, sim: Any, written: dict[str, Any]) -> None:
    """[sim] names the simulator's trucks and hard cases: a typo is found here, with its line,
    not when the first scan starts."""
    from hardware.sim import TRUCK_PRESETS
    from hardware.sim.obstacles import OBSTACLE_CASES
    from hardware.sim.scene import HARD_CASES

    trucks = [*TRUCK_PRESETS, "random"]
    if "truck" in written and sim.truck not in trucks:
        known = ", ".join(trucks)
        why = near_miss(sm.M_UNKNOWN_TRUCK, sim.truck, trucks, name=sim.truck, known=known)
        raise reader.fail("sim", "truck", why)
    cases = HARD_CASES + OBSTACLE_CASES
    for case in sim.hard if "hard" in written else []:
        if case not in cases:
            known = ", ".join(cases)
            why = near_miss(sm.M_UNKNOWN_CASE, case, cases, name=case, known=known)
            raise reader.fail("sim", "hard", why)


def station_to_dict(station: Station) -> dict[str, Any]:
    out: dict[str, Any] = {"schema_version": station.schema_version}
    for f in dataclasses.fields(Station):
        if f.name in ("schema_version", "path"):
            continue
        out[f.name] = dataclasses.asdict(getattr(station, f.name))
    return out


def _merge(doc: Any, values: dict[str, Any]) -> None:
    for key, value in values.items():
        if isinstance(value, dict):
            if key not in doc or not isinstance(doc[key], dict):
                doc[key] = tomlkit.table()
            _merge(doc[key], value)
        else:
            doc[key] = value


def save_station(station: Station, path: str | Path, tables: tuple[str, ...] = ()) -> None:
    """Write the station file atomically; an existing file keeps its comments and layout.
    With ``tables`` only those tables are written (the rest of the file left as it is)."""
    p = Path(path)
    doc = tomlkit.document()
    if p.exists():
        try:
            doc = tomlkit.parse(p.read_text(encoding="utf-8"))
        except Exception as err:  # tomlkit raises its own parse errors
            raise SiteError.of(sm.M_NOT_TOML, path=str(p), detail=str(err)) from err
    values = station_to_dict(station)
    if tables:
        values = {name: values[name] for name in tables}
    _merge(doc, values)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", dir=p.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(tomlkit.dumps(doc))
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise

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

    def fail(self, table: str, key: str | None, why: str) -> SiteError:
        line = _line_of(self.text, table, key)
        where = f"[{table}]" + (f" {key}" if key else "")
        at = f", line {line}" if line else ""
        return SiteError(f"station file {self.path}{at}: {where}: {why}")

    def fill(self, obj: Any, table: str, data: dict[str, Any]) -> Any:
        fields = {f.name: f for f in dataclasses.fields(obj) if f.name != "path"}
        for key, value in data.items():
            if key not in fields:
                known = ", ".join(sorted(fields))
                raise self.fail(
                    table, key, f"unknown key{did_you_mean(key, fields)} (known: {known})"
                )
            current = getattr(obj, key)
            if dataclasses.is_dataclass(current):
                if not isinstance(value, dict):
                    raise self.fail(table, key, "must be a table")
                self.fill(current, f"{table}.{key}", value)
                continue
            setattr(obj, key, self.convert(table, key, current, value))
        return obj

    def convert(self, table: str, key: str, current: Any, value: Any) -> Any:
        if isinstance(current, bool):
            if not isinstance(value, bool):
                raise self.fail(table, key, "must be true or false")
            return value
        if isinstance(current, int):
            if isinstance(value, bool) or not isinstance(value, int):
                raise self.fail(table, key, f"must be a whole number, got {value!r}")
            if value < 0 or (key in POSITIVE and value <= 0):
                raise self.fail(table, key, f"must be positive, got {value}")
            low, high = RANGES.get(key, (value, value))
            if not low <= value <= high:
                raise self.fail(table, key, f"must be {low}..{high}, got {value}")
            return value
        if isinstance(current, float):
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise self.fail(table, key, f"must be a number, got {value!r}")
            if not math.isfinite(value):
                raise self.fail(table, key, "must be finite")
            if key in POSITIVE and value <= 0:
                raise self.fail(table, key, f"must be positive, got {value}")
            if key not in POSITIVE and not key.endswith("_deg") and value < 0:
                raise self.fail(table, key, f"must not be negative, got {value}")
            return float(value)
        if isinstance(current, str):
            if not isinstance(value, str):
                raise self.fail(table, key, f"must be a string, got {value!r}")
            choices = CHOICES.get((table, key))
            if choices is not None and value not in choices:
                raise self.fail(
                    table, key, f"must be one of {', '.join(map(repr, choices))}, got {value!r}"
                )
            return value
        if isinstance(current, list):
            if not isinstance(value, list):
                raise self.fail(table, key, "must be a list")
            if key == "offset":
                if len(value) != 3 or not all(
                    isinstance(v, int | float) and not isinstance(v, bool) for v in value
                ):
                    raise self.fail(table, key, "must be three numbers [x, y, z] in metres")
                return [float(v) for v in value]
            if not all(isinstance(v, str) for v in value):
                raise self.fail(table, key, "must be a list of strings")
            return list(value)
        raise self.fail(table, key, "unsupported value")


def load_station(path: str | Path) -> Station:
    """Read a station file; SiteError (exit 2) names the key and the line of any mistake."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError as err:
        raise SiteError(f"station file {p} does not exist") from err
    except (OSError, UnicodeDecodeError) as err:
        raise SiteError(f"station file {p} cannot be read: {err}") from err
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SiteError(f"station file {p} is not valid TOML: {err}") from err
    reader = _Reader(text, str(p))
    station = Station(path=p)
    version = data.pop("schema_version", SCHEMA_VERSION)
    if version != SCHEMA_VERSION:
        raise SiteError(
            f"station file {p}: schema_version {version!r} is not supported "
            f"(this truckloc reads {SCHEMA_VERSION})"
        )
    tables = {f.name for f in dataclasses.fields(Station)} - {"schema_version", "path"}
    for name, value in data.items():
        if name not in tables:
            line = _line_of(text, name, None)
            at = f", line {line}" if line else ""
            raise SiteError(
                f"station file {p}{at}: unknown table or key {name!r}{did_you_mean(name, tables)} "
                f"(known: {', '.join(sorted(tables))})"
            )
        if not isinstance(value, dict):
            raise reader.fail(name, None, "must be a table")
        reader.fill(getattr(station, name), name, value)
    if isinstance(data.get("sim"), dict):
        _check_sim(reader, station.sim, data["sim"])
    return station


def did_you_mean(word: str, known: Any) -> str:
    """``; did you mean 'seed'?`` for a near miss, else nothing."""
    import difflib

    close = difflib.get_close_matches(word, sorted(known), n=2, cutoff=0.6)
    return f"; did you mean {' or '.join(map(repr, close))}?" if close else ""


def _check_sim(reader: _Reader, sim: Any, written: dict[str, Any]) -> None:
    """[sim] names the simulator's trucks and hard cases: a typo is found here, with its line,
    not when the first scan starts."""
    from hardware.sim import TRUCK_PRESETS
    from hardware.sim.obstacles import OBSTACLE_CASES
    from hardware.sim.scene import HARD_CASES

    trucks = [*TRUCK_PRESETS, "random"]
    if "truck" in written and sim.truck not in trucks:
        raise reader.fail(
            "sim", "truck", f"unknown truck {sim.truck!r}{did_you_mean(sim.truck, trucks)} "
            f"(choose one of: {', '.join(trucks)})",
        )  # fmt: skip
    cases = HARD_CASES + OBSTACLE_CASES
    for case in sim.hard if "hard" in written else []:
        if case not in cases:
            raise reader.fail(
                "sim", "hard", f"unknown hard case {case!r}{did_you_mean(case, cases)} "
                f"(choose from: {', '.join(cases)})",
            )  # fmt: skip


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
            raise SiteError(f"station file {p} is not valid TOML: {err}") from err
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

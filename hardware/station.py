"""The station file: what stands at a station (LiDAR, motor drive, mounting, arm link, simulator)
and how to reach it, in one TOML file a technician edits; typos are named with key and line."""

from __future__ import annotations

import dataclasses
import math
import os
import tempfile
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import tomlkit

from core.errors import SiteError
from hardware.mount import LidarMount
from hardware.protocols import Arm, Scanner

SCHEMA_VERSION = 1
PARITIES = ("N", "E", "O")
LIDAR_SOURCES = ("sim", "udp", "pcap")
LIDAR_MODELS = (
    "VLP16",
    "PuckLite",
    "PuckHiRes",
    "VLP32A",
    "VLP32B",
    "VLP32C",
    "HDL32E",
    "VLS128",
    "AlphaPrime",
)


@dataclass
class LidarSettings:
    """[lidar]: where the LiDAR's packets come from."""

    source: str = "sim"  # "sim" simulated scanner | "udp" live sensor | "pcap" recording
    model: str = "VLP16"  # velodyne-decoder model name
    host: str = "0.0.0.0"  # local address the receiver binds
    port: int = 2368  # UDP data port
    sensor_address: str = ""  # accept packets only from this sender address ("" any)
    pcap: str = ""  # recording replayed when source = "pcap"
    pace: float = 1.0  # pcap replay pace: 1 as recorded, 2 twice as fast, 0 as fast as possible
    timeout: float = 1.0  # s without a packet before the scan fails
    revolutions: int = 10  # LiDAR revolutions in a scan when motor port = "none"
    max_lost_fraction: float = 0.02  # share of lost packets beyond which a scan is refused


@dataclass
class MotorRegisters:
    """[motor.registers]: the drive's holding-register addresses (0-based)."""

    speed: int = 0  # target speed, signed 16-bit, speed_scale units per rpm
    command: int = 1  # run_value runs, stop_value stops
    status: int = 2  # bit flags, see status_*_bit
    encoder: int = 3  # position counts, 32-bit over two registers, high word first


@dataclass
class MotorSettings:
    """[motor]: the rotation drive on Modbus RTU."""

    port: str = "sim"  # device path, COM name or pyserial URL; "sim" simulated drive; "none"
    baud: int = 19200
    parity: str = "E"
    bytesize: int = 8
    stopbits: int = 1
    unit: int = 2
    timeout: float = 0.3
    retries: int = 2
    speed_rpm: float = 1.5
    speed_scale: float = 100.0  # register units per rpm (100: 0.01 rpm per unit)
    counts_per_rev: int = 36000
    run_value: int = 1
    stop_value: int = 0
    status_running_bit: int = 0
    status_at_speed_bit: int = 1
    status_fault_bit: int = 2
    poll_s: float = 0.05  # encoder poll period
    spinup_timeout: float = 20.0  # s for the drive to reach speed
    speed_tolerance: float = 0.05  # fraction of speed_rpm the measured speed may stray
    registers: MotorRegisters = field(default_factory=MotorRegisters)


@dataclass
class MountSettings:
    """[mount]: the LiDAR on the motor (hardware.mount.LidarMount), angles in degrees."""

    offset: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # metres
    roll_deg: float = 0.0
    pitch_deg: float = 0.0
    yaw_deg: float = 0.0

    def to_mount(self) -> LidarMount:
        o = self.offset
        return LidarMount(
            offset=(float(o[0]), float(o[1]), float(o[2])),
            roll=math.radians(self.roll_deg),
            pitch=math.radians(self.pitch_deg),
            yaw=math.radians(self.yaw_deg),
        )


@dataclass
class ArmStationSettings:
    """[arm]: the sampling arm controller's serial link (contract register map)."""

    port: str = "sim"  # device path, COM name or pyserial URL; "sim" simulated controller
    baud: int = 19200
    parity: str = "E"
    bytesize: int = 8
    stopbits: int = 1
    unit: int = 1
    timeout: float = 0.5  # s per response
    retries: int = 3
    backoff: float = 0.1  # s before the first retry, doubled each time
    heartbeat_s: float = 1.0
    poll_s: float = 0.2
    ack_timeout: float = 5.0
    plan_timeout: float = 900.0
    link_lost_timeout: float = 30.0


@dataclass
class SimSettings:
    """[sim]: the simulated station (scanner and arm controller)."""

    truck: str = "table1-1"
    seed: int = 0
    density: float = 1.0
    realtime: float = 1.0  # 1 real time, 10 ten times faster, 0 as fast as possible
    side: str = ""  # "" | "left" | "right"
    rear: str = ""  # "" | "near" | "far"
    hard: list[str] = field(default_factory=list)
    seconds_per_point: float = 3.0  # simulated arm: time per sampling point
    load: str = ""  # "" drawn from the seed, or one of hardware.sim.loads.LOAD_KINDS
    dark: str = ""  # "" drawn, "yes" dark panel spans, "no" none
    parking: str = "drivers"  # "drivers" (drawn as drivers park) or "legacy"


@dataclass
class RecordsStationSettings:
    """[records]: where this station keeps its run history (shared by lanes via a URL)."""

    url: str = ""  # "" the platform data dir's SQLite file; a file path; or postgresql://...
    scan_dir: str = ""  # folder for kept scans; "" beside the SQLite file (or the data dir)
    keep_scans: bool = True  # keep each run's scan file (pruned by the history's retention)
    station: str = ""  # name recorded with each run; "" the station file's name


@dataclass
class Station:
    """Everything at one station; each table of the file is one attribute."""

    lidar: LidarSettings = field(default_factory=LidarSettings)
    motor: MotorSettings = field(default_factory=MotorSettings)
    mount: MountSettings = field(default_factory=MountSettings)
    arm: ArmStationSettings = field(default_factory=ArmStationSettings)
    sim: SimSettings = field(default_factory=SimSettings)
    records: RecordsStationSettings = field(default_factory=RecordsStationSettings)
    schema_version: int = SCHEMA_VERSION
    path: Path | None = None


CHOICES: dict[tuple[str, str], tuple[str, ...]] = {
    ("lidar", "source"): LIDAR_SOURCES,
    ("lidar", "model"): LIDAR_MODELS,
    ("motor", "parity"): PARITIES,
    ("arm", "parity"): PARITIES,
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
                raise self.fail(table, key, f"unknown key (known: {known})")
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
                f"station file {p}{at}: unknown table or key {name!r} "
                f"(known: {', '.join(sorted(tables))})"
            )
        if not isinstance(value, dict):
            raise reader.fail(name, None, "must be a table")
        reader.fill(getattr(station, name), name, value)
    return station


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


def save_station(station: Station, path: str | Path) -> None:
    """Write the station file atomically; an existing file keeps its comments and layout."""
    p = Path(path)
    doc = tomlkit.document()
    if p.exists():
        try:
            doc = tomlkit.parse(p.read_text(encoding="utf-8"))
        except Exception as err:  # tomlkit raises its own parse errors
            raise SiteError(f"station file {p} is not valid TOML: {err}") from err
    _merge(doc, station_to_dict(station))
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", dir=p.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(tomlkit.dumps(doc))
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def open_scanner(station: Station) -> Scanner:
    """The station's scanner: simulated, live VLP-16 + motor drive, or a pcap replay."""
    if station.lidar.source == "sim":
        from hardware.sim.sim_scanner import SimScanner

        return SimScanner(station)
    from hardware.scanner import RotatingScanner

    return RotatingScanner(station)


def open_arm(station: Station) -> Arm:
    """The station's arm link: the real Modbus RTU link, or (port "sim") the real link talking to
    the simulated controller over a pty pair served from a background thread."""
    from hardware.arm.factory import arm_from_settings

    return arm_from_settings(station.arm, station.sim)

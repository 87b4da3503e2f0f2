"""What stands at a station (LiDAR, motor drive, mounting, arm link, simulator, records), as the
settings the drivers read; hardware.station reads and writes them from the station file."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from hardware.mount import LidarMount

SCHEMA_VERSION = 1
PARITIES = ("N", "E", "O")
DEPTH_BLOCK_MODES = ("auto", "required", "off")  # hardware.arm.depth_block AUTO, REQUIRED, OFF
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
class SimMountError(MountSettings):
    """[sim] mount_error: where the simulated LiDAR really sits on its motor (on top of the
    nominal mount), whatever ``[mount]`` says; by default the simulator's own seat
    (hardware.sim.scene.SIM_MOUNT: 3 cm off the axis, about 0.1 degree off square)."""

    offset: list[float] = field(default_factory=lambda: [0.03, -0.01, 0.0])
    roll_deg: float = math.degrees(0.002)
    pitch_deg: float = math.degrees(-0.0015)
    yaw_deg: float = math.degrees(0.001)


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
    # "auto": probe whether the controller holds the DEPTH block and send plans without it when
    # it does not; "required": refuse to send then; "off": never write it
    depth_block: str = "auto"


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
    arm_depth_block: bool = True  # False: the simulated controller's older map, ending at 300
    mount_error: SimMountError = field(default_factory=SimMountError)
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

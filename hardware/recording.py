"""Raw recordings: what came off the wires during a scan (the LiDAR packets with their arrival
stamps, every encoder reading with its transaction's start and end), so a scan that went wrong at
a depot is assembled again in the lab, bit for bit, through the live scanner's own code.

A recording is a directory: ``lidar.pcap`` (libpcap, Ethernet/IPv4/UDP, each packet stamped with
its host arrival time), ``encoder.csv`` (``t_start,t_end,counts``) and ``recording.json``."""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from core.cloud import Cloud
from core.errors import InputError
from hardware.assembly import assemble_scan
from hardware.lidar.pcapfile import PcapWriter, iter_pcap_udp
from hardware.mount import LidarMount
from hardware.scanslice import ScanSlice
from hardware.slicing import AssemblySettings, Reading, RecordedReadings, SliceMaker
from hardware.station_settings import MountSettings

FORMAT = "truckloc-recording"
VERSION = 1
PCAP = "lidar.pcap"
ENCODER = "encoder.csv"
INFO = "recording.json"
ENCODER_HEADER = "t_start,t_end,counts"


@dataclass
class Recording:
    """One recording read back: packets (host stamp, payload), readings, and its description."""

    path: Path
    packets: list[tuple[float, bytes]]
    readings: list[Reading]
    info: dict[str, Any]

    @property
    def settings(self) -> AssemblySettings:
        return AssemblySettings.from_dict(self.info["station"])

    @property
    def mount(self) -> MountSettings:
        m = self.info.get("mount") or {}
        return MountSettings(
            offset=[float(v) for v in m.get("offset", [0.0, 0.0, 0.0])],
            roll_deg=float(m.get("roll_deg", 0.0)),
            pitch_deg=float(m.get("pitch_deg", 0.0)),
            yaw_deg=float(m.get("yaw_deg", 0.0)),
        )

    @property
    def ready(self) -> float:
        """Host time from which returns were used (the motor was at speed)."""
        ready = self.info.get("ready")
        return -math.inf if ready is None else float(ready)


class RecordingWriter:
    """Writes a recording into a fresh hidden directory beside where it will be kept; ``finish``
    completes it, ``discard`` removes it (a stopped or failed scan leaves nothing)."""

    def __init__(self, parent: str | Path | None = None) -> None:
        base = Path(parent) if parent is not None else Path(tempfile.gettempdir())
        base.mkdir(parents=True, exist_ok=True)
        self.path = Path(tempfile.mkdtemp(prefix=".recording-", dir=base))
        self._pcap = PcapWriter(self.path / PCAP)
        self.started = datetime.now(UTC).isoformat(timespec="seconds")

    def packet(self, stamp: float, payload: bytes) -> None:
        self._pcap.write(stamp, payload)

    def finish(
        self,
        readings: list[Reading],
        settings: AssemblySettings,
        mount: MountSettings,
        *,
        ready: float,
        lost_packets: int,
        scanner: str = "",
    ) -> Path:
        self._pcap.close()
        lines = [ENCODER_HEADER] + [f"{a!r},{b!r},{int(c)}" for a, b, c in readings]
        (self.path / ENCODER).write_text("\n".join(lines) + "\n")
        info = {
            "format": FORMAT,
            "version": VERSION,
            "lidar_model": settings.lidar_model,
            "counts_per_rev": settings.counts_per_rev,
            "mount": asdict(mount),
            "station": settings.to_dict(),
            "started": self.started,
            "packets": self._pcap.count,
            "readings": len(readings),
            "lost_packets": int(lost_packets),
            "ready": ready if math.isfinite(ready) else None,
            "scanner": scanner,
        }
        (self.path / INFO).write_text(json.dumps(info, indent=2) + "\n")
        return self.path

    def discard(self) -> None:
        self._pcap.close()
        shutil.rmtree(self.path, ignore_errors=True)


def keep_recording(src: str | Path, dst: str | Path) -> Path:
    """Move a finished recording to ``dst`` (which must not exist yet)."""
    src, dst = Path(src), Path(dst)
    if dst.exists():
        raise InputError(f"{dst} already exists; not overwriting a recording")
    dst.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.replace(src, dst)
    except OSError:
        shutil.copytree(src, dst)
        shutil.rmtree(src, ignore_errors=True)
    return dst


def _read_encoder(path: Path) -> list[Reading]:
    try:
        lines = path.read_text().splitlines()
    except OSError as err:
        raise InputError(f"cannot read {path}: {err.strerror}") from err
    if not lines or lines[0].strip() != ENCODER_HEADER:
        raise InputError(f"{path} does not start with the header {ENCODER_HEADER!r}")
    out: list[Reading] = []
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        try:
            a, b, c = line.split(",")
            out.append((float(a), float(b), int(c)))
        except ValueError:
            raise InputError(f"{path} line {n}: expected t_start,t_end,counts") from None
    return out


def load_recording(path: str | Path) -> Recording:
    """Read a recording directory; InputError naming what is missing or malformed."""
    d = Path(path)
    if not d.is_dir():
        raise InputError(f"recording {d} is not a directory")
    try:
        info = json.loads((d / INFO).read_text())
    except OSError:
        raise InputError(f"{d} holds no {INFO}: not a truckloc recording") from None
    except json.JSONDecodeError as err:
        raise InputError(f"{d / INFO} is not valid JSON: {err.msg} (line {err.lineno})") from None
    if not isinstance(info, dict) or info.get("format") != FORMAT:
        raise InputError(f"{d / INFO} is not a truckloc recording")
    if int(info.get("version", 0)) > VERSION:
        raise InputError(f"{d} is a version {info.get('version')} recording; update truckloc")
    if not isinstance(info.get("station"), dict):
        raise InputError(f"{d / INFO} has no station settings")
    if not (d / PCAP).is_file():
        raise InputError(f"{d} holds no {PCAP}")
    packets = list(iter_pcap_udp(d / PCAP))
    readings = _read_encoder(d / ENCODER) if (d / ENCODER).is_file() else []
    return Recording(d, packets, readings, info)


def _as_mount(mount: LidarMount | MountSettings | None, rec: Recording) -> LidarMount:
    if mount is None:
        return rec.mount.to_mount()
    if isinstance(mount, MountSettings):
        return mount.to_mount()
    return mount


def recording_slices(
    rec: Recording,
    mount: LidarMount | MountSettings | None = None,
    *,
    keep_lidar: bool = False,
) -> Iterator[ScanSlice]:
    """The recording's slices through the live scanner's path, with ``mount`` (default: the
    mount it was recorded with); ``keep_lidar`` also keeps LiDAR-frame points and motor angles
    in each slice's info (``lidar_xyz``, ``angles``)."""
    maker = SliceMaker(
        rec.settings,
        _as_mount(mount, rec),
        RecordedReadings(rec.readings),
        rec.ready,
        keep_lidar=keep_lidar,
    )
    return maker.slices(rec.packets)


def scan_metadata(scanner: str, slices: list[ScanSlice]) -> dict[str, Any]:
    """The metadata a scan's cloud is assembled with (live and replayed alike)."""
    return {"scanner": scanner, "slices": len(slices)}


def assemble_recording(
    rec: Recording,
    mount: LidarMount | MountSettings | None = None,
    *,
    strict: bool = True,
) -> Cloud:
    """The recording assembled into one Cloud exactly as the live scan was."""
    slices = list(recording_slices(rec, mount))
    meta = scan_metadata(str(rec.info.get("scanner", "")), slices)
    return assemble_scan(
        slices, meta, strict=strict, max_lost_fraction=rec.settings.max_lost_fraction
    )

"""The LiDAR on its own: packets arriving, the model they say they come from, their rate, lost
packets and the sensor's clock, from a couple of seconds of traffic (live UDP, a pcap, or the
simulated sensor sent over loopback)."""

from __future__ import annotations

import contextlib
import threading
import time

import numpy as np

from core.errors import DeviceError, TruckLocError
from hardware.check.report import CheckStep, failed, passed, skipped
from hardware.lidar.clock import SensorClock
from hardware.lidar.decode import PRODUCT_IDS, check_model, model_in_packet
from hardware.lidar.packets import SEQUENCE_S, SEQUENCES_PER_PACKET, packet_stamp_us
from hardware.lidar.receiver import PacketCounter, UdpReceiver
from hardware.station_settings import Station

DEV = "lidar"
VLP16_FAMILY = ("VLP16", "PuckLite", "PuckHiRes")
RETURN_DUAL = 0x39
DRIFT_LIMIT_PPM = 5000.0  # a couple of seconds show gross errors only (quartz: < 100 ppm)


def expected_rate(model: str, packet: bytes) -> float | None:
    """Data packets per second the model sends in the packet's return mode (None: unknown)."""
    if model not in VLP16_FAMILY:
        return None
    single = 1.0 / (SEQUENCES_PER_PACKET * SEQUENCE_S)
    return 2 * single if packet[1204] == RETURN_DUAL else single


def collect_udp(
    station: Station, seconds: float, port: int | None = None
) -> list[tuple[float, bytes]]:
    """Data packets received for ``seconds`` (DeviceError when none come within the timeout)."""
    lidar = station.lidar
    rx = UdpReceiver(
        lidar.host if port is None else "127.0.0.1",
        lidar.port if port is None else port,
        sensor_address=lidar.sensor_address,
        timeout=max(lidar.timeout, 1.0),
    )
    out: list[tuple[float, bytes]] = []
    stop = threading.Event()
    with rx:
        end = time.monotonic() + seconds
        for stamp, data in rx.packets(stop):
            out.append((stamp, data))
            if time.monotonic() >= end:
                break
    return out


def lidar_steps(
    packets: list[tuple[float, bytes]], station: Station, where: str
) -> list[CheckStep]:
    """Steps 2-5 from the packets (step 1, arriving, is the caller's)."""
    lidar = station.lidar
    first = packets[0][1]
    steps: list[CheckStep] = []
    pid, found = model_in_packet(first)
    try:
        check_model(lidar.model, first)
        label = found or lidar.model
        note = "" if lidar.model in PRODUCT_IDS else " (this model's id is not checked)"
        steps.append(passed(DEV, "model", f"{label} (model id {pid}){note}", model_id=pid))
    except DeviceError as err:
        steps.append(
            failed(
                DEV, "model", f"packets say {found or 'unknown'} (id {pid})", str(err), model_id=pid
            )
        )
    stamps = np.array([s for s, _ in packets])
    span = float(stamps[-1] - stamps[0])
    rate = (len(packets) - 1) / span if span > 0 else 0.0
    sensor = np.array([packet_stamp_us(p) for _, p in packets], dtype=np.int64)
    sensor_span = float(((sensor[-1] - sensor[0]) % 3_600_000_000) * 1e-6)
    want = expected_rate(lidar.model, first)
    sent_rate = (len(packets) - 1) / sensor_span if sensor_span > 0 else 0.0
    figure = f"{rate:.0f} packets/s received, {sent_rate:.0f}/s by the sensor's stamps"
    if want is not None:
        figure += f", {want:.0f}/s expected"
    if rate <= 0 or (want is not None and abs(sent_rate - want) > 0.05 * want):
        steps.append(
            failed(
                DEV,
                "packet rate",
                figure,
                "the sensor sends at another rate than its model does: check "
                "[lidar] model and the sensor's return mode on its web page",
                rate=rate,
            )
        )
    else:
        steps.append(passed(DEV, "packet rate", figure, rate=rate))
    counter = PacketCounter()
    for _, p in packets:
        counter.add(p)
    figure = f"{counter.lost} of {counter.received + counter.lost} ({counter.lost_fraction:.2%})"
    if counter.lost_fraction > lidar.max_lost_fraction:
        steps.append(
            failed(
                DEV,
                "lost packets",
                figure,
                "packets are lost on the way: use a direct cable or a switch of its "
                "own, a 1 Gbit/s port, and no other traffic on this network card",
                lost=counter.lost,
            )
        )
    else:
        steps.append(passed(DEV, "lost packets", figure, lost=counter.lost))
    steps.append(_clock_step(packets, where))
    return steps


def _clock_step(packets: list[tuple[float, bytes]], where: str) -> CheckStep:
    """The sensor's clock against the host's: same rate, no restarts, how late packets come."""
    clock = SensorClock()
    host, sens, late = [], [], []
    for stamp, data in packets:
        s = clock.observe(stamp, packet_stamp_us(data))
        host.append(stamp)
        sens.append(s)
        late.append(clock.latest_delay)
    h, s = np.array(host), np.array(sens)
    steps = np.diff(s)
    if steps.size and (steps < -1e-6).any():
        return failed(
            DEV,
            "sensor clock",
            "the sensor's timestamps went backwards",
            "the sensor restarted or two sensors send to this port: check the power "
            "and that only this LiDAR sends here",
        )
    span = float(h[-1] - h[0])
    if span < 0.5:
        return passed(DEV, "sensor clock", "too short a sample to measure its rate", late_ms=0.0)
    # the least-delayed packets of the first and last quarter: a late one does not count
    q = max(1, len(h) // 4)
    off = h - s
    a, b = int(np.argmin(off[:q])), len(h) - q + int(np.argmin(off[-q:]))
    drift = (off[b] - off[a]) / float(s[b] - s[a]) * 1e6 if s[b] > s[a] else 0.0
    worst = 1000.0 * float(np.max(late))
    figure = f"runs at the host's rate within {drift:+.0f} ppm; packets up to {worst:.0f} ms late"
    if where == "pcap":
        figure += " (as recorded)"
    if abs(drift) > DRIFT_LIMIT_PPM:
        return failed(
            DEV,
            "sensor clock",
            figure,
            "the sensor's clock runs at another rate than this computer's: check that "
            "the packets come from one sensor, and the host's clock (NTP)",
            drift_ppm=drift,
        )
    return passed(DEV, "sensor clock", figure, drift_ppm=drift, late_ms=worst)


def check_lidar(station: Station, seconds: float = 2.0) -> list[CheckStep]:
    """All LiDAR steps; the first failing one says what to do."""
    lidar = station.lidar
    sender: threading.Thread | None = None
    stop = threading.Event()
    try:
        if lidar.source == "pcap":
            from hardware.lidar.pcap import read_pcap_packets

            where = f"pcap {lidar.pcap}"
            packets = read_pcap_packets(lidar.pcap)
        else:
            port = None
            if lidar.source == "sim":
                from hardware.check.simsensor import start_sim_sensor

                port, sender = start_sim_sensor(station, seconds + 1.5, stop)
                where = "the simulated sensor over loopback UDP"
            else:
                where = f"UDP {lidar.host}:{lidar.port}"
            packets = collect_udp(station, seconds, port)
    except TruckLocError as err:
        names = ("model", "packet rate", "lost packets", "sensor clock")
        advice = (
            "check the sensor's power and cable, that it sends to this computer's address "
            "(its web page, 'Host IP'), [lidar] port, and that no firewall drops UDP"
            if lidar.source != "pcap"
            else "check [lidar] pcap names a recording of this LiDAR"
        )
        return [failed(DEV, "packets arriving", str(err), advice)] + [
            skipped(DEV, n, "no packets") for n in names
        ]
    finally:
        stop.set()
        if sender is not None:
            with contextlib.suppress(Exception):
                sender.join(timeout=5.0)
    first = passed(DEV, "packets arriving", f"{len(packets)} data packets from {where}")
    return [first, *lidar_steps(packets, station, "pcap" if lidar.source == "pcap" else "live")]

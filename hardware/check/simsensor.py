"""The simulated station's LiDAR for the check: the station's simulated truck encoded into real
VLP-16 packets and sent over loopback UDP, so the check runs the same receiver as on site."""

from __future__ import annotations

import itertools
import socket
import threading
import time

import numpy as np

from hardware.lidar.simsensor import returns_to_packets, send_packets
from hardware.station_settings import Station


def free_udp_port() -> int:
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = int(probe.getsockname()[1])
    probe.close()
    return port


def sim_packets(station: Station, seconds: float) -> tuple[list[bytes], np.ndarray]:
    """``seconds`` of the station's simulated truck as VLP-16 packets and their times."""
    from hardware.sim import make_scene, stream_slices

    sim = station.sim
    scene = make_scene(sim.truck, seed=sim.seed)
    n = max(1, round(seconds / 0.1))
    slices = list(itertools.islice(stream_slices(scene, seed=sim.seed, density=sim.density), n))
    info = {k: np.concatenate([s.info[k] for s in slices]) for k in ("laser", "range")}
    return returns_to_packets(
        np.concatenate([s.time for s in slices]),
        info["laser"],
        info["range"],
        np.concatenate([s.intensity for s in slices]),
        spin_hz=scene.lidar.spin_hz,
        azimuth0=scene.lidar.azimuth0,
    )


def start_sim_sensor(
    station: Station, seconds: float, stop: threading.Event, delay: float = 0.3
) -> tuple[int, threading.Thread]:
    """Send ``seconds`` of packets to a free loopback port from ``delay`` s on; (port, thread)."""
    packets, packet_t = sim_packets(station, seconds)
    port = free_udp_port()

    def run() -> None:
        if not stop.wait(delay):
            send_packets(packets, packet_t, "127.0.0.1", port, stop=stop)

    thread = threading.Thread(target=run, daemon=True, name="sim-lidar")
    thread.start()
    time.sleep(0)  # let it start
    return port, thread

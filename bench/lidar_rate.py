"""The live LiDAR receiver's sustained packet rate (UDP on loopback, receive + velodyne-decoder
+ loss accounting) against the VLP-16's 754 packets per second. A separate process sends
simulated VLP-16 packets flat out, then at the sensor's own rate. Prints numbers."""

from __future__ import annotations

import itertools
import multiprocessing as mp
import time

import numpy as np

from hardware.lidar.decode import PacketDecoder
from hardware.lidar.packets import VLP16_PACKET_RATE
from hardware.lidar.receiver import UdpReceiver
from hardware.lidar.simsensor import returns_to_packets, send_packets

SECONDS = 3.0


def _packets(seconds: float) -> tuple[list[bytes], np.ndarray]:
    from hardware.sim import make_scene, stream_slices

    scene = make_scene("table1-1", seed=1)
    slices = list(itertools.islice(stream_slices(scene, seed=1), 10))  # 1 s of real returns
    t = np.concatenate([s.time for s in slices])
    laser = np.concatenate([s.info["laser"] for s in slices])
    rng = np.concatenate([s.info["range"] for s in slices])
    inten = np.concatenate([s.intensity for s in slices])
    packets, packet_t = returns_to_packets(
        t, laser, rng, inten, spin_hz=scene.lidar.spin_hz, azimuth0=scene.lidar.azimuth0
    )
    reps = max(1, int(np.ceil(seconds / (packet_t[-1] + 1 / VLP16_PACKET_RATE))))
    # repeat the second of traffic, with the sensor's clock running on
    base = packets
    out, times = [], []
    period = len(base) / VLP16_PACKET_RATE
    for r in range(reps):
        for p, pt in zip(base, packet_t, strict=True):
            stamp = int((pt + r * period) * 1e6) % 3_600_000_000
            out.append(p[:1200] + stamp.to_bytes(4, "little") + p[1204:])
            times.append(pt + r * period)
    return out, np.array(times)


def _sender(port: int, pace: float, seconds: float, sent: mp.Value) -> None:  # type: ignore[valid-type]
    packets, packet_t = _packets(seconds)
    n = int(seconds * VLP16_PACKET_RATE)
    time.sleep(0.3)
    sent.value = send_packets(packets[:n], packet_t[:n], "127.0.0.1", port, pace=pace)


def run(pace: float, decode: bool, seconds: float) -> tuple[float, int, int, int, int]:
    ctx = mp.get_context("spawn")
    sent = ctx.Value("i", 0)
    with UdpReceiver("127.0.0.1", 0, timeout=30.0) as rx:
        proc = ctx.Process(target=_sender, args=(rx.port, pace, seconds, sent))
        proc.start()
        decoder = PacketDecoder("VLP16")
        first = last = None
        points = 0
        try:
            for stamp, packet in rx.packets():
                if first is None:
                    first = time.perf_counter()
                    rx.timeout = 0.5  # the sender process is up: end soon after it stops
                last = time.perf_counter()
                if decode and (rev := decoder.feed(stamp, packet)) is not None:
                    points += len(rev.time)
        except Exception:  # the sender finished: the receiver times out
            pass
        proc.join()
        n = rx.counter.received
        rate = (n - 1) / (last - first) if first and last and last > first else 0.0
        return rate, sent.value, n, rx.counter.lost, points


def main() -> None:
    print(
        f"live receiver on UDP loopback: receive + velodyne-decoder + loss accounting, simulated "
        f"VLP-16 packets sent by another process at multiples of the sensor's "
        f"{VLP16_PACKET_RATE:.0f} packets/s"
    )
    best = 0.0
    for pace in (1.0, 4.0, 8.0, 16.0, 32.0, 64.0):
        seconds = 3.0 if pace == 1.0 else 8.0
        rate, sent, n, lost, pts = run(pace, True, seconds)
        print(
            f"  sent at {pace:4.0f} x ({pace * VLP16_PACKET_RATE:7.0f}/s): received {rate:7.0f} "
            f"packets/s, {n} of {sent} received, {lost} counted lost from the sensor "
            f"stamps, {pts} points"
        )
        if n == sent and lost == 0:
            best = max(best, rate)
    print(
        f"sustained without loss: {best:.0f} packets/s = {best / VLP16_PACKET_RATE:.1f} x the "
        "VLP-16's 754 packets/s"
    )


if __name__ == "__main__":
    main()

"""The LiDAR path on real UDP sockets over loopback: simulated returns encoded into genuine VLP-16
packets come back through the live receiver and velodyne-decoder, and the real VLP-16 / HDL-32E
recordings decode the same through replay and through the live receiver."""

from __future__ import annotations

import itertools
import threading
from pathlib import Path

import numpy as np
import pytest
import velodyne_decoder as vd
from hwrig import shared_data_dir
from scipy.spatial import cKDTree

from core.errors import DeviceTimeout, InputError
from hardware.lidar.clock import SensorClock
from hardware.lidar.decode import PacketDecoder, Revolution
from hardware.lidar.packets import PACKET_SIZE, encode_vlp16, packet_stamp_us
from hardware.lidar.pcap import read_pcap_packets, replay_udp
from hardware.lidar.receiver import PacketCounter, UdpReceiver
from hardware.lidar.simsensor import VLP16_VERTICAL_OFFSET_MM, returns_to_packets, send_packets
from hardware.sim import make_scene, stream_slices
from hardware.sim.lidar import LASER_RING, VLP16_ELEVATION_DEG

DATA = shared_data_dir()
VLP16_PCAP = DATA / "mrpt_sample_velodyne_vlp16_gps.pcap"
HDL32_PCAP = DATA / "mrpt_sample_velodyne_hdl32.pcap"
needs_data = pytest.mark.skipif(not DATA.is_dir(), reason=f"real recordings folder {DATA} absent")


def _receive(rx: UdpReceiver, model: str, expected_packets: int) -> list[Revolution]:
    decoder = PacketDecoder(model)
    revs: list[Revolution] = []
    for stamp, packet in rx.packets():
        rev = decoder.feed(stamp, packet)
        if rev is not None:
            revs.append(rev)
        if rx.counter.received + rx.counter.lost >= expected_packets:
            break
    last = decoder.finish()
    if last is not None:
        revs.append(last)
    return revs


def _sim_returns(n_slices: int = 4) -> tuple[dict[str, np.ndarray], object]:
    scene = make_scene("table1-1", seed=3)
    slices = list(itertools.islice(stream_slices(scene, seed=3), n_slices))
    cat = {k: np.concatenate([s.info[k] for s in slices]) for k in ("laser", "range", "azimuth")}
    cat["time"] = np.concatenate([s.time for s in slices])
    cat["intensity"] = np.concatenate([s.intensity for s in slices])
    return cat, scene.lidar


def test_packet_layout_is_the_published_one() -> None:
    az = np.arange(24) * 0.2
    dist = np.full((24, 16), 10.0)
    dist[0, 0] = 0.0
    refl = np.full((24, 16), 7)
    (pkt,) = encode_vlp16(az, dist, refl, np.array([123456]))
    assert len(pkt) == PACKET_SIZE == 1206
    assert pkt[0:2] == b"\xff\xee" and pkt[100:102] == b"\xff\xee"
    assert int.from_bytes(pkt[102:104], "little") == 40  # block 1 = sequence 2 at 0.4 degrees
    assert pkt[4:7] == b"\x00\x00\x07" and int.from_bytes(pkt[7:9], "little") == 5000
    assert packet_stamp_us(pkt) == 123456 and pkt[1204:1206] == b"\x37\x22"


def test_simulated_returns_survive_udp_and_the_decoder() -> None:
    r, lidar = _sim_returns()
    packets, packet_t = returns_to_packets(
        r["time"], r["laser"], r["range"], r["intensity"],
        spin_hz=lidar.spin_hz, azimuth0=lidar.azimuth0, t0_us=5_000_000,
    )  # fmt: skip
    with UdpReceiver("127.0.0.1", 0, timeout=2.0) as rx:
        sender = threading.Thread(
            target=send_packets, args=(packets, packet_t, "127.0.0.1", rx.port),
            kwargs={"pace": 4.0},
        )  # fmt: skip
        sender.start()
        revs = _receive(rx, "VLP16", len(packets))
        sender.join()
        assert rx.counter.received == len(packets) and rx.counter.lost == 0
    got = np.concatenate([v.xyz for v in revs])
    ring = np.concatenate([v.ring for v in revs])
    intensity = np.concatenate([v.intensity for v in revs])
    assert got.shape[0] == r["range"].size  # every return, none invented
    laser_of_ring = np.argsort(VLP16_ELEVATION_DEG)
    got[:, 2] -= VLP16_VERTICAL_OFFSET_MM[laser_of_ring[ring]] / 1000.0
    w = np.radians(VLP16_ELEVATION_DEG[r["laser"]])
    a, rng = r["azimuth"], r["range"]
    want = np.c_[rng * np.cos(w) * np.sin(a), rng * np.cos(w) * np.cos(a), rng * np.sin(w)]
    dist, idx = cKDTree(want).query(got)
    assert np.unique(idx).size == idx.size
    # 2 mm range steps (the simulator already quantises) + the 0.01 degree azimuth steps of
    # two blocks the decoder interpolates between
    tol = 0.0012 + rng[idx] * np.radians(0.011)
    assert np.all(dist <= tol)
    assert np.array_equal(ring, LASER_RING[r["laser"][idx]])
    assert np.array_equal(intensity, np.rint(r["intensity"][idx]).astype(np.float32))


def test_lost_packets_are_counted_from_sensor_stamps() -> None:
    r, _lidar = _sim_returns(2)
    packets, packet_t = returns_to_packets(r["time"], r["laser"], r["range"], r["intensity"])
    drop = {10, 11, 12, 50}
    with UdpReceiver("127.0.0.1", 0, timeout=0.5) as rx:
        sender = threading.Thread(
            target=send_packets, args=(packets, packet_t, "127.0.0.1", rx.port),
            kwargs={"pace": 4.0, "drop": drop},
        )  # fmt: skip
        sender.start()
        _receive(rx, "VLP16", len(packets) - 1)
        sender.join()
    assert rx.counter.lost == len(drop)
    assert rx.counter.lost_fraction == pytest.approx(len(drop) / len(packets), rel=0.02)


def test_counter_handles_hour_wrap_and_dual_returns() -> None:
    c = PacketCounter()
    base = bytearray(PACKET_SIZE)
    for stamp in (3_599_997_000, 3_599_998_327, 3_599_998_327, 3_599_999_654, 981, 2308, 6289):
        base[1200:1204] = int(stamp % 3_600_000_000).to_bytes(4, "little")
        c.add(bytes(base))
    assert c.received == 7 and c.lost == 2


def test_revolutions_are_timed_by_the_sensor_clock_not_a_late_arrival() -> None:
    r, _lidar = _sim_returns(6)
    packets, packet_t = returns_to_packets(
        r["time"], r["laser"], r["range"], r["intensity"], t0_us=3_600_000_000 - 250_000
    )  # the sensor's hour wraps inside the second revolution
    on_time = 1_797_000_000.0 + packet_t + 0.0003
    late = on_time.copy()
    for k in (70, 71, 75, 150, 151, 300):  # held up 20-80 ms, some ending a revolution
        late[k:] = np.maximum(late[k:], on_time[k] + 0.02 + 0.01 * (k % 7))
    timed = []
    for stamps in (on_time, late):
        decoder = PacketDecoder("VLP16")
        fed = (decoder.feed(float(t), p) for t, p in zip(stamps, packets, strict=True))
        timed.append([v for v in fed if v is not None])
    assert len(timed[0]) == len(timed[1]) >= 4
    for a, b in zip(*timed, strict=True):
        assert np.allclose(a.time, b.time, rtol=0, atol=1e-6)
        assert a.stamp == pytest.approx(b.stamp, abs=1e-6)
    # the sensor restarting its clock is followed at once, not held to the old offset
    clock = SensorClock()
    clock.observe(100.0, 5_000_000)
    s = clock.observe(100.5, 200_000)
    assert clock.host_time(s) == pytest.approx(100.5)


def test_receiver_times_out_and_filters_senders() -> None:
    with (
        UdpReceiver("127.0.0.1", 0, timeout=0.3) as rx,
        pytest.raises(DeviceTimeout, match="no LiDAR"),
    ):
        next(rx.packets())
    r, _ = _sim_returns(1)
    packets, packet_t = returns_to_packets(r["time"], r["laser"], r["range"], r["intensity"])
    with UdpReceiver("127.0.0.1", 0, sensor_address="10.9.9.9", timeout=0.4) as rx:
        send_packets(packets[:5], packet_t[:5], "127.0.0.1", rx.port, pace=0)
        with pytest.raises(DeviceTimeout):
            next(rx.packets())
        assert rx.foreign == 5


def test_not_a_pcap_is_a_clear_input_error(tmp_path: Path) -> None:
    bad = tmp_path / "x.pcap"
    bad.write_bytes(b"not a pcap at all")
    with pytest.raises(InputError, match="not a readable pcap"):
        read_pcap_packets(bad)
    with pytest.raises(InputError, match="does not exist"):
        read_pcap_packets(tmp_path / "missing.pcap")


def _reference(path: Path, model: str) -> list[np.ndarray]:
    cfg = vd.Config(model=getattr(vd.Model, model))
    return [pts for _stamp, pts in vd.read_pcap(str(path), cfg)]


@needs_data
@pytest.mark.parametrize(("path", "model"), [(VLP16_PCAP, "VLP16"), (HDL32_PCAP, "HDL32E")])
def test_pcap_replay_decodes_like_velodyne_decoder(path: Path, model: str) -> None:
    ref = _reference(path, model)
    decoder = PacketDecoder(model)
    revs = [v for s, p in read_pcap_packets(path) if (v := decoder.feed(s, p)) is not None]
    if (last := decoder.finish()) is not None:
        revs.append(last)
    assert [len(v.xyz) for v in revs] == [len(p) for p in ref]
    for v, p in zip(revs, ref, strict=True):
        assert np.allclose(v.xyz[:, 0], -p[:, 1]) and np.allclose(v.xyz[:, 1], p[:, 0])
        assert np.array_equal(v.ring, p[:, 6].astype(np.uint16))
    assert sum(len(v.xyz) for v in revs) == {"VLP16": 73486, "HDL32E": 146705}[model]


@needs_data
@pytest.mark.parametrize(("path", "model"), [(VLP16_PCAP, "VLP16"), (HDL32_PCAP, "HDL32E")])
def test_recordings_replayed_over_udp_at_recorded_pace(path: Path, model: str) -> None:
    packets = read_pcap_packets(path)
    ref = _reference(path, model)
    with UdpReceiver("127.0.0.1", 0, timeout=2.0) as rx:
        sender = threading.Thread(
            target=replay_udp, args=(packets, "127.0.0.1", rx.port), kwargs={"pace": 1.0}
        )
        sender.start()
        revs = _receive(rx, model, len(packets))
        sender.join()
    assert rx.counter.received == len(packets) and rx.counter.lost == 0
    assert [len(v.xyz) for v in revs] == [len(p) for p in ref]
    for v, p in zip(revs, ref, strict=True):
        assert np.allclose(v.xyz[:, 1], p[:, 0]) and np.allclose(v.xyz[:, 2], p[:, 2])

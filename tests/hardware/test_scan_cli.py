"""``truckloc scan`` and ``truckloc replay``: a headless scan of the simulated station (with
locate), of a pcap (and its replay, bit for bit), Ctrl-C on a real drive link (a simulated drive
on a pty pair, a simulated VLP-16 over UDP) stopping the motor and leaving nothing, and a device
failure as one line with exit 4."""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from test_motor_scanner import FAST_RPM, _sim_packets

from core.formats import load_cloud
from hardware.lidar.pcapfile import PcapWriter
from hardware.lidar.simsensor import send_packets
from hardware.ptycable import PtyCable
from hardware.sim.drive import SimDrive
from hardware.station import save_station
from hardware.station_settings import MotorSettings, Station
from truckloc_gui.cli import main

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _own_history(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A station scan with --site is recorded: into this test's history, not the user's."""
    monkeypatch.setenv("TRUCKLOC_DB", str(tmp_path / "history.sqlite3"))


def _station_file(path: Path, station: Station) -> Path:
    save_station(station, path)
    return path


def test_scan_of_the_simulated_station_with_locate(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["simulate", "--truck", "table1-1", "--seed", "3", "--density", "0.3",
                 "--out", str(tmp_path / "sim")]) == 0  # fmt: skip
    st = Station()
    st.sim = dataclasses.replace(st.sim, truck="table1-1", seed=3, density=0.3, realtime=0.0)
    station = _station_file(tmp_path / "station.toml", st)
    out = tmp_path / "out"
    code = main(["scan", "--station", str(station), "--out", str(out),
                 "--site", str(tmp_path / "sim" / "site.toml")])  # fmt: skip
    printed = capsys.readouterr().out
    assert "360.0 degrees" in printed and "lost packets" in printed
    assert sorted(p.name for p in out.iterdir()) == ["recording", "result.json", "scan.pcd"]
    result = json.loads((out / "result.json").read_text())
    # the command's part: the result written and the exit code following it (whether the
    # method passes this sparse scan is the method's business, and its tuning moves)
    assert code == (0 if result["ok"] else 3), printed
    if result["ok"]:
        assert 12.0 < result["length"] < 14.0
    else:
        assert "NOT LOCALIZED" in printed and result["error"]
    assert len(load_cloud(out / "scan.pcd")) > 100_000
    assert [p.name for p in tmp_path.iterdir() if ".part-" in p.name] == []


def _pcap_station(
    tmp_path: Path,
    revolutions: int = 5,
    seconds: float = 1.0,
    model: str = "VLP16",
    pid: int = 0,
    first: int = 0,
) -> Path:
    packets, packet_t, _ = _sim_packets(seconds)
    if first:
        packets, packet_t = packets[:first], packet_t[:first]
    with PcapWriter(tmp_path / "lane.pcap") as w:
        for t, p in zip(packet_t, packets, strict=True):
            w.write(1.7e9 + float(t), p[:-1] + bytes([pid]) if pid else p)
    st = Station()
    st.lidar = dataclasses.replace(
        st.lidar, source="pcap", pcap=str(tmp_path / "lane.pcap"), pace=0.0,
        revolutions=revolutions, model=model,
    )  # fmt: skip
    st.motor = dataclasses.replace(st.motor, port="none")
    return _station_file(tmp_path / "station.toml", st)


def test_scan_of_a_pcap_and_its_replay_bit_for_bit(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    station = _pcap_station(tmp_path)
    out = tmp_path / "out"
    assert main(["scan", "--station", str(station), "--out", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["recording", "scan.pcd"]
    assert sorted(p.name for p in (out / "recording").iterdir()) == [
        "encoder.csv", "lidar.pcap", "recording.json"
    ]  # fmt: skip
    capsys.readouterr()
    code = main(["replay", str(out / "recording"), "--compare", str(out / "scan.pcd"),
                 "--out", str(tmp_path / "again.pcd")])  # fmt: skip
    printed = capsys.readouterr().out
    assert code == 0 and "identical to" in printed and "bit for bit" in printed, printed
    assert len(load_cloud(tmp_path / "again.pcd")) == len(load_cloud(out / "scan.pcd"))
    # a different scan is told apart
    other = tmp_path / "other"
    st2 = _pcap_station(tmp_path, revolutions=4)
    assert main(["scan", "--station", str(st2), "--out", str(other)]) == 0
    capsys.readouterr()
    assert main(["replay", str(out / "recording"), "--compare", str(other / "scan.pcd")]) == 1
    assert "differs from" in capsys.readouterr().out


def test_scan_into_an_existing_folder_is_refused(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    station = _pcap_station(tmp_path)
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "keep.txt").write_text("x")
    assert main(["scan", "--station", str(station), "--out", str(tmp_path / "out")]) == 2
    assert "already exists" in capsys.readouterr().err
    assert main(["replay", str(tmp_path / "nowhere")]) == 2


def test_packets_of_another_model_are_named_in_one_line(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """A short pcap of model-id 33 packets with VLP32C configured: the decoder's own
    RuntimeError escaped from finish() as an internal error."""
    station = _pcap_station(tmp_path, seconds=0.1, model="VLP32C", pid=33, first=20)
    assert main(["scan", "--station", str(station), "--out", str(tmp_path / "out")]) == 4
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "HDL32E (model id 33)" in err[0] and "VLP32C (model id 40)" in err[0]
    assert not (tmp_path / "out").exists()


def test_fewer_revolutions_than_wanted_says_wanted_and_found(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    station = _pcap_station(tmp_path, revolutions=20, seconds=0.35)
    assert main(["scan", "--station", str(station), "--out", str(tmp_path / "out")]) == 4
    err = capsys.readouterr().err
    assert "3 of the 20 LiDAR revolutions wanted ([lidar] revolutions) were found" in err, err
    # the raw recording of the refused scan is kept, alone, for the lab
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["recording"]


def _free_udp_port() -> int:
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    return port


def _live_station(tmp_path: Path, cable_path: str, port: int, rpm: float) -> Path:
    st = Station()
    st.lidar = dataclasses.replace(st.lidar, source="udp", host="127.0.0.1", port=port, timeout=2.0)
    st.motor = dataclasses.replace(
        st.motor, port=cable_path, parity="N", baud=115200, speed_rpm=rpm, poll_s=0.02,
        timeout=0.2, spinup_timeout=3.0,
    )  # fmt: skip
    return _station_file(tmp_path / "station.toml", st)


def _cli(*args: str) -> subprocess.Popen[str]:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.Popen(
        [sys.executable, "-m", "truckloc_gui.cli", *args],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def test_ctrl_c_stops_the_motor_and_writes_nothing(cable: PtyCable, tmp_path: Path) -> None:
    port = _free_udp_port()
    station = _live_station(tmp_path, cable.a_path, port, rpm=10.0)  # 6 s per revolution
    drive = MotorSettings(port=cable.b_path, parity="N", baud=115200, speed_rpm=10.0)
    sim = SimDrive(cable.b_path, drive, accel_rpm_s=400.0).start()
    packets, packet_t, _ = _sim_packets(3.5)
    stop = threading.Event()
    out = tmp_path / "out"
    proc = _cli("scan", "--station", str(station), "--out", str(out))
    sender: threading.Thread | None = None
    try:
        deadline = time.monotonic() + 30
        while not sim.model.running and time.monotonic() < deadline:
            time.sleep(0.02)  # connected (UDP bound) and the motor started
        assert sim.model.running, proc.stderr.read() if proc.poll() is not None else "no start"
        sender = threading.Thread(
            target=send_packets, args=(packets, packet_t, "127.0.0.1", port),
            kwargs={"stop": stop}, daemon=True,
        )  # fmt: skip
        sender.start()
        assert proc.stdout is not None
        line = proc.stdout.readline()  # the first progress line: the scan is under way
        assert line.startswith("scanning:"), line
        proc.send_signal(signal.SIGINT)
        _out, err = proc.communicate(timeout=20)
        assert proc.returncode == 130, err
        assert err.strip().splitlines() == ["truckloc: interrupted"]
        assert not sim.model.running  # the motor was told to stop
        assert not out.exists() and list(tmp_path.glob(".out.part-*")) == []
    finally:
        stop.set()
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        if sender is not None:
            sender.join()
        sim.stop()


def test_a_device_failure_is_one_line_and_exit_4(tmp_path: Path) -> None:
    station = _live_station(tmp_path, str(tmp_path / "no-such-port"), _free_udp_port(), FAST_RPM)
    proc = _cli("scan", "--station", str(station), "--out", str(tmp_path / "out"))
    _out, err = proc.communicate(timeout=60)
    assert proc.returncode == 4, err
    assert len(err.strip().splitlines()) == 1 and "motor" in err.lower(), err
    assert not (tmp_path / "out").exists() and list(tmp_path.glob(".out.part-*")) == []


@pytest.mark.parametrize("args", [["scan", "--help"], ["replay", "--help"]])
def test_help_of_the_new_commands(args: list[str], capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as e:
        main(args)
    assert e.value.code == 0 and "usage: truckloc" in capsys.readouterr().out

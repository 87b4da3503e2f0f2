"""The station file: defaults load, every typo is named with its key and line (exit 2), saving
is atomic and keeps a technician's comments, and open_arm/open_scanner honour the file."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from core.errors import SiteError
from hardware.factory import open_arm, open_scanner
from hardware.protocols import Arm, Scanner
from hardware.station import Station, default_station_path, load_station, save_station

ROOT = Path(__file__).resolve().parents[2]


def test_shipped_station_files_load() -> None:
    sim = load_station(default_station_path())
    assert sim.lidar.source == "sim" and sim.arm.port == "sim" and sim.motor.speed_rpm == 1.5
    real = load_station(ROOT / "resources" / "station_example.toml")
    assert real.lidar.source == "udp" and real.lidar.port == 2368
    assert (real.arm.baud, real.arm.parity, real.arm.unit) == (19200, "E", 1)
    assert real.motor.registers.encoder == 3 and real.mount.offset == [0.0, 0.0, 0.08]


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("[arm]\nbaud = 19200\nbuad = 9600\n", r"line 3: \[arm\] buad: unknown key"),
        ("[arm]\n\nparity = 'X'\n", r"line 3: \[arm\] parity: must be one of 'N', 'E', 'O'"),
        ("[motor]\nspeed_rpm = 'fast'\n", r"line 2: \[motor\] speed_rpm: must be a number"),
        ("[motor]\nspeed_rpm = 0\n", r"\[motor\] speed_rpm: must be positive"),
        ("[motor.registers]\nencoder = -1\n", r"line 2: \[motor.registers\] encoder"),
        ("[mount]\noffset = [0, 1]\n", r"line 2: \[mount\] offset: must be three numbers"),
        ("[lidar]\nport = 2368.5\n", r"\[lidar\] port: must be a whole number"),
        ("[lidar]\nsource = 'usb'\n", r"\[lidar\] source: must be one of"),
        ("[lidra]\nport = 1\n", r"line 1: unknown table or key 'lidra'"),
        ("schema_version = 7\n", r"schema_version 7 is not supported"),
        ("[arm\nport = 1\n", r"is not valid TOML"),
        ("[arm]\nunit = 0\n", r"line 2: \[arm\] unit: must be 1..247, got 0"),
        ("[motor]\nunit = 300\n", r"\[motor\] unit: must be 1..247, got 300"),
        ("[arm]\nbaud = 99999999999\n", r"\[arm\] baud: must be 1..12000000"),
    ],
)
def test_typos_are_named_with_key_and_line(tmp_path: Path, text: str, match: str) -> None:
    path = tmp_path / "station.toml"
    path.write_text(text)
    with pytest.raises(SiteError, match=match) as err:
        load_station(path)
    assert err.value.exit_code == 2
    assert "\n" not in str(err.value)


def test_missing_file_is_a_site_error(tmp_path: Path) -> None:
    with pytest.raises(SiteError, match="does not exist"):
        load_station(tmp_path / "nope.toml")


def test_save_roundtrip_keeps_comments(tmp_path: Path) -> None:
    path = tmp_path / "station.toml"
    path.write_text("# my station\n[arm]\nport = '/dev/ttyUSB1'  # the PLC\n")
    st = load_station(path)
    st.arm.baud = 115200
    st.mount.roll_deg = -0.25
    save_station(st, path)
    text = path.read_text()
    assert "# my station" in text and "# the PLC" in text
    back = load_station(path)
    assert back.arm.port == "/dev/ttyUSB1" and back.arm.baud == 115200
    assert back.mount.roll_deg == -0.25 and back.motor == Station().motor
    assert [p.name for p in tmp_path.iterdir()] == ["station.toml"]  # no temp file left


def test_open_devices_follow_the_file() -> None:
    st = load_station(default_station_path())
    st.sim.seconds_per_point = 0.05
    scanner = open_scanner(st)
    assert isinstance(scanner, Scanner)
    arm = open_arm(st)
    assert isinstance(arm, Arm)
    arm.connect()
    try:
        import numpy as np

        out = arm.send_plan(np.array([[1.0, 2.0, 0.0], [0.5, -1.0, 0.0]]))
        assert out.done and out.done_count == 2
    finally:
        arm.disconnect()


def test_connect_all_reports_every_device(tmp_path: Path) -> None:
    from hardware.protocols import DeviceState
    from hardware.status import connect_all, summary

    st = load_station(default_station_path())
    good = open_arm(st)
    st.arm.port = str(tmp_path / "no-such-port")
    bad = open_arm(st)
    reports = connect_all({"scanner": open_scanner(st), "arm": good, "spare arm": bad})
    try:
        assert [r.ok for r in reports] == [True, True, False]
        assert reports[2].state == DeviceState.DISCONNECTED and "cannot open" in reports[2].message
        text = summary(reports)
        assert text.splitlines()[1].startswith("arm: simulated arm connected")
        assert "spare arm: arm disconnected: " in text
    finally:
        good.disconnect()


def test_the_simulated_lidar_sits_where_sim_mount_error_says_not_where_mount_says(
    tmp_path: Path,
) -> None:
    from hardware.sim.scene import SIM_MOUNT
    from hardware.sim.sim_scanner import SimScanner, assembly_mount, sensor_mount

    p = tmp_path / "station.toml"
    p.write_text(
        "[mount]\nroll_deg = 0.1\n"
        "[sim]\nmount_error = {roll_deg = -0.5, pitch_deg = 0.8, yaw_deg = 0.2, "
        "offset = [0.02, -0.03, 0.01]}\n"
    )
    st = load_station(p)
    assert st.sim.mount_error.pitch_deg == 0.8 and st.sim.mount_error.offset == [0.02, -0.03, 0.01]
    scanner = SimScanner(st)
    scanner.connect()
    scene = scanner.scene
    assert math.isclose(scene.mount.roll, math.radians(-0.5)) and scene.mount.offset[1] == -0.03
    assert math.isclose(sensor_mount(st).pitch, math.radians(0.8))
    assert math.isclose(scene.assembly_mount.roll, math.radians(0.1))
    assert assembly_mount(st).offset == (0.0, 0.0, 0.0)
    # nothing said: the simulator's own seat, assembled as it is (a calibrated station)
    default = SimScanner(Station())
    default.connect()
    assert default.scene.mount is SIM_MOUNT and default.scene.assembly_mount is SIM_MOUNT
    bad = tmp_path / "bad.toml"
    bad.write_text("[sim]\nmount_error = {roll = 0.5}\n")
    with pytest.raises(SiteError, match=r"\[sim.mount_error\] roll: unknown key"):
        load_station(bad)

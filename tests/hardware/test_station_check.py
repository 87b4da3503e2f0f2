"""``truckloc station check``: the simulated station passes every step; each FAIL case is made to
happen with the real protocol on the other side (packets over UDP loopback, the simulated drive
and arm controller on real pty pairs) and is reported at the right step."""

from __future__ import annotations

import dataclasses
import json
import math
import threading
from pathlib import Path

import pytest
from test_motor_scanner import _sim_packets

from hardware.check.arm import check_arm
from hardware.check.drive import check_drive
from hardware.check.lidar import check_lidar
from hardware.check.report import FAIL, PASS, SKIP, CheckStep
from hardware.check.scan import mount_halves_step, mount_roll_step
from hardware.check.simsensor import free_udp_port
from hardware.lidar.simsensor import send_packets
from hardware.ptycable import PtyCable
from hardware.sim.controller import ControllerSettings, SimController
from hardware.sim.drive import SimDrive
from hardware.station import save_station
from hardware.station_settings import MountSettings, Station
from truckloc_gui.cli import main


def _outcomes(steps: list[CheckStep]) -> dict[str, str]:
    return {s.name: s.outcome for s in steps}


def _sim_station() -> Station:
    st = Station()
    st.sim = dataclasses.replace(st.sim, density=0.3, realtime=0.0)
    return st


def test_the_simulated_station_passes_every_step(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    save_station(_sim_station(), tmp_path / "station.toml")
    code = main(["station", "check", "--station", str(tmp_path / "station.toml"),
                 "--out", str(tmp_path / "report")])  # fmt: skip
    printed = capsys.readouterr().out
    assert code == 0, printed
    doc = json.loads((tmp_path / "report" / "station-check.json").read_text())
    steps = {(s["device"], s["name"]): s["outcome"] for s in doc["steps"]}
    assert doc["ok"] is True and len(steps) == 18
    assert [k for k, v in steps.items() if v != PASS] == []
    assert {d for d, _ in steps} == {"lidar", "drive", "scan", "arm"}
    assert "ALL STEPS PASSED" in (tmp_path / "report" / "station-check.txt").read_text()
    assert (tmp_path / "report" / "station-check.pdf").read_bytes()[:5] == b"%PDF-"


def _udp_station(port: int, model: str = "VLP16") -> Station:
    st = Station()
    st.lidar = dataclasses.replace(
        st.lidar, source="udp", host="127.0.0.1", port=port, timeout=1.0, model=model
    )
    return st


def test_no_packets_fails_at_packets_arriving() -> None:
    steps = check_lidar(_udp_station(free_udp_port()), seconds=1.0)
    assert steps[0].name == "packets arriving" and steps[0].outcome == FAIL
    assert "no LiDAR packet on UDP port" in steps[0].figure and "Host IP" in steps[0].advice
    assert all(s.outcome == SKIP for s in steps[1:])


def test_packets_of_another_model_fail_at_model() -> None:
    port = free_udp_port()
    packets, packet_t, _ = _sim_packets(2.5)
    stop = threading.Event()
    sender = threading.Timer(0.3, send_packets, args=(packets, packet_t, "127.0.0.1", port),
                             kwargs={"stop": stop})  # fmt: skip
    sender.start()
    try:
        steps = check_lidar(_udp_station(port, model="VLP32C"), seconds=1.0)
    finally:
        stop.set()
        sender.join()
    out = _outcomes(steps)
    assert out["packets arriving"] == PASS and out["model"] == FAIL
    model = next(s for s in steps if s.name == "model")
    assert "VLP16 (model id 34)" in model.advice and "VLP32C (model id 40)" in model.advice
    assert out["lost packets"] == PASS and out["sensor clock"] == PASS


def _drive_station(cable: PtyCable, counts_per_rev: int = 20000) -> Station:
    st = Station()
    st.motor = dataclasses.replace(
        st.motor, port=cable.a_path, parity="N", baud=115200, speed_rpm=40.0,
        counts_per_rev=counts_per_rev, poll_s=0.02, timeout=0.2, spinup_timeout=3.0,
    )  # fmt: skip
    return st


@pytest.mark.parametrize("case", ["counting down", "wrong counts per revolution", "good"])
def test_drive_faults_fail_at_their_step(cable: PtyCable, case: str) -> None:
    st = _drive_station(cable)
    real = dataclasses.replace(
        st.motor, port=cable.b_path,
        counts_per_rev=36000 if case == "wrong counts per revolution" else 20000,
    )  # fmt: skip
    sim = SimDrive(cable.b_path, real, accel_rpm_s=400.0)
    sim.model.direction = -1 if case == "counting down" else 1
    sim.start()
    try:
        steps = check_drive(st, seconds=1.5)
    finally:
        sim.stop()
    out = _outcomes(steps)
    assert out["answers"] == PASS and out["reaches speed"] == PASS
    if case == "counting down":
        assert out["encoder direction"] == FAIL
        step = next(s for s in steps if s.name == "encoder direction")
        assert "counts DOWN" in step.figure and "A and B" in step.advice
    elif case == "wrong counts per revolution":
        assert out["encoder direction"] == PASS and out["counts per revolution"] == FAIL
        step = next(s for s in steps if s.name == "counts per revolution")
        assert step.values["measured"] == pytest.approx(36000, rel=0.03)
        assert "set [motor] counts_per_rev = 3" in step.advice
    else:
        assert set(out.values()) == {PASS}, steps
    assert not sim.model.running  # the motor was stopped


def test_a_drive_that_does_not_answer_fails_at_answers(tmp_path: Path) -> None:
    st = Station()
    st.motor = dataclasses.replace(st.motor, port=str(tmp_path / "ttyNONE"), timeout=0.1)
    steps = check_drive(st, seconds=0.5)
    assert steps[0].outcome == FAIL and steps[0].name == "answers"
    assert all(s.outcome == SKIP for s in steps[1:])


def test_a_silent_arm_fails_at_protocol(cable: PtyCable) -> None:
    ctl = SimController(cable.b_path, baudrate=115200, settings=ControllerSettings())
    ctl.model.silent = True
    ctl.start()
    st = Station()
    st.arm = dataclasses.replace(
        st.arm, port=cable.a_path, parity="N", baud=115200, timeout=0.1, retries=1, backoff=0.02
    )
    try:
        steps = check_arm(st)
    finally:
        ctl.stop()
    assert steps[0].name == "protocol" and steps[0].outcome == FAIL
    assert "no answer" in steps[0].figure and "[arm] port" in steps[0].advice
    assert [s.outcome for s in steps[1:]] == [SKIP, SKIP, SKIP]
    assert ctl.model.starts == []  # nothing was started


def test_a_wrong_mount_roll_is_read_from_the_ground() -> None:
    from hardware.sim.sim_scanner import SimScanner

    st = _sim_station()
    scanner = SimScanner(st)
    scanner.connect()
    slices = list(scanner.scan_slices(threading.Event()))
    true = slices[0].info["mount"]
    st.mount = MountSettings(
        offset=list(true.offset), roll_deg=math.degrees(true.roll) + 0.3,
        pitch_deg=math.degrees(true.pitch), yaw_deg=math.degrees(true.yaw),
    )  # fmt: skip
    step = mount_roll_step(slices, st)
    assert step.outcome == FAIL and step.values["roll_error_deg"] == pytest.approx(-0.3, abs=0.02)
    st.mount = dataclasses.replace(st.mount, roll_deg=math.degrees(true.roll))
    step = mount_roll_step(slices, st)
    assert step.outcome == PASS and abs(step.values["roll_error_deg"]) < 0.02


def test_a_wrong_mount_pitch_and_offset_show_in_the_two_halves() -> None:
    """What a flat ground hides (pitch, offset across the axis) the halves' quick fit shows."""
    from hardware.sim.sim_scanner import SimScanner

    st = _sim_station()
    scanner = SimScanner(st)
    scanner.connect()
    slices = list(scanner.scan_slices(threading.Event()))
    true = slices[0].info["mount"]
    right = MountSettings(
        offset=list(true.offset), roll_deg=math.degrees(true.roll),
        pitch_deg=math.degrees(true.pitch), yaw_deg=math.degrees(true.yaw),
    )  # fmt: skip
    st.mount = dataclasses.replace(right, pitch_deg=right.pitch_deg + 0.3)
    step = mount_halves_step(slices, st)
    assert step.outcome == FAIL and "calibrate-mount" in step.advice
    assert step.values["pitch_error_deg"] == pytest.approx(-0.3, abs=0.03)
    st.mount = dataclasses.replace(right, offset=[true.offset[0] + 0.02, *true.offset[1:]])
    step = mount_halves_step(slices, st)
    assert step.outcome == FAIL and step.values["offset_error_mm"][0] == pytest.approx(-20, abs=3)
    st.mount = right
    step = mount_halves_step(slices, st)
    assert step.outcome == PASS, step.figure

"""An older controller whose register map ends before the DEPTH block (300): a read or write
there answers Modbus exception 2. Over a real pty pair with the simulated controller: "auto"
sends the plan without depth limits and says so, "required" refuses before anything is written,
"off" never writes the block, and a controller that holds the block but reads back something
else is still a verification failure."""

from __future__ import annotations

import contextlib
import dataclasses
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from hwrig import FAST, ArmRig, rig_on

from core.errors import DeviceError, ProtocolError, SiteError
from hardware.arm import depth_block as db
from hardware.arm import registers as rm
from hardware.check.arm import check_arm
from hardware.check.report import FAIL, PASS, SKIP
from hardware.modbus_line import ILLEGAL_DATA_ADDRESS, RefusedRequestError
from hardware.ptycable import PtyCable
from hardware.sim.controller import ControllerSettings
from hardware.station import load_station
from hardware.station_settings import DEPTH_BLOCK_MODES, Station
from truckloc_gui.cli import main

PTS = np.array([[1.0, 1.0, 0.0], [1.2, 2.0, 0.0]])
DEPTHS = np.array([[2.2, 1.4], [2.1, 1.45]])
NOTE = "arm controller does not take the DEPTH block"


older_rig_on = contextlib.contextmanager(rig_on)


def _older() -> ControllerSettings:
    return dataclasses.replace(ControllerSettings(**vars(FAST)), depth_block=False)


@pytest.fixture
def older_rig(cable: PtyCable) -> Iterator[ArmRig]:
    yield from rig_on(cable, _older())


def _with_mode(rig: ArmRig, mode: str) -> ArmRig:
    rig.link.settings = dataclasses.replace(rig.link.settings, depth_block=mode)
    return rig


def test_the_older_map_answers_illegal_address_past_299(older_rig: ArmRig) -> None:
    older_rig.link.connect()
    assert len(older_rig.link.line.read(rm.PLAN_ID, 4)) == 4
    with pytest.raises(RefusedRequestError) as got:
        older_rig.link.line.read(rm.DEPTH, rm.DEPTH_WORDS)
    assert got.value.code == ILLEGAL_DATA_ADDRESS
    assert older_rig.link.holds_depth_block() is False


def test_auto_sends_the_plan_without_the_block_and_says_so(older_rig: ArmRig) -> None:
    out = older_rig.link.send_plan(PTS, depths_arm=DEPTHS)
    assert out.done and out.done_count == 2
    assert out.info["depth_block"] == db.NOT_HELD
    assert out.info["depth_note"].startswith(NOTE)
    assert (
        "depth limits are not sent; the controller's own depth logic applies"
        in (out.info["depth_note"])
    )
    sampled = older_rig.controller.model.sampled
    assert [s.mm for s in sampled] == [(1000, 1000, 0), (1200, 2000, 0)]
    assert [s.depth_mm for s in sampled] == [None, None]
    again = older_rig.link.send_plan(PTS, depths_arm=DEPTHS)  # same connection: probed once
    assert again.done and again.info["depth_block"] == db.NOT_HELD


def test_auto_on_a_full_controller_sends_the_block(arm_rig: ArmRig) -> None:
    out = arm_rig.link.send_plan(PTS, depths_arm=DEPTHS)
    assert out.done and out.info["depth_block"] == db.SENT and out.info["depth_note"] == ""
    assert [s.depth_mm for s in arm_rig.controller.model.sampled] == [(2200, 1400), (2100, 1450)]


def test_required_refuses_before_anything_is_written(older_rig: ArmRig) -> None:
    rig = _with_mode(older_rig, db.REQUIRED)
    with pytest.raises(DeviceError) as got:
        rig.link.send_plan(PTS, depths_arm=DEPTHS)
    assert got.value.msg_id == db.M_REQUIRED and got.value.exit_code == 4
    assert "nothing was sent" in str(got.value) and "\n" not in str(got.value)
    regs = rig.controller.model.regs
    assert rig.controller.model.starts == []
    assert regs[rm.PLAN_ID] == 0 and regs[rm.COUNT] == 0 and not any(regs[rm.POINTS : rm.DEPTH])


def test_required_on_a_full_controller_sends_the_block(arm_rig: ArmRig) -> None:
    out = _with_mode(arm_rig, db.REQUIRED).link.send_plan(PTS, depths_arm=DEPTHS)
    assert out.done and out.info["depth_block"] == db.SENT


def test_off_never_writes_the_block(arm_rig: ArmRig) -> None:
    rig = _with_mode(arm_rig, db.OFF)
    out = rig.link.send_plan(PTS, depths_arm=DEPTHS)
    assert out.done and out.info["depth_block"] == db.SENT_OFF
    assert 'depth_block = "off"' in out.info["depth_note"]
    assert not any(rig.controller.model.regs[rm.DEPTH : rm.REGISTER_SPAN])
    assert [s.depth_mm for s in rig.controller.model.sampled] == [None, None]


def test_off_on_the_older_map_runs(older_rig: ArmRig) -> None:
    out = _with_mode(older_rig, db.OFF).link.send_plan(PTS, depths_arm=DEPTHS)
    assert out.done and out.info["depth_block"] == db.SENT_OFF


def test_a_plan_without_depths_on_the_older_map_needs_no_probe(older_rig: ArmRig) -> None:
    out = older_rig.link.send_plan(PTS)
    assert out.done and out.info["depth_block"] == db.NO_DEPTHS and out.info["depth_note"] == ""


def test_a_block_held_but_read_back_otherwise_is_a_verification_failure(arm_rig: ArmRig) -> None:
    """A controller that keeps its own depth limit (it clamps what it is sent) is never taken for
    one without the block: the plan is refused, not started with the block silently dropped."""
    model = arm_rig.controller.model
    on_write = model.on_write

    def clamping(address: int, values: list[int]) -> None:
        on_write(address, values)
        if address == rm.DEPTH:
            model.regs[rm.DEPTH + 3] ^= 1  # the first depth limit held 1 mm off
        return None

    model.on_write = clamping  # type: ignore[method-assign]
    with pytest.raises(ProtocolError, match="does not hold the plan as written"):
        arm_rig.link.send_plan(PTS, depths_arm=DEPTHS)
    assert model.starts == []


def test_the_probe_is_asked_again_after_a_reconnect(older_rig: ArmRig) -> None:
    link = older_rig.link
    link.connect()
    assert link.holds_depth_block() is False
    link.disconnect()
    link.connect()
    assert link._depth_held is None  # a new connection: the controller may have been replaced


@pytest.mark.parametrize(
    ("mode", "outcome", "words"),
    [
        ("auto", PASS, NOTE),
        ("required", FAIL, "illegal data address"),
        ("off", SKIP, 'depth_block = "off"'),
    ],
)
def test_the_station_check_says_whether_the_block_is_held(
    cable: PtyCable, mode: str, outcome: str, words: str
) -> None:
    with older_rig_on(cable, _older()):
        st = Station()
        st.arm = dataclasses.replace(
            st.arm, port=cable.a_path, parity="N", baud=115200, timeout=0.15, depth_block=mode
        )
        steps = {s.name: s for s in check_arm(st)}
    step = steps["depth block"]
    assert step.outcome == outcome and words in step.figure
    assert [steps[n].outcome for n in ("protocol", "state and fault", "heartbeat")] == [PASS] * 3
    if outcome == FAIL:
        assert 'depth_block = "auto"' in step.advice


def test_the_station_check_passes_a_full_controller(arm_rig: ArmRig) -> None:
    st = Station()
    st.arm = dataclasses.replace(
        st.arm, port=arm_rig.cable.a_path, parity="N", baud=115200, depth_block="required"
    )
    step = {s.name: s for s in check_arm(st)}["depth block"]
    assert step.outcome == PASS and "300..303 answer" in step.figure


def test_the_station_file_setting(tmp_path: Path) -> None:
    assert DEPTH_BLOCK_MODES == (db.AUTO, db.REQUIRED, db.OFF)
    path = tmp_path / "station.toml"
    path.write_text('schema_version = 1\n[arm]\ndepth_block = "required"\n')
    assert load_station(path).arm.depth_block == "required"
    assert Station().arm.depth_block == "auto"
    path.write_text('schema_version = 1\n[arm]\ndepth_block = "maybe"\n')
    with pytest.raises(SiteError, match=r"depth_block.*one of 'auto', 'required', 'off'"):
        load_station(path)


def _cli_station(tmp_path: Path, port: str, mode: str) -> Path:
    path = tmp_path / "station.toml"
    path.write_text(
        f'schema_version = 1\n[arm]\nport = "{port}"\nparity = "N"\nbaud = 115200\n'
        f'timeout = 0.15\nheartbeat_s = 0.2\npoll_s = 0.02\ndepth_block = "{mode}"\n'
    )
    return path


def _depth_result(tmp_path: Path) -> Path:
    import json

    pts = PTS.tolist()
    data = {
        "schema_version": 1,
        "ok": True,
        "error": None,
        "corners": [[0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [0.0, 3.0, 0.0], [3.0, 3.0, 0.0]],
        "sampling_points": pts,
        "sampling_points_arm": pts,
        "sampling_surface_arm": [[p[0], p[1], d[0]] for p, d in zip(pts, DEPTHS, strict=True)],
        "sampling_depth_limit_arm": [[p[0], p[1], d[1]] for p, d in zip(pts, DEPTHS, strict=True)],
    }
    path = tmp_path / "result.json"
    path.write_text(json.dumps(data))
    return path


def test_arm_send_says_the_depth_limits_were_not_sent(
    cable: PtyCable, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    with older_rig_on(cable, _older()):
        station = _cli_station(tmp_path, cable.a_path, "auto")
        code = main(["arm", "send", str(_depth_result(tmp_path)), "--station", str(station)])
    printed = capsys.readouterr()
    out = printed.out
    assert code == 0, out
    assert printed.err == ""  # said once, on stdout: not an error
    lines = out.splitlines()
    assert any(line.startswith(NOTE) for line in lines), out
    surface = DEPTHS[0][0]
    line = f"point 1/2 sampled: x=1.000 y=1.000 m, surface {surface:.3f} m; no depth limit sent"
    assert line in lines, out  # the surface it was planned on, and plainly: no limit went in
    assert not any("z=0.000" in line for line in lines)
    assert lines[-1].endswith("done: 2 of 2 points sampled")


def test_arm_send_required_is_one_line_and_exit_4(cable: PtyCable, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    with older_rig_on(cable, _older()) as rig:
        station = _cli_station(tmp_path, cable.a_path, "required")
        code = main(["arm", "send", str(_depth_result(tmp_path)), "--station", str(station)])
        assert rig.controller.model.starts == []
    err = capsys.readouterr().err.strip()
    assert code == 4
    assert len(err.splitlines()) == 1 and 'depth_block is "required": nothing was sent' in err


def test_simulated_station_with_the_older_map(tmp_path: Path) -> None:
    """[sim] arm_depth_block = false: the station's own simulated arm has the older map."""
    from hardware.factory import open_arm

    path = tmp_path / "station.toml"
    path.write_text('schema_version = 1\n[arm]\nport = "sim"\n[sim]\narm_depth_block = false\n')
    link = open_arm(load_station(path))
    try:
        link.connect()
        assert link.holds_depth_block() is False
    finally:
        link.disconnect()


def test_arm_status_says_whether_the_block_is_held(cable: PtyCable, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    station = _cli_station(tmp_path, cable.a_path, "auto")
    with older_rig_on(cable, _older()):
        assert main(["arm", "status", "--station", str(station)]) == 0
    assert "  DEPTH       not held (registers 300..303 answer 'illegal data address')" in (
        capsys.readouterr().out.splitlines()
    )
    with older_rig_on(cable, ControllerSettings(**vars(FAST))):
        assert main(["arm", "status", "--station", str(station)]) == 0
    assert "  DEPTH       held" in capsys.readouterr().out.splitlines()


def test_arm_simulate_without_the_depth_block(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """`truckloc arm simulate --without-depth-block` plays the older controller on its own pty."""
    import signal
    import subprocess
    import sys

    proc = subprocess.Popen(
        [sys.executable, "-m", "truckloc_gui.cli", "arm", "simulate", "--without-depth-block",
         "--baud", "115200"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )  # fmt: skip
    try:
        assert proc.stdout is not None
        head = proc.stdout.readline()
        assert "older map without the DEPTH block" in head, head
        port = proc.stdout.readline().split("connect truckloc to: ")[1].strip()
        station = _cli_station(tmp_path, port, "auto")
        assert main(["arm", "status", "--station", str(station)]) == 0
        assert "  DEPTH       not held" in capsys.readouterr().out
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(10)

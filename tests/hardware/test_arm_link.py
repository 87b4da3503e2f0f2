"""The arm link against the simulated controller over real pseudo-terminals, faults included:
every case ends with a clear error or a finished plan, a plan never starts twice, no point is
dropped or changed, and the same link object works again afterwards."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from hwrig import ArmRig

from core.errors import DeviceDisconnected, DeviceError, DeviceTimeout, InputError
from hardware.arm import registers as rm
from hardware.protocols import Arm, PlanProgress
from hardware.sim.controller import FAULT_HEARTBEAT_LOST


def _points(k: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-20.0, 20.0, (k, 3))


def _sampled_mm(rig: ArmRig, plan_id: int) -> np.ndarray:
    return np.array([s.mm for s in rig.controller.model.sampled if s.plan_id == plan_id])


def _later(delay: float, fn) -> threading.Timer:  # type: ignore[no-untyped-def]
    t = threading.Timer(delay, fn)
    t.start()
    return t


def _wait_state(rig: ArmRig, state: int, timeout: float = 3.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        with rig.controller.model.lock:
            rig.controller.model.advance()
            if rig.controller.model.regs[rm.STATE] == state:
                return
        time.sleep(0.02)
    raise AssertionError(f"controller never reached state {state}")


def test_registers_roundtrip_negative_and_large() -> None:
    mm = np.array([[-1, 0, 1], [2**31 - 1, -(2**31) + 1, 123456789]])
    assert np.array_equal(rm.words_to_mm(rm.mm_to_words(mm)), mm)
    assert rm.mm_to_words(np.array([[-1, 0, 65536]]))[:2] == [0xFFFF, 0xFFFF]
    assert rm.next_plan_id(65535) == 1 and rm.next_plan_id(0) == 1 and rm.next_plan_id(7) == 8


def test_plan_runs_to_done_with_every_point_as_sent(arm_rig: ArmRig) -> None:
    pts = _points(32)
    progress: list[PlanProgress] = []
    assert isinstance(arm_rig.link, Arm)
    out = arm_rig.link.send_plan(pts, on_progress=progress.append)
    assert out.done and out.done_count == 32 and out.count == 32
    assert arm_rig.controller.model.starts == [out.plan_id]
    assert np.array_equal(_sampled_mm(arm_rig, out.plan_id), np.rint(pts * 1000))
    dones = [p.done_count for p in progress]
    assert dones == sorted(dones) and dones[-1] == 32
    assert {p.state for p in progress} >= {rm.STATE_MOVING, rm.STATE_DONE}


def test_plan_id_wraps_past_65535_to_1(arm_rig: ArmRig) -> None:
    model = arm_rig.controller.model
    with model.lock:
        model.regs[rm.ACK_PLAN] = 65535
    out = arm_rig.link.send_plan(_points(2))
    assert out.plan_id == 1 and out.done
    out2 = arm_rig.link.send_plan(_points(1))
    assert out2.plan_id == 2 and model.starts == [1, 2]


def test_bad_plans_refused_before_anything_is_written(arm_rig: ArmRig) -> None:
    for bad in (np.zeros((0, 3)), np.zeros((33, 3)), np.array([[np.nan, 0, 0]]), np.zeros((2, 2))):
        with pytest.raises(InputError):
            arm_rig.link.send_plan(bad)
    arm_rig.link.connect()
    status = arm_rig.link.read_status()
    assert status["PLAN_ID"] == 0 and status["COUNT"] == 0
    assert arm_rig.controller.model.starts == []


def test_corrupted_bytes_are_retried_and_the_plan_is_intact(arm_rig: ArmRig) -> None:
    pts = _points(12, seed=1)
    stop_noise = threading.Event()

    rng = np.random.default_rng(5)

    def noise() -> None:
        while not stop_noise.is_set():
            arm_rig.cable.corrupt(int(rng.integers(1, 3)), "ba" if rng.random() < 0.5 else "ab")
            # longer than one transaction's whole retry budget (4 x 0.15 s + backoff), so the
            # noise cannot spoil every try of one request; closer together it sometimes did
            time.sleep(float(rng.uniform(1.2, 1.6)))

    t = threading.Thread(target=noise, daemon=True)
    t.start()
    try:
        out = arm_rig.link.send_plan(pts)
    finally:
        stop_noise.set()
        t.join()
    assert out.done and out.done_count == 12
    assert arm_rig.controller.model.starts == [out.plan_id]
    assert np.array_equal(_sampled_mm(arm_rig, out.plan_id), np.rint(pts * 1000))
    assert arm_rig.link.line.errors > 0


def test_silent_controller_gives_a_timeout_then_the_link_recovers(arm_rig: ArmRig) -> None:
    arm_rig.controller.model.silent = True
    with pytest.raises(DeviceTimeout, match="no valid answer"):
        arm_rig.link.send_plan(_points(3))
    assert arm_rig.controller.model.starts == []
    arm_rig.controller.model.silent = False
    out = arm_rig.link.send_plan(_points(3))
    assert out.done and arm_rig.controller.model.starts == [out.plan_id]


def test_answers_lost_mid_plan_the_plan_is_followed_on(arm_rig: ArmRig) -> None:
    pts = _points(10, seed=2)
    cable = arm_rig.cable
    _later(0.25, lambda: cable.swallow(True, "ba"))
    _later(0.7, lambda: cable.swallow(False, "ba"))
    out = arm_rig.link.send_plan(pts)
    assert out.done and arm_rig.link.line.errors > 0
    assert arm_rig.controller.model.starts == [out.plan_id]
    assert np.array_equal(_sampled_mm(arm_rig, out.plan_id), np.rint(pts * 1000))


def test_cable_pulled_mid_plan_and_plugged_back(arm_rig: ArmRig) -> None:
    pts = _points(12, seed=3)
    cable = arm_rig.cable
    _later(0.3, cable.pull)
    _later(0.8, cable.plug)
    out = arm_rig.link.send_plan(pts)
    assert out.done and out.done_count == 12
    assert arm_rig.controller.model.starts == [out.plan_id]
    assert np.array_equal(_sampled_mm(arm_rig, out.plan_id), np.rint(pts * 1000))


def test_cable_pulled_for_good_is_reported_then_link_comes_back(arm_rig: ArmRig) -> None:
    link = arm_rig.link
    link.settings.link_lost_timeout = 0.6
    _later(0.25, arm_rig.cable.pull)
    with pytest.raises(DeviceDisconnected, match="lost the arm link") as got:
        link.send_plan(_points(32))
    assert got.value.msg_id == "arm_lost_during_plan"  # the window says it in its language
    assert isinstance(got.value.figures["err"], DeviceError)  # its cause, said in turn
    starts = list(arm_rig.controller.model.starts)
    assert len(starts) == 1
    time.sleep(1.2)  # the cable stays out longer than the controller's heartbeat timeout
    arm_rig.cable.plug()
    # the machine stopped safely when the heartbeat stalled; clear it as a technician would
    _wait_state(arm_rig, rm.STATE_FAULT)
    assert arm_rig.controller.model.regs[rm.FAULT] == FAULT_HEARTBEAT_LOST
    arm_rig.controller.model.clear_fault()
    out = link.send_plan(_points(2))
    assert out.done and arm_rig.controller.model.starts == [*starts, out.plan_id]


def test_heartbeat_stall_stops_the_machine_safely(arm_rig: ArmRig) -> None:
    link = arm_rig.link
    _later(0.2, lambda: link._hb_stop.set())
    out = link.send_plan(_points(32))
    assert out.state == rm.STATE_FAULT and out.fault == FAULT_HEARTBEAT_LOST
    assert out.done_count < 32


def test_controller_in_fault_refuses_and_nothing_is_written(arm_rig: ArmRig) -> None:
    arm_rig.controller.model.fault(9)
    with pytest.raises(DeviceError, match=r"not ready.*fault 9") as got:
        arm_rig.link.send_plan(_points(3))
    assert got.value.msg_id == "arm_not_ready" and got.value.figures["state"] == "fault"
    assert arm_rig.link.read_status()["PLAN_ID"] == 0
    arm_rig.controller.model.clear_fault()
    assert arm_rig.link.send_plan(_points(3)).done


def test_fault_mid_plan_is_the_outcome(arm_rig: ArmRig) -> None:
    _later(0.3, lambda: arm_rig.controller.model.fault(11))
    out = arm_rig.link.send_plan(_points(20))
    assert out.state == rm.STATE_FAULT and out.fault == 11 and 0 < out.done_count < 20
    assert arm_rig.controller.model.starts == [out.plan_id]


def test_controller_restart_mid_plan_is_reported_and_not_restarted(arm_rig: ArmRig) -> None:
    _later(0.3, arm_rig.controller.model.restart)
    with pytest.raises(DeviceError, match="restarted; the plan was not restarted") as got:
        arm_rig.link.send_plan(_points(20))
    assert got.value.msg_id == "arm_restarted"
    starts = list(arm_rig.controller.model.starts)
    assert len(starts) == 1
    time.sleep(0.3)
    assert arm_rig.controller.model.starts == starts
    out = arm_rig.link.send_plan(_points(2))
    assert out.done and arm_rig.controller.model.starts == [*starts, out.plan_id]


def test_abort_stops_the_plan(arm_rig: ArmRig) -> None:
    stop = threading.Event()
    _later(0.3, stop.set)
    out = arm_rig.link.send_plan(_points(20), stop=stop)
    assert out.state == rm.STATE_ABORTED and out.done_count < 20


def test_controller_silent_right_after_the_start_is_never_restarted(arm_rig: ArmRig) -> None:
    model = arm_rig.controller.model
    original = model.on_write

    def on_write(address: int, values: list[int]) -> None:
        original(address, values)
        if address == rm.COMMAND and values[0] == rm.COMMAND_START:
            model.silent = True  # took the start, then no answer ever again

    model.on_write = on_write  # type: ignore[method-assign]
    arm_rig.link.settings.ack_timeout = 0.8
    with pytest.raises(DeviceTimeout, match="it may have started; check the machine") as got:
        arm_rig.link.send_plan(_points(4))
    assert got.value.msg_id == "arm_no_answer_after_start"
    with model.lock:
        model.advance()  # the machine took the start on its own clock
    assert len(model.starts) == 1
    model.silent = False
    model.on_write = original  # type: ignore[method-assign]
    time.sleep(0.6)  # the 4 points finish
    out = arm_rig.link.send_plan(_points(2))
    assert out.done and len(model.starts) == 2 and out.plan_id == model.starts[0] + 1


def test_start_that_is_never_taken_is_withdrawn(arm_rig: ArmRig) -> None:
    model = arm_rig.controller.model
    model.settings.accept_delay = 60.0  # the controller never gets round to the command
    arm_rig.link.settings.ack_timeout = 0.5
    with pytest.raises(DeviceTimeout, match="withdrawn") as got:
        arm_rig.link.send_plan(_points(3))
    assert got.value.msg_id == "arm_start_withdrawn"
    assert str(got.value) == (
        "arm controller did not take plan 1 within 0.5 s; the start request was withdrawn "
        "(abort sent)"
    )
    model.settings.accept_delay = 0.0
    with model.lock:
        model.advance()
    assert model.starts == [] and model.regs[rm.COMMAND] == rm.COMMAND_NONE

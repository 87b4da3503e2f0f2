"""A line cut of 2-3 s just before a plan starts (the cable pulled and plugged back on a real pty
pair): waited for within link_lost_timeout, as during a plan; past it, the error says whether
anything was written, and nothing was started."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from hwrig import ArmRig

from core.errors import DeviceError


def _points(k: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-20.0, 20.0, (k, 3))


@pytest.mark.parametrize("noticed", [False, True])
def test_a_cut_just_before_the_start_is_waited_for(arm_rig: ArmRig, noticed: bool) -> None:
    """``noticed``: the heartbeat found the line gone (and closed it) before the send began."""
    link, cable = arm_rig.link, arm_rig.cable
    link.connect()
    link.settings.link_lost_timeout = 4.0
    pts = _points(4, seed=5)
    cable.pull()
    if noticed:
        end = time.monotonic() + 3.0
        while link.line.connected and time.monotonic() < end:
            time.sleep(0.02)
        assert not link.line.connected
    timer = threading.Timer(2.5, cable.plug)
    timer.start()
    try:
        out = link.send_plan(pts)
    finally:
        timer.join()
    assert out.done and out.done_count == 4
    assert arm_rig.controller.model.starts == [out.plan_id]
    sampled = [s.mm for s in arm_rig.controller.model.sampled if s.plan_id == out.plan_id]
    assert np.array_equal(np.array(sampled), np.rint(pts * 1000))


def test_a_cut_past_the_bound_says_nothing_was_written(arm_rig: ArmRig) -> None:
    link, cable = arm_rig.link, arm_rig.cable
    link.connect()
    link.settings.link_lost_timeout = 0.8
    cable.pull()
    with pytest.raises(DeviceError, match="before the plan was started") as err:
        link.send_plan(_points(3))
    assert "nothing was written" in str(err.value)
    assert err.value.msg_id == "arm_lost_before_start"
    assert arm_rig.controller.model.starts == []
    cable.plug()
    out = link.send_plan(_points(2))
    assert out.done and arm_rig.controller.model.starts == [out.plan_id]

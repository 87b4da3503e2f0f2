"""Shared real peers for the hardware tests: pty cables and the simulated arm controller
(fixtures are re-exported by conftest.py)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

from hardware.arm.link import ArmLink, ArmSettings
from hardware.modbus_line import LineSettings
from hardware.ptycable import PtyCable
from hardware.sim.controller import ControllerSettings, SimController

FAST = ControllerSettings(
    seconds_per_point=0.08,
    move_fraction=0.5,
    accept_delay=0.02,
    heartbeat_timeout=1.5,
    settle_seconds=0.3,
    boot_seconds=0.2,
)


@dataclass
class ArmRig:
    cable: PtyCable
    controller: SimController
    link: ArmLink


def make_link(path: str, **kw: float) -> ArmLink:
    line = LineSettings(path, baudrate=115200, parity="N", timeout=0.15, retries=3, backoff=0.05)
    opts = {
        "heartbeat_s": 0.2,
        "poll_s": 0.02,
        "ack_timeout": 2.0,
        "plan_timeout": 20.0,
        "link_lost_timeout": 3.0,
    }
    opts.update(kw)
    return ArmLink(ArmSettings(line, **opts))  # type: ignore[arg-type]


@pytest.fixture
def cable() -> Iterator[PtyCable]:
    with PtyCable() as c:
        yield c


def rig_on(cable: PtyCable, settings: ControllerSettings) -> Iterator[ArmRig]:
    """A simulated controller with ``settings`` on one end of the cable, the link on the other."""
    ctl = SimController(cable.b_path, baudrate=115200, settings=settings)
    ctl.start()
    link = make_link(cable.a_path)
    try:
        yield ArmRig(cable, ctl, link)
    finally:
        link.disconnect()
        ctl.stop()


@pytest.fixture
def arm_rig(cable: PtyCable) -> Iterator[ArmRig]:
    yield from rig_on(cable, ControllerSettings(**vars(FAST)))


def shared_data_dir() -> Path:
    """The real recordings: shared/data beside the checkout (as CI lays it), else /work/shared."""
    import os

    env = os.environ.get("TRUCKLOC_SHARED_DATA")
    candidates = [Path(env)] if env else []
    beside = Path(__file__).resolve().parents[3] / "shared" / "data"
    candidates += [beside, Path("/work/shared/data")]
    return next((c for c in candidates if c.is_dir()), candidates[0])
